// The ablation's T1-off Tree Refinement (Sec. V-E): no conditional parallelism. Its registration
// makes the planner draw one sample per batch (planner.features.parallel_batches follows the
// variant), so there is nothing to speculate on, and it checks one parent or rewire motion at a
// time instead of keeping the collision-check queue full.
#include "modules/tree_refinement/tree_refinement_module.h"

namespace scalempa {

std::unique_ptr<TreeRefinementIf> make_serial_tree_refinement(const char* name, BuildContext& ctx) {
  return std::make_unique<TreeRefinementModule>(name, ctx, /*max_in_flight=*/1);
}

}  // namespace scalempa
