#pragma once
// The Collision Check family's ports. Extensions come from Neighbor Search (a free one goes back
// as a neighbourhood job, a colliding one is dropped to Tree Refinement); parent, rewire and goal
// motions come from Tree Refinement and are answered in order of completion, by tag. It loads
// obstacle OBBs from the Obstacle OBB Memory; variants may link further memories.
#include "modules/common/module_base.h"

namespace scalempa {

class CollisionCheckIf : public ModuleBase {
 public:
  InPort<Extension> extensions;
  InPort<MotionRequest> requests;
  OutPort<MotionResponse> responses;
  OutPort<SearchJob> search_jobs;     // neighbourhood jobs for free extensions
  OutPort<RefineMessage> refinement;  // colliding extensions, dropped
  MemoryLink obb_memory;

 protected:
  CollisionCheckIf(sc_core::sc_module_name name, BuildContext& ctx)
      : ModuleBase(name, ctx),
        extensions("extensions"),
        requests("requests"),
        responses("responses"),
        search_jobs("search_jobs"),
        refinement("refinement"),
        obb_memory("obb_memory", "obstacle_obb_memory") {
    uses(obb_memory);
  }
};

}  // namespace scalempa
