// The ball nearest search (node_grid.nn_search "ball"): after the first ring, every cell whose
// box is nearer to the query than the best node found, nearest box first, up to nn_ball_cells.
// The exact nearest comes from a scan of the node positions, not from the grid.
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "models/grid/multires_grid.h"
#include "models/util/rng.h"
#include "multires_grid_test_util.h"

namespace scalempa {
namespace {
using namespace multires_grid_test;

MultiResGrid ball_grid(int dims, int cap, const char* rule = "ball", int queue = 1 << 16) {
  NodeGridConfig c;
  c.finest_cell = 1;
  c.nn_search = rule;
  c.nn_ball_cells = cap;
  c.nn_ball_queue = queue;
  return MultiResGrid(constant(dims, 0), constant(dims, 10), c, 1.0, /*multi_resolution=*/false,
                      /*hashing=*/true);
}

double nearest_distance(const std::vector<Config>& nodes, const Config& q, std::uint32_t visible) {
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t id = 0; id < visible; ++id)
    best = std::min(best, (nodes[id] - q).squaredNorm());
  return best;
}

double found_distance(const std::vector<Config>& nodes, const GridLookup& out, const Config& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t id : out.candidates) best = std::min(best, (nodes[id] - q).squaredNorm());
  return best;
}

struct Cloud {
  std::vector<Config> nodes;
  std::vector<Config> queries;
};

Cloud random_cloud(int dims, int nodes, int queries, std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  for (int i = 0; i < nodes; ++i) {
    Config p(dims);
    for (int d = 0; d < dims; ++d) p[d] = 2 + 4 * rng.uniform();  // the explored box [2, 6]
    c.nodes.push_back(p);
  }
  for (int i = 0; i < queries; ++i) {
    Config p(dims);
    for (int d = 0; d < dims; ++d) p[d] = 10 * rng.uniform();  // inside and outside the box
    c.queries.push_back(p);
  }
  return c;
}

void fill(MultiResGrid& g, const std::vector<Config>& nodes) {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(i), nodes[i], nullptr));
}

class BallSearch : public testing::TestWithParam<int> {};  // dimensions

TEST_P(BallSearch, FindsTheExactNearestWhereTheFirstRingMissesIt) {
  const int dims = GetParam();
  const Cloud cloud = random_cloud(dims, 60 * dims, 300, 7 + static_cast<std::uint64_t>(dims));
  MultiResGrid ring = ball_grid(dims, 1 << 20, "ring");
  MultiResGrid ball = ball_grid(dims, 1 << 20);
  fill(ring, cloud.nodes);
  fill(ball, cloud.nodes);
  int ring_misses = 0;
  for (const Config& q : cloud.queries) {
    const double exact = nearest_distance(cloud.nodes, q, static_cast<std::uint32_t>(60 * dims));
    GridLookup r, b;
    ring.nearest_candidates(q, r);
    ball.nearest_candidates(q, b);
    EXPECT_DOUBLE_EQ(found_distance(cloud.nodes, b, q), exact);
    EXPECT_FALSE(b.ball.capped);
    ring_misses += found_distance(cloud.nodes, r, q) > exact;
    // The ball phase comes after the first ring, which it leaves as the ring search read it.
    ASSERT_TRUE(b.ball.ran);
    ASSERT_LE(b.ball.first_access, b.accesses.size());
    EXPECT_EQ(b.ball.first_access, r.accesses.size());
    EXPECT_EQ(std::vector<std::uint32_t>(
                  b.candidates.begin(),
                  b.candidates.begin() + static_cast<std::ptrdiff_t>(b.ball.first_candidate)),
              r.candidates);
    EXPECT_EQ(b.hit, r.hit);
    EXPECT_FALSE(r.ball.ran);
  }
  // Not a vacuous comparison: the first ring alone misses the exact nearest on some queries.
  EXPECT_GT(ring_misses, 0);
}

INSTANTIATE_TEST_SUITE_P(Dims, BallSearch, testing::Values(2, 3, 5, 7));

TEST(BallSearchCap, ReadsAtMostTheCapAndSaysWhenItStopped) {
  const int dims = 5;
  const Cloud cloud = random_cloud(dims, 300, 300, 11);
  MultiResGrid wide = ball_grid(dims, 1 << 20);
  fill(wide, cloud.nodes);
  for (int cap : {1, 2, 4}) {
    MultiResGrid g = ball_grid(dims, cap);
    fill(g, cloud.nodes);
    int capped = 0;
    for (const Config& q : cloud.queries) {
      GridLookup out, all;
      g.nearest_candidates(q, out);
      wide.nearest_candidates(q, all);
      const std::size_t read = out.accesses.size() - out.ball.first_access;
      EXPECT_LE(read, static_cast<std::size_t>(cap));
      const std::size_t needed = all.accesses.size() - all.ball.first_access;
      // Capped exactly when the unbounded search needed more cells; nearest first, so the
      // capped search reads a prefix of the unbounded one's cells.
      EXPECT_EQ(out.ball.capped, needed > static_cast<std::size_t>(cap));
      EXPECT_EQ(read, std::min(needed, static_cast<std::size_t>(cap)));
      capped += out.ball.capped;
    }
    EXPECT_GT(capped, 0) << "cap " << cap;
  }
}

TEST(BallSearchQueue, AFullQueueDropsCellsButNeverLosesTheRingsAnswer) {
  const int dims = 7;
  const Cloud cloud = random_cloud(dims, 420, 300, 13);
  MultiResGrid ring = ball_grid(dims, 1 << 20, "ring");
  MultiResGrid small = ball_grid(dims, 1 << 20, "ball", 2);
  fill(ring, cloud.nodes);
  fill(small, cloud.nodes);
  std::int64_t dropped = 0;
  int inexact = 0;
  for (const Config& q : cloud.queries) {
    GridLookup r, s;
    ring.nearest_candidates(q, r);
    small.nearest_candidates(q, s);
    EXPECT_LE(s.ball.open_peak, 2);
    EXPECT_LE(found_distance(cloud.nodes, s, q), found_distance(cloud.nodes, r, q));
    dropped += s.ball.dropped;
    inexact += found_distance(cloud.nodes, s, q) > nearest_distance(cloud.nodes, q, 420);
  }
  EXPECT_GT(dropped, 0);
  EXPECT_GT(inexact, 0);  // what the drops cost: the unbounded queue is exact on these queries
}

TEST(BallSearchView, SeesOnlyTheViewsNodes) {
  const int dims = 3;
  const Cloud cloud = random_cloud(dims, 200, 200, 5);
  MultiResGrid g = ball_grid(dims, 1 << 20);
  fill(g, std::vector<Config>(cloud.nodes.begin(), cloud.nodes.begin() + 100));
  const GridView early = g.view();
  for (std::size_t i = 100; i < cloud.nodes.size(); ++i)
    ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(i), cloud.nodes[i], nullptr));
  for (const Config& q : cloud.queries) {
    GridLookup out;
    g.nearest_candidates(q, early, out);
    for (std::uint32_t id : out.candidates) EXPECT_LT(id, 100u);
    EXPECT_DOUBLE_EQ(found_distance(cloud.nodes, out, q), nearest_distance(cloud.nodes, q, 100));
  }
}

TEST(BallSearchHit, StopsAtTheQueryCellWhenItsNodeIsNearerThanEveryOtherBox) {
  MultiResGrid g = ball_grid(2, 64);
  Reference ref{constant(2, 0), {}};
  add(g, ref, point({0.5, 0.5}));  // cell (0, 0)
  add(g, ref, point({3.5, 3.5}));  // cell (3, 3): the box is [0, 3.5]^2
  GridLookup out;
  // The node is 0.1 away; cell (1, 0)'s box is 0.45 away: nothing nearer to read.
  g.nearest_candidates(point({0.55, 0.6}), out);
  EXPECT_TRUE(out.hit);
  EXPECT_EQ(out.accesses.size(), 1u);
  // Near the cell's edge the neighbour box at 0.05 must be read (it is empty).
  g.nearest_candidates(point({0.95, 0.5}), out);
  EXPECT_EQ(out.accesses.size(), 2u);
  EXPECT_EQ(out.candidates, (Ids{0}));
}

}  // namespace
}  // namespace scalempa
