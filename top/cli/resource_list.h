#pragma once
// The resources of a design that `bench-resources` halves and doubles: every memory's ports,
// latency and word banks, the lanes and units of every module, every FIFO's depth. The one list:
// bench-resources sweeps it, `netlist` prints it (with the reason a resource costs nothing where
// it declares one), and the resource-cost test doubles each entry and checks its area or energy.
// Each module and memory declares its own (HardwarePart::tunables, plumbing/tunable_resource.h);
// this only collects them, with the FIFOs of the config.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plumbing/tunable_resource.h"
#include "top/sim/design_description.h"

namespace scalempa {

using Resource = TunableResource;

// What the design built: the SystemC names of its memories and of every FIFO (a report's
// `memories` and `fifos`, or a DesignDescription's). A memory or FIFO of the config that the
// design's variants do not build is listed free ("not built"), and bench-resources skips it.
struct BuiltParts {
  std::vector<std::string> memories, fifos;
  // Every part's own resources, modules in pipeline order, then memories.
  std::vector<Resource> tunables;
};
// What `d` built.
BuiltParts built_parts(const DesignDescription& d);
inline constexpr const char* kNotBuilt = "not built by this design's variants";

// The resources of the design that `config` (a resolved config, as reports carry it) builds.
std::vector<Resource> resources(const nlohmann::ordered_json& config, const BuiltParts& built);

}  // namespace scalempa
