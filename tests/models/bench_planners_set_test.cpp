// `scalempa bench-planners --set` and the per-robot comparison on real runs of the drone
// settings with one task each: a --set applies to every setting (an Exploration Tree Memory of 20
// nodes ends every task memory_full, and the tables and JSON count those stops), the per_robot
// JSON pools the settings' per-task results task by task, and a bad --set (an unknown key, a bad
// value, a key the settings set themselves) is one line naming it, exit 2, nothing written.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using Json = nlohmann::ordered_json;

std::vector<std::string> drone_run(const TempDir& dir, const std::string& name,
                                   const std::vector<std::string>& sets) {
  std::vector<std::string> a = {"bench-planners",
                                "--tasks",
                                "1",
                                "--settings",
                                "drone",
                                "--planners",
                                "tree,grid",
                                "--json",
                                dir.str(name + ".json"),
                                "--out",
                                dir.str(name + ".md")};
  for (const std::string& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

// The per-task results of `planner` over every setting, in setting order.
std::vector<Json> tasks_of(const Json& j, const std::string& planner) {
  std::vector<Json> out;
  for (const Json& s : j.at("settings"))
    for (const Json& t : s.at("planners").at(planner).at("per_task")) out.push_back(t);
  return out;
}

TEST(BenchPlannersSet, AppliesToEverySettingAndCountsMemoryFullStops) {
  TempDir dir("scalempa-bench-planners-set");
  const ProcResult plain = scalempa(drone_run(dir, "plain", {}), 300);
  ASSERT_EQ(plain.exit_code, 0) << plain.describe();
  const std::string set = "architecture.memories.exploration_tree.nodes=20";
  const ProcResult small = scalempa(drone_run(dir, "small", {set}), 300);
  ASSERT_EQ(small.exit_code, 0) << small.describe();

  const Json p = read_json(dir.str("plain.json")), s = read_json(dir.str("small.json"));
  EXPECT_EQ(p.at("sets"), Json::array());
  EXPECT_EQ(s.at("sets"), Json::array({set}));
  EXPECT_NE(slurp(dir.str("small.md")).find("--set " + set), std::string::npos);
  ASSERT_EQ(s.at("settings").size(), 5u);
  for (const char* planner : {"tree", "grid"}) {
    SCOPED_TRACE(planner);
    const std::vector<Json> before = tasks_of(p, planner), after = tasks_of(s, planner);
    ASSERT_EQ(before.size(), 5u);
    ASSERT_EQ(after.size(), 5u);
    int plain_full = 0;
    for (std::size_t i = 0; i < 5; ++i) {
      // 20 nodes hold no drone path here: every task stops at the full memory, unsolved and
      // with fewer samples drawn than the unconstrained run.
      EXPECT_EQ(after[i].at("termination"), "memory_full");
      EXPECT_FALSE(after[i].at("success").get<bool>());
      EXPECT_LT(after[i].at("iterations").get<double>(), before[i].at("iterations").get<double>());
      plain_full += before[i].at("termination") == "memory_full";
    }
    EXPECT_EQ(plain_full, 0);
    for (const Json& st : s.at("settings"))
      EXPECT_EQ(st.at("planners").at(planner).at("stops").at("memory_full"), 1);
  }
  const Json& c = s.at("per_robot").at("drone").at("comparisons");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].at("planner"), "grid");
  EXPECT_EQ(c[0].at("against"), "tree");
  EXPECT_EQ(c[0].at("memory_full_stops"), 5);
  EXPECT_EQ(c[0].at("memory_full_stops_against"), 5);
  EXPECT_EQ(p.at("per_robot").at("drone").at("comparisons")[0].at("memory_full_stops"), 0);
  EXPECT_NE(small.out.find("| drone | grid | tree | 5 |"), std::string::npos) << small.out;
  EXPECT_NE(small.out.find("| 5 / 5 |"), std::string::npos) << small.out;
}

TEST(BenchPlannersSet, PerRobotPoolsTheSettingsTaskByTask) {
  TempDir dir("scalempa-bench-planners-set");
  const ProcResult run = scalempa(drone_run(dir, "a", {}), 300);
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  const Json j = read_json(dir.str("a.json"));
  const std::vector<Json> tree = tasks_of(j, "tree"), grid = tasks_of(j, "grid");
  ASSERT_EQ(tree.size(), grid.size());
  const Json& robot = j.at("per_robot").at("drone");
  EXPECT_EQ(robot.at("settings").size(), 5u);
  const Json& c = robot.at("comparisons")[0];
  EXPECT_EQ(c.at("tasks"), tree.size());
  int solved_tree = 0, solved_grid = 0, both = 0;
  double log_it = 0, log_cost = 0, diff = 0;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    ASSERT_EQ(tree[i].at("id"), grid[i].at("id"));
    const bool t = tree[i].at("success").get<bool>(), g = grid[i].at("success").get<bool>();
    solved_tree += t;
    solved_grid += g;
    diff += static_cast<double>(g) - static_cast<double>(t);
    if (!t || !g) continue;
    ++both;
    log_it +=
        std::log(grid[i].at("iterations").get<double>() / tree[i].at("iterations").get<double>());
    log_cost +=
        std::log(grid[i].at("path_cost").get<double>() / tree[i].at("path_cost").get<double>());
  }
  EXPECT_EQ(c.at("success").at("successes"), solved_grid);
  EXPECT_EQ(c.at("success_against").at("successes"), solved_tree);
  EXPECT_NEAR(c.at("success_difference").at("mean").get<double>(), diff / tree.size(), 1e-12);
  ASSERT_GT(both, 0);
  EXPECT_EQ(c.at("iteration_ratio").at("tasks"), both);
  EXPECT_NEAR(c.at("iteration_ratio").at("geomean").get<double>(), std::exp(log_it / both), 1e-9);
  EXPECT_NEAR(c.at("path_cost_ratio").at("geomean").get<double>(), std::exp(log_cost / both), 1e-9);
  // The verdicts are the intervals'.
  EXPECT_EQ(c.at("iterations_no_worse").get<bool>(),
            c.at("iteration_ratio").at("ci95")[0].get<double>() <= 1);
  const Json& d = c.at("success_difference").at("ci95");
  EXPECT_EQ(c.at("success_same").get<bool>(), d[0].get<double>() <= 0 && d[1].get<double>() >= 0);
  // The exactness pools the settings' nn-check passes, beside the paper's Table II.
  const Json& e = robot.at("nn_exactness")[0];
  EXPECT_EQ(e.at("planner"), "grid");
  double checked = 0;
  for (const Json& st : j.at("settings"))
    checked += st.at("planners").at("grid").at("grid_lookup").at("nn_checked").get<double>();
  EXPECT_EQ(e.at("nn_checked").get<double>(), checked);
  EXPECT_DOUBLE_EQ(e.at("paper").at("exact_match_rate").get<double>(), 0.931);
  EXPECT_DOUBLE_EQ(e.at("paper").at("mismatch_increase").get<double>(), 0.017);
}

TEST(BenchPlannersSet, BadSetIsOneLineExitTwoAndWritesNothing) {
  TempDir dir("scalempa-bench-planners-set");
  for (const std::string& set :
       {std::string("planner.no_such_key=1"), std::string("planner.max_iterations=many"),
        std::string("workload.obstacles=3"), std::string("planner.stride=0.5"),
        std::string("no_equals_sign")}) {
    SCOPED_TRACE(set);
    const std::vector<std::string> args = drone_run(dir, "bad", {set});
    const ProcResult r = scalempa(args, 60);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.err;
    EXPECT_NE(r.err.find("--set " + set.substr(0, set.find('='))), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists(dir.str("bad.json")));
    EXPECT_FALSE(std::filesystem::exists(dir.str("bad.md")));
  }
}

}  // namespace
}  // namespace scalempa
