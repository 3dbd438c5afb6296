#pragma once
// The Neighbor Search family's ports. It takes nearest-neighbour jobs (from Sampling) and
// neighbourhood jobs (from Collision Check) from one queue; steered, deduplicated extensions go
// to Collision Check, neighbourhoods and dropped samples to Tree Refinement. It reads candidate
// configurations from the Exploration Tree Memory and may look cells up through the Grid Search
// Engine.
#include "modules/common/module_base.h"
#include "modules/grid_engine/grid_search_if.h"

namespace scalempa {

class NeighborSearchIf : public ModuleBase {
 public:
  InPort<SearchJob> search_jobs;
  OutPort<Extension> extensions;      // to Collision Check: x_nearest -> x_new to check
  OutPort<RefineMessage> refinement;  // to Tree Refinement: ready or dropped
  sc_core::sc_port<GridSearchIf> engine;
  MemoryLink tree_memory;

 protected:
  NeighborSearchIf(sc_core::sc_module_name name, BuildContext& ctx)
      : ModuleBase(name, ctx),
        search_jobs("search_jobs"),
        extensions("extensions"),
        refinement("refinement"),
        engine("engine"),
        tree_memory("tree_memory", "exploration_tree_memory") {
    uses(tree_memory);
  }
};

}  // namespace scalempa
