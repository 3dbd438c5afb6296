#pragma once
// The Tree Refinement family's ports. It paces the batches (BatchStart to Sampling), takes the
// batch header, neighbourhoods and drops, asks Collision Check for parent, rewire and goal
// motions, commits through the Exploration Tree Memory and the Grid Search Engine, and tells the
// top level when the task is done.
#include "modules/common/module_base.h"
#include "modules/grid_engine/grid_search_if.h"

namespace scalempa {

class TreeRefinementIf : public ModuleBase {
 public:
  InPort<RefineMessage> refinement;
  OutPort<BatchStart> go;
  OutPort<MotionRequest> cc_requests;
  InPort<MotionResponse> cc_responses;
  sc_core::sc_port<GridSearchIf> engine;
  MemoryLink tree_memory;

  // Notified when the task handed over by start_task() is finished.
  virtual const sc_core::sc_event& task_done() const = 0;

 protected:
  TreeRefinementIf(sc_core::sc_module_name name, BuildContext& ctx)
      : ModuleBase(name, ctx),
        refinement("refinement"),
        go("go"),
        cc_requests("cc_requests"),
        cc_responses("cc_responses"),
        engine("engine"),
        tree_memory("tree_memory", "exploration_tree_memory") {
    uses(tree_memory);
  }
};

}  // namespace scalempa
