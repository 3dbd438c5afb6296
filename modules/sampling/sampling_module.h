#pragma once
// The Sampling Module: `lfsr_lanes` LFSR lanes produce the batch's samples, one per lane per
// cycle, and the sample filter compares every pair (same finest-level cell, or closer than the
// minimum distance). What the lanes produce is defined once, in the kernel's sample stream
// (models/sampling/lfsr_sample_stream.h, whose words do not depend on the number of lanes), so
// the model sees exactly the software planner's x_rand; the module adds the lanes' time.
// Variants: `lfsr` takes the LFSR stream (planner.sampler lfsr); `rng` the software RNG's
// stream at the same rate, as an idealised sampler to measure what the LFSRs change.
#include "modules/sampling/sampling_if.h"

namespace scalempa {

class SamplingModule : public SamplingIf {
 public:
  SC_HAS_PROCESS(SamplingModule);
  SamplingModule(sc_core::sc_module_name name, BuildContext& ctx);
  // The module of a variant that draws the LFSR stream (`lfsr`) or the RNG's. The planner's
  // sampler must agree (the config checks see to it): std::logic_error otherwise.
  static std::unique_ptr<SamplingIf> make(const char* name, BuildContext& ctx, bool lfsr);

  ModuleDesign inventory() const override;

 protected:
  // Cycles to draw and filter a batch of `drawn` samples (a variant with other lanes or another
  // filter overrides this and its inventory).
  virtual std::int64_t batch_cycles(std::int64_t drawn) const;

 private:
  void run();

  UnitActivity* unit_;
  Stage stage_;  // the trace's lfsr+filter thread, for the VCD
  ActionCounter::Id sample_, filter_pair_;
  int jobs_full_ = 0, header_full_ = 0;  // critical-path entries of its output channels
};

}  // namespace scalempa
