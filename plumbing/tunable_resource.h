#pragma once
// A resource of a part that `bench-resources` halves and doubles and `netlist` lists: each module
// and memory declares its own (HardwarePart::tunables), so a variant's lanes, units or testers
// come with the variant and top/cli/resource_list.cpp only collects them.
#include <string>
#include <vector>

namespace scalempa {

struct TunableResource {
  std::string key;  // under `architecture.`
  // The names its report bound goes by (a unit kind or a memory's name suffix); FIFOs and
  // latencies have no bound of their own.
  std::vector<std::string> bounds;
  // Empty: more of it costs area or energy. Otherwise why doubling it costs nothing.
  std::string free_reason;
};

}  // namespace scalempa
