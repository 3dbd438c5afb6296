#include "models/planning/planning_bounds.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "models/util/input_error.h"

namespace scalempa {
namespace {

std::string num(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

}  // namespace

void check_planning_bounds(const PlannerConfig& p, const Robot& robot) {
  const Config extent = robot.upper() - robot.lower();
  const double diagonal = extent.norm();
  if (p.stride > diagonal) {
    throw KeyError("planner.stride", "a step of " + num(p.stride) +
                                         " is longer than the whole configuration space of " +
                                         robot.name() + " (diagonal " + num(diagonal) + ")");
  }
  const double cell = p.node_grid.cell(p.stride);
  const char* cell_key =
      p.node_grid.finest_cell > 0 ? "planner.node_grid.finest_cell" : "planner.stride";
  if (extent.maxCoeff() / cell > kMaxCellsPerAxis) {
    throw KeyError(cell_key, "a finest node-grid cell of " + num(cell) + " cuts the widest axis (" +
                                 num(extent.maxCoeff()) + ") into more than " +
                                 num(kMaxCellsPerAxis) + " cells");
  }
  if (p.obstacle_grid.cell > 0) {
    const double side = robot.is_drone() ? robot.workspace_side() : 2 * robot.reach();
    if (side / p.obstacle_grid.cell > kMaxCellsPerAxis) {
      throw KeyError("planner.obstacle_grid.cell", "a cell of " + num(p.obstacle_grid.cell) +
                                                       " cuts the workspace (" + num(side) +
                                                       ") into more than " + num(kMaxCellsPerAxis) +
                                                       " cells per axis");
    }
  }
  // The longest motion checked: a steering step, a parent or rewire motion within r_near, or a
  // goal connection.
  const double longest = std::max({p.stride, p.radius_max(), p.tolerance()});
  if (longest / p.resolution() > kMaxCheckPoints) {
    const char* key =
        p.collision_resolution > 0 ? "planner.collision_resolution" : "planner.stride";
    throw KeyError(key, "check points every " + num(p.resolution()) + " on motions up to " +
                            num(longest) + " long are more than " + num(kMaxCheckPoints) +
                            " per motion");
  }
}

}  // namespace scalempa
