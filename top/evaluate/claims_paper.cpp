// The ledger's claims on the paper's own parts: the prior designs (RACOD; MOPED is the
// moped-conditions study's), the CPU baselines, the ablation's T1, T2 and all (T3 is the
// t3-conditions study's), the work reduction, the path cost of cross-iteration parallelism and
// the design-space choices. Every verdict follows from the numbers and intervals of
// evaluate.json (evaluate_summary.h, evaluate_pooled.h) by the rule its row states.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "top/evaluate/claims_ledger.h"
#include "top/evaluate/markdown_table.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

// A range is met when ours lies in the paper's widened by a factor of 2 at both ends, a factor
// within 20% (kFactorTolerance): the report's tolerances (evaluate_report.h).
struct Ratio {
  double g = NAN, lo = NAN, hi = NAN;
  int n = 0;
  bool ran() const { return !std::isnan(g); }
  bool resolved() const { return !std::isnan(lo); }
};

Ratio pooled(const Json& e, const char* name) {
  Ratio r;
  if (!e.contains("pooled") || !e["pooled"].contains(name)) return r;
  const Json& p = e["pooled"][name];
  if (p["geomean"].is_number()) r.g = p["geomean"].get<double>();
  if (p["ci95"].is_array()) {
    r.lo = p["ci95"][0].get<double>();
    r.hi = p["ci95"][1].get<double>();
  }
  r.n = p.value("n", 0);
  return r;
}

std::string text(const Ratio& r, const std::string& unit = "x") {
  if (!r.ran()) return "not run";
  std::string t = num(r.g) + unit;
  if (r.resolved()) t += " [" + num(r.lo) + ", " + num(r.hi) + "]";
  return t + ", n " + std::to_string(r.n);
}

// Per-setting values of `field` in `rows` (those `match` picks), with their settings.
template <class Match>
std::vector<std::pair<std::string, Ratio>> per_setting(const Json& rows, const char* field,
                                                       Match match) {
  std::vector<std::pair<std::string, Ratio>> out;
  if (!rows.is_array()) return out;
  for (const Json& r : rows) {
    if (!match(r) || !r.contains(field) || !r[field].is_number()) continue;
    Ratio x;
    x.g = r[field].get<double>();
    const std::string ci = std::string(field) + "_ci95";
    if (r.contains(ci) && r[ci].is_array()) {
      x.lo = r[ci][0].get<double>();
      x.hi = r[ci][1].get<double>();
    }
    out.push_back({r["robot"].get<std::string>() + " " + r["setting"].get<std::string>(), x});
  }
  return out;
}

std::string range_text(const std::vector<std::pair<std::string, Ratio>>& v,
                       const std::string& unit = "x") {
  if (v.empty()) return "not run";
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [s, r] : v) {
    lo = std::min(lo, r.g);
    hi = std::max(hi, r.g);
  }
  return num(lo) + " – " + num(hi) + unit + " over " + std::to_string(v.size()) + " settings";
}

// The settings whose interval lies inside [lo, hi], as "s1, s2 (x [lo, hi])".
std::string settings_inside(const std::vector<std::pair<std::string, Ratio>>& v, double lo,
                            double hi) {
  std::string out;
  for (const auto& [s, r] : v)
    if (r.resolved() && r.lo >= lo && r.hi <= hi)
      out += (out.empty() ? "" : "; ") + s + " " + text(r).substr(0, text(r).find(", n"));
  return out;
}

// A range claim on per-setting speed-ups: reproduced when every setting lies in the paper's range
// widened by a factor of 2; holds on the settings whose interval lies in the paper's range;
// otherwise not, with `cause`.
std::string range_verdict(const std::vector<std::pair<std::string, Ratio>>& v, double lo, double hi,
                          const std::string& cause) {
  if (v.empty()) return "not run";
  bool all = true;
  for (const auto& [s, r] : v) all = all && r.g >= lo / 2 && r.g <= hi * 2;
  if (all) return reproduced("every setting within the paper's range widened by 2x");
  const std::string inside = settings_inside(v, lo, hi);
  if (!inside.empty()) return holds_when("the setting is " + inside);
  return not_reproduced(cause);
}

// The rows of `section`, or none when it did not run.
const Json& rows_of(const Json& e, const char* section) {
  static const Json none = Json::array();
  return e.is_object() && e.contains(section) && e[section].is_array() ? e[section] : none;
}

void racod_claim(const Json& e, std::vector<Claim>& out) {
  Claim c;
  c.claim = "speed-up over RACOD (42.7–232.3x)";
  c.paper = "42.7 – 232.3x";
  const auto v = per_setting(rows_of(e, "prior"), "speedup",
                             [](const Json& r) { return r["design"] == "racod"; });
  const Ratio all = pooled(e, "racod_speedup"), per_it = pooled(e, "racod_speedup_per_iteration");
  c.ours = text(all) + " pooled; " + range_text(v);
  // The smallest and largest advantage, and where: the RACOD-like design (configs/arch/racod.yaml)
  // scans the tree and every obstacle, so ScaleMPA's advantage grows with the problem.
  std::string spread;
  if (!v.empty()) {
    const auto [lo, hi] = std::minmax_element(
        v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second.g < b.second.g; });
    spread = "from " + num(lo->second.g) + "x (" + lo->first + ") to " + num(hi->second.g) + "x (" +
             hi->first + ")";
  }
  c.verdict = range_verdict(v, 42.7, 232.3,
                            "ScaleMPA's advantage over a design with no spatial index grows "
                            "with the problem, " +
                                spread + "; per iteration " + text(per_it));
  c.evidence = "racod; evaluate.json prior, pooled.racod_speedup";
  out.push_back(c);
}

void cpu_claim(const Json& e, std::vector<Claim>& out) {
  auto planner_is = [](const char* p) { return [p](const Json& r) { return r["planner"] == p; }; };
  const auto brute =
      per_setting(rows_of(e, "cpu"), "accelerator_speedup", planner_is("tree-brute"));
  const auto tree = per_setting(rows_of(e, "cpu"), "accelerator_speedup", planner_is("tree"));
  Claim c;
  c.claim = "speed-up over CPU tree-based RRT* (61.1–1,372.9x)";
  c.paper = "61.1 – 1372.9x (RTRBench's RRT*, i7-13650HX)";
  c.ours = "over tree-brute: " + text(pooled(e, "cpu_tree_brute_speedup")) + " pooled, " +
           range_text(brute) + "; over tree: " + text(pooled(e, "cpu_tree_speedup")) + " pooled, " +
           range_text(tree);
  c.verdict = range_verdict(
      brute, 61.1, 1372.9,
      "the accelerator's latency against this host's wall time: " + range_text(brute) +
          " over `tree-brute` and " + range_text(tree) + " over `tree`");
  if (!brute.empty())
    c.verdict +=
        ". Mapping: the paper's CPU rows are RTRBench's RRT*, whose nearest search scans "
        "every node, so `tree-brute` (a linear scan, SAT against every obstacle) is the "
        "faithful row; `tree` (a k-d tree and an R-tree of the obstacles) is the "
        "stronger CPU baseline an architect should also beat";
  c.evidence = "cpu-tree, cpu-tree-brute; evaluate.json cpu";
  out.push_back(c);
}

void work_claim(const Json& e, std::vector<Claim>& out) {
  // Work per iteration (SAT-test multiplies and D per distance) of the CPU grid planner against
  // each tree planner, per setting.
  const Json& cpu = rows_of(e, "cpu");
  bool serial = false;
  for (const Json& r : cpu) serial = serial || r["planner"] == "grid-serial";
  const char* grid = serial ? "grid-serial" : "grid";
  std::map<std::string, double> grid_work;
  for (const Json& r : cpu)
    if (r["planner"] == grid && r["work_per_iteration"].is_number())
      grid_work[r["robot"].get<std::string>() + " " + r["setting"].get<std::string>()] =
          r["work_per_iteration"].get<double>();
  auto reductions = [&](const char* planner) {
    std::vector<std::pair<std::string, Ratio>> v;
    for (const Json& r : cpu) {
      const std::string s = r["robot"].get<std::string>() + " " + r["setting"].get<std::string>();
      if (r["planner"] != planner || !r["work_per_iteration"].is_number() || !grid_work.count(s))
        continue;
      Ratio x;
      x.g = 100 * (1 - grid_work[s] / r["work_per_iteration"].get<double>());
      v.push_back({s, x});
    }
    return v;
  };
  const auto brute = reductions("tree-brute"), tree = reductions("tree");
  Claim c;
  c.claim = "grid-based RRT* does 97.22–99.44% less work per iteration than tree-based";
  c.paper = "97.22 – 99.44%";
  c.ours =
      "against tree-brute " + range_text(brute, "%") + "; against tree " + range_text(tree, "%");
  // A share is met within 5 points: every setting's reduction at least 92.22%.
  auto all_within = [](const std::vector<std::pair<std::string, Ratio>>& v) {
    if (v.empty()) return false;
    for (const auto& [s, r] : v)
      if (r.g < 97.22 - 5) return false;
    return true;
  };
  if (brute.empty() && tree.empty())
    c.verdict = "not run";
  else if (all_within(tree) && all_within(brute))
    c.verdict = reproduced("against both tree planners");
  else if (all_within(brute))
    c.verdict = holds_when(
        "the tree-based planner scans the whole tree for its neighbours (tree-brute, as "
        "RTRBench's RRT*); against a k-d tree and an R-tree (tree) the grid saves " +
        range_text(tree, "%"));
  else
    c.verdict = not_reproduced("the grid planner's work per iteration is " +
                               range_text(brute, "%") + " below tree-brute's");
  c.evidence = "cpu-" + std::string(grid) + ", cpu-tree, cpu-tree-brute; evaluate.json cpu";
  out.push_back(c);
}

// The ablation's factor for `config` (the paper's `paper`x over the baseline), with the measured
// make-up of ours when it falls short: per iteration and iterations, and the most the replaced
// module could give (1 / (1 - its share of the baseline's critical path)).
void ablation_claim(const Json& e, const char* config, double paper, const char* what,
                    const char* module, std::vector<Claim>& out) {
  Claim c;
  c.claim = std::string(config) + ", " + what + ", over the baseline (" + num(paper) + "x)";
  c.paper = num(paper) + "x";
  const Ratio r = pooled(e, (std::string("ablation_") + config).c_str());
  c.ours = text(r) + " (the robots' middle settings, pooled)";
  c.evidence = "ablation; evaluate.json ablation, pooled.ablation_" + std::string(config);
  double per_it = 0, iters = 0, share = 0;
  int n = 0, n_share = 0;
  std::string per_robot;
  for (const Json& row : rows_of(e, "ablation")) {
    if (row["config"] == "baseline" && module && row["path_shares"].is_object()) {
      share += row["path_shares"].value(module, 0.0);
      ++n_share;
    }
    if (row["config"] != config || !row["speedup_per_iteration"].is_number()) continue;
    per_it += std::log(row["speedup_per_iteration"].get<double>());
    iters +=
        std::log(row["iterations_ratio"].is_number() ? row["iterations_ratio"].get<double>() : 1.0);
    ++n;
    per_robot += (per_robot.empty() ? "" : "; ") + row["robot"].get<std::string>() + " " +
                 cell(row["speedup"]) + "x " + cell(row["speedup_ci95"]);
  }
  if (!r.ran()) {
    c.verdict = "not run";
  } else if (const std::string short_of = factor_shortfall(r.g, r.lo, r.hi, r.n, paper);
             short_of.empty()) {
    c.verdict = reproduced("the interval meets " + num(paper) + "x within 20%");
  } else {
    std::ostringstream why;
    why << short_of << ": per iteration " << num(n ? std::exp(per_it / n) : NAN)
        << "x and the baseline takes " << num(n ? std::exp(iters / n) : NAN)
        << "x the iterations (geometric means over the robots: " << per_robot << ")";
    if (module && n_share > 0) {
      const double s = share / n_share;
      why << "; " << module << " holds " << num(100 * s, 2)
          << "% of the baseline's critical path, so removing it entirely gives at most "
          << num(1 / (1 - s)) << "x";
    }
    c.verdict = not_reproduced(why.str());
  }
  out.push_back(c);
}

void path_cost_claim(const Json& e, std::vector<Claim>& out) {
  Claim c;
  c.claim = "cross-iteration parallelism changes the path cost by 0.8%";
  c.paper = "0.8% (same sample sequence)";
  const Ratio t1 = pooled(e, "ablation_T1_path_cost");
  c.ours = "T1 over the baseline " + text(t1) + "; all over the baseline " +
           text(pooled(e, "ablation_all_path_cost"));
  // Met when the interval of the cost ratio lies within 1 +- 1.6% (0.8% within a factor of 2).
  if (!t1.resolved())
    c.verdict = "not run";
  else if (t1.lo >= 1 - 0.016 && t1.hi <= 1 + 0.016)
    c.verdict = reproduced("the ratio's interval lies within 1 ± 1.6%");
  else {
    // Planning stops at the first solution, so a design that needs other iterations returns
    // another path: the iterations beside the cost say how much of the change that is.
    double iters = 0;
    int n = 0;
    for (const Json& row : rows_of(e, "ablation"))
      if (row["config"] == "T1" && row["iterations_ratio"].is_number()) {
        iters += std::log(row["iterations_ratio"].get<double>());
        ++n;
      }
    c.verdict = not_reproduced("the ratio's interval [" + num(t1.lo) + ", " + num(t1.hi) +
                               "] reaches beyond 1 ± 1.6%; planning to the first solution, the "
                               "baseline runs " +
                               num(n ? std::exp(iters / n) : NAN) +
                               "x T1's iterations (geometric mean over the robots), so the two "
                               "stop at different trees");
  }
  c.evidence = "ablation (T1, all against baseline); evaluate.json pooled";
  out.push_back(c);
}

// A design-space choice: per robot, the reference point against each other value, paired.
// Met when every other value is worse with an interval saying so (`worse` on the ratio's
// interval: above 1 for energy, at least 1 - 5% for latency beyond the choice).
void choice_claim(const Json& e, const char* section, const char* field, const char* measure,
                  const std::string& claim, const std::string& paper, bool diminishing,
                  std::vector<Claim>& out) {
  Claim c;
  c.claim = claim;
  c.paper = paper;
  c.evidence = std::string("dse-") + (section + 4) + "; evaluate.json " + section;
  const std::string ratio = std::string(measure) + "_ratio_to_reference";
  std::string ours, against;
  int rows = 0, against_n = 0;
  for (const Json& r : rows_of(e, section)) {
    if (!r.contains(ratio) || !r[ratio].is_number()) continue;
    ++rows;
    const int value = r[field].get<int>(), ref = r["reference"].get<int>();
    if (value == ref) continue;
    const Json& ci = r[ratio + "_ci95"];
    if (!ci.is_array()) continue;
    const double lo = ci[0].get<double>(), hi = ci[1].get<double>();
    // Larger values beyond the choice only need not pay off (diminishing returns); the rest
    // must be worse.
    const bool beyond = diminishing && value > ref;
    const bool ok = beyond ? lo >= 0.95 : lo > 1;
    if (!ok) {
      ++against_n;
      against += (against.empty() ? "" : "; ") + r["robot"].get<std::string>() + " " + field + " " +
                 std::to_string(value) + ": " + num(r[ratio].get<double>()) + "x [" + num(lo) +
                 ", " + num(hi) + "]";
    }
  }
  c.ours = rows == 0 ? "not run"
                     : std::to_string(rows) + " points, " + std::to_string(against_n) +
                           " not worse than the choice (" + measure + " over the choice's)";
  if (rows == 0)
    c.verdict = "not run";
  else if (against_n == 0)
    c.verdict = reproduced("every other value is worse, its interval saying so");
  else
    c.verdict = not_reproduced(against);
  out.push_back(c);
}

void memory_claim(const Json& e, std::vector<Claim>& out) {
  Claim c;
  c.claim = "a larger hash-grid memory lowers probe depth and load factor and costs area";
  c.paper = "probe depth and load factor fall, area rises; 106 KB chosen";
  c.evidence = "dse-memory; evaluate.json dse_memory";
  std::map<std::string, std::vector<const Json*>> by_robot;
  for (const Json& r : rows_of(e, "dse_memory"))
    if (r["probe_depth_mean"].is_number()) by_robot[r["robot"].get<std::string>()].push_back(&r);
  if (by_robot.empty()) {
    c.ours = c.verdict = "not run";
    out.push_back(c);
    return;
  }
  std::string broken, ours;
  for (auto& [robot, rows] : by_robot) {
    std::sort(rows.begin(), rows.end(), [](const Json* a, const Json* b) {
      return (*a)["entries"].get<int>() < (*b)["entries"].get<int>();
    });
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const Json &a = *rows[i - 1], &b = *rows[i];
      auto rises = [&](const char* f, bool up) {
        return !a[f].is_number() || !b[f].is_number() ||
               (up ? b[f].get<double>() > a[f].get<double>()
                   : b[f].get<double>() <= a[f].get<double>());
      };
      for (const auto& [f, up] : {std::pair<const char*, bool>{"probe_depth_mean", false},
                                  {"load_factor", false},
                                  {"area_mm2", true}})
        if (!rises(f, up))
          broken += (broken.empty() ? "" : "; ") + robot + " " + f + " " +
                    (up ? "does not rise" : "rises") + " from " +
                    std::to_string(a["entries"].get<int>()) + " to " +
                    std::to_string(b["entries"].get<int>()) + " entries";
    }
    const Json &first = *rows.front(), &last = *rows.back();
    ours += (ours.empty() ? "" : "; ") + robot + ": probe depth " +
            num(first["probe_depth_mean"].get<double>()) + " -> " +
            num(last["probe_depth_mean"].get<double>()) + ", latency " +
            cell(last["latency_ratio_to_reference"]) + "x " +
            cell(last["latency_ratio_to_reference_ci95"]) + " at " +
            std::to_string(last["entries"].get<int>()) + " against " +
            std::to_string(first["entries"].get<int>()) + " entries";
  }
  c.ours = ours;
  c.verdict = broken.empty() ? reproduced("on every robot") : not_reproduced(broken);
  out.push_back(c);
}

}  // namespace

void paper_part_claims(const Json& e, std::vector<Claim>& out) {
  racod_claim(e, out);
  cpu_claim(e, out);
  work_claim(e, out);
  ablation_claim(e, "T1", 1.6, "parallel RRT* iterations", nullptr, out);
  ablation_claim(e, "T2", 1.3, "grid-based neighbour search", "neighbor_search", out);
  ablation_claim(e, "all", 14.7, "T1 to T3 together", nullptr, out);
  path_cost_claim(e, out);
  choice_claim(e, "dse_parallelism", "parallelism", "energy",
               "N = 2 is the most power-efficient parallelism", "N = 2 (lowest energy per plan)",
               false, out);
  choice_claim(e, "dse_levels", "levels", "latency", "three grid levels are the best trade-off",
               "3 levels; diminishing returns beyond", true, out);
  memory_claim(e, out);
}

}  // namespace scalempa
