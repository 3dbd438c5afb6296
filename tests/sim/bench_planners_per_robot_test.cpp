// bench-planners' comparison per robot, from hand-made setting results (no planning; here
// because the report's code is the command-line library's, which this binary links): the tasks
// of a robot's settings are pooled in setting and task order, skipping other robots' settings and
// settings whose tasks could not be generated, so that two planners pair task by task; memory-
// full stops are counted; and the verdicts ("iterations: no worse", "success: same") follow the
// intervals, in the Markdown and the JSON alike.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "top/cli/bench_planners.h"

namespace scalempa::bench_planners {
namespace {

const std::vector<std::string> kPlanners = {"tree", "grid-serial", "grid"};

PlanResult result(int id, bool success, std::int64_t iterations, double cost,
                  const std::string& termination = "") {
  PlanResult r;
  r.task_id = id;
  r.success = success;
  r.iterations = iterations;
  r.path_cost = success ? cost : 0;
  r.termination = !termination.empty() ? termination : success ? "solved" : "iteration_cap";
  return r;
}

// A setting whose planners are given as lists of results (in kPlanners order).
SettingResult setting(const std::string& robot, int obstacles,
                      const std::vector<std::vector<PlanResult>>& planners) {
  SettingResult s;
  s.setting = {robot, robot == "drone" ? 40.0 : 0.0, obstacles, robot == "drone" ? 2.0 : 0.1};
  s.dof = robot == "drone" ? 3 : 6;
  for (const auto& results : planners) {
    Totals t;
    for (const PlanResult& r : results) t.add(r);
    s.tasks = t.tasks;
    s.planners.push_back(t);
  }
  return s;
}

// Two viperx300 settings with a drone setting and a failed viperx300 setting between them. In
// every task grid-serial draws twice tree's iterations and grid half, and every tree task has
// its own count, so a task paired with another task's would not give exactly 2 or 0.5.
std::vector<SettingResult> hand_made() {
  std::vector<SettingResult> out;
  out.push_back(
      setting("viperx300", 5,
              {{result(0, true, 100, 2.0), result(1, true, 300, 3.0), result(2, false, 20000, 0)},
               {result(0, true, 200, 2.2), result(1, true, 600, 3.3), result(2, true, 40000, 5.0)},
               {result(0, true, 50, 1.0), result(1, false, 150, 0, "memory_full"),
                result(2, false, 10000, 0)}}));
  out.push_back(setting("drone", 10,
                        {{result(0, true, 7, 1.0)},
                         {result(0, false, 9, 0, "memory_full")},
                         {result(0, false, 11, 0)}}));
  SettingResult failed;
  failed.setting = {"viperx300", 0, 10, 0.1};
  failed.error = "tasks could not be generated";
  out.push_back(failed);
  out.push_back(setting("viperx300", 15,
                        {{result(0, true, 1000, 4.0), result(1, true, 5000, 8.0)},
                         {result(0, true, 2000, 4.4), result(1, false, 10000, 0, "memory_full")},
                         {result(0, true, 500, 2.0), result(1, true, 2500, 4.0)}}));
  return out;
}

TEST(BenchPlannersPerRobot, PoolsARobotsSettingsInOrder) {
  const std::vector<SettingResult> results = hand_made();
  const PooledTasks tree = pool_tasks(results, "viperx300", 0);
  ASSERT_EQ(tree.size(), 5u);  // 3 + 2: the drone's and the failed setting's left out
  EXPECT_EQ(tree.setting,
            (std::vector<std::string>{"viperx300 5 obs", "viperx300 5 obs", "viperx300 5 obs",
                                      "viperx300 15 obs", "viperx300 15 obs"}));
  EXPECT_EQ(tree.task_id, (std::vector<int>{0, 1, 2, 0, 1}));
  EXPECT_EQ(tree.iterations, (std::vector<double>{100, 300, 20000, 1000, 5000}));
  EXPECT_EQ(tree.solved, (std::vector<bool>{true, true, false, true, true}));
  EXPECT_TRUE(std::isnan(tree.cost[2]));
  EXPECT_EQ(tree.memory_full, 0);
  EXPECT_EQ(pool_tasks(results, "viperx300", 1).memory_full, 1);
  EXPECT_EQ(pool_tasks(results, "viperx300", 2).memory_full, 1);
  EXPECT_EQ(pool_tasks(results, "drone", 1).memory_full, 1);
  EXPECT_EQ(pool_tasks(results, "drone", 0).size(), 1u);
  EXPECT_EQ(pool_tasks(results, "baxter", 0).size(), 0u);
}

TEST(BenchPlannersPerRobot, PairsTaskByTask) {
  const std::vector<RobotResult> robots = per_robot(hand_made(), kPlanners);
  ASSERT_EQ(robots.size(), 2u);  // in order of appearance
  const RobotResult& arm = robots[0];
  EXPECT_EQ(arm.robot, "viperx300");
  EXPECT_EQ(arm.settings, (std::vector<std::string>{"viperx300 5 obs", "viperx300 15 obs"}));
  ASSERT_EQ(arm.pairings.size(), 2u);  // grid-serial and grid against tree

  const PlannerPairing& serial = arm.pairings[0];
  EXPECT_EQ(serial.planner, "grid-serial");
  EXPECT_EQ(serial.baseline, "tree");
  EXPECT_EQ(serial.tasks, 5);
  EXPECT_EQ(serial.planner_success.successes, 4);
  EXPECT_EQ(serial.baseline_success.successes, 4);
  // Solved 1,1,1,1,0 against 1,1,0,1,1: +1 and -1, mean 0.
  EXPECT_EQ(*serial.success_difference.mean, 0.0);
  EXPECT_EQ(serial.success_difference.n, 5);
  // Both solved: tasks 0 and 1 of the first setting, task 0 of the third; ratio 2 on each.
  EXPECT_EQ(serial.iteration_ratio.n, 3);
  EXPECT_DOUBLE_EQ(*serial.iteration_ratio.geomean, 2.0);
  EXPECT_DOUBLE_EQ(serial.iteration_ratio.ci95->lo, 2.0);
  EXPECT_DOUBLE_EQ(serial.iteration_ratio.ci95->hi, 2.0);
  EXPECT_DOUBLE_EQ(*serial.path_cost_ratio.geomean, 1.1);
  EXPECT_EQ(serial.planner_memory_full, 1);
  EXPECT_EQ(serial.baseline_memory_full, 0);
  EXPECT_EQ(serial.iterations_no_worse(), false);  // [2, 2] lies above 1
  EXPECT_EQ(serial.success_same(), true);

  const PlannerPairing& grid = arm.pairings[1];
  EXPECT_EQ(grid.planner, "grid");
  EXPECT_EQ(grid.planner_success.successes, 3);
  EXPECT_DOUBLE_EQ(*grid.success_difference.mean, -1.0 / 5);
  EXPECT_EQ(grid.iteration_ratio.n, 3);  // tasks 0 of the first setting, 0 and 1 of the third
  EXPECT_DOUBLE_EQ(*grid.iteration_ratio.geomean, 0.5);
  EXPECT_DOUBLE_EQ(*grid.path_cost_ratio.geomean, 0.5);
  EXPECT_EQ(grid.iterations_no_worse(), true);

  const RobotResult& drone = robots[1];
  EXPECT_EQ(drone.robot, "drone");
  ASSERT_EQ(drone.pairings.size(), 2u);
  EXPECT_EQ(drone.pairings[0].tasks, 1);
  EXPECT_EQ(drone.pairings[0].iteration_ratio.n, 0);
  EXPECT_FALSE(drone.pairings[0].iterations_no_worse());  // no task both solved: no verdict
  EXPECT_DOUBLE_EQ(*drone.pairings[0].success_difference.mean, -1.0);
  EXPECT_EQ(drone.pairings[0].success_same(), false);  // [-1, -1]

  // Lists that are not the same tasks are a bug, not a comparison.
  PooledTasks other = pool_tasks(hand_made(), "viperx300", 0);
  other.task_id[1] = 7;
  EXPECT_THROW(pair_planners("grid", pool_tasks(hand_made(), "viperx300", 2), "tree", other),
               std::logic_error);
}

// Ratios r[i] on n tasks, all solved by both: tree draws 1000 + i, the planner r[i] times that.
PlannerPairing with_ratios(const std::vector<double>& r, int solved_by_tree_only = 0) {
  PooledTasks tree, grid;
  for (std::size_t i = 0; i < r.size() + solved_by_tree_only; ++i) {
    const bool both = i < r.size();
    tree.setting.push_back("s");
    grid.setting.push_back("s");
    tree.task_id.push_back(static_cast<int>(i));
    grid.task_id.push_back(static_cast<int>(i));
    tree.solved.push_back(true);
    grid.solved.push_back(both);
    tree.iterations.push_back(1000.0 + i);
    grid.iterations.push_back(both ? (1000.0 + i) * r[i] : 20000);
    tree.cost.push_back(5.0);
    grid.cost.push_back(both ? 5.0 : std::nan(""));
  }
  return pair_planners("grid-serial", grid, "tree", tree);
}

TEST(BenchPlannersPerRobot, VerdictsFollowTheIntervals) {
  std::vector<double> below, around, above;
  for (int i = 0; i < 30; ++i) {
    below.push_back(0.6 + 0.01 * (i % 7));  // every ratio 0.60 .. 0.66
    above.push_back(1.4 + 0.02 * (i % 5));  // every ratio 1.40 .. 1.48
    around.push_back(i % 2 ? 0.5 : 2.0);    // geometric mean 1, wide
  }
  const PlannerPairing b = with_ratios(below), a = with_ratios(around), u = with_ratios(above);
  EXPECT_LT(b.iteration_ratio.ci95->hi, 1.0);
  EXPECT_EQ(b.iterations_no_worse(), true);  // below 1: no worse
  EXPECT_LE(a.iteration_ratio.ci95->lo, 1.0);
  EXPECT_GE(a.iteration_ratio.ci95->hi, 1.0);
  EXPECT_EQ(a.iterations_no_worse(), true);  // contains 1
  EXPECT_GT(u.iteration_ratio.ci95->lo, 1.0);
  EXPECT_EQ(u.iterations_no_worse(), false);  // above 1: worse
  EXPECT_EQ(b.success_same(), true);          // every task solved by both: +0 [0, 0]

  // Success: losing 1 task of 31 leaves 0 in the interval; losing 15 of 45 does not.
  const PlannerPairing one = with_ratios(below, 1), many = with_ratios(below, 15);
  EXPECT_EQ(one.success_same(), true);
  EXPECT_FALSE(one.success_difference.ci95->excludes(0.0));
  EXPECT_EQ(many.success_same(), false);
  EXPECT_LT(many.success_difference.ci95->hi, 0.0);

  // The tables print the verdicts the code computed.
  RobotResult robot{"viperx300", {"s"}, {b, u, many}, {}};
  const std::string md = per_robot_markdown({robot});
  const auto row = [&md](std::size_t k) {
    std::size_t at = 0;
    for (std::size_t i = 0; i <= k; ++i) at = md.find("| viperx300 | grid-serial | tree |", at + 1);
    return md.substr(at, md.find('\n', at) - at);
  };
  EXPECT_NE(row(0).rfind("| yes | yes |"), std::string::npos) << row(0);
  EXPECT_NE(row(1).rfind("| no | yes |"), std::string::npos) << row(1);
  EXPECT_NE(row(2).rfind("| yes | no |"), std::string::npos) << row(2);
  const Json j = per_robot_json({robot});
  const Json& c = j.at("viperx300").at("comparisons");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].at("iterations_no_worse"), true);
  EXPECT_EQ(c[1].at("iterations_no_worse"), false);
  EXPECT_EQ(c[2].at("success_same"), false);
  EXPECT_DOUBLE_EQ(c[1].at("iteration_ratio").at("ci95")[0].get<double>(),
                   u.iteration_ratio.ci95->lo);
  EXPECT_EQ(c[2].at("success_difference").at("tasks"), 45);
}

}  // namespace
}  // namespace scalempa::bench_planners
