// Sampling with the software RNG's samples (planner.sampler rng): the stock module's lanes and
// filter and their time, drawing the reference stream instead of the LFSR words, so a run can
// show what the LFSRs' samples change in the plan while the hardware stays the same.
#include "modules/sampling/sampling_module.h"

namespace scalempa {

std::unique_ptr<SamplingIf> make_rng_sampling(const char* name, BuildContext& ctx) {
  return SamplingModule::make(name, ctx, /*lfsr=*/false);
}

}  // namespace scalempa
