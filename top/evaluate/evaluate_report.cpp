#include "top/evaluate/evaluate_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "top/evaluate/claims_ledger.h"
#include "top/evaluate/markdown_table.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

// The values of `field` over the rows that match, skipping nulls.
std::vector<double> values(const Json& rows, const std::string& field,
                           const std::function<bool(const Json&)>& match) {
  std::vector<double> out;
  if (!rows.is_array()) return out;
  for (const Json& r : rows)
    if (match(r) && r.contains(field) && r[field].is_number())
      out.push_back(r[field].get<double>());
  return out;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

auto any_row = [](const Json&) { return true; };
auto robot_is(const std::string& robot) {
  return [robot](const Json& r) { return r["robot"] == robot; };
}

// The tolerance rules of the header.
enum class Rule { kFactor2, kPercent20, kShare };

bool within(double ours, double paper, Rule rule) {
  switch (rule) {
    case Rule::kFactor2:
      return ours >= paper / 2 && ours <= paper * 2;
    case Rule::kPercent20:
      return std::abs(ours - paper) <= 0.2 * std::abs(paper);
    case Rule::kShare:
      return std::abs(ours - paper) <= std::max(5.0, 0.25 * std::abs(paper));
  }
  return false;
}

double widen_low(double lo, Rule rule) {
  return rule == Rule::kFactor2     ? lo / 2
         : rule == Rule::kPercent20 ? lo * 0.8
                                    : lo - std::max(5.0, 0.25 * std::abs(lo));
}
double widen_high(double hi, Rule rule) {
  return rule == Rule::kFactor2     ? hi * 2
         : rule == Rule::kPercent20 ? hi * 1.2
                                    : hi + std::max(5.0, 0.25 * std::abs(hi));
}

class Comparison {
 public:
  explicit Comparison(Json& out) : out_(out) {}

  void point(const std::string& section, const std::string& quantity, double paper, double ours,
             Rule rule, const std::string& note = "") {
    Json within_j = std::isnan(ours) ? Json(nullptr) : Json(within(ours, paper, rule));
    add(section, quantity, num(paper, 4), std::isnan(ours) ? "not run" : num(ours), within_j, note);
  }
  void range(const std::string& section, const std::string& quantity, double lo, double hi,
             const std::vector<double>& ours, Rule rule, const std::string& note = "") {
    if (ours.empty()) {
      add(section, quantity, num(lo, 4) + " – " + num(hi, 4), "not run", nullptr, note);
      return;
    }
    const auto [mn, mx] = std::minmax_element(ours.begin(), ours.end());
    const bool ok = *mn >= widen_low(lo, rule) && *mx <= widen_high(hi, rule);
    add(section, quantity, num(lo, 4) + " – " + num(hi, 4), num(*mn) + " – " + num(*mx), ok, note);
  }
  void choice(const std::string& section, const std::string& quantity, const std::string& paper,
              const std::string& ours, Json ok, const std::string& note = "") {
    add(section, quantity, paper, ours, std::move(ok), note);
  }

 private:
  void add(const std::string& section, const std::string& quantity, const std::string& paper,
           const std::string& ours, Json ok, const std::string& note) {
    out_.push_back(Json{{"section", section},
                        {"quantity", quantity},
                        {"paper", paper},
                        {"ours", ours},
                        {"within", std::move(ok)},
                        {"note", note}});
  }
  Json& out_;
};

// (row of `a` by robot and setting) -> value of `field` in `rows` where `match`.
std::map<std::pair<std::string, std::string>, double> by_setting(
    const Json& rows, const std::string& field, const std::function<bool(const Json&)>& match) {
  std::map<std::pair<std::string, std::string>, double> out;
  if (!rows.is_array()) return out;
  for (const Json& r : rows)
    if (match(r) && r[field].is_number())
      out[{r["robot"].get<std::string>(), r["setting"].get<std::string>()}] =
          r[field].get<double>();
  return out;
}

// e[key], or an empty array for an evaluate.json written before the key existed.
const Json& rows_of(const Json& e, const char* key) {
  static const Json empty = Json::array();
  return e.contains(key) ? e[key] : empty;
}

constexpr const char* kRobots[] = {"drone", "viperx300", "rozum", "baxter"};
constexpr double kPaperLatencyMs[] = {3.6, 1.0, 4.0, 4.6};

void compare_hardware(const Json& e, Comparison& c) {
  const Json& acc = e["accelerator"];
  for (std::size_t i = 0; i < std::size(kRobots); ++i)
    c.point("hardware", std::string("mean latency, ") + kRobots[i] + " (ms)", kPaperLatencyMs[i],
            mean(values(acc, "latency_ms_mean", robot_is(kRobots[i]))), Rule::kFactor2,
            "mean over the robot's five settings");
  c.point("hardware", "mean latency, all settings (ms)", 3.3,
          mean(values(acc, "latency_ms_mean", any_row)), Rule::kFactor2);
  const std::vector<double> p99 = values(acc, "batch_latency_ms_p99", any_row);
  c.point("hardware", "p99 iteration latency (ms)", 0.018,
          p99.empty() ? NAN : *std::max_element(p99.begin(), p99.end()), Rule::kFactor2,
          "ours: the largest p99 batch latency over the settings (a batch is N iterations)");
  const Json& b = e["breakdown"];
  auto get = [&](const char* k) {
    return b.contains(k) && b[k].is_number() ? b[k].get<double>() : NAN;
  };
  double area = NAN, power = NAN;
  if (b.contains("area_mm2")) {
    area = 0;
    for (const auto& [k, v] : b["area_mm2"].items()) area += v.get<double>();
  }
  if (b.contains("power_mw")) {
    power = 0;
    for (const auto& [k, v] : b["power_mw"].items()) power += v.get<double>();
  }
  c.point(
      "hardware", "area (mm²)", 0.88, area, Rule::kPercent20,
      "the default design (2 ports per port group, larger memories); the table is calibrated at "
      "the paper's design point, configs/arch/scalempa-paper.yaml, in the power study's rows");
  c.point("hardware", "power (mW)", 89.09, power, Rule::kPercent20,
          "on the breakdown's setting (" + cell(b.value("robot", Json())) + " " +
              cell(b.value("setting", Json())) + ")");
  c.point("hardware", "16-bit multipliers", 486, get("multipliers"), Rule::kPercent20);
  c.point("hardware", "16-bit adders", 562, get("adders"), Rule::kPercent20);
  c.point("hardware", "on-chip SRAM (KB)", 202, get("sram_kb"), Rule::kPercent20);
  c.point("hardware", "compute share of area (%)", 33.09, 100 * get("compute_share"), Rule::kShare);
  // Module shares (Sec. V-C), in the paper's order.
  const char* modules[] = {
      "sampling",           "neighbor_search",           "collision_check",
      "tree_refinement",    "multires_hash_grid_memory", "obstacle_hash_grid_memory",
      "obstacle_obb_memory"};
  const double area_share[] = {0.09, 14.32, 18.42, 32.89, 31.06, 2.32, 0.91};
  const double power_share[] = {0.22, 48.95, 17.40, 15.63, 15.75, 1.30, 0.75};
  for (std::size_t m = 0; m < std::size(modules); ++m) {
    const double a = b.contains("area_mm2") && b["area_mm2"].contains(modules[m])
                         ? 100 * b["area_mm2"][modules[m]].get<double>() / area
                         : NAN;
    const double p = b.contains("power_mw") && b["power_mw"].contains(modules[m])
                         ? 100 * b["power_mw"][modules[m]].get<double>() / power
                         : NAN;
    c.point("hardware", std::string("area share, ") + modules[m] + " (%)", area_share[m], a,
            Rule::kShare);
    c.point("hardware", std::string("power share, ") + modules[m] + " (%)", power_share[m], p,
            Rule::kShare);
  }
}

void compare_cpu(const Json& e, Comparison& c) {
  const Json& cpu = e["cpu"];
  auto planner_is = [](const char* p) { return [p](const Json& r) { return r["planner"] == p; }; };
  // The CPU grid planner is grid-serial when it ran (the algorithm as a CPU runs it, one sample
  // at a time), else the accelerator's batched grid.
  bool serial = false;
  for (const Json& r : cpu) serial = serial || r["planner"] == "grid-serial";
  const char* cpu_grid = serial ? "grid-serial" : "grid";
  // Every ratio paired per task over the tasks both solved (evaluate_summary.h); the work
  // reduction is of work counts per iteration summed over the set.
  const auto tree_work = by_setting(cpu, "work_per_iteration", planner_is("tree"));
  const auto grid_work = by_setting(cpu, "work_per_iteration", planner_is(cpu_grid));
  const std::vector<double> over_tree = values(cpu, "accelerator_speedup", planner_is("tree"));
  const std::vector<double> over_brute =
      values(cpu, "accelerator_speedup", planner_is("tree-brute"));
  const std::vector<double> grid_speedup = values(cpu, "speedup_over_tree", planner_is(cpu_grid));
  std::vector<double> reduction, cost_change;
  for (double r : values(cpu, "path_cost_vs_tree", planner_is(cpu_grid)))
    cost_change.push_back(100 * std::abs(r - 1));
  for (const auto& [k, w] : tree_work)
    if (grid_work.count(k) && w > 0) reduction.push_back(100 * (1 - grid_work.at(k) / w));
  c.range("cpu", "speed-up of the accelerator over CPU tree RRT* (x)", 61.1, 1372.9, over_tree,
          Rule::kFactor2, "CPU: this host's `tree` planner, wall time per task");
  c.range("cpu", "speed-up of the accelerator over CPU tree-brute RRT* (x)", 61.1, 1372.9,
          over_brute, Rule::kFactor2,
          "the paper's CPU range again; `tree-brute` scans the whole tree, as RTRBench's does");
  c.range("cpu", "CPU grid RRT* speed-up over CPU tree RRT* (x)", 1.3, 11.3, grid_speedup,
          Rule::kFactor2, std::string("same host, same tasks; grid: `") + cpu_grid + "`");
  c.range("cpu", "grid work reduction per iteration vs tree (%)", 97.22, 99.44, reduction,
          Rule::kShare,
          "work: SAT-test multiplies and D per distance evaluation (bench-planners' measure)");
  c.point("cpu", "path cost difference, grid vs tree (%)", 0.8, mean(cost_change), Rule::kFactor2,
          "the paper's 0.8% is from cross-iteration parallelism; our planners draw different "
          "sample streams, so this also holds sampling noise");
}

void compare_studies(const Json& e, Comparison& c) {
  const Json& ab = e["ablation"];
  const std::pair<const char*, double> factors[] = {
      {"T1", 1.6}, {"T2", 1.3}, {"T3", 7.2}, {"all", 14.7}};
  for (const auto& [name, paper] : factors)
    c.point("ablation", std::string(name) + " speed-up over the baseline (x)", paper,
            mean(values(ab, "speedup",
                        [n = std::string(name)](const Json& r) { return r["config"] == n; })),
            Rule::kPercent20, "mean over the robots' middle settings");
  // On against off, paired per task (evaluate_summary.h).
  std::vector<double> reduction;
  for (double r : values(e["multires"], "latency_ratio_to_off", any_row))
    reduction.push_back(100 * (1 - r));
  c.point("multi-resolution", "latency reduction, mean (%)", 76, mean(reduction), Rule::kShare);
  c.range("multi-resolution", "latency reduction, range (%)", 46.6, 98.5, reduction, Rule::kShare);
  const Json& acc = e["accelerator"];
  c.range(
      "hash grid", "Grid Memory load factor (%)", 60, 76,
      [&] {
        auto v = values(acc, "load_factor", any_row);
        for (double& x : v) x *= 100;
        return v;
      }(),
      Rule::kShare, "the node grid's Grid Memory, per setting");
  const std::pair<const char*, double> depths[] = {
      {"probe_depth_p50", 2}, {"probe_depth_p90", 4}, {"probe_depth_p99", 13}};
  for (const auto& [field, paper] : depths) {
    const auto v = values(acc, field, any_row);
    c.point("hash grid", std::string(field).substr(12) + " probe depth", paper,
            v.empty() ? NAN : *std::max_element(v.begin(), v.end()), Rule::kFactor2,
            "ours: the largest over the settings");
  }
  const auto hashed = values(acc, "memory_kb_hashed", any_row);
  c.point("hash grid", "hash-grid memory (KB), largest setting", 106,
          hashed.empty() ? NAN : *std::max_element(hashed.begin(), hashed.end()), Rule::kPercent20);
  const auto dense = values(acc, "memory_kb_dense", any_row);
  c.point("hash grid", "dense grid memory (KB), largest setting", 84332,
          dense.empty() ? NAN : *std::max_element(dense.begin(), dense.end()), Rule::kFactor2);
  c.point("hash grid", "grid hit rate (%)", 72, 100 * mean(values(acc, "grid_hit_rate", any_row)),
          Rule::kShare, "the paper's multi-resolution hit rate (32.9% single-resolution)");

  // Design-space optima, per robot.
  for (const char* robot : kRobots) {
    const Json& dp = e["dse_parallelism"];
    double best = NAN, best_n = NAN;
    for (const Json& r : dp)
      if (r["robot"] == robot && r["energy_per_plan_uj"].is_number() &&
          (std::isnan(best) || r["energy_per_plan_uj"].get<double>() < best)) {
        best = r["energy_per_plan_uj"].get<double>();
        best_n = r["parallelism"].get<double>();
      }
    c.choice("design space", std::string("most power-efficient parallelism, ") + robot, "2",
             std::isnan(best_n) ? "not run" : num(best_n),
             std::isnan(best_n) ? Json(nullptr) : Json(best_n == 2),
             "lowest energy per plan over N = 1, 2, 4, 8, 16");
    const Json& dl = e["dse_levels"];
    double best_l = NAN, best_lat = NAN, at3 = NAN;
    for (const Json& r : dl)
      if (r["robot"] == robot && r["latency_ms_mean"].is_number()) {
        const double lat = r["latency_ms_mean"].get<double>();
        if (r["levels"] == 3) at3 = lat;
        if (std::isnan(best_lat) || lat < best_lat) {
          best_lat = lat;
          best_l = r["levels"].get<double>();
        }
      }
    c.choice("design space", std::string("grid levels, ") + robot,
             "3 (best trade-off; diminishing returns beyond)",
             std::isnan(best_l) ? "not run"
                                : "fastest at " + num(best_l) + "; 3 levels " +
                                      num(100 * (at3 / best_lat - 1), 2) + "% slower",
             std::isnan(best_l) ? Json(nullptr) : Json(at3 <= 1.05 * best_lat),
             "met when 3 levels are within 5% of the fastest");
  }
}

void table(std::ostringstream& md, const Json& rows, const std::vector<std::string>& fields) {
  md << markdown_table(rows, fields);
}

}  // namespace

// ScaleMPA over the MOPED-like and RACOD-like designs (Sec. V-B: "our simulation framework is
// also extended to model RACOD and MOPED"), per setting, against the paper's ranges over all
// robots and settings.
void compare_prior(const Json& e, Comparison& c) {
  const auto ratios = [&e](const char* design, const char* field) {
    std::vector<double> out;
    for (const Json& r : rows_of(e, "prior"))
      if (r["design"] == design && r[field].is_number()) out.push_back(r[field].get<double>());
    return out;
  };
  const std::string note =
      "configs/arch/moped.yaml, racod.yaml: our reading of their public descriptions, at "
      "ScaleMPA's multiplier budget; same tasks, tables and clock";
  c.range("prior accelerators", "speed-up over MOPED-like (x)", 4.7, 44.4,
          ratios("moped", "speedup"), Rule::kFactor2, note);
  c.range("prior accelerators", "area efficiency over MOPED-like (x)", 3.3, 31.3,
          ratios("moped", "area_efficiency_ratio"), Rule::kFactor2, "plans/s/mm^2");
  c.range("prior accelerators", "energy efficiency over MOPED-like (x)", 7.2, 68.5,
          ratios("moped", "energy_efficiency_ratio"), Rule::kFactor2, "plans/J");
  c.range("prior accelerators", "speed-up over RACOD-like (x)", 42.7, 232.3,
          ratios("racod", "speedup"), Rule::kFactor2, note);
  c.range("prior accelerators", "speed-up per iteration over MOPED-like (x)", 4.7, 44.4,
          ratios("moped", "speedup_per_iteration"), Rule::kFactor2,
          "the paper's range for the whole plan; per iteration leaves out the sample streams");
}

void compare_with_paper(Json& evaluation) {
  Json out = Json::array();
  Comparison c(out);
  compare_hardware(evaluation, c);
  compare_cpu(evaluation, c);
  compare_prior(evaluation, c);
  compare_studies(evaluation, c);
  evaluation["paper_comparison"] = out;
}

std::string evaluation_report_markdown(const Json& e) {
  std::ostringstream md;
  md << "# ScaleMPA-Sim evaluation against the paper\n\n"
     << e["tasks_per_setting"].get<int>()
     << " tasks per setting that OMPL's RRTstar solved within the design's iterations and tree "
        "memory "
        "(`gen-tasks --certify`, MPNet's protocol). Tolerances: a latency, a speed-up "
        "over the CPU, a "
        "memory size or a probe depth within a factor of 2; area, power, multipliers, adders, SRAM "
        "and the ablation's factors within 20%; a share or rate within 5 percentage points or a "
        "quarter of the paper's value, whichever is more; a range is met when ours lies inside the "
        "paper's "
        "range widened by the same rule at both ends; an optimum when ours is the paper's "
        "choice.\n\n";
  int met = 0, missed = 0, not_run = 0;
  for (const Json& r : e["paper_comparison"]) {
    if (r["within"].is_null()) {
      ++not_run;
    } else if (r["within"].get<bool>()) {
      ++met;
    } else {
      ++missed;
    }
  }
  md << "**" << met << " within tolerance, " << missed << " outside, " << not_run
     << " not run.**\n\n";
  std::string section;
  for (const Json& r : e["paper_comparison"]) {
    if (r["section"] != section) {
      section = r["section"].get<std::string>();
      md << "\n## " << section << "\n\n| quantity | paper | ours | within | note |\n"
         << "| --- | ---: | ---: | :---: | --- |\n";
    }
    const std::string mark =
        r["within"].is_null() ? "—" : (r["within"].get<bool>() ? "yes" : "**no**");
    md << "| " << r["quantity"].get<std::string>() << " | " << r["paper"].get<std::string>()
       << " | " << r["ours"].get<std::string>() << " | " << mark << " | "
       << r["note"].get<std::string>() << " |\n";
  }
  if (e.contains("timing")) {
    md << "\n## Host time per part\n\n| part | points | seconds |\n| --- | ---: | ---: |\n";
    for (const Json& t : e["timing"])
      md << "| " << t["part"].get<std::string>() << " | " << t["points"].get<int>() << " | "
         << num(t["seconds"].get<double>(), 4) << " |\n";
  }
  md << "\n## Accelerator per setting\n\n";
  table(md, e["accelerator"],
        {"robot", "setting", "success_rate", "latency_ms_mean", "latency_ms_p99",
         "batch_latency_ms_p99", "iterations_mean", "first_solution_iteration_mean",
         "energy_per_plan_uj", "schedule_efficiency", "grid_hit_rate", "load_factor"});
  md << "## Prior accelerators per setting (ScaleMPA's advantage over each)\n\n";
  table(md, rows_of(e, "prior"),
        {"robot", "setting", "design", "success_rate", "latency_ms_mean", "area_mm2", "multipliers",
         "energy_per_plan_uj", "both_solved", "speedup", "speedup_ci95", "area_efficiency_ratio",
         "energy_efficiency_ratio", "energy_efficiency_ratio_ci95"});
  md << "## CPU planners per setting\n\n";
  table(md, e["cpu"],
        {"robot", "setting", "planner", "success_rate", "wall_ms_mean", "path_cost_mean",
         "distance_evals_per_iteration", "sat_tests_per_iteration", "work_per_iteration",
         "accelerator_speedup", "accelerator_speedup_ci95", "speedup_over_tree",
         "speedup_over_tree_ci95"});
  md << "## Ablation\n\n";
  table(
      md, e["ablation"],
      {"robot", "setting", "config", "latency_ms_mean", "both_solved", "speedup", "speedup_ci95"});
  md << "## Multi-resolution lookup\n\n";
  table(md, e["multires"],
        {"robot", "setting", "multi_resolution", "latency_ms_mean", "latency_ratio_to_off",
         "latency_ratio_to_off_ci95", "grid_hit_rate", "visited_cells_mean"});
  md << "## Parallelism\n\n";
  table(md, e["dse_parallelism"],
        {"robot", "setting", "parallelism", "latency_ms_mean", "cycles_per_iteration", "area_mm2",
         "power_mw", "energy_per_plan_uj"});
  md << "## Hash-grid memory size\n\n";
  table(md, e["dse_memory"],
        {"robot", "setting", "entries", "memory_kb", "probe_depth_mean", "probe_depth_p99",
         "load_factor", "latency_ms_mean", "area_mm2"});
  md << "## Grid levels\n\n";
  table(md, e["dse_levels"], {"robot", "setting", "levels", "latency_ms_mean"});
  for (const EvalStudy& study : evaluation_studies())
    if (study.markdown) md << study.markdown(e);
  return md.str();
}

}  // namespace scalempa
