#pragma once
// x_rand from LFSR lanes, as the Sampling Module's hardware draws it (planner.sampler: lfsr).
//
// A lane holds one Lfsr16 per joint and one for the goal-bias decision, register r on its own
// primitive polynomial (Lfsr16::kMaximalTaps, entry r mod 8). Each register advances
// 16 steps per sample (its next-state network unrolled 16 times), so a sample's 16-bit word
// shares no bit with the previous one; one step per sample would make each word its
// predecessor shifted by one bit, i.e. successive samples strongly correlated.
//
// The stream is one sequence per register: sample k takes word k of every register. Lane l of
// L produces samples l, l + L, l + 2L, ... by leaping 16 L steps per sample (the standard
// leap-ahead LFSR), so the samples do not depend on the number of lanes: lanes set how many
// samples a cycle yields, never which. Register r of a task is seeded from
// derive_seed(task seed, r), never zero.
//
// A word w in [1, 65535] maps onto joint i as lower_i + (upper_i - lower_i) w / 2^16 (a
// multiply and a shift); the goal is taken when the goal register's word is below
// round(goal_bias 2^16), so goal_bias 0 never and 1 always takes it.
#include <cstdint>
#include <vector>

#include "models/geometry/types.h"
#include "models/sampling/lfsr16.h"

namespace scalempa {

class LfsrSampleStream {
 public:
  static constexpr std::uint32_t kStepsPerSample = 16;

  LfsrSampleStream(const Config& lower, const Config& upper, const Config& goal, double goal_bias,
                   std::uint64_t task_seed, int lanes);

  // The next sample: the goal, or uniform in the joint limits.
  Config next();

  int lanes() const { return static_cast<int>(lanes_.size()); }
  int registers_per_lane() const { return static_cast<int>(lower_.size()) + 1; }
  // The seed of register r (0 .. D - 1 the joints, D the goal bias) for a task seed.
  static std::uint16_t register_seed(std::uint64_t task_seed, int r);

 private:
  Config lower_, upper_, goal_;
  std::uint32_t goal_threshold_;  // words below it take the goal
  std::vector<std::vector<Lfsr16>> lanes_;
  std::vector<Lfsr16Leap> leaps_;  // register r's leap of kStepsPerSample x lanes steps
  std::uint64_t drawn_ = 0;
};

}  // namespace scalempa
