#pragma once
// The deterministic sample stream: for the same seed and task every planner sees the same
// sequence of x_rand, so ablations compare like with like (as the paper's Fig. 10 does).
// planner.sampler picks the source: the hardware's LFSR lanes (models/sampling/) or a 64-bit
// software RNG (the reference: statistically ideal samples). Both the software planners and the
// timed model draw from here, so the choice changes the plan identically in both.
#include <cstdint>
#include <optional>

#include "models/geometry/types.h"
#include "models/robot/robot.h"
#include "models/sampling/lfsr_sample_stream.h"
#include "models/util/rng.h"

namespace scalempa {

class SampleStream {
 public:
  // `lfsr`: draw from `lanes` LFSR lanes (the samples do not depend on `lanes`).
  SampleStream(const Robot& robot, const Config& goal, double goal_bias, std::uint64_t seed,
               bool lfsr = false, int lanes = 1)
      : lower_(robot.lower()),
        upper_(robot.upper()),
        goal_(goal),
        goal_bias_(goal_bias),
        rng_(seed) {
    if (lfsr) lfsr_.emplace(lower_, upper_, goal_, goal_bias, seed, lanes);
  }

  // One x_rand: the goal with probability goal_bias, else uniform within the joint limits. Every
  // draw consumes the same number of random words, whichever branch it takes.
  Config next() {
    if (lfsr_) return lfsr_->next();
    const bool to_goal = rng_.uniform() < goal_bias_;
    Config q(lower_.size());
    for (int i = 0; i < q.size(); ++i) q[i] = rng_.uniform(lower_[i], upper_[i]);
    return to_goal ? goal_ : q;
  }

 private:
  Config lower_, upper_, goal_;
  double goal_bias_;
  Rng rng_;
  std::optional<LfsrSampleStream> lfsr_;
};

}  // namespace scalempa
