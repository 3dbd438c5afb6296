#pragma once
// The Sampling Module: `lfsr_lanes` LFSR lanes produce the batch's samples, one per lane per
// cycle, and the sample filter compares every pair (same finest-level cell, or closer than the
// minimum distance). The samples themselves come from the shared sample stream, so the model sees
// exactly the software planner's x_rand; only the time is the hardware's.
#include "modules/sampling/sampling_if.h"

namespace scalempa {

class SamplingModule : public SamplingIf {
 public:
  SC_HAS_PROCESS(SamplingModule);
  SamplingModule(sc_core::sc_module_name name, BuildContext& ctx);

  ModuleDesign inventory() const override;

 private:
  void run();

  UnitActivity* unit_;
  ActionCounter::Id sample_, filter_pair_;
};

}  // namespace scalempa
