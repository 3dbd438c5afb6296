#pragma once
// Limits that keep a planning task bounded in memory and time whatever the config says: grid
// coordinates that fit their cell keys, motions with a bounded number of check points, a step no
// longer than the configuration space, and an obstacle grid of bounded size. Checked before any
// planning, by every command that plans (and by check-config): once per robot, and the obstacle
// grid once per task; a violation is a KeyError naming the key to change.
#include "models/config/planner_config.h"
#include "models/robot/robot.h"
#include "models/workload/task_set.h"

namespace scalempa {

// Most cells along one axis of a grid (node or obstacle): cell coordinates stay well inside the
// 32-bit cell keys and the hash arithmetic.
inline constexpr double kMaxCellsPerAxis = 1 << 20;
// Most check points on one motion (steering, parent, rewire or goal connection).
inline constexpr double kMaxCheckPoints = 1 << 16;

// Most entries of a dense obstacle grid (planner.features.hashing false), one per cell of the
// obstacles' bounding box: 48 MB of modelled SRAM at its 12-byte entries (the default designs'
// dense grids have some 10^4), and a bound on the host's map of occupied cells.
inline constexpr double kMaxDenseGridCells = 1 << 22;
// Most cells the obstacle grid visits while it stores one task's obstacles (the cells of every
// obstacle's AABB, summed): a few seconds of host time at most.
inline constexpr double kMaxObstacleGridCells = 1 << 26;

void check_planning_bounds(const PlannerConfig& planner, const Robot& robot);

// The obstacle grid of `task` (built by the Grid Memory in `run`, by the grid planner's checker in
// `plan`) within kMaxDenseGridCells and kMaxObstacleGridCells at its cell side.
void check_obstacle_grid_bounds(const PlannerConfig& planner, const Robot& robot, const Task& task);

}  // namespace scalempa
