// The obstacle MBR-tree (models/planning/checker/obstacle_mbr_tree.h), MOPED's collision
// pre-filter: on random rotated obstacles and query boxes, at several fan-outs, a query's
// candidates are exactly the obstacles whose AABB meets the box's, each once; the packed tree
// holds every obstacle in one leaf, all leaves at one depth, each node's MBR around its entries,
// and no more nodes than max_nodes; a query reads one level after another from the root. The
// checker built on it answers as the brute-force checker on random arm configurations while
// handing SAT far fewer candidates; the grid checker's AABB test (obstacle_grid.aabb_test), the
// same bounding-volume stage after the grid's cells, answers alike with fewer SAT tests still.
#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "models/planning/checker/brute_force_checker.h"
#include "models/planning/checker/grid_checker.h"
#include "models/planning/checker/mbr_tree_checker.h"
#include "models/planning/checker/obstacle_mbr_tree.h"
#include "tests/models/robot_test_util.h"

namespace scalempa {
namespace {

Obb random_obb(std::mt19937_64& rng, double side, double size) {
  std::uniform_real_distribution<double> pos(0.0, side), ext(0.05 * size, size), ang(-3.0, 3.0);
  Obb o;
  o.center = Vec3(pos(rng), pos(rng), pos(rng));
  o.half_extents = Vec3(ext(rng), ext(rng), ext(rng));
  o.rotation =
      (Eigen::AngleAxisd(ang(rng), Vec3::UnitZ()) * Eigen::AngleAxisd(ang(rng), Vec3::UnitY()) *
       Eigen::AngleAxisd(ang(rng), Vec3::UnitX()))
          .toRotationMatrix();
  return o;
}

std::vector<Obb> random_obstacles(int n, std::uint64_t seed, double side = 100, double size = 8) {
  std::mt19937_64 rng(seed);
  std::vector<Obb> out;
  for (int i = 0; i < n; ++i) out.push_back(random_obb(rng, side, size));
  return out;
}

// Checks the tree's structure below `node` at `depth`; records leaf depths and obstacles seen.
void check_node(const ObstacleMbrTree& t, const std::vector<Obb>& obstacles, int node, int depth,
                std::set<int>& leaf_depths, std::vector<int>& seen) {
  const ObstacleMbrTree::Node& n = t.nodes()[static_cast<std::size_t>(node)];
  ASSERT_FALSE(n.entries.empty());
  ASSERT_LE(static_cast<int>(n.entries.size()), t.fanout());
  for (int e : n.entries) {
    const Aabb b = n.leaf ? obstacles[static_cast<std::size_t>(e)].aabb()
                          : t.nodes()[static_cast<std::size_t>(e)].box;
    EXPECT_TRUE((n.box.min.array() <= b.min.array()).all() &&
                (b.max.array() <= n.box.max.array()).all())
        << "node " << node << " entry " << e;
    if (n.leaf) {
      seen.push_back(e);
    } else {
      check_node(t, obstacles, e, depth + 1, leaf_depths, seen);
    }
  }
  if (n.leaf) leaf_depths.insert(depth);
}

TEST(ObstacleMbrTree, PackedTreeHoldsEveryObstacleOnceWithLeavesAtOneDepth) {
  for (int fanout : {2, 4, 8, 16}) {
    for (int n : {1, 5, 7, 40, 160, 300}) {
      SCOPED_TRACE("fanout " + std::to_string(fanout) + ", " + std::to_string(n) + " obstacles");
      const std::vector<Obb> obstacles = random_obstacles(n, 11 + n);
      const ObstacleMbrTree t(obstacles, fanout);
      ASSERT_GE(t.root(), 0);
      std::set<int> depths;
      std::vector<int> seen;
      check_node(t, obstacles, t.root(), 0, depths, seen);
      EXPECT_EQ(depths.size(), 1u);
      std::sort(seen.begin(), seen.end());
      std::vector<int> all(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
      EXPECT_EQ(seen, all);
      EXPECT_LE(static_cast<std::int64_t>(t.nodes().size()), ObstacleMbrTree::max_nodes(n, fanout));
    }
  }
}

TEST(ObstacleMbrTree, CandidatesAreExactlyTheObstaclesWhoseAabbMeetsTheBox) {
  std::mt19937_64 rng(7);
  for (int fanout : {2, 8, 16}) {
    const std::vector<Obb> obstacles = random_obstacles(160, 3);
    const ObstacleMbrTree t(obstacles, fanout);
    ObstacleMbrTree::Query q;
    std::int64_t kept = 0, total = 0;
    for (int k = 0; k < 2000; ++k) {
      const Obb link = random_obb(rng, 100, 12);
      const Aabb box = link.aabb();
      std::vector<int> got;
      t.query(box, got, q);
      std::vector<int> want;
      for (int i = 0; i < static_cast<int>(obstacles.size()); ++i)
        if (obstacles[static_cast<std::size_t>(i)].aabb().overlaps(box)) want.push_back(i);
      std::vector<int> sorted = got;
      std::sort(sorted.begin(), sorted.end());
      ASSERT_EQ(sorted, want) << "query " << k << ", fanout " << fanout;
      ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
      // One level after another from the root, each level's nodes children of kept entries.
      ASSERT_FALSE(q.levels.empty());
      EXPECT_EQ(q.levels.front(), std::vector<int>{t.root()});
      for (std::size_t l = 1; l < q.levels.size(); ++l) {
        for (int node : q.levels[l]) {
          bool child = false;
          for (int parent : q.levels[l - 1]) {
            const auto& e = t.nodes()[static_cast<std::size_t>(parent)].entries;
            child = child || std::find(e.begin(), e.end(), node) != e.end();
          }
          EXPECT_TRUE(child) << "level " << l << " node " << node;
        }
      }
      kept += static_cast<std::int64_t>(got.size());
      total += static_cast<std::int64_t>(obstacles.size());
    }
    EXPECT_LT(kept, total / 4);  // the pre-filter filters
  }
}

TEST(ObstacleMbrTree, NoObstaclesNoCandidatesNoReads) {
  const ObstacleMbrTree t({}, 8);
  EXPECT_EQ(t.root(), -1);
  std::vector<int> got;
  ObstacleMbrTree::Query q;
  t.query(Aabb{Vec3::Zero(), Vec3::Ones()}, got, q);
  EXPECT_TRUE(got.empty());
  EXPECT_TRUE(q.levels.empty());
  EXPECT_EQ(q.entry_tests, 0);
}

TEST(MbrTreeChecker, AnswersAsBruteForceWithFewerSatCandidates) {
  const Robot robot = robot_test::load("viperx300", 1.2);
  // Obstacles within the arm's reach, about its links' size.
  std::vector<Obb> obstacles = random_obstacles(25, 5, 1.2, 0.12);
  for (Obb& o : obstacles) o.center -= Vec3(0.6, 0.6, 0.2);
  PlannerConfig config;
  MbrTreeChecker mbr(robot, obstacles, config, /*fanout=*/8);
  BruteForceChecker brute(robot, obstacles, config.resolution(), config.swept_margin);
  Rng rng(9);
  PlanStats ms, bs;
  int free = 0;
  for (int k = 0; k < 3000; ++k) {
    const Config q = robot_test::random_within_limits(robot, rng);
    const bool a = mbr.config_free(q, ms), b = brute.config_free(q, bs);
    ASSERT_EQ(a, b) << "configuration " << k;
    free += a;
  }
  EXPECT_GT(free, 300);
  EXPECT_LT(free, 2700);  // both answers occur
  EXPECT_LT(ms.sat_tests, bs.sat_tests / 3);
  EXPECT_GT(ms.obstacle_box_tests, 0);
  EXPECT_GT(ms.obstacle_records.count(), 0);
}

TEST(GridCheckerAabbTest, AnswersAsWithoutItWithFewerSatTests) {
  const Robot robot = robot_test::load("viperx300", 1.2);
  std::vector<Obb> obstacles = random_obstacles(25, 5, 1.2, 0.12);
  for (Obb& o : obstacles) o.center -= Vec3(0.6, 0.6, 0.2);
  PlannerConfig plain, tested;
  plain.obstacle_grid.aabb_test = false;
  tested.obstacle_grid.aabb_test = true;
  GridChecker a(robot, obstacles, plain), b(robot, obstacles, tested);
  MbrTreeChecker mbr(robot, obstacles, plain, /*fanout=*/8);
  Rng rng(21);
  PlanStats as, bs, ms;
  std::int64_t free_b = 0, free_m = 0;  // SAT tests at free configurations, where all are made
  for (int k = 0; k < 3000; ++k) {
    const Config q = robot_test::random_within_limits(robot, rng);
    const std::int64_t b0 = bs.sat_tests, m0 = ms.sat_tests;
    const bool free = a.config_free(q, as);
    ASSERT_EQ(b.config_free(q, bs), free) << "configuration " << k;
    mbr.config_free(q, ms);
    if (free) {
      free_b += bs.sat_tests - b0;
      free_m += ms.sat_tests - m0;
    }
  }
  EXPECT_LT(bs.sat_tests, as.sat_tests);
  // Its candidates are the grid's that also pass the MBR-tree's leaf test: never more of them.
  // (A colliding configuration stops at its first hit, which the candidates' order decides.)
  EXPECT_GT(free_m, 0);
  EXPECT_LE(free_b, free_m);
  EXPECT_GT(bs.obstacle_box_tests, 0);
  EXPECT_EQ(as.obstacle_box_tests, 0);
}

}  // namespace
}  // namespace scalempa
