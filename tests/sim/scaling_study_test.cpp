// The scaling study (top/evaluate/study_scaling.h): its parts are the designs times their
// budgets (or the drone settings), each point with the keys the study means; the log-log slope
// fit recovers a known exponent with an interval that holds it; the tree rows turn point reports
// into marginal costs per iteration at the tree size between two budgets, leave out a run that
// ended on a full memory, and take the critical-path stack's difference.
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "top/evaluate/evaluate_plan.h"
#include "top/evaluate/study_scaling.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

const ScalingDesign& design(const std::string& name) {
  for (const ScalingDesign& d : scaling_designs())
    if (d.name == name) return d;
  throw std::runtime_error("no design " + name);
}

// The point values of `part` as key -> value, for point `i`.
std::map<std::string, std::string> point(const EvalPart& part, std::size_t i) {
  std::map<std::string, std::string> out;
  for (const SweepAxis& a : part.spec.axes) out[a.key] = a.values.at(i);
  for (const auto& [k, v] : part.spec.sets) out[k] = v;
  return out;
}

std::vector<EvalPart> scaling_parts() {
  const auto settings = evaluation_settings({"drone"}, "/tmp/scaling-test-dir");
  return evaluation_parts(settings, SCALEMPA_CONFIGS, {"scaling"});
}

TEST(ScalingStudy, PartsAreTheDesignsTimesTheirBudgetsAndTheMaps) {
  const std::vector<EvalPart> parts = scaling_parts();
  std::vector<std::string> names;
  for (const EvalPart& p : parts) {
    names.push_back(p.name);
    EXPECT_EQ(p.study, "scaling");
    EXPECT_EQ(p.spec.mode, "zip");
    EXPECT_NE(p.name.rfind("scaling", 0), std::string::npos);
  }
  EXPECT_EQ(names, (std::vector<std::string>{
                       "scaling-tree", "scaling-tree-cpu-tree", "scaling-tree-cpu-tree-brute",
                       "scaling-map", "scaling-map-cpu-tree", "scaling-map-cpu-tree-brute"}));
  // Tree growth: every accelerator at each of its budgets, on drone 640/160, budget-terminated,
  // with the large memories; labels name design and budget.
  const EvalPart& tree = parts[0];
  EXPECT_EQ(tree.spec.command, "run");
  std::map<std::string, std::vector<int>> budgets;
  for (std::size_t i = 0; i < tree.rows.size(); ++i) {
    const auto p = point(tree, i);
    EXPECT_EQ(p.at("planner.termination"), "budget");
    EXPECT_EQ(p.at("planner.time_limit_s"), "0");
    EXPECT_EQ(p.at("workload.workspace"), "640");
    EXPECT_EQ(p.at("workload.obstacles"), "160");
    EXPECT_GE(std::stoi(p.at("architecture.memories.exploration_tree.nodes")), 65536);
    // Every level's cells of a 65,536-node tree, and every ID of its three levels in chunks.
    EXPECT_GE(std::stoi(p.at("architecture.memories.multires_hash_grid.entries")), 16384);
    EXPECT_GE(16 * std::stoi(p.at("architecture.memories.multires_hash_grid.linked_chunks")),
              3 * 65536);
    const std::string arch = p.at("architecture");
    EXPECT_EQ(p.at("workload.tasks"), std::to_string(design(arch).tasks));
    EXPECT_EQ(tree.rows[i].value, arch + " " + p.at("planner.max_iterations"));
    budgets[arch].push_back(std::stoi(p.at("planner.max_iterations")));
  }
  EXPECT_EQ(budgets.size(), 3u);
  for (const auto& [arch, b] : budgets) {
    EXPECT_EQ(b, scaling_budgets(design(arch))) << arch;
    // Ascending, and far enough for trees of 32,768 nodes (iterations bound the nodes).
    EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
    EXPECT_GT(b.back(), 32768) << arch;
    EXPECT_LE(b.back(), 65536) << arch;  // the tree memory's 65,536 nodes, plus the filter's slack
  }
  // The CPU planners: `plan` with their planner, the same keys, no architecture axis.
  for (std::size_t k : {1u, 2u}) {
    const EvalPart& cpu = parts[k];
    EXPECT_EQ(cpu.spec.command, "plan");
    const ScalingDesign& d = design(cpu.spec.planner);
    EXPECT_EQ(cpu.rows.size(), scaling_budgets(d).size());
    for (std::size_t i = 0; i < cpu.rows.size(); ++i) {
      const auto p = point(cpu, i);
      EXPECT_EQ(p.count("architecture"), 0u);
      EXPECT_EQ(p.at("planner.termination"), "budget");
      EXPECT_EQ(std::stoi(p.at("planner.max_iterations")), scaling_budgets(d)[i]);
    }
  }
  // Map growth: every accelerator on every drone setting at the fixed budget.
  const EvalPart& map = parts[3];
  EXPECT_EQ(map.rows.size(), 3u * 5u);
  std::set<std::string> settings;
  for (std::size_t i = 0; i < map.rows.size(); ++i) {
    const auto p = point(map, i);
    EXPECT_EQ(p.at("planner.max_iterations"), std::to_string(kScalingMapBudget));
    EXPECT_EQ(map.rows[i].setting, p.at("workload.workspace") + "/" + p.at("workload.obstacles"));
    settings.insert(map.rows[i].setting);
  }
  EXPECT_EQ(settings, (std::set<std::string>{"40/10", "80/20", "160/40", "320/80", "640/160"}));
}

TEST(ScalingStudy, NoPartsWithoutTheDrone) {
  const auto settings = evaluation_settings({"viperx300"}, "/tmp/scaling-test-dir");
  EXPECT_TRUE(evaluation_parts(settings, SCALEMPA_CONFIGS, {"scaling"}).empty());
}

TEST(ScalingStudy, SlopeFitRecoversTheExponent) {
  std::vector<double> n, c;
  for (double x = 1000; x <= 64000; x *= 2) {
    n.push_back(x);
    c.push_back(7 * std::sqrt(x));
  }
  const SlopeFit exact = fit_loglog(n, c);
  EXPECT_EQ(exact.points, 7);
  EXPECT_NEAR(exact.slope, 0.5, 1e-12);
  ASSERT_TRUE(exact.has_interval);
  EXPECT_NEAR(exact.lo, 0.5, 1e-9);
  EXPECT_NEAR(exact.hi, 0.5, 1e-9);
  // With a deterministic +-5% wobble the interval widens and still holds 0.5; a flat cost gives
  // a slope whose interval holds 0.
  std::vector<double> noisy, flat;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double w = (i % 3 == 0 ? 1.05 : i % 3 == 1 ? 0.95 : 1.0);
    noisy.push_back(c[i] * w);
    flat.push_back(80 * w);
  }
  const SlopeFit f = fit_loglog(n, noisy);
  EXPECT_LT(f.lo, 0.5);
  EXPECT_GT(f.hi, 0.5);
  EXPECT_GT(f.hi - f.lo, 1e-3);
  const SlopeFit z = fit_loglog(n, flat);
  EXPECT_LT(z.lo, 0);
  EXPECT_GT(z.hi, 0);
  // Non-positive costs are left out; one tree size gives no slope; two give no interval.
  const SlopeFit two = fit_loglog({1000, 2000, 3000}, {10, 20, -1});
  EXPECT_EQ(two.points, 2);
  EXPECT_NEAR(two.slope, 1, 1e-12);
  EXPECT_FALSE(two.has_interval);
  EXPECT_EQ(fit_loglog({5, 5}, {1, 2}).points, 0);
  EXPECT_NEAR(t_quantile_975(10), 2.228, 1e-3);
  EXPECT_NEAR(t_quantile_975(120), 1.980, 2e-3);
}

// A budget-run report of `tasks` tasks: nodes = budget, cycles = budget^2 (so the marginal
// cost between budgets a and b is a + b = twice the mean tree size), energy = budget uJ, and a
// two-entry critical-path stack that grows as budget and budget^2.
Json synthetic_report(int budget, int tasks, const std::string& termination = "budget") {
  Json r;
  r["tasks"] = Json::array();
  const double b = budget;
  for (int t = 0; t < tasks; ++t)
    r["tasks"].push_back({{"id", t},
                          {"termination", termination},
                          {"iterations", budget},
                          {"nodes", budget},
                          {"cycles", b * b * (1 + t)},
                          {"energy_uj", b},
                          {"wall_ms", b * 1e-3}});
  r["stats"] = {{"iterations", b * tasks}, {"distance_evals", 3 * b * tasks}, {"sat_tests", 0}};
  r["critical_path"] = {
      {"cycles", b * b * tasks + b},
      {"stack",
       Json::array({{{"resource", "grid"}, {"kind", "memory"}, {"part", "m"}, {"cycles", b}},
                    {{"resource", "ns_distance"},
                     {"kind", "service"},
                     {"part", "ns"},
                     {"cycles", b * b * tasks}}})}};
  return r;
}

TEST(ScalingStudy, TreeRowsAreMarginalCostsAtTheMeanTreeSize) {
  const ScalingDesign& d = design("moped");
  const std::vector<int> budgets = scaling_budgets(d);
  std::vector<Json> reports;
  for (int b : budgets) reports.push_back(synthetic_report(b, 2));
  const Json rows = scaling_tree_rows(d, reports);
  ASSERT_EQ(rows.size(), budgets.size() - 1);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Json& r = rows[k];
    const double a = budgets[k], b = budgets[k + 1];
    EXPECT_EQ(r["complete"], true);
    EXPECT_EQ(r["tasks"], 2);
    EXPECT_DOUBLE_EQ(r["nodes_mean"].get<double>(), (a + b) / 2);
    // Task 0 costs a + b per iteration, task 1 twice that: the mean is 1.5 (a + b).
    EXPECT_DOUBLE_EQ(r["cost_per_iteration"].get<double>(), 1.5 * (a + b));
    EXPECT_DOUBLE_EQ(r["energy_nj_per_iteration"].get<double>(), 1e3);
    EXPECT_DOUBLE_EQ(r["distance_evals_per_iteration"].get<double>(), 3);
    // The stack's difference per iteration, largest first.
    ASSERT_EQ(r["critical_path_stack"].size(), 2u);
    EXPECT_EQ(r["critical_path_stack"][0]["resource"], "ns_distance");
    EXPECT_DOUBLE_EQ(r["critical_path_stack"][0]["cycles_per_iteration"].get<double>(),
                     (b * b - a * a) * 2 / (2 * (b - a)));
    EXPECT_DOUBLE_EQ(r["critical_path_stack"][1]["cycles_per_iteration"].get<double>(),
                     (b - a) / (2 * (b - a)));
  }
  // Cost grows as the tree: slope 1 over every row, energy flat.
  const Json s = scaling_slope(d, rows, 36864);
  EXPECT_NEAR(s["slope"].get<double>(), 1, 1e-9);
  // Task 1 costs twice task 0 at the same size: the interval widens about the slope.
  EXPECT_LT(s["slope_ci95"][0].get<double>(), 1);
  EXPECT_GT(s["slope_ci95"][1].get<double>(), 1);
  EXPECT_NEAR(s["energy_slope"].get<double>(), 0, 1e-9);
  EXPECT_EQ(s["points"], 2 * static_cast<int>(rows.size()));
  // Over the common budgets only: the rows up to 36,864.
  EXPECT_NEAR(s["slope_common"].get<double>(), 1, 1e-9);

  // A run that ended on a full memory is no marginal cost: both rows it bounds are left out.
  std::vector<Json> broken = reports;
  broken[3] = synthetic_report(budgets[3], 2, "memory_full");
  const Json rb = scaling_tree_rows(d, broken);
  EXPECT_EQ(rb[2]["complete"], false);
  EXPECT_EQ(rb[3]["complete"], false);
  EXPECT_TRUE(rb[2]["cost_per_iteration"].is_null());
  EXPECT_EQ(rb[4]["complete"], true);
  EXPECT_EQ(scaling_slope(d, rb, 36864)["points"], 2 * static_cast<int>(rows.size() - 2));
  // A point that did not run (null) leaves its rows incomplete too.
  broken[5] = nullptr;
  EXPECT_EQ(scaling_tree_rows(d, broken)[5]["complete"], false);
}

TEST(ScalingStudy, CpuRowsAreHostNanosecondsPerIteration) {
  const ScalingDesign& d = design("tree");
  std::vector<Json> reports;
  for (int b : scaling_budgets(d)) reports.push_back(synthetic_report(b, 2));
  const Json rows = scaling_tree_rows(d, reports);
  // wall_ms = budget / 1000: one microsecond per iteration.
  EXPECT_EQ(rows[0]["unit"], "host ns");
  EXPECT_NEAR(rows[0]["cost_per_iteration"].get<double>(), 1e3, 1e-6);
  EXPECT_TRUE(rows[0]["critical_path_stack"].is_null());
  EXPECT_TRUE(rows[0]["energy_nj_per_iteration"].is_null());
  EXPECT_NEAR(scaling_slope(d, rows, 36864)["slope"].get<double>(), 0, 1e-6);
}

}  // namespace
}  // namespace scalempa
