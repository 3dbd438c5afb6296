#include "top/evaluate/study_scaling.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "top/evaluate/evaluate_summary.h"
#include "top/evaluate/markdown_table.h"
#include "top/evaluate/report_fields.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

// The map the trees grow in: the paper's largest drone setting, where the issue measured the
// MOPED-like design's 164 -> 150 cycles per iteration.
constexpr int kTreeWorkspace = 640;
constexpr int kTreeObstacles = 160;
constexpr const char* kTreeSetting = "640/160";

// Budgets every design runs; the largest reaches trees of more than 32,768 nodes (about 34,000
// on drone 640/160). The designs whose per-iteration work is linear in the tree (host time
// quadratic in the budget) stop there; the others go on to a tree of about 62,000 nodes, under
// the 65,536 the tree memory holds.
constexpr int kCommonBudgets[] = {1024, 2048, 4096, 8192, 16384, 32768, 36864};
constexpr int kLongBudgets[] = {49152, 65536};
constexpr int kCommonMaxBudget = 36864;
constexpr int kLongMaxBudget = 65536;

// Memories large enough that capacity never decides: the Exploration Tree Memory holds what
// 16-bit IDs name (65,536 nodes), and the multi-resolution hash grid holds a 65,536-node tree's
// cells and IDs: 16,384 entries per level (load factor at most 0.34 at 62,000 nodes, where 65,536
// entries measured 0.084) and 16,384 Linked Memory chunks of 16 IDs (262,144 IDs, more than the
// 3 levels x 65,536 nodes even if no local buffer held one). Sized to the tree, not larger: the
// grid memory's leakage is in the energy per iteration. The same at every budget and map, so
// only the tree (or the map) changes along a sweep.
const std::vector<std::pair<std::string, std::string>>& fixed_sets() {
  static const std::vector<std::pair<std::string, std::string>> sets = {
      {"planner.termination", "budget"},
      {"planner.time_limit_s", "0"},  // a 36,864-iteration RACOD-like task takes minutes
      {"architecture.memories.exploration_tree.nodes", "65536"},
      {"architecture.memories.multires_hash_grid.entries", "16384"},
      {"architecture.memories.multires_hash_grid.linked_chunks", "16384"},
  };
  return sets;
}

constexpr std::size_t kStackEntries = 5;  // the critical-path stack's top entries reported

struct PointSpec {
  std::vector<std::string> values;  // one per key
  EvalRow row;
};

// A zipped sweep of `command` over points of the drone config with generated tasks: `keys` set
// per point, fixed_sets() for all.
EvalPart scaling_part(const std::string& name, const ScalingDesign& d, const std::string& configs,
                      const std::vector<std::string>& keys, const std::vector<PointSpec>& points) {
  EvalPart part;
  part.name = name;
  SweepSpec& spec = part.spec;
  spec.source = "evaluate " + name;
  spec.command = d.command;
  spec.planner = d.planner;
  spec.mode = "zip";
  spec.sets = fixed_sets();
  spec.axes.push_back({kBaseAxis, {}});
  for (const std::string& k : keys) spec.axes.push_back({k, {}});
  for (const PointSpec& p : points) {
    spec.axes[0].values.push_back(config_of(configs, "drone"));
    for (std::size_t k = 0; k < keys.size(); ++k) spec.axes[1 + k].values.push_back(p.values[k]);
    part.rows.push_back(p.row);
  }
  spec.base = spec.axes[0].values.front();
  return part;
}

// The designs of one command, in scaling_designs() order.
std::vector<ScalingDesign> designs_of(const std::string& command) {
  std::vector<ScalingDesign> out;
  for (const ScalingDesign& d : scaling_designs())
    if (d.command == command) out.push_back(d);
  return out;
}

std::string part_suffix(const ScalingDesign& d) {
  return d.cpu() ? "-cpu-" + d.planner : "";
}

std::vector<EvalPart> scaling_parts(const std::vector<EvalSetting>& settings,
                                    const std::string& configs) {
  std::vector<EvalSetting> drone;
  for (const EvalSetting& s : settings)
    if (s.robot == "drone") drone.push_back(s);
  if (drone.empty()) return {};
  std::vector<EvalPart> out;
  // Tree growth: the accelerators in one part (their architecture a key), each CPU planner in
  // its own (a part is one command and planner).
  {
    std::vector<PointSpec> points;
    for (const ScalingDesign& d : designs_of("run"))
      for (int b : scaling_budgets(d))
        points.push_back({{d.architecture, std::to_string(b), std::to_string(d.tasks),
                           std::to_string(kTreeWorkspace), std::to_string(kTreeObstacles)},
                          {"drone", kTreeSetting, d.name + " " + std::to_string(b)}});
    out.push_back(scaling_part("scaling-tree", designs_of("run").front(), configs,
                               {"architecture", "planner.max_iterations", "workload.tasks",
                                "workload.workspace", "workload.obstacles"},
                               points));
  }
  for (const ScalingDesign& d : designs_of("plan")) {
    std::vector<PointSpec> points;
    for (int b : scaling_budgets(d))
      points.push_back({{std::to_string(b), std::to_string(d.tasks), std::to_string(kTreeWorkspace),
                         std::to_string(kTreeObstacles)},
                        {"drone", kTreeSetting, d.name + " " + std::to_string(b)}});
    out.push_back(scaling_part(
        "scaling-tree" + part_suffix(d), d, configs,
        {"planner.max_iterations", "workload.tasks", "workload.workspace", "workload.obstacles"},
        points));
  }
  // Map growth: every drone setting at a fixed budget.
  {
    std::vector<PointSpec> points;
    for (const ScalingDesign& d : designs_of("run"))
      for (const EvalSetting& s : drone)
        points.push_back(
            {{d.architecture, std::to_string(kScalingMapBudget), std::to_string(d.tasks),
              std::to_string(s.workspace), std::to_string(s.obstacles)},
             {"drone", s.label, d.name}});
    out.push_back(scaling_part("scaling-map", designs_of("run").front(), configs,
                               {"architecture", "planner.max_iterations", "workload.tasks",
                                "workload.workspace", "workload.obstacles"},
                               points));
  }
  for (const ScalingDesign& d : designs_of("plan")) {
    std::vector<PointSpec> points;
    for (const EvalSetting& s : drone)
      points.push_back({{std::to_string(kScalingMapBudget), std::to_string(d.tasks),
                         std::to_string(s.workspace), std::to_string(s.obstacles)},
                        {"drone", s.label, d.name}});
    out.push_back(scaling_part(
        "scaling-map" + part_suffix(d), d, configs,
        {"planner.max_iterations", "workload.tasks", "workload.workspace", "workload.obstacles"},
        points));
  }
  return out;
}

Json number_or_null(double x) {
  return std::isfinite(x) ? Json(x) : Json(nullptr);
}

// Whether every task of `r` drew exactly `budget` samples and ended on its budget (not on a
// full memory or the time limit).
bool budget_complete(const Json& r, int budget) {
  if (!r.is_object() || !r.contains("tasks") || r["tasks"].empty()) return false;
  for (const Json& t : r["tasks"])
    if (t.value("termination", "") != "budget" || number_or(t["iterations"], NAN) != budget)
      return false;
  return true;
}

std::map<int, const Json*> tasks_by_id(const Json& r) {
  std::map<int, const Json*> out;
  for (const Json& t : r["tasks"]) out[t["id"].get<int>()] = &t;
  return out;
}

std::string stack_key(const Json& s) {
  return s.value("resource", "") + " (" + s.value("kind", "") + ")";
}

std::map<std::string, const Json*> stack_of(const Json& r) {
  std::map<std::string, const Json*> out;
  if (!r.contains("critical_path") || !r["critical_path"].contains("stack")) return out;
  for (const Json& s : r["critical_path"]["stack"]) out[stack_key(s)] = &s;
  return out;
}

// The stack's top entries per iteration: each entry's cycles in `b` less those in `a` (null: `a`
// is empty), over `iterations`.
Json stack_per_iteration(const Json& a, const Json& b, double iterations) {
  const auto sa = a.is_object() ? stack_of(a) : std::map<std::string, const Json*>{};
  std::vector<std::pair<double, const Json*>> entries;
  for (const auto& [key, s] : stack_of(b)) {
    const auto it = sa.find(key);
    const double before = it == sa.end() ? 0 : number_or((*it->second)["cycles"], 0);
    entries.push_back({(number_or((*s)["cycles"], 0) - before) / iterations, s});
  }
  // Largest first; equal costs by name, so the order is the same on every host.
  std::stable_sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : stack_key(*x.second) < stack_key(*y.second);
  });
  Json out = Json::array();
  for (std::size_t i = 0; i < entries.size() && i < kStackEntries; ++i)
    out.push_back({{"resource", (*entries[i].second)["resource"]},
                   {"kind", (*entries[i].second)["kind"]},
                   {"part", (*entries[i].second)["part"]},
                   {"cycles_per_iteration", entries[i].first}});
  return out;
}

double stat_total(const Json& r, const char* name) {
  return r.contains("stats") ? number_or(r["stats"].value(name, Json()), NAN) : NAN;
}

// Work as bench-planners counts it (report_fields.h), over the report's tasks; NaN without it.
double work_total(const Json& r) {
  return number_or(work_count(r), NAN);
}

const char* unit_of(const ScalingDesign& d) {
  return d.cpu() ? "host ns" : "cycles";
}

Json fit_json(const SlopeFit& f) {
  return f.points >= 2 ? Json(f.slope) : Json(nullptr);
}
Json fit_ci(const SlopeFit& f) {
  return f.has_interval ? Json::array({f.lo, f.hi}) : Json(nullptr);
}

const Json* slope_of(const Json& e, const std::string& design) {
  if (!e.contains("scaling")) return nullptr;
  for (const Json& s : e["scaling"]["slopes"])
    if (s["design"] == design) return &s;
  return nullptr;
}

void summarize_scaling(const std::string& dir, const std::vector<EvalPart>& parts, Json& e) {
  // Each point's report by design and label value ("moped 4096", or the design for the map).
  std::map<std::string, Json> tree;                                  // "moped 4096" -> report
  std::map<std::string, std::map<std::string, Json>> map_by_design;  // design -> setting -> report
  for (const EvalPart& part : parts) {
    const std::vector<Json> reports = part_reports(dir, part);
    const bool is_tree = part.name.rfind("scaling-tree", 0) == 0;
    for (std::size_t i = 0; i < reports.size(); ++i) {
      if (is_tree)
        tree[part.rows[i].value] = reports[i];
      else
        map_by_design[part.rows[i].value][part.rows[i].setting] = reports[i];
    }
  }
  Json s;
  s["method"] =
      "tree growth: drone 640/160, planner.termination budget; the cost per iteration at a tree "
      "size is the marginal cost between consecutive budgets, per task (the budget-B1 run is the "
      "prefix of the budget-B2 run), at the mean of the two trees' sizes; slope: least squares "
      "of log cost on log nodes over the per-task points, 95% interval from the regression's "
      "standard error (Student's t); map growth: the drone settings at a fixed budget";
  s["tree_setting"] = kTreeSetting;
  s["map_budget"] = kScalingMapBudget;
  s["common_budget"] = kCommonMaxBudget;
  Json sets = Json::object();
  for (const auto& [k, v] : fixed_sets()) sets[k] = v;
  s["fixed"] = sets;
  s["tree"] = Json::array();
  s["slopes"] = Json::array();
  s["map"] = Json::array();
  for (const ScalingDesign& d : scaling_designs()) {
    std::vector<Json> reports;
    for (int b : scaling_budgets(d)) {
      const auto it = tree.find(d.name + " " + std::to_string(b));
      reports.push_back(it != tree.end() ? it->second : Json(nullptr));
    }
    if (std::all_of(reports.begin(), reports.end(), [](const Json& r) { return r.is_null(); }))
      continue;
    const Json rows = scaling_tree_rows(d, reports);
    for (const Json& r : rows) s["tree"].push_back(r);
    s["slopes"].push_back(scaling_slope(d, rows, kCommonMaxBudget));
  }
  for (const ScalingDesign& d : scaling_designs()) {
    const auto by = map_by_design.find(d.name);
    if (by == map_by_design.end()) continue;
    // In the settings' order (40/10 first): by the workspace in the report's setting.
    std::vector<std::pair<double, std::string>> order;
    for (const auto& [setting, r] : by->second)
      order.push_back({std::stod(setting.substr(0, setting.find('/'))), setting});
    std::sort(order.begin(), order.end());
    for (const auto& [w, setting] : order) {
      const Json& r = by->second.at(setting);
      Json o{{"design", d.name}, {"unit", unit_of(d)}, {"setting", setting}};
      o["complete"] = budget_complete(r, kScalingMapBudget);
      o["nodes_mean"] = task_mean(r, "nodes");
      const double iterations = stat_total(r, "iterations");
      if (d.cpu()) {
        o["cost_per_iteration"] =
            number_or_null(1e3 * number_or(at(r, {"summary", "wall_us_per_iteration"}), NAN));
        o["energy_nj_per_iteration"] = nullptr;
      } else {
        o["cost_per_iteration"] = at(r, {"summary", "cycles_per_iteration"});
        o["energy_nj_per_iteration"] =
            number_or_null(1e3 * number_or(at(r, {"summary", "energy_uj_per_iteration"}), NAN));
      }
      o["distance_evals_per_iteration"] =
          number_or_null(stat_total(r, "distance_evals") / iterations);
      o["sat_tests_per_iteration"] = number_or_null(stat_total(r, "sat_tests") / iterations);
      o["work_per_iteration"] = number_or_null(work_total(r) / iterations);
      o["critical_path_stack"] =
          d.cpu() || !r.is_object() ? Json(nullptr) : stack_per_iteration(nullptr, r, iterations);
      s["map"].push_back(o);
    }
  }
  e["scaling"] = s;
}

std::string stack_text(const Json& stack) {
  if (!stack.is_array() || stack.empty()) return "—";
  std::string out;
  for (std::size_t i = 0; i < stack.size() && i < 3; ++i) {
    if (i) out += "; ";
    out += stack[i]["resource"].get<std::string>() + " " + stack[i]["kind"].get<std::string>() +
           " " + num(stack[i]["cycles_per_iteration"].get<double>());
  }
  return out;
}

Json with_stack_text(Json rows) {
  for (Json& r : rows) {
    for (const char* k : {"budget_from", "budget_to"})
      if (r.contains(k) && r[k].is_number()) r[k] = std::to_string(r[k].get<int>());
  }
  for (Json& r : rows)
    r["critical_path (top 3, cycles/iteration)"] = stack_text(r["critical_path_stack"]);
  return rows;
}

std::string scaling_markdown(const Json& e) {
  if (!e.contains("scaling")) return "";
  const Json& s = e["scaling"];
  std::ostringstream md;
  md << "## Scaling: per-iteration cost as the tree and the map grow\n\n"
     << "Tree growth on drone " << s["tree_setting"].get<std::string>()
     << " (iteration budgets, generated tasks); each row is the marginal cost per iteration "
        "between two budgets, at the mean tree size between them (accelerators in cycles, the "
        "CPU planners in host ns: wall time on a shared host, noisy). Slope: log–log least "
        "squares over the per-task points, with its 95% interval (regression standard error); "
        "`slope_common`: over the budgets every design ran (to "
     << s["common_budget"].get<int>()
     << "); `work_slope`: of the work counts per iteration (a full SAT test's multiplies, D per "
        "distance) and `distance_evals_slope` of the distance evaluations alone, one point per "
        "row, free of host noise.\n\n"
     << markdown_table(s["slopes"],
                       {"design", "unit", "slope", "slope_ci95", "slope_common",
                        "slope_common_ci95", "energy_slope", "energy_slope_ci95", "work_slope",
                        "work_slope_ci95", "distance_evals_slope", "distance_evals_slope_ci95",
                        "points", "nodes_min", "nodes_max"})
     << markdown_table(
            with_stack_text(s["tree"]),
            {"design", "unit", "budget_from", "budget_to", "nodes_mean", "cost_per_iteration",
             "energy_nj_per_iteration", "nodes_per_iteration", "distance_evals_per_iteration",
             "sat_tests_per_iteration", "work_per_iteration", "complete",
             "critical_path (top 3, cycles/iteration)"})
     << "Map growth at a budget of " << s["map_budget"].get<int>() << " iterations:\n\n"
     << markdown_table(
            with_stack_text(s["map"]),
            {"design", "setting", "unit", "nodes_mean", "cost_per_iteration",
             "energy_nj_per_iteration", "distance_evals_per_iteration", "sat_tests_per_iteration",
             "work_per_iteration", "complete", "critical_path (top 3, cycles/iteration)"});
  return md.str();
}

std::string slope_text(const Json& s) {
  if (!s["slope_common"].is_number()) return "not run";
  return num(s["slope_common"].get<double>(), 2) + " " + cell(s["slope_common_ci95"], 2);
}

// Flat: the slope's interval reaches within 0.1 of zero (a tenfold tree costs at most 26% more
// per iteration). A wall: the interval lies above 0.1 and above ScaleMPA's.
constexpr double kFlat = 0.1;

void scaling_claims(const Json& e, std::vector<Claim>& out) {
  const Json* ours = slope_of(e, "scalempa");
  const Json* moped = slope_of(e, "moped");
  const Json* racod = slope_of(e, "racod");
  if (!ours) return;
  Claim c;
  c.claim =
      "the scalability wall: tree-based accelerators' per-iteration cost grows with the "
      "tree while ScaleMPA's stays flat";
  c.paper = "MOPED-like grows with the tree, ScaleMPA flat";
  auto interval = [](const Json* s) -> std::pair<double, double> {
    if (!s || !(*s)["slope_common_ci95"].is_array()) return {NAN, NAN};
    return {(*s)["slope_common_ci95"][0].get<double>(), (*s)["slope_common_ci95"][1].get<double>()};
  };
  const auto [olo, ohi] = interval(ours);
  const auto [mlo, mhi] = interval(moped);
  const auto [rlo, rhi] = interval(racod);
  const std::string nodes = "trees to " + cell((*ours)["nodes_max_common"], 3) + " nodes";
  c.ours = "log-log slope of cycles per iteration on tree nodes (" + nodes + ", drone " +
           kTreeSetting + "): ScaleMPA " + slope_text(*ours) + ", MOPED-like " +
           (moped ? slope_text(*moped) : "not run") + ", RACOD-like " +
           (racod ? slope_text(*racod) : "not run");
  c.evidence = "scaling-tree, scaling-tree-cpu-*; evaluate.json scaling.slopes";
  const bool flat = std::isfinite(olo) && olo <= kFlat && ohi >= -kFlat;
  auto wall = [&](double lo) { return std::isfinite(lo) && lo > kFlat && lo > ohi; };
  if (!std::isfinite(olo) || !std::isfinite(mlo)) {
    c.verdict =
        not_reproduced("the scaling sweep of ScaleMPA or the MOPED-like design did not run");
  } else if (flat && wall(mlo)) {
    c.verdict = reproduced(
        "the MOPED-like slope's interval lies above ScaleMPA's, which is flat "
        "(within " +
        num(kFlat) + " of 0)");
  } else if (flat && wall(rlo)) {
    c.verdict =
        holds_when("the tree-based design scans its tree (RACOD-like, slope " + slope_text(*racod) +
                   "), not for the MOPED-like design's MBR-tree search (slope " +
                   slope_text(*moped) + ", not above ScaleMPA's " + slope_text(*ours) + ")");
  } else if (!flat) {
    c.verdict = not_reproduced("ScaleMPA's own per-iteration cost is not flat (slope " +
                               slope_text(*ours) + ")");
  } else {
    c.verdict = not_reproduced(
        "neither tree-based design's slope lies above ScaleMPA's (MOPED-like " +
        slope_text(*moped) + ", RACOD-like " + (racod ? slope_text(*racod) : "not run") + ")");
  }
  (void)mhi;
  (void)rhi;
  out.push_back(c);
}

}  // namespace

const std::vector<ScalingDesign>& scaling_designs() {
  // The RACOD-like design scans its whole tree per iteration in the timed model: a budget of
  // 36,864 takes minutes of host time per task, so it runs one task; the others run two.
  static const std::vector<ScalingDesign> designs = {
      {"scalempa", "run", "", "scalempa", 2, kLongMaxBudget},
      {"moped", "run", "", "moped", 2, kLongMaxBudget},
      {"racod", "run", "", "racod", 1, kCommonMaxBudget},
      {"tree", "plan", "tree", "", 2, kLongMaxBudget},
      {"tree-brute", "plan", "tree-brute", "", 2, kCommonMaxBudget},
  };
  return designs;
}

std::vector<int> scaling_budgets(const ScalingDesign& d) {
  std::vector<int> out(std::begin(kCommonBudgets), std::end(kCommonBudgets));
  for (int b : kLongBudgets)
    if (b <= d.max_budget) out.push_back(b);
  return out;
}

double t_quantile_975(int df) {
  static constexpr double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                      2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                      2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                      2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return NAN;
  if (df <= 30) return kTable[df - 1];
  return 1.96 + 2.5 / df;  // within 0.002 of the quantile beyond 30 degrees of freedom
}

SlopeFit fit_loglog(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] > 0 && y[i] > 0 && std::isfinite(x[i]) && std::isfinite(y[i])) {
      lx.push_back(std::log(x[i]));
      ly.push_back(std::log(y[i]));
    }
  SlopeFit f;
  f.points = static_cast<int>(lx.size());
  if (f.points < 2) return f;
  const double n = f.points;
  double mx = 0, my = 0;
  for (int i = 0; i < f.points; ++i) {
    mx += lx[i] / n;
    my += ly[i] / n;
  }
  double sxx = 0, sxy = 0;
  for (int i = 0; i < f.points; ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
  }
  if (sxx <= 0) {
    f.points = 0;  // one tree size only: no slope
    return f;
  }
  f.slope = sxy / sxx;
  if (f.points < 3) return f;
  double sse = 0;
  for (int i = 0; i < f.points; ++i) {
    const double r = ly[i] - my - f.slope * (lx[i] - mx);
    sse += r * r;
  }
  const double se = std::sqrt(sse / (n - 2) / sxx);
  const double t = t_quantile_975(f.points - 2);
  f.lo = f.slope - t * se;
  f.hi = f.slope + t * se;
  f.has_interval = true;
  return f;
}

Json scaling_tree_rows(const ScalingDesign& d, const std::vector<Json>& reports) {
  const std::vector<int> budgets = scaling_budgets(d);
  Json rows = Json::array();
  for (std::size_t k = 1; k < budgets.size() && k < reports.size(); ++k) {
    const Json& a = reports[k - 1];
    const Json& b = reports[k];
    Json o{{"design", d.name},
           {"unit", unit_of(d)},
           {"budget_from", budgets[k - 1]},
           {"budget_to", budgets[k]}};
    const bool complete = budget_complete(a, budgets[k - 1]) && budget_complete(b, budgets[k]);
    o["complete"] = complete;
    Json fit = Json::array();
    double nodes = 0, cost = 0, energy = 0, iterations = 0, nodes_a = 0, nodes_b = 0;
    int tasks = 0;
    if (complete) {
      const auto ta = tasks_by_id(a);
      for (const auto& [id, tb] : tasks_by_id(b)) {
        const auto it = ta.find(id);
        if (it == ta.end()) continue;
        const Json& t0 = *it->second;
        const Json& t1 = *tb;
        const double di = number_or(t1["iterations"], NAN) - number_or(t0["iterations"], NAN);
        const double n = (number_or(t0["nodes"], NAN) + number_or(t1["nodes"], NAN)) / 2;
        const double c =
            d.cpu() ? 1e6 * (number_or(t1["wall_ms"], NAN) - number_or(t0["wall_ms"], NAN)) / di
                    : (number_or(t1["cycles"], NAN) - number_or(t0["cycles"], NAN)) / di;
        const double en =
            d.cpu()
                ? NAN
                : 1e3 * (number_or(t1["energy_uj"], NAN) - number_or(t0["energy_uj"], NAN)) / di;
        fit.push_back({n, number_or_null(c), number_or_null(en)});
        nodes_a += number_or(t0["nodes"], NAN);
        nodes_b += number_or(t1["nodes"], NAN);
        nodes += n;
        cost += c;
        energy += en;
        iterations += di;
        ++tasks;
      }
    }
    o["tasks"] = tasks;
    o["nodes_mean"] = tasks ? Json(nodes / tasks) : Json(nullptr);
    o["cost_per_iteration"] = tasks ? number_or_null(cost / tasks) : Json(nullptr);
    o["energy_nj_per_iteration"] = tasks ? number_or_null(energy / tasks) : Json(nullptr);
    const double di = iterations > 0 ? iterations : NAN;
    o["distance_evals_per_iteration"] =
        number_or_null((stat_total(b, "distance_evals") - stat_total(a, "distance_evals")) / di);
    o["sat_tests_per_iteration"] =
        number_or_null((stat_total(b, "sat_tests") - stat_total(a, "sat_tests")) / di);
    o["work_per_iteration"] = number_or_null((work_total(b) - work_total(a)) / di);
    o["nodes_per_iteration"] = tasks ? number_or_null((nodes_b - nodes_a) / di) : Json(nullptr);
    if (!d.cpu() && tasks) {
      o["critical_path_cycles_per_iteration"] =
          number_or_null((number_or(at(b, {"critical_path", "cycles"}), NAN) -
                          number_or(at(a, {"critical_path", "cycles"}), NAN)) /
                         di);
      o["critical_path_stack"] = stack_per_iteration(a, b, di);
    } else {
      o["critical_path_cycles_per_iteration"] = nullptr;
      o["critical_path_stack"] = nullptr;
    }
    o["fit_points"] = fit;
    rows.push_back(o);
  }
  return rows;
}

Json scaling_slope(const ScalingDesign& d, const Json& rows, int common_budget) {
  std::vector<double> n, c, en, nc, cc, wn, w, dist;
  for (const Json& r : rows) {
    if (r["design"] != d.name || r["complete"] != true) continue;
    wn.push_back(number_or(r["nodes_mean"], NAN));
    w.push_back(number_or(r["work_per_iteration"], NAN));
    dist.push_back(number_or(r["distance_evals_per_iteration"], NAN));
    const bool common = r["budget_to"].get<int>() <= common_budget;
    for (const Json& p : r["fit_points"]) {
      const double x = number_or(p[0], NAN), y = number_or(p[1], NAN), z = number_or(p[2], NAN);
      n.push_back(x);
      c.push_back(y);
      en.push_back(z);
      if (common) {
        nc.push_back(x);
        cc.push_back(y);
      }
    }
  }
  const SlopeFit all = fit_loglog(n, c), shared = fit_loglog(nc, cc);
  Json o{{"design", d.name}, {"unit", unit_of(d)}};
  o["slope"] = fit_json(all);
  o["slope_ci95"] = fit_ci(all);
  o["slope_common"] = fit_json(shared);
  o["slope_common_ci95"] = fit_ci(shared);
  if (d.cpu()) {
    o["energy_slope"] = nullptr;
    o["energy_slope_ci95"] = nullptr;
  } else {
    const SlopeFit e = fit_loglog(n, en);
    o["energy_slope"] = fit_json(e);
    o["energy_slope_ci95"] = fit_ci(e);
  }
  // The work counts (one point per row: they are totals over the tasks), free of host noise.
  const SlopeFit work = fit_loglog(wn, w);
  o["work_slope"] = fit_json(work);
  o["work_slope_ci95"] = fit_ci(work);
  const SlopeFit distances = fit_loglog(wn, dist);
  o["distance_evals_slope"] = fit_json(distances);
  o["distance_evals_slope_ci95"] = fit_ci(distances);
  o["points"] = all.points;
  o["nodes_min"] = n.empty() ? Json(nullptr) : Json(*std::min_element(n.begin(), n.end()));
  o["nodes_max"] = n.empty() ? Json(nullptr) : Json(*std::max_element(n.begin(), n.end()));
  o["nodes_max_common"] =
      nc.empty() ? Json(nullptr) : Json(*std::max_element(nc.begin(), nc.end()));
  return o;
}

EvalStudy scaling_study() {
  EvalStudy s;
  s.name = "scaling";
  s.parts = scaling_parts;
  s.summarize = summarize_scaling;
  s.claims = scaling_claims;
  s.markdown = scaling_markdown;
  return s;
}

}  // namespace scalempa
