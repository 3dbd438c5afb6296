// The prior accelerators' designs (issue 12): the mbr_tree Collision Check variant
// (modules/collision_check/mbr_tree_collision_check.cpp) and the whole MOPED-like and RACOD-like
// architectures (configs/arch/moped.yaml, racod.yaml). Each timed model plans exactly what the
// software grid planner plans when it follows the same variants (the kernel's MBR-trees, brute
// force, batch semantics), on the drone and the ViperX 300, and every solved path re-checks
// collision-free with FCL at ten times the planner's check-point density. The variant's gather
// time comes from its record reads on the Obstacle OBB Memory and its box tests: more ports make
// the run faster when the memory binds, fewer box testers never make it faster.
#include <string>
#include <tuple>
#include <vector>

#include "tests/models/fcl_path_check.h"
#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

using Param = std::tuple<std::string, std::string>;  // robot, what to build

// "mbr_tree_cc": the default design with the mbr_tree Collision Check; "grid": the default design
// as it is (its AABB test before SAT: MOPED's bounding-volume stage, after the grid's cells);
// "grid_cells": the paper's grid, whose cells alone choose the SAT candidates; otherwise an
// architecture by name.
Overrides design(const std::string& what) {
  if (what == "mbr_tree_cc") return {{"architecture.collision_check.variant", "mbr_tree"}};
  if (what == "grid") return {};
  if (what == "grid_cells") return {{"planner.obstacle_grid.aabb_test", "false"}};
  return {{"architecture", what}};
}

class PriorDesignTest : public SimTest, public testing::WithParamInterface<Param> {};

TEST_P(PriorDesignTest, SimulatedPlanEqualsSoftwarePlanAndPathsRecheckFree) {
  const auto& [robot, what] = GetParam();
  const RunConfig config = load_config(robot, design(what), 2);
  const ArchitectureConfig& a = config.architecture;
  if (what == "moped") {
    EXPECT_EQ(a.neighbor_search.variant, "mbr_tree");
    EXPECT_EQ(config.planner.features.index().name, "mbr_tree");
    EXPECT_EQ(config.planner.samples_per_batch, 1);
  }
  if (what == "racod") {
    EXPECT_EQ(config.planner.features.index().name, "brute");
    EXPECT_EQ(config.planner.features.filter().name, "brute");
    EXPECT_EQ(a.collision_check.units, 8);
  }
  if (what == "mbr_tree_cc" || what == "moped") {
    EXPECT_EQ(config.planner.features.filter().name, "mbr_tree");
    EXPECT_FALSE(config.planner.features.grid_collision_check);
  }
  const Workload workload = make_workload(config);
  const std::vector<PlanResult> sw = expect_sim_plans_as_software(config, workload);
  for (std::size_t t = 0; t < sw.size(); ++t) {
    EXPECT_GT(sw[t].nodes, 10);
    if (what == "mbr_tree_cc" || what == "moped") {
      EXPECT_GT(sw[t].stats.obstacle_records.count(), 0);
    }
    if (what == "grid") {
      EXPECT_GT(sw[t].stats.obstacle_box_tests, 0);
    }
    if (what == "grid_cells") {
      EXPECT_EQ(sw[t].stats.obstacle_box_tests, 0);
    }
  }
  EXPECT_GT(expect_solved_paths_free(workload.robot, workload.tasks.tasks, sw,
                                     config.planner.resolution(), 10),
            0);
}

INSTANTIATE_TEST_SUITE_P(Designs, PriorDesignTest,
                         testing::Combine(testing::Values("drone", "viperx300"),
                                          testing::Values("mbr_tree_cc", "grid", "grid_cells",
                                                          "moped", "racod")),
                         [](const testing::TestParamInfo<Param>& i) {
                           return std::get<0>(i.param) + "_" + std::get<1>(i.param);
                         });

std::int64_t cycles(const std::string& key, const std::string& value,
                    const std::string& what = "mbr_tree_cc", const std::string& robot = "drone") {
  fresh_context();
  Overrides o = design(what);
  if (!key.empty()) o[key] = value;
  const RunConfig config = load_config(robot, o, robot == "drone" ? 2 : 1);
  const SimRunResult r = run_sim(config, make_workload(config));
  EXPECT_FALSE(r.deadlock) << r.deadlock_report;
  return r.total_cycles;
}

TEST_F(SimTest, MbrTreeCollisionCheckTimeFollowsItsMemoryAndTesters) {
  const std::int64_t base = cycles("", "");
  // The Obstacle OBB Memory carries the records and the OBB loads, and binds on the drone.
  EXPECT_LT(cycles("architecture.memories.obstacle_obb.ports", "4"), base);
  EXPECT_GT(cycles("architecture.memories.obstacle_obb.latency", "3"), base);
  // One box tester instead of two: a level's entries take twice the cycles.
  EXPECT_GT(cycles("architecture.collision_check.box_testers", "1"), base);
  // Wider records (fan-out 16: 8 OBB-memory words instead of 4) with a shallower tree: time
  // moves, the plan does not (the equivalence test above holds at any fan-out).
  EXPECT_NE(cycles("architecture.collision_check.mbr_tree.fanout", "16"), base);
}

// The grid's AABB test: one box tester instead of two never makes a run faster. On the
// ViperX 300, whose links collect many obstacles, it costs cycles.
TEST_F(SimTest, GridAabbTestTimeFollowsItsTesters) {
  const std::int64_t drone = cycles("", "", "grid");
  EXPECT_GE(cycles("architecture.collision_check.box_testers", "1", "grid"), drone);
  const std::int64_t arm = cycles("", "", "grid", "viperx300");
  EXPECT_GT(cycles("architecture.collision_check.box_testers", "1", "grid", "viperx300"), arm);
}

// Obstacle-cell generation binds the default design on the arms (docs/model/prior-accelerators.md
// compares it with the MOPED-like design): two cell lanes make the ViperX 300 run faster, and the
// plan is the same (cell_lanes is timing only).
TEST_F(SimTest, GridCellLanesSpeedTheCellStageWhereItBinds) {
  fresh_context();
  const RunConfig one = load_config("viperx300", {}, 1);
  const Workload w = make_workload(one);
  const SimRunResult a = run_sim(one, w);
  fresh_context();
  const RunConfig two =
      load_config("viperx300", {{"architecture.collision_check.grid.cell_lanes", "2"}}, 1);
  const SimRunResult b = run_sim(two, w);
  expect_same_plans(plans_of(a), plans_of(b));
  EXPECT_LT(b.total_cycles, a.total_cycles);
}

// Against the paper's grid, whose cells alone choose the SAT candidates (with the grid's own AABB
// test, the default, the two hand SAT nearly the same candidates).
TEST_F(SimTest, MbrTreeCollisionCheckHandsSatFewerCandidatesThanTheGridsCells) {
  const RunConfig mbr = load_config("drone", design("mbr_tree_cc"), 2);
  const RunConfig grid = load_config("drone", {{"planner.obstacle_grid.aabb_test", "false"}}, 2);
  const Workload w = make_workload(mbr);
  const std::vector<PlanResult> a = run_software(mbr, w), b = run_software(grid, w);
  ASSERT_EQ(a.size(), b.size());
  std::int64_t sat_mbr = 0, sat_grid = 0;
  for (std::size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t].path_cost, b[t].path_cost);  // the same answers, so the same plan
    sat_mbr += a[t].stats.sat_tests;
    sat_grid += b[t].stats.sat_tests;
  }
  EXPECT_LT(sat_mbr, sat_grid);
}

}  // namespace
}  // namespace scalempa::simtest
