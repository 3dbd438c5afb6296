#pragma once
// Configurations on a fixed-point datapath (architecture.datapath.format: fixed). Every joint
// value is a `bits`-wide word in one format, the one whose range holds the largest |joint limit|
// of the robot: the planner's metric weighs all joints alike, so one ulp for all of them gives
// distances the same resolution along every joint, and a squared distance is an integer sum of
// squared word differences (times ulp^2). Below 26 bits that sum is exactly representable in a
// double (2 (bits + 1) + 3 bits for up to 8 joints), so the planners' squared-distance
// comparisons on word-valued configurations are the exact integer comparisons a wide
// accumulator makes; above, they round at 2^-53 of the value, which only ties can tell apart.
//
// Costs: an edge is the square root of the exact squared distance rounded to the nearest ulp
// (the square-root unit's output word); cost-to-come sums edges in a register of twice the
// word (the same ulp, `bits` more integer bits), so costs are exact sums of integers of ulps.
#include <cstdint>

#include "models/fixed/fixed_format.h"
#include "models/geometry/types.h"
#include "models/robot/robot.h"

namespace scalempa {

class ConfigWords {
 public:
  ConfigWords(const Robot& robot, int bits);

  const FixedFormat& format() const { return format_; }
  double ulp() const { return format_.ulp(); }
  // q with every joint rounded to its nearest word within the joint's limits (saturating).
  Config round(const Config& q) const;
  // True if every entry of q is a word.
  bool is_word(const Config& q) const;
  // sqrt(|b - a|^2) rounded to the nearest ulp (a and b words).
  double edge(const Config& a, const Config& b) const;

 private:
  FixedFormat format_;
  Config lower_, upper_;
};

}  // namespace scalempa
