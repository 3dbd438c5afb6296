#include "models/planning/planning_bounds.h"

#include <algorithm>
#include <cmath>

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

}  // namespace scalempa
