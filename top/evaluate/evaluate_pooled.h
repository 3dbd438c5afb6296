#pragma once
// The claims' numbers over many settings at once: ScaleMPA against the prior designs, the CPU
// planners, the ablation's baseline and single resolution, each pooled task by task over every
// setting's tasks both solved (report_fields.h pooled_ratio), into evaluate.json's `pooled`:
//   {NAME: {"geomean", "ci95": [lo, hi], "n", "measure", "over"}}
// with NAME moped_speedup, racod_speedup (and _per_iteration), cpu_tree_speedup,
// cpu_tree_brute_speedup (the accelerator's latency against the planner's wall time),
// ablation_T1, ablation_T2, ablation_T3, ablation_all (the baseline's latency over the
// config's, the robots' middle settings), ablation_T1_path_cost and ablation_all_path_cost (the
// config's path cost over the baseline's), multires_latency_ratio (on over off).
#include <map>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace scalempa {

using SettingKey = std::pair<std::string, std::string>;  // robot (or robot/design), setting

struct PaperPartReports {
  const std::map<SettingKey, nlohmann::ordered_json>& scalempa;  // (robot, setting)
  const std::map<SettingKey, nlohmann::ordered_json>& prior;     // (robot/design, setting)
  const std::map<SettingKey, nlohmann::ordered_json>& cpu;       // (robot/planner, setting)
  const std::map<SettingKey, nlohmann::ordered_json>& ablation;  // (robot, config)
  const std::map<SettingKey, nlohmann::ordered_json>& multires;  // (robot, "true"/"false")
};

void add_pooled_ratios(nlohmann::ordered_json& e, const PaperPartReports& reports);

}  // namespace scalempa
