#include "top/cli/resource_list.h"

#include <algorithm>

namespace scalempa {
namespace {

std::string last_component(const std::string& name) {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// A FIFO key names one FIFO (a channel) or a stage buffer per lane or unit: ns_collect is
// ns_lane0_collect, ns_lane1_collect, ...
bool fifo_built(const std::string& key, const std::vector<std::string>& fifos) {
  const auto underscore = key.find('_');
  for (const std::string& f : fifos) {
    const std::string n = last_component(f);
    if (n == key) return true;
    if (underscore == std::string::npos) continue;
    const std::string head = key.substr(0, underscore), tail = key.substr(underscore);
    if (n.size() > key.size() && n.compare(0, head.size(), head) == 0 &&
        n.compare(n.size() - tail.size(), tail.size(), tail) == 0)
      return true;
  }
  return false;
}

}  // namespace

BuiltParts built_parts(const DesignDescription& d) {
  BuiltParts built;
  for (const MemoryStats& m : d.memories) built.memories.push_back(m.name);
  for (const FifoStats& f : d.fifos) built.fifos.push_back(f.name);
  for (const PartInfo& p : d.parts)
    built.tunables.insert(built.tunables.end(), p.tunables.begin(), p.tunables.end());
  return built;
}

std::vector<Resource> resources(const nlohmann::ordered_json& config, const BuiltParts& built) {
  const auto& arch = config["architecture"];
  std::vector<Resource> out;
  // The memories in the config's order: a built one's own list; one the design's variants do
  // not build, its keys, marked so.
  for (const auto& [name, m] : arch["memories"].items()) {
    const std::string section = "memories." + name;
    bool is_built = false;
    for (const Resource& r : built.tunables) {
      if (r.key.rfind(section + ".", 0) != 0) continue;
      out.push_back(r);
      is_built = true;
    }
    if (is_built) continue;
    out.push_back({section + ".ports", {name + "_memory"}, kNotBuilt});
    out.push_back({section + ".latency", {}, kNotBuilt});
    if (m.contains("banks")) out.push_back({section + ".banks", {name + "_memory"}, kNotBuilt});
  }
  for (const Resource& r : built.tunables)
    if (r.key.rfind("memories.", 0) != 0) out.push_back(r);
  for (const auto& [name, depth] : arch["fifos"].items())
    out.push_back({"fifos." + name, {}, fifo_built(name, built.fifos) ? "" : kNotBuilt});
  return out;
}

}  // namespace scalempa
