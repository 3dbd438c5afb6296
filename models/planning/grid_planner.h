#pragma once
// The grid-native ScaleMPA algorithm: RRT* with conditional parallelism (T1), the multi-resolution
// hash-grid neighbour search (T2) and the obstacle hash grid (T3); each feature that is switched
// off falls back to the baseline's brute force.
#include <memory>

#include "models/planning/planner.h"

namespace scalempa {

std::unique_ptr<Planner> make_grid_planner(const PlannerConfig& config, const Robot& robot);
// The same, one sample at a time on the whole tree (grid_serial_planner.cpp).
std::unique_ptr<Planner> make_grid_serial_planner(const PlannerConfig& config, const Robot& robot);

}  // namespace scalempa
