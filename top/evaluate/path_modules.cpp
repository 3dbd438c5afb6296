#include "top/evaluate/path_modules.h"

namespace scalempa {

namespace {
bool starts(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}
}  // namespace

std::string module_of_part(const std::string& part) {
  if (starts(part, "ns_") || starts(part, "grid_engine") || part == "exploration_tree_memory")
    return "neighbor_search";
  if (starts(part, "cc_") || part == "sat" || starts(part, "obstacle_")) return "collision_check";
  if (starts(part, "tr_")) return "tree_refinement";
  if (part == "sampling") return "sampling";
  if (part == "multires_hash_grid_memory") return "multires_hash_grid_memory";
  return "other";
}

nlohmann::ordered_json path_shares_by_module(const nlohmann::ordered_json& report) {
  if (!report.is_object() || !report.contains("critical_path")) return nullptr;
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& p : report["critical_path"]["parts"]) {
    const std::string m = module_of_part(p["part"].get<std::string>());
    out[m] = out.value(m, 0.0) + p["share"].get<double>();
  }
  return out;
}

}  // namespace scalempa
