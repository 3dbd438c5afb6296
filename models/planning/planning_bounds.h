#pragma once
// Limits that keep a planning task bounded in memory and time whatever the config says: grid
// coordinates that fit their cell keys, motions with a bounded number of check points, and a
// step no longer than the configuration space. Checked once per robot, before any planning, by
// every command that plans (and by check-config); a violation is a KeyError naming the key to
// change.
#include "models/config/planner_config.h"
#include "models/robot/robot.h"

namespace scalempa {

// Most cells along one axis of a grid (node or obstacle): cell coordinates stay well inside the
// 32-bit cell keys and the hash arithmetic.
inline constexpr double kMaxCellsPerAxis = 1 << 20;
// Most check points on one motion (steering, parent, rewire or goal connection).
inline constexpr double kMaxCheckPoints = 1 << 16;

void check_planning_bounds(const PlannerConfig& planner, const Robot& robot);

}  // namespace scalempa
