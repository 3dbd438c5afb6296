#include "models/sampling/lfsr_sample_stream.h"

#include <cmath>
#include <stdexcept>

#include "models/util/rng.h"

namespace scalempa {

std::uint16_t LfsrSampleStream::register_seed(std::uint64_t task_seed, int r) {
  return Lfsr16::seed_from(derive_seed(task_seed, static_cast<std::uint64_t>(r)));
}

LfsrSampleStream::LfsrSampleStream(const Config& lower, const Config& upper, const Config& goal,
                                   double goal_bias, std::uint64_t task_seed, int lanes)
    : lower_(lower),
      upper_(upper),
      goal_(goal),
      goal_threshold_(static_cast<std::uint32_t>(std::lround(goal_bias * 65536.0))) {
  if (lanes < 1) throw std::logic_error("an LFSR sample stream needs a lane");
  const int registers = registers_per_lane();
  for (int l = 0; l < lanes; ++l) {
    std::vector<Lfsr16> lane;
    for (int r = 0; r < registers; ++r) {
      Lfsr16 reg(register_seed(task_seed, r),
                 Lfsr16::kMaximalTaps[static_cast<std::size_t>(r) % Lfsr16::kMaximalTaps.size()]);
      // Lane l's first sample is word l of the register: 16 (l + 1) steps from the seed.
      reg.advance(kStepsPerSample * static_cast<std::uint32_t>(l + 1));
      lane.push_back(reg);
    }
    lanes_.push_back(std::move(lane));
  }
  const std::uint32_t leap = kStepsPerSample * static_cast<std::uint32_t>(lanes);
  for (const Lfsr16& reg : lanes_.front()) leaps_.emplace_back(reg.taps(), leap);
}

Config LfsrSampleStream::next() {
  std::vector<Lfsr16>& lane = lanes_[drawn_ % lanes_.size()];
  ++drawn_;
  const int D = static_cast<int>(lower_.size());
  const bool to_goal = lane[static_cast<std::size_t>(D)].state() < goal_threshold_;
  Config q(D);
  for (int i = 0; i < D; ++i) {
    const double w = lane[static_cast<std::size_t>(i)].state();
    q[i] = lower_[i] + (upper_[i] - lower_[i]) * (w * 0x1.0p-16);
  }
  // Every register leaps to this lane's next sample, whichever branch was taken.
  for (std::size_t r = 0; r < lane.size(); ++r) lane[r].leap(leaps_[r]);
  return to_goal ? goal_ : q;
}

}  // namespace scalempa
