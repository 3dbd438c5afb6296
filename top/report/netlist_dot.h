#pragma once
// The Graphviz block diagram of `scalempa netlist --dot`: modules as boxes, memories as
// cylinders, each top-level channel as an edge from each writer to its reader (name and depth),
// each memory link as a dashed edge from the module to the memory. With the units detail each
// module is a cluster that also holds its lanes, units and stage buffers
// (top/report/netlist_dot_units.h), so the diagram shows the design's parallelism.
#include <optional>
#include <string>

#include "top/sim/design_description.h"

namespace scalempa {

enum class DotDetail { kModules, kUnits };

// `--dot-detail`'s values.
inline constexpr const char* kDotDetails = "modules|units";
// The detail a `--dot-detail` value names; nullopt for anything else.
std::optional<DotDetail> dot_detail(const std::string& value);

std::string netlist_dot(const DesignDescription& d, DotDetail detail = DotDetail::kUnits);

}  // namespace scalempa
