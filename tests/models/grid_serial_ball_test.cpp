// The ball nearest search is exact, so grid-serial with it plans the tree planner's very tree:
// the same sample stream, an exact nearest and neighbourhood, and the obstacle grid only
// filters. At the accelerator's speculation depth too: the sequential planners run one sample on
// the whole tree whatever the config's depth. With the first ring alone grid-serial plans other
// trees (its nearest is approximate), so the comparison can fail.
#include <gtest/gtest.h>

#include "grid_planner_bench.h"

namespace scalempa {
namespace {
using namespace grid_planner_test;

class GridSerialBall : public testing::TestWithParam<std::string> {};

TEST_P(GridSerialBall, PlansTheTreePlannersTreeWithTheExactSearch) {
  const Bench& b = setup(GetParam());
  PlannerConfig config = b.config;
  config.samples_per_batch = 2;
  config.speculation_depth = 2;  // the accelerator's: the sequential planners ignore it
  PlannerConfig ball = config;
  ball.node_grid.nn_search = "ball";
  // Bounds that never stop the walk on these trees, so the search is exact.
  ball.node_grid.nn_ball_cells = 1 << 20;
  ball.node_grid.nn_ball_queue = 1 << 16;
  PlannerConfig ring = config;
  ring.node_grid.nn_search = "ring";
  const auto tree = make_planner("tree", config, b.robot);
  const auto exact = make_planner("grid-serial", ball, b.robot);
  const auto approximate = make_planner("grid-serial", ring, b.robot);
  int differ = 0;
  for (const Task& t : b.tasks.tasks) {
    PlanOptions check;
    check.nn_check = true;
    const PlanResult e = tree->plan(t, {}), g = exact->plan(t, check);
    EXPECT_EQ(g.tree_q, e.tree_q);
    EXPECT_EQ(g.tree_parent, e.tree_parent);
    EXPECT_EQ(g.path_cost, e.path_cost);
    EXPECT_EQ(g.iterations, e.iterations);
    EXPECT_EQ(g.stats.nn_exact, g.stats.nn_checked);
    EXPECT_GT(g.stats.nn_checked, 0);
    differ += approximate->plan(t, {}).tree_q != e.tree_q;
  }
  EXPECT_GT(differ, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, GridSerialBall, testing::Values("drone", "viperx300"));

}  // namespace
}  // namespace scalempa
