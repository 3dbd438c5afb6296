// A budget run is a prefix of every longer budget run of the same task and seed (what the scaling
// study's marginal cost per iteration rests on, top/evaluate/study_scaling.h): the tree grown in
// B1 samples is the first nodes of the tree grown in B2 > B1 samples, in the order they were
// added, for the grid planner (batched, speculative with re-execution) and the CPU tree planners;
// and in the timed model a longer budget takes more cycles and energy, never fewer nodes, and
// finds its first path at the same iteration when the shorter run found one.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grid_planner_bench.h"
#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {

using grid_planner_test::Bench;
using grid_planner_test::make_bench;

const Bench& drone() {
  static const Bench b = make_bench("drone", 80, 3, 5);
  return b;
}

PlanResult plan_budget(const std::string& planner, PlannerConfig c, const Task& task, int budget) {
  c.termination = "budget";
  c.max_iterations = budget;
  c.time_limit_s = 0;
  return make_planner(planner, c, drone().robot)->plan(task, PlanOptions{});
}

TEST(BudgetPrefix, AShorterBudgetGrowsTheFirstNodesOfALongerOne) {
  struct Design {
    std::string planner;
    int n, depth;
    bool reexecute;
  };
  const std::vector<Design> designs = {{"grid", 2, 1, false},
                                       {"grid", 1, 2, true},
                                       {"tree", 1, 1, false},
                                       {"tree-brute", 1, 1, false}};
  constexpr int kShort = 300, kLong = 900;
  for (const Design& d : designs) {
    PlannerConfig c = drone().config;
    c.samples_per_batch = d.n;
    c.speculation_depth = d.depth;
    c.reexecute_stale = d.reexecute;
    for (const Task& task : drone().tasks.tasks) {
      SCOPED_TRACE(d.planner + " N " + std::to_string(d.n) + " D " + std::to_string(d.depth) +
                   " task " + std::to_string(task.id));
      const PlanResult a = plan_budget(d.planner, c, task, kShort);
      const PlanResult b = plan_budget(d.planner, c, task, kLong);
      ASSERT_EQ(a.termination, "budget");
      ASSERT_EQ(b.termination, "budget");
      ASSERT_GT(b.tree_q.size(), a.tree_q.size());  // the longer run kept growing
      for (std::size_t i = 0; i < a.tree_q.size(); ++i) {
        ASSERT_EQ(a.tree_q[i], b.tree_q[i]) << "node " << i;
      }
      if (a.first_solution_iteration >= 0) {
        EXPECT_EQ(a.first_solution_iteration, b.first_solution_iteration);
      } else {
        EXPECT_TRUE(b.first_solution_iteration < 0 || b.first_solution_iteration > kShort);
      }
      EXPECT_GE(a.stats.distance_evals, 1);
      EXPECT_GT(b.stats.distance_evals, a.stats.distance_evals);
    }
  }
}

TEST(BudgetPrefix, TheTimedModelsLongerBudgetExtendsTheShorter) {
  using namespace cli_harness;
  using Json = nlohmann::ordered_json;
  TempDir dir("scalempa-budget-prefix");
  for (const std::string arch : {"scalempa", "moped"}) {
    std::vector<Json> reports;
    for (int budget : {400, 1200}) {
      const std::string out = dir.str(arch + std::to_string(budget) + ".json");
      const ProcResult r = scalempa(
          {"run", config("drone"), "--report", out, "--no-wall-time", "--set",
           "architecture=" + arch, "--set", "workload.tasks=2", "--set", "workload.workspace=80",
           "--set", "workload.obstacles=20", "--set", "planner.termination=budget", "--set",
           "planner.max_iterations=" + std::to_string(budget)},
          120);
      ASSERT_EQ(r.exit_code, 0) << r.describe();
      std::ifstream in(out);
      reports.push_back(Json::parse(in));
    }
    for (std::size_t t = 0; t < 2; ++t) {
      SCOPED_TRACE(arch + " task " + std::to_string(t));
      const Json& a = reports[0]["tasks"][t];
      const Json& b = reports[1]["tasks"][t];
      EXPECT_EQ(a["termination"], "budget");
      EXPECT_EQ(b["termination"], "budget");
      EXPECT_GT(b["nodes"].get<int>(), a["nodes"].get<int>());
      EXPECT_GT(b["cycles"].get<double>(), a["cycles"].get<double>());
      EXPECT_GT(b["energy_uj"].get<double>(), a["energy_uj"].get<double>());
      if (a["first_solution_iteration"].get<int>() >= 0) {
        EXPECT_EQ(a["first_solution_iteration"], b["first_solution_iteration"]);
      }
    }
  }
}

}  // namespace
}  // namespace scalempa
