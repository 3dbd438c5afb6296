// The grid planner with a full node-grid memory: the arms and the drone end a search with
// memory_full, and degenerate memories end the task at once (grid_planner_bench.h has the task
// sets).
#include <string>

#include <gtest/gtest.h>

#include "grid_planner_bench.h"
#include "models/planning/planner.h"

namespace scalempa {
namespace {
using namespace grid_planner_test;

// ---------------------------------------------------------------------------------------------
// Full node-grid memory

void expect_memory_full(const PlanResult& r, const PlannerConfig& cfg) {
  EXPECT_EQ(r.termination, "memory_full");
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.path_cost, 0);
  EXPECT_LT(r.iterations, cfg.max_iterations);
  EXPECT_EQ(static_cast<int>(r.tree_q.size()), r.nodes);
  EXPECT_EQ(r.tree_parent.size(), r.tree_q.size());
  EXPECT_LE(r.stats.load_factor, 1.0);
}

// The arms' 1-rad finest cells: a search leaves 8 cells long before it reaches the goal.
class GridPlannerMemory : public ::testing::TestWithParam<std::string> {};

TEST_P(GridPlannerMemory, TinyNodeGridEndsWithMemoryFull) {
  const Bench& s = setup(GetParam());
  PlannerConfig cfg = s.config;
  cfg.node_grid.entries = 8;
  cfg.node_grid.linked_chunks = 2;
  const auto planner = make_planner("grid", cfg, s.robot);
  for (const Task& task : s.tasks.tasks) {
    SCOPED_TRACE("task " + std::to_string(task.id));
    const PlanResult r = planner->plan(task, PlanOptions{});
    expect_memory_full(r, cfg);
    EXPECT_GT(r.nodes, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, GridPlannerMemory,
                         ::testing::Values("viperx300", "rozum", "baxter"),
                         [](const auto& i) { return std::string(i.param); });

// The drone in the 80 workspace: the coarsest level's one cell (80 wide) holds every node, so
// with 4 IDs in the local buffer and 2 chunks of 4 the tree cannot pass 12 nodes plus the one
// that does not fit. A goal farther than 11 strides plus the goal tolerance cannot be reached.
TEST(GridPlannerMemoryDrone, TinyNodeGridEndsWithMemoryFull) {
  const Bench& s = setup("drone80");
  PlannerConfig cfg = s.config;
  cfg.node_grid.entries = 8;
  cfg.node_grid.linked_chunks = 2;
  cfg.node_grid.local_capacity = 4;
  cfg.node_grid.chunk_capacity = 4;
  const auto planner = make_planner("grid", cfg, s.robot);
  const double reach = 11 * cfg.stride + cfg.tolerance();
  int far = 0;
  for (const Task& task : s.tasks.tasks) {
    SCOPED_TRACE("task " + std::to_string(task.id));
    const PlanResult r = planner->plan(task, PlanOptions{});
    EXPECT_LE(r.nodes, 13);
    if ((task.goal - task.start).norm() <= reach) continue;
    ++far;
    expect_memory_full(r, cfg);
  }
  EXPECT_GE(far, 4);
}

// Degenerate memories end the task at once, without a crash.
TEST(GridPlannerMemoryDrone, DegenerateMemoriesEndTheTask) {
  const Bench& s = setup("drone");
  const Task& task = s.tasks.tasks.front();
  {
    PlannerConfig cfg = s.config;
    cfg.node_grid.entries = 1;
    cfg.node_grid.local_capacity = 1;
    cfg.node_grid.linked_chunks = 0;
    const PlanResult r = make_planner("grid", cfg, s.robot)->plan(task, PlanOptions{});
    expect_memory_full(r, cfg);
    EXPECT_LE(r.nodes, 3);
  }
  {
    // An obstacle grid too small for the obstacles: the checker is not ready, nothing is planned.
    PlannerConfig cfg = s.config;
    cfg.obstacle_grid.entries = 1;
    cfg.obstacle_grid.linked_chunks = 0;
    const PlanResult r = make_planner("grid", cfg, s.robot)->plan(task, PlanOptions{});
    expect_memory_full(r, cfg);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.nodes, 1);
  }
}

}  // namespace
}  // namespace scalempa
