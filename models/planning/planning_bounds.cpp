#include "models/planning/planning_bounds.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "models/grid/obstacle_grid.h"
#include "models/util/input_error.h"
#include "models/util/number_text.h"

namespace scalempa {

void check_planning_bounds(const PlannerConfig& p, const Robot& robot) {
  const Config extent = robot.upper() - robot.lower();
  const double diagonal = extent.norm();
  if (p.stride > diagonal) {
    throw KeyError("planner.stride", "a step of " + number_text(p.stride) +
                                         " is longer than the whole configuration space of " +
                                         robot.name() + " (diagonal " + number_text(diagonal) +
                                         ")");
  }
  const double cell = p.node_grid.cell(p.stride);
  const char* cell_key =
      p.node_grid.finest_cell > 0 ? "planner.node_grid.finest_cell" : "planner.stride";
  if (extent.maxCoeff() / cell > kMaxCellsPerAxis) {
    throw KeyError(cell_key, "a finest node-grid cell of " + number_text(cell) +
                                 " cuts the widest axis (" + number_text(extent.maxCoeff()) +
                                 ") into more than " + number_text(kMaxCellsPerAxis) + " cells");
  }
  if (p.obstacle_grid.cell > 0) {
    const double side = robot.is_drone() ? robot.workspace_side() : 2 * robot.reach();
    if (side / p.obstacle_grid.cell > kMaxCellsPerAxis) {
      throw KeyError("planner.obstacle_grid.cell",
                     "a cell of " + number_text(p.obstacle_grid.cell) + " cuts the workspace (" +
                         number_text(side) + ") into more than " + number_text(kMaxCellsPerAxis) +
                         " cells per axis");
    }
  }
  // The longest motion checked: a steering step, a parent or rewire motion within r_near, or a
  // goal connection.
  const double longest = std::max({p.stride, p.radius_max(), p.tolerance()});
  if (longest / p.resolution() > kMaxCheckPoints) {
    const char* key =
        p.collision_resolution > 0 ? "planner.collision_resolution" : "planner.stride";
    throw KeyError(key, "check points every " + number_text(p.resolution()) + " on motions up to " +
                            number_text(longest) + " long are more than " +
                            number_text(kMaxCheckPoints) + " per motion");
  }
}

void check_obstacle_grid_bounds(const PlannerConfig& p, const Robot& robot, const Task& task) {
  const ObstacleGridConfig& g = p.obstacle_grid;
  const double cell = obstacle_cell_side(robot, task.obstacles, g);
  const ObstacleGridExtent e = obstacle_grid_extent(task.obstacles, cell);
  const std::string at = "task " + std::to_string(task.id) + ": obstacle-grid cells of " +
                         number_text(cell) + (g.cell > 0 ? "" : " (automatic)");
  const char* cell_key = "planner.obstacle_grid.cell";
  if (!p.features.hashing && e.bounding_cells > kMaxDenseGridCells) {
    throw KeyError(g.cell > 0 ? cell_key : "planner.features.hashing",
                   at + " make a dense grid (planner.features.hashing false) of " +
                       number_text(e.bounding_cells) + " cells over the obstacles' bounding box, " +
                       "more than " + std::to_string(static_cast<long long>(kMaxDenseGridCells)) +
                       "; raise planner.obstacle_grid.cell or set planner.features.hashing true");
  }
  if (e.obstacle_cells > kMaxObstacleGridCells) {
    throw KeyError(cell_key, at + " put the obstacles' AABBs over " +
                                 number_text(e.obstacle_cells) + " cells, more than " +
                                 std::to_string(static_cast<long long>(kMaxObstacleGridCells)) +
                                 " for the grid to visit; raise planner.obstacle_grid.cell " +
                                 "(0: automatic)");
  }
}

}  // namespace scalempa
