// The grid planner in its CPU form, `grid-serial`: the same grids (T2, T3) and the same kernel,
// one sample at a time against the whole tree (batch size 1, speculation depth 1). Batches and
// speculation (T1) are the accelerator's way to keep its pipeline full; a single-threaded CPU
// gains nothing from them and pays their staler trees in iterations, so this is the planner a
// CPU user of the algorithm runs, and the one bench-planners times against `tree`.
#include "models/planning/grid_planner.h"

namespace scalempa {

std::unique_ptr<Planner> make_grid_serial_planner(const PlannerConfig& config, const Robot& robot) {
  PlannerConfig serial = config;
  serial.features.parallel_batches = false;
  serial.speculation_depth = 1;
  serial.reexecute_stale = false;
  return make_grid_planner(serial, robot);
}

}  // namespace scalempa
