#pragma once
// The Graphviz block diagram of `scalempa netlist --dot`: modules as boxes, memories as
// cylinders, each top-level channel as an edge from each writer to its reader (name and depth),
// each memory link as a dashed edge from the module to the memory.
#include <string>

#include "top/sim/design_description.h"

namespace scalempa {

std::string netlist_dot(const DesignDescription& d);

}  // namespace scalempa
