// Speculative batches in the shared kernel (planner.speculation_depth D, Sec. III-B2) and the
// tree's capacity: a batch's lookups see the grid as it was when the batch began whatever was
// inserted since, D changes the plan but never its reproducibility, and a tree that reaches
// planner.tree_capacity ends the task memory_full.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grid_planner_bench.h"
#include "models/planning/index/brute_force_index.h"
#include "models/planning/kernel_twins.h"
#include "multires_grid_test_util.h"

namespace scalempa {
namespace {

using multires_grid_test::constant;
using multires_grid_test::point;

// A view taken before later inserts answers exactly as a grid holding only the nodes before it:
// hits, rings and ranges are judged on the visible nodes alone.
TEST(SpeculativeView, LookupsThroughAViewIgnoreLaterNodes) {
  MultiResGrid grid = multires_grid_test::unit_grid(2);
  MultiResGrid before = multires_grid_test::unit_grid(2);
  const std::vector<Config> early = {point({1.5, 1.5}), point({8.5, 8.5}), point({8.2, 1.2})};
  // Later nodes right where the queries below look: in their cells and on nearer rings.
  const std::vector<Config> late = {point({5.5, 5.5}), point({4.5, 5.2}), point({1.2, 8.7}),
                                    point({9.9, 9.9})};
  std::uint32_t id = 0;
  for (const Config& q : early) {
    ASSERT_TRUE(grid.insert(id, q, nullptr));
    ASSERT_TRUE(before.insert(id, q, nullptr));
    ++id;
  }
  MemoryCost unused;
  grid.select_level(&unused);
  before.select_level(&unused);
  const GridView view = grid.view();
  EXPECT_EQ(view.visible, 3u);
  for (const Config& q : late) ASSERT_TRUE(grid.insert(id++, q, nullptr));
  for (const Config& q : {point({5.4, 5.6}), point({4.6, 5.1}), point({1.0, 9.0})}) {
    GridLookup seen, want, now;
    grid.nearest_candidates(q, view, seen);
    before.nearest_candidates(q, want);
    EXPECT_EQ(seen.candidates, want.candidates);
    EXPECT_EQ(seen.hit, want.hit);
    grid.range_candidates(q, 3.0, view, seen);
    before.range_candidates(q, 3.0, want);
    EXPECT_EQ(seen.candidates, want.candidates);
    // Not vacuous: the grid as it stands finds the later nodes.
    grid.nearest_candidates(q, now);
    EXPECT_NE(now.candidates, want.candidates);
  }
}

TEST(SpeculativeView, BruteForceIndexSearchesTheVisibleNodesOnly) {
  ExplorationTree tree;
  tree.add(point({0, 0}), -1, 0);
  tree.add(point({5, 5}), 0, 1);
  tree.add(point({1, 1}), 0, 1);  // committed after the view: invisible
  BruteForceIndex index(tree);
  PlanStats stats;
  EXPECT_EQ(index.nearest(point({1.1, 1.1}), 2, stats), 0);
  EXPECT_EQ(index.nearest(point({1.1, 1.1}), stats), 2);
  std::vector<int> near;
  index.near(point({0.5, 0.5}), 2.0, 2, near, stats);
  EXPECT_EQ(near, std::vector<int>{0});
}

std::vector<PlanResult> plan_all(const std::string& robot, int depth, int capacity = 0,
                                 int max_iterations = 0) {
  const grid_planner_test::Bench& b = grid_planner_test::setup(robot);
  PlannerConfig c = b.config;
  c.speculation_depth = depth;
  c.tree_capacity = capacity;
  if (max_iterations > 0) c.max_iterations = max_iterations;
  const auto planner = make_planner("grid", c, b.robot);
  std::vector<PlanResult> out;
  for (const Task& t : b.tasks.tasks) out.push_back(planner->plan(t, {}));
  return out;
}

// D is part of what is planned: deeper speculation searches staler trees, so the trees differ,
// yet every depth is reproducible, and the plans stay trees rooted at the start.
TEST(SpeculativeBatches, DepthChangesThePlanReproducibly) {
  const std::vector<PlanResult> d1 = plan_all("drone", 1, 0, 800);
  const std::vector<PlanResult> d4 = plan_all("drone", 4, 0, 800);
  const std::vector<PlanResult> d4_again = plan_all("drone", 4, 0, 800);
  int differ = 0;
  for (std::size_t i = 0; i < d1.size(); ++i) {
    EXPECT_EQ(d4[i].tree_parent, d4_again[i].tree_parent);
    EXPECT_EQ(d4[i].path_cost, d4_again[i].path_cost);
    differ += d1[i].tree_parent != d4[i].tree_parent;
    // Every node reaches the root (rewiring with stale views must not make a cycle).
    const std::vector<int>& parent = d4[i].tree_parent;
    for (std::size_t n = 1; n < parent.size(); ++n) {
      int k = static_cast<int>(n);
      std::size_t steps = 0;
      while (k > 0 && steps++ <= parent.size()) k = parent[static_cast<std::size_t>(k)];
      EXPECT_EQ(k, 0) << "node " << n;
    }
  }
  EXPECT_GT(differ, 0);
}

// Correctness-ensured speculation (planner.reexecute_stale): with an exact neighbour search a
// stale front runs again and a fresh one keeps its result, so a depth-D plan is the barrier's
// (D = 1) plan, node for node. Termination by the iteration cap alone, so both runs commit the
// same batches (a first solution would stop D = 1 a batch earlier: see rrt_kernel.h).
TEST(SpeculativeBatches, ReexecutionWithExactSearchPlansTheBarrierPlan) {
  const grid_planner_test::Bench& b = grid_planner_test::setup("drone");
  for (const char* index : {"brute", "mbr_tree"}) {
    for (int n : {1, 2}) {
      PlannerConfig c = b.config;
      c.features.neighbor_index = builtin_index_twin(index);
      c.samples_per_batch = n;
      c.max_iterations = 500;
      c.refine_iterations = 1000000;
      auto plan = [&](int depth, bool reexecute) {
        PlannerConfig d = c;
        d.speculation_depth = depth;
        d.reexecute_stale = reexecute;
        std::vector<PlanResult> out;
        const auto planner = make_planner("grid", d, b.robot);
        for (const Task& t : b.tasks.tasks) out.push_back(planner->plan(t, {}));
        return out;
      };
      const std::vector<PlanResult> barrier = plan(1, false);
      for (int depth : {2, 4}) {
        const std::vector<PlanResult> exact = plan(depth, true), stale = plan(depth, false);
        std::int64_t replayed = 0;
        int differ = 0;
        for (std::size_t i = 0; i < barrier.size(); ++i) {
          EXPECT_EQ(exact[i].tree_q, barrier[i].tree_q) << "task " << i << " D " << depth;
          EXPECT_EQ(exact[i].tree_parent, barrier[i].tree_parent);
          EXPECT_EQ(exact[i].path_cost, barrier[i].path_cost);
          EXPECT_EQ(barrier[i].stats.stale_checks, 0);
          EXPECT_GT(exact[i].stats.stale_checks, 0);
          replayed += exact[i].stats.replayed_batches;
          differ += stale[i].tree_parent != barrier[i].tree_parent;
        }
        // Not vacuous: fronts did go stale, and without re-execution the plan is another.
        EXPECT_GT(replayed, 0);
        EXPECT_GT(differ, 0);
      }
    }
  }
}

// grid-serial, the grid planner in its CPU form, is the grid planner with one sample per batch
// and depth 1, whatever the config's batches; with exact (brute) neighbour search it plans the
// tree planner's very tree: the same sample stream, and the obstacle grid only filters.
TEST(GridSerialPlanner, IsTheGridPlannerOneSampleAtATimeOnTheWholeTree) {
  const grid_planner_test::Bench& b = grid_planner_test::setup("drone");
  PlannerConfig batched = b.config;
  batched.samples_per_batch = 2;
  batched.speculation_depth = 2;
  PlannerConfig serial = batched;
  serial.features.parallel_batches = false;
  serial.speculation_depth = 1;
  PlannerConfig brute = batched;
  brute.features.grid_neighbor_search = false;
  const auto grid_serial = make_planner("grid-serial", batched, b.robot);
  const auto grid_one = make_planner("grid", serial, b.robot);
  const auto grid_two = make_planner("grid", batched, b.robot);
  const auto serial_brute = make_planner("grid-serial", brute, b.robot);
  const auto tree = make_planner("tree", b.config, b.robot);
  int differ = 0;
  for (const Task& t : b.tasks.tasks) {
    const PlanResult a = grid_serial->plan(t, {}), c = grid_one->plan(t, {});
    EXPECT_EQ(a.tree_q, c.tree_q);
    EXPECT_EQ(a.path_cost, c.path_cost);
    EXPECT_EQ(a.stats.batches, a.iterations);  // one sample per batch
    differ += grid_two->plan(t, {}).tree_q != a.tree_q;
    const PlanResult d = serial_brute->plan(t, {}), e = tree->plan(t, {});
    EXPECT_EQ(d.tree_q, e.tree_q);
    EXPECT_EQ(d.tree_parent, e.tree_parent);
    EXPECT_EQ(d.path_cost, e.path_cost);
  }
  EXPECT_GT(differ, 0);
}

// At most tree_capacity nodes: the task ends memory_full with the tree full, and a task solved
// before that keeps its solution.
TEST(TreeCapacity, AFullTreeEndsTheTaskMemoryFull) {
  const std::vector<PlanResult> free_run = plan_all("drone", 1);
  const std::vector<PlanResult> capped = plan_all("drone", 1, 40);
  int full = 0;
  for (std::size_t i = 0; i < capped.size(); ++i) {
    if (free_run[i].nodes <= 40) {
      EXPECT_EQ(capped[i].tree_parent, free_run[i].tree_parent);
      continue;
    }
    ++full;
    EXPECT_EQ(capped[i].termination, "memory_full");
    EXPECT_EQ(capped[i].nodes, 40);
    // A solution found before the tree filled stays a success.
    if (capped[i].first_solution_iteration >= 0) {
      EXPECT_TRUE(capped[i].success);
    }
  }
  EXPECT_GT(full, 0);
}

}  // namespace
}  // namespace scalempa
