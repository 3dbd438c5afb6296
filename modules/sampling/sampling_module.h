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

 protected:
  // Cycles to draw and filter a batch of `drawn` samples (a variant with other lanes or another
  // filter overrides this and its inventory).
  virtual std::int64_t batch_cycles(std::int64_t drawn) const;

 private:
  void run();

  UnitActivity* unit_;
  ActionCounter::Id sample_, filter_pair_;
};

}  // namespace scalempa
