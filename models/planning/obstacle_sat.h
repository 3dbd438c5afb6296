#pragma once
// How a collision check decides one link box against one obstacle: the double-precision SAT, or
// with a fixed datapath (architecture.datapath.format: fixed) the conservative fixed-point one
// of models/fixed/fixed_sat.h. The software planners' checkers and the Collision Check module
// both decide through this, so `run` plans as `plan` in either arithmetic.
//
// The fixed datapath's ranges come from the task: the largest |coordinate| a box centre can take
// (the obstacles' centres; the drone's workspace, an arm's reach ball) and the largest half
// extent (the obstacles'; the links', grown by the largest swept margin of a check step). A box
// beyond them, which the ranges should make impossible, is decided overlapping: conservative.
#include <optional>
#include <vector>

#include "models/fixed/fixed_sat.h"
#include "models/geometry/obb.h"
#include "models/planning/robot_datapath.h"
#include "models/robot/robot.h"

namespace scalempa {

class ObstacleSat {
 public:
  ObstacleSat() = default;  // double precision
  // `datapath`: the words and kinematics the link boxes come from (double precision if it is).
  ObstacleSat(const RobotDatapath& datapath, const Robot& robot, const std::vector<Obb>& obstacles,
              double resolution, bool swept_margin);

  bool overlap(const Obb& link, const Obb& obstacle) const;

 private:
  std::optional<FixedSat> fixed_;
};

}  // namespace scalempa
