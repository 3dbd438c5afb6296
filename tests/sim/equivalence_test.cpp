// Functional equivalence: the timed model plans exactly what the untimed software grid planner
// plans, for every robot, with batches of 1, 2 (default) and 4 samples, with the brute-force
// variants of Collision Check and Neighbor Search, with either nearest search, at speculation
// depths 1, 2 and 4, and with planner.termination: budget. Success, termination, path, path cost,
// nodes, iterations and the whole final tree must match bit for bit.
#include <string>
#include <tuple>
#include <vector>

#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

struct Variant {
  const char* name;
  Overrides overrides;  // for both the model and the software planner
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v = {
      {"default", {}},
      {"batch1", {{"planner.samples_per_batch", "1"}}},
      {"batch4", {{"planner.samples_per_batch", "4"}}},
      // The software side keeps the obstacle grid: a checker only filters SAT candidates, so
      // the brute-force Collision Check must still agree with it.
      {"brute_cc", {{"architecture.collision_check.variant", "brute"}}},
      // T2 off on both sides: every node compared, from the tree memory / brute-force index.
      {"brute_ns",
       {{"architecture.neighbor_search.variant", "brute"},
        {"planner.features.grid_neighbor_search", "false"}}},
      // T1 off: the serial Tree Refinement; the planner follows it to one sample per batch.
      {"serial_tr", {{"architecture.tree_refinement.variant", "serial"}}},
      // Both nearest searches: the first ring alone, and the ball phase after it (cut short by a
      // small cap, so the capped path runs too); the model times the ball phase in the lane's
      // distance stage, after the first ring's nodes are compared.
      {"nn_ring", {{"planner.node_grid.nn_search", "ring"}}},
      {"nn_ball_cap2",
       {{"planner.node_grid.nn_search", "ball"}, {"planner.node_grid.nn_ball_cells", "2"}}},
  };
  return v;
}

using Param = std::tuple<std::string, int>;  // robot, index into variants()

class EquivalenceTest : public SimTest, public testing::WithParamInterface<Param> {};

TEST_P(EquivalenceTest, SimulatedPlanEqualsSoftwarePlan) {
  const auto& [robot, vi] = GetParam();
  const Variant& v = variants()[static_cast<std::size_t>(vi)];
  // The drone in its default 160^3 workspace with 40 obstacles and in an 80^3 one with 20
  // ("drone80"); the arms with their defaults.
  Overrides overrides = v.overrides;
  if (robot == "drone80") {
    overrides["workload.workspace"] = "80";
    overrides["workload.obstacles"] = "20";
  }
  // Baxter's first three tasks fill the 4,096-node tree memory unsolved at one sample per
  // batch; its fourth and fifth solve.
  const int tasks = robot.rfind("drone", 0) == 0 ? 4 : robot == "baxter" ? 5 : 3;
  const RunConfig config = load_config(robot == "drone80" ? "drone" : robot, overrides, tasks);
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  ASSERT_EQ(sim.tasks.size(), workload.tasks.tasks.size());
  const std::vector<PlanResult> sw = run_software(config, workload);
  expect_same_plans(plans_of(sim), sw);
  // Not a vacuous comparison: the planner grew trees and found paths.
  int solved = 0;
  for (const PlanResult& p : sw) {
    EXPECT_GT(p.nodes, 10);
    solved += p.success;
  }
  EXPECT_GT(solved, 0);
  for (const SimTaskResult& t : sim.tasks) EXPECT_GT(t.cycles, 0);
}

std::string param_name(const testing::TestParamInfo<Param>& info) {
  return std::get<0>(info.param) + "_" +
         variants()[static_cast<std::size_t>(std::get<1>(info.param))].name;
}

INSTANTIATE_TEST_SUITE_P(AllRobots, EquivalenceTest,
                         testing::Combine(testing::Values("drone", "drone80", "viperx300", "rozum",
                                                          "baxter"),
                                          testing::Range(0, 8)),
                         param_name);

// Speculative batches (architecture.tree_refinement.speculation_depth D): the model overlaps a
// batch's sampling, search and extension checks with the commits of the D - 1 before it, and
// must still plan what the software planner plans at the same D, for every batch size N. Short
// tasks (a small iteration cap) keep the cases quick; the drone and one arm, grid and brute-force
// Neighbor Search (whose view of the tree is filtered by node id rather than by the grid).
using SpecParam = std::tuple<std::string, int, int, bool>;  // robot, D, N, brute NS

class SpeculativeEquivalenceTest : public SimTest, public testing::WithParamInterface<SpecParam> {};

TEST_P(SpeculativeEquivalenceTest, SimulatedPlanEqualsSoftwarePlan) {
  const auto& [robot, depth, n, brute] = GetParam();
  Overrides overrides = {{"architecture.tree_refinement.speculation_depth", std::to_string(depth)},
                         {"planner.samples_per_batch", std::to_string(n)},
                         {"planner.max_iterations", robot == "drone" ? "600" : "400"}};
  if (brute) {
    overrides["architecture.neighbor_search.variant"] = "brute";
    overrides["planner.features.grid_neighbor_search"] = "false";
  }
  const RunConfig config = load_config(robot, overrides, 2);
  ASSERT_EQ(config.planner.speculation_depth, depth);
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  const std::vector<PlanResult> sw = run_software(config, workload);
  expect_same_plans(plans_of(sim), sw);
  for (const PlanResult& p : sw) EXPECT_GT(p.nodes, 10);
}

std::string spec_name(const testing::TestParamInfo<SpecParam>& info) {
  return std::get<0>(info.param) + "_D" + std::to_string(std::get<1>(info.param)) + "_N" +
         std::to_string(std::get<2>(info.param)) + (std::get<3>(info.param) ? "_brute" : "");
}

INSTANTIATE_TEST_SUITE_P(Depths, SpeculativeEquivalenceTest,
                         testing::Combine(testing::Values("drone", "viperx300"),
                                          testing::Values(1, 2, 4), testing::Values(1, 2, 4),
                                          testing::Values(false)),
                         spec_name);
INSTANTIATE_TEST_SUITE_P(DepthsBrute, SpeculativeEquivalenceTest,
                         testing::Combine(testing::Values("drone"), testing::Values(2, 4),
                                          testing::Values(2), testing::Values(true)),
                         spec_name);

// Correctness-ensured speculation (architecture.tree_refinement.reexecute): the Tree Refinement
// Module checks each batch against the nodes committed since its view and sends a stale one's
// samples through Sampling, Neighbor Search and Collision Check again; the model still plans
// what the software planner plans, with every Neighbor Search variant, and fronts do go stale.
using ReexecParam = std::tuple<std::string, int, int, std::string>;  // robot, D, N, NS variant

class ReexecutionEquivalenceTest : public SimTest,
                                   public testing::WithParamInterface<ReexecParam> {};

TEST_P(ReexecutionEquivalenceTest, SimulatedPlanEqualsSoftwarePlan) {
  const auto& [robot, depth, n, variant] = GetParam();
  Overrides overrides = {{"architecture.tree_refinement.speculation_depth", std::to_string(depth)},
                         {"architecture.tree_refinement.reexecute", "true"},
                         {"planner.samples_per_batch", std::to_string(n)},
                         {"planner.max_iterations", robot == "drone" ? "600" : "400"}};
  if (variant != "grid") {
    overrides["architecture.neighbor_search.variant"] = variant;
    overrides["planner.features.grid_neighbor_search"] = "false";
  }
  const RunConfig config = load_config(robot, overrides, 2);
  ASSERT_TRUE(config.planner.reexecute_stale);
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  const std::vector<PlanResult> sw = run_software(config, workload);
  expect_same_plans(plans_of(sim), sw);
  std::int64_t replayed = 0;
  for (const PlanResult& p : sw) replayed += p.stats.replayed_batches;
  EXPECT_GT(replayed, 0);
}

INSTANTIATE_TEST_SUITE_P(Fronts, ReexecutionEquivalenceTest,
                         testing::Values(ReexecParam{"drone", 2, 2, "grid"},
                                         ReexecParam{"drone", 4, 1, "mbr_tree"},
                                         ReexecParam{"drone", 2, 2, "brute"},
                                         ReexecParam{"viperx300", 2, 2, "grid"}),
                         [](const testing::TestParamInfo<ReexecParam>& i) {
                           return std::get<0>(i.param) + "_D" +
                                  std::to_string(std::get<1>(i.param)) + "_N" +
                                  std::to_string(std::get<2>(i.param)) + "_" + std::get<3>(i.param);
                         });

// Budget runs (planner.termination: budget): the model, too, draws exactly max_iterations
// samples per task and refines after its first solution, and plans what the software planner
// plans at every batch size, speculation depth and with re-execution. Small budgets keep it quick.
using BudgetParam = std::tuple<std::string, int, int, bool>;  // robot, N, D, re-execution

class BudgetEquivalenceTest : public SimTest, public testing::WithParamInterface<BudgetParam> {};

TEST_P(BudgetEquivalenceTest, SimulatedPlanEqualsSoftwarePlan) {
  const auto& [robot, n, depth, reexecute] = GetParam();
  const int budget = robot == "drone" ? 901 : 501;  // odd: N = 2 cuts the last batch
  const RunConfig config =
      load_config(robot,
                  {{"planner.termination", "budget"},
                   {"planner.max_iterations", std::to_string(budget)},
                   {"planner.samples_per_batch", std::to_string(n)},
                   {"architecture.tree_refinement.speculation_depth", std::to_string(depth)},
                   {"architecture.tree_refinement.reexecute", reexecute ? "true" : "false"}},
                  2);
  ASSERT_TRUE(config.planner.budget());
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  const std::vector<PlanResult> sw = run_software(config, workload);
  expect_same_plans(plans_of(sim), sw);
  for (const PlanResult& p : sw) {
    EXPECT_GT(p.nodes, 10);
    EXPECT_EQ(p.termination, "budget");
    EXPECT_EQ(p.iterations, budget);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Budgets, BudgetEquivalenceTest,
    testing::Values(BudgetParam{"drone", 1, 1, false}, BudgetParam{"drone", 2, 1, false},
                    BudgetParam{"drone", 2, 2, true}, BudgetParam{"viperx300", 1, 1, false},
                    BudgetParam{"viperx300", 2, 2, false}),
    [](const testing::TestParamInfo<BudgetParam>& i) {
      return std::get<0>(i.param) + "_N" + std::to_string(std::get<1>(i.param)) + "_D" +
             std::to_string(std::get<2>(i.param)) + (std::get<3>(i.param) ? "_reexec" : "");
    });

// A small Exploration Tree Memory ends the task memory_full in the model and in the software
// planner alike, with the tree at exactly the capacity.
TEST_F(SimTest, TreeCapacityEndsTheTaskMemoryFullInModelAndPlanner) {
  const RunConfig config = load_config("drone",
                                       {{"architecture.memories.exploration_tree.nodes", "60"},
                                        {"architecture.tree_refinement.speculation_depth", "2"}},
                                       2);
  ASSERT_EQ(config.planner.tree_capacity, 60);
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  const std::vector<PlanResult> sw = run_software(config, workload);
  expect_same_plans(plans_of(sim), sw);
  for (const PlanResult& p : sw) {
    EXPECT_EQ(p.termination, "memory_full");
    EXPECT_EQ(p.nodes, 60);
  }
}

// The brute-force Neighbor Search keeps no node hash grid, so that grid's size must not matter:
// with 16 entries and no linked chunks (which the grid variant outgrows at once) the model still
// plans what the software brute-force index plans, and no task ends memory_full.
TEST_F(SimTest, BruteNeighborSearchDoesNotUseTheNodeGridMemory) {
  const RunConfig config =
      load_config("drone",
                  {{"architecture.neighbor_search.variant", "brute"},
                   {"planner.features.grid_neighbor_search", "false"},
                   {"architecture.memories.multires_hash_grid.entries", "16"},
                   {"architecture.memories.multires_hash_grid.linked_chunks", "0"}},
                  3);
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  const std::vector<PlanResult> sw = run_software(config, workload);
  expect_same_plans(plans_of(sim), sw);
  for (const PlanResult& p : plans_of(sim)) EXPECT_NE(p.termination, "memory_full");
  std::int64_t grid_accesses = 0;
  for (const MemoryStats& m : sim.memories) {
    if (m.name.find("multires_hash_grid") == std::string::npos) continue;
    for (const BankStats& b : m.banks) grid_accesses += b.reads + b.writes;
  }
  EXPECT_EQ(grid_accesses, 0);
}

}  // namespace
}  // namespace scalempa::simtest
