#pragma once
// How a motion's check points become link boxes: in double precision, or on the fixed-point
// datapath (architecture.datapath.format: fixed), where a check point is rounded to a
// configuration word (models/fixed/config_words.h) and its boxes come from the fixed-point
// kinematics (models/fixed/fixed_kinematics.h). The software planners' checkers and the
// Collision Check module both go through this, so `run` checks the points `plan` checks.
#include <optional>
#include <vector>

#include "models/config/datapath_config.h"
#include "models/fixed/config_words.h"
#include "models/fixed/fixed_kinematics.h"
#include "models/geometry/obb.h"
#include "models/robot/robot.h"

namespace scalempa {

class RobotDatapath {
 public:
  RobotDatapath(const DatapathConfig& datapath, const Robot& robot);

  // Check point k (1 .. points - 1) of a -> b: a + k / (points - 1) (b - a), as a word in fixed.
  Config check_point(const Config& a, const Config& b, int k, int points) const;
  // The swept margin of a -> b's check points (CollisionChecker::motion_margin). In fixed mode
  // a point sits up to half an ulp off the segment on every joint, so the step it covers grows
  // by one ulp per joint.
  double motion_margin(const Config& a, const Config& b, int points, bool swept) const;
  // The link boxes at q (for every link, grown by its kinematics' error bound in fixed mode).
  void link_obbs(const Config& q, std::vector<Obb>& out) const;

  bool fixed() const { return words_.has_value(); }
  const ConfigWords* words() const { return words_ ? &*words_ : nullptr; }
  const FixedKinematics* kinematics() const { return kinematics_ ? &*kinematics_ : nullptr; }

 private:
  const Robot* robot_;
  std::optional<ConfigWords> words_;
  std::optional<FixedKinematics> kinematics_;
};

}  // namespace scalempa
