#include "top/evaluate/evaluate_pooled.h"

#include <vector>

#include "top/evaluate/report_fields.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

Json pooled_json(const PairedRatio& r, const char* measure, const std::string& over) {
  return Json{{"geomean", r.geomean ? Json(*r.geomean) : Json(nullptr)},
              {"ci95", r.ci95 ? Json::array({r.ci95->lo, r.ci95->hi}) : Json(nullptr)},
              {"n", r.n},
              {"measure", measure},
              {"over", over}};
}

// The pairs (A = ScaleMPA, B = the other) of every setting where both ran: ratios B/A, the
// other's cost over ScaleMPA's, i.e. ScaleMPA's speed-up.
std::vector<ReportPair> against_scalempa(const std::map<SettingKey, Json>& scalempa,
                                         const std::map<SettingKey, Json>& other,
                                         const std::string& suffix) {
  std::vector<ReportPair> out;
  for (const auto& [key, b] : other) {
    const std::string who = key.first;
    if (who.size() <= suffix.size() ||
        who.compare(who.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const auto a = scalempa.find({who.substr(0, who.size() - suffix.size()), key.second});
    if (a != scalempa.end()) out.push_back({a->second, b});
  }
  return out;
}

}  // namespace

void add_pooled_ratios(Json& e, const PaperPartReports& r) {
  Json pooled = Json::object();
  for (const char* design : {"moped", "racod"}) {
    const auto pairs = against_scalempa(r.scalempa, r.prior, std::string("/") + design);
    pooled[std::string(design) + "_speedup"] =
        pooled_json(pooled_ratio(pairs, "latency_ms"), "latency_ms", "every setting");
    pooled[std::string(design) + "_speedup_per_iteration"] =
        pooled_json(pooled_ratio(pairs, "latency_ms_per_iteration"), "latency_ms_per_iteration",
                    "every setting");
  }
  for (const char* planner : {"tree", "tree-brute"}) {
    const auto pairs = against_scalempa(r.scalempa, r.cpu, std::string("/") + planner);
    std::string name = std::string("cpu_") + planner + "_speedup";
    for (char& ch : name)
      if (ch == '-') ch = '_';
    // The planner's host wall time against the accelerator's latency.
    pooled[name] = pooled_json(pooled_ratio(pairs, "latency_ms", "wall_ms"),
                               "wall_ms over latency_ms", "every setting");
  }
  for (const char* config : {"T1", "T2", "T3", "all"}) {
    std::vector<ReportPair> pairs;
    for (const auto& [key, report] : r.ablation) {
      if (key.second != config) continue;
      const auto base = r.ablation.find({key.first, "baseline"});
      if (base != r.ablation.end()) pairs.push_back({report, base->second});
    }
    pooled[std::string("ablation_") + config] =
        pooled_json(pooled_ratio(pairs, "latency_ms"), "latency_ms", "the robots' middle settings");
  }
  // Path cost with and without cross-iteration parallelism (the same sample stream): T1 and all
  // over the baseline.
  for (const char* config : {"T1", "all"}) {
    std::vector<ReportPair> pairs;
    for (const auto& [key, report] : r.ablation) {
      if (key.second != config) continue;
      const auto base = r.ablation.find({key.first, "baseline"});
      if (base != r.ablation.end()) pairs.push_back({base->second, report});
    }
    pooled[std::string("ablation_") + config + "_path_cost"] =
        pooled_json(pooled_ratio(pairs, "path_cost"), "path_cost", "the robots' middle settings");
  }
  std::vector<ReportPair> multires;
  for (const auto& [key, off] : r.multires) {
    if (key.second != "false") continue;
    const auto on = r.multires.find({key.first, "true"});
    if (on != r.multires.end()) multires.push_back({off, on->second});
  }
  pooled["multires_latency_ratio"] = pooled_json(pooled_ratio(multires, "latency_ms"), "latency_ms",
                                                 "the robots' middle settings");
  e["pooled"] = pooled;
}

}  // namespace scalempa
