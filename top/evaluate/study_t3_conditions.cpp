// The study behind the ablation's T3 (grid-based collision check: 7.2x over the baseline in the
// paper, Sec. V-D, "the benefits of T3 scale with map size and obstacle density"): the baseline
// and T3 on every setting (obstacle count, and for the drone the map size), and on each arm's
// middle configuration with more and larger obstacles than the paper's settings (generated,
// uncertified tasks: both designs plan the same ones, and the ratio is over those both solved).
// Per point, the SAT tests and box tests per checked motion and collision check's share of the
// critical path say where T3's gain comes from and what caps it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "top/evaluate/claims_ledger.h"
#include "top/evaluate/evaluate_summary.h"
#include "top/evaluate/markdown_table.h"
#include "top/evaluate/path_modules.h"
#include "top/evaluate/report_fields.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

constexpr double kPaperT3 = 7.2;
// Tasks per generated point of the obstacle study (its tasks are generated, not certified).
constexpr int kGeneratedTasks = 6;

// The two ablation configurations the study compares (evaluate_plan.h ablation_configs()).
StudiedValues baseline_and_t3() {
  StudiedValues s;
  s.keys = {"architecture.tree_refinement.variant", "architecture.neighbor_search.variant",
            "architecture.collision_check.variant"};
  for (const AblationConfig& c : ablation_configs()) {
    if (std::string(c.name) != "baseline" && std::string(c.name) != "T3") continue;
    s.values.push_back({c.tree_refinement, c.neighbor_search, c.collision_check});
    s.names.push_back(c.name);
  }
  return s;
}

// Obstacle conditions beyond the paper's settings, on the arms: count and full-size range.
struct ObstacleCondition {
  int obstacles;
  const char* size_range;  // robot.environment.size_range
  const char* label;
};
// (The middle setting itself, 15 obstacles of the default sizes, is in the first part.) With 20
// obstacles of twice the size the generator finds no collision-free start for the ViperX 300 or
// Baxter.
constexpr ObstacleCondition kObstacleConditions[] = {
    {15, "[0.1,0.4]", "15 x2"},
    {25, "[0.075,0.3]", "25 x1.5"},
    {45, "[0.05,0.2]", "45 x1"},
};

EvalPart obstacle_part(const std::vector<EvalSetting>& settings, const std::string& configs) {
  EvalPart part;
  part.name = "t3-conditions-obstacles";
  SweepSpec& spec = part.spec;
  spec.source = "evaluate " + part.name;
  spec.command = "run";
  spec.mode = "zip";
  const StudiedValues designs = baseline_and_t3();
  spec.axes.push_back({kBaseAxis, {}});
  for (const char* key : {"workload.obstacles", "robot.environment.size_range", "workload.tasks"})
    spec.axes.push_back({key, {}});
  for (const std::string& key : designs.keys) spec.axes.push_back({key, {}});
  for (const EvalSetting& s : settings) {
    if (s.workspace != 0 || !s.middle) continue;
    for (const ObstacleCondition& c : kObstacleConditions) {
      for (std::size_t d = 0; d < designs.names.size(); ++d) {
        spec.axes[0].values.push_back(config_of(configs, s.robot));
        spec.axes[1].values.push_back(std::to_string(c.obstacles));
        spec.axes[2].values.push_back(c.size_range);
        spec.axes[3].values.push_back(std::to_string(kGeneratedTasks));
        for (std::size_t k = 0; k < designs.keys.size(); ++k)
          spec.axes[4 + k].values.push_back(designs.values[d][k]);
        part.rows.push_back({s.robot, c.label, designs.names[d]});
      }
    }
  }
  if (!spec.axes[0].values.empty()) spec.base = spec.axes[0].values.front();
  return part;
}

std::vector<EvalPart> t3_parts(const std::vector<EvalSetting>& settings,
                               const std::string& configs) {
  std::vector<EvalPart> out;
  out.push_back(zipped_part("t3-conditions", settings, configs, baseline_and_t3(), false));
  EvalPart obstacles = obstacle_part(settings, configs);
  if (!obstacles.rows.empty()) out.push_back(std::move(obstacles));
  return out;
}

// Collision check's share of the critical path (path_modules.h).
double collision_share(const Json& r) {
  const Json shares = path_shares_by_module(r);
  return shares.is_object() ? shares.value("collision_check", 0.0) : NAN;
}

Json per_motion(const Json& r, std::int64_t PlanStats::*m) {
  return ratio(stat_at(r, plan_stats().of(m)),
               stat_at(r, plan_stats().of(&PlanStats::motions_checked)));
}

void summarize_t3(const std::string& dir, const std::vector<EvalPart>& parts, Json& e) {
  Json rows = Json::array();
  // The pairs (T3, baseline) whose ratio is the baseline's latency over T3's, by group.
  std::map<std::string, std::vector<ReportPair>> groups;
  for (const EvalPart& part : parts) {
    const bool paper_settings = part.name == "t3-conditions";
    const std::vector<Json> reports = part_reports(dir, part);
    std::map<std::pair<std::string, std::string>, Json> baseline;
    for (std::size_t i = 0; i < reports.size(); ++i)
      if (part.rows[i].value == "baseline")
        baseline[{part.rows[i].robot, part.rows[i].setting}] = reports[i];
    for (std::size_t i = 0; i < reports.size(); ++i) {
      const EvalRow& row = part.rows[i];
      const Json& r = reports[i];
      Json o{{"robot", row.robot},
             {"setting", row.setting},
             {"config", row.value},
             {"obstacles_study", !paper_settings}};
      o["success_rate"] = at(r, {"summary", "success_rate"});
      o["latency_ms_mean"] = at(r, {"summary", "latency_ms", "mean"});
      o["sat_tests_per_motion"] = per_motion(r, &PlanStats::sat_tests);
      o["box_tests_per_motion"] = per_motion(r, &PlanStats::obstacle_box_tests);
      o["check_points_per_motion"] = per_motion(r, &PlanStats::check_points);
      const double cc = collision_share(r);
      o["collision_check_path_share"] = std::isnan(cc) ? Json(nullptr) : Json(cc);
      const auto b = baseline.find({row.robot, row.setting});
      const bool t3 = b != baseline.end() && row.value != "baseline";
      const auto c = t3 ? paired(r, b->second) : std::nullopt;
      o["speedup"] = geomean(c, "latency_ms");
      o["speedup_ci95"] = ci95(c, "latency_ms");
      o["both_solved"] = both_solved(c);
      rows.push_back(o);
      if (!t3) continue;
      const ReportPair pair{r, b->second};
      groups[paper_settings ? "all settings" : "obstacles " + row.setting].push_back(pair);
      if (paper_settings) groups["robot " + row.robot].push_back(pair);
    }
  }
  e["t3_conditions"] = rows;
  Json pooled = Json::array();
  for (const auto& [group, pairs] : groups) {
    const PairedRatio p = pooled_ratio(pairs, "latency_ms");
    pooled.push_back({{"group", group},
                      {"speedup", p.geomean ? Json(*p.geomean) : Json(nullptr)},
                      {"speedup_ci95", p.ci95 ? Json::array({p.ci95->lo, p.ci95->hi}) : Json()},
                      {"n", p.n}});
  }
  e["t3_conditions_pooled"] = pooled;
}

void t3_claims(const Json& e, std::vector<Claim>& out) {
  Claim c;
  c.claim = "T3, grid-based collision check, over the baseline (7.2x)";
  c.paper = "7.2x (mean over the robots; grows with map size and obstacle density)";
  c.evidence = "t3-conditions, t3-conditions-obstacles; evaluate.json t3_conditions";
  // Ours: the ablation's middle settings, pooled over the robots (the ablation part).
  if (!e.contains("t3_conditions_pooled")) {
    c.ours = "not run";
    c.verdict = "not run";
    out.push_back(c);
    return;
  }
  const Json* all = nullptr;
  const Json* best = nullptr;
  for (const Json& g : e["t3_conditions_pooled"]) {
    if (g["group"] == "all settings") all = &g;
    if (g["speedup_ci95"].is_array() &&
        (!best || g["speedup_ci95"][0].get<double>() > (*best)["speedup_ci95"][0].get<double>()))
      best = &g;
  }
  auto text = [](const Json& g) {
    if (!g["speedup"].is_number()) return std::string("not run");
    return num(g["speedup"].get<double>()) + "x " + cell(g["speedup_ci95"]) + ", n " +
           std::to_string(g["n"].get<int>()) + " (" + g["group"].get<std::string>() + ")";
  };
  c.ours = all ? text(*all) : "not run";
  // Where the gain comes from and what caps it: SAT tests per motion, baseline against T3, and
  // collision check's share of the baseline's critical path, whose removal would give at most
  // 1 / (1 - share) (Amdahl), over the paper's settings.
  double sat_base = 0, sat_t3 = 0, share_base = 0, best_bound = 0;
  int n_base = 0, n_t3 = 0;
  std::string best_bound_at;
  for (const Json& r : e.value("t3_conditions", Json::array())) {
    if (r["obstacles_study"] == true || !r["sat_tests_per_motion"].is_number()) continue;
    if (r["config"] == "baseline") {
      sat_base += r["sat_tests_per_motion"].get<double>();
      ++n_base;
      if (r["collision_check_path_share"].is_number()) {
        const double share = r["collision_check_path_share"].get<double>();
        share_base += share;
        const double bound = share < 1 ? 1 / (1 - share) : INFINITY;
        if (bound > best_bound) {
          best_bound = bound;
          best_bound_at = r["robot"].get<std::string>() + " " + r["setting"].get<std::string>();
        }
      }
    } else {
      sat_t3 += r["sat_tests_per_motion"].get<double>();
      ++n_t3;
    }
  }
  const double lo_band = kPaperT3 * (1 - kFactorTolerance);
  const bool ran = all && (*all)["speedup_ci95"].is_array();
  if (!ran) {
    c.verdict = "not run";
  } else if (factor_shortfall(
                 (*all)["speedup"].get<double>(), (*all)["speedup_ci95"][0].get<double>(),
                 (*all)["speedup_ci95"][1].get<double>(), (*all)["n"].get<int>(), kPaperT3)
                 .empty()) {
    c.verdict = reproduced("the interval meets 7.2x within 20%");
  } else if (best && (*best)["speedup_ci95"][0].get<double>() >= lo_band) {
    c.verdict = holds_when("the obstacles are as in " + (*best)["group"].get<std::string>() + ": " +
                           text(*best));
  } else {
    std::ostringstream why;
    why << "T3 cuts SAT tests per motion from " << num(n_base ? sat_base / n_base : NAN) << " to "
        << num(n_t3 ? sat_t3 / n_t3 : NAN)
        << " (mean over the settings), but collision check holds only "
        << num(n_base ? 100 * share_base / n_base : NAN, 2)
        << "% of the baseline's critical path on average, so even a free collision check gives "
           "at most "
        << num(best_bound) << "x (at " << best_bound_at
        << ", the most); the rest is the baseline's serial neighbour search and refinement. "
           "Best condition: "
        << (best ? text(*best) : "none");
    c.verdict = not_reproduced(why.str());
  }
  out.push_back(c);
}

std::string t3_markdown(const Json& e) {
  std::string md = "## T3: grid-based collision check against the baseline\n\n";
  md += markdown_table(e.value("t3_conditions", Json()),
                       {"robot", "setting", "config", "success_rate", "latency_ms_mean",
                        "sat_tests_per_motion", "box_tests_per_motion",
                        "collision_check_path_share", "both_solved", "speedup", "speedup_ci95"});
  md += markdown_table(e.value("t3_conditions_pooled", Json()),
                       {"group", "n", "speedup", "speedup_ci95"});
  return md;
}

}  // namespace

EvalStudy t3_conditions_study() {
  return {"t3-conditions", t3_parts, summarize_t3, t3_claims, t3_markdown};
}

}  // namespace scalempa
