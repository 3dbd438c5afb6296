#pragma once
// The Grid Search Engine family: a module that offers GridSearchIf to the modules bound to it.
// Its variants decide where the node grid lives (the Multi-resolution Hash-grid Memory, or
// nowhere when Neighbor Search is brute force).
#include "modules/common/module_base.h"
#include "modules/grid_engine/grid_search_if.h"

namespace scalempa {

class GridEngineIf : public ModuleBase, public GridSearchIf {
 protected:
  GridEngineIf(sc_core::sc_module_name name, BuildContext& ctx) : ModuleBase(name, ctx) {}
};

}  // namespace scalempa
