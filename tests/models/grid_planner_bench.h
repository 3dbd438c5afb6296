#pragma once
// The shared part of the grid planner tests (grid_planner_paths_test.cpp,
// grid_planner_variants_test.cpp, grid_planner_memory_test.cpp): small generated task sets for
// the drone and the three arms, the planner variants they are planned with, and the plans.
//
// Plans are cached per (robot, variant) so each is computed once for the whole binary. Everything
// here is in a named namespace with inline definitions, not an anonymous one: the files share one
// cache and one GridPlannerPaths fixture class (GoogleTest requires one class per suite).
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "models/planning/planner.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/workload/task_generator.h"

namespace scalempa::grid_planner_test {

// ---------------------------------------------------------------------------------------------
// Robots, tasks and configurations

struct Bench {
  Robot robot;
  TaskSet tasks;
  PlannerConfig config;  // PlannerConfig defaults, stride 2 (drone) or 0.1 (arms)
};

inline Bench make_bench(const std::string& robot, double workspace, int tasks, std::uint64_t seed) {
  Robot r = Robot::from_spec(load_robot_spec(robot, SCALEMPA_CONFIGS), workspace);
  GeneratorOptions opt;
  opt.tasks = tasks;
  opt.seed = seed;
  TaskSet set = generate_tasks(r, opt);
  PlannerConfig cfg;
  cfg.stride = r.is_drone() ? 2.0 : 0.1;
  return Bench{std::move(r), std::move(set), cfg};
}

inline const std::vector<std::string> kRobots = {"drone", "viperx300", "rozum", "baxter"};

inline const Bench& setup(const std::string& robot) {
  static std::map<std::string, std::unique_ptr<Bench>> cache;
  auto& s = cache[robot];
  if (!s) {
    if (robot == "drone") {
      s = std::make_unique<Bench>(
          make_bench("drone", 40, 24, 1));  // enough tasks for a 5% cost bound
    } else if (robot == "drone80") {
      s = std::make_unique<Bench>(make_bench("drone", 80, 8, 2));
    } else {
      s = std::make_unique<Bench>(make_bench(robot, 40, 8, 1));
    }
  }
  return *s;
}

// A planner variant: the planner's name and what differs from the robot's default config.
struct Variant {
  std::string planner = "grid";
  PlanOptions options;
  void (*adjust)(PlannerConfig&) = nullptr;
};

inline const std::map<std::string, Variant>& variants() {
  static const std::map<std::string, Variant> v = {
      {"grid", {"grid", {}, nullptr}},
      {"grid-again", {"grid", {}, nullptr}},
      {"grid-nn", {"grid", PlanOptions{true, false}, nullptr}},
      {"tree-brute", {"tree-brute", {}, nullptr}},
      {"tree", {"tree", {}, nullptr}},
      {"grid-off",
       {"grid",
        {},
        [](PlannerConfig& c) {
          c.features.parallel_batches = false;
          c.features.grid_neighbor_search = false;
          c.features.grid_collision_check = false;
        }}},
      {"grid-no-obstacle-grid",
       {"grid", {}, [](PlannerConfig& c) { c.features.grid_collision_check = false; }}},
      {"grid-n1", {"grid", {}, [](PlannerConfig& c) { c.samples_per_batch = 1; }}},
      {"grid-n4", {"grid", {}, [](PlannerConfig& c) { c.samples_per_batch = 4; }}},
  };
  return v;
}

inline PlannerConfig config_of(const std::string& robot, const std::string& variant) {
  PlannerConfig c = setup(robot).config;
  const Variant& v = variants().at(variant);
  if (v.adjust) v.adjust(c);
  return c;
}

// The plans of every task of `robot` by `variant`, computed once.
inline const std::vector<PlanResult>& plans(const std::string& robot, const std::string& variant) {
  static std::map<std::pair<std::string, std::string>, std::vector<PlanResult>> cache;
  const auto key = std::make_pair(robot, variant);
  const auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const Bench& s = setup(robot);
  const Variant& v = variants().at(variant);
  const auto planner = make_planner(v.planner, config_of(robot, variant), s.robot);
  std::vector<PlanResult> out;
  for (const Task& t : s.tasks.tasks) out.push_back(planner->plan(t, v.options));
  return cache[key] = std::move(out);
}

// Every robot of kRobots. Its tests are in grid_planner_paths_test.cpp (which instantiates the
// suite once, for all of them) and grid_planner_variants_test.cpp.
class GridPlannerPaths : public ::testing::TestWithParam<std::string> {};

}  // namespace scalempa::grid_planner_test
