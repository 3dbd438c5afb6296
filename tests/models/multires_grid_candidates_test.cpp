// The multi-resolution node grid (Sec. IV-A), its candidates: nearest candidates (hit cell, else
// the first non-empty Manhattan ring within the explored AABB, queries clamped into it) by hand
// and on random data, and range candidates on random data. Expected candidates come from the
// reference in multires_grid_test_util.h, not from the grid.
#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "models/grid/multires_grid.h"
#include "models/util/rng.h"
#include "multires_grid_test_util.h"

namespace scalempa {
namespace {
using namespace multires_grid_test;

// ---------------------------------------------------------------------------------------------
// Nearest candidates, by hand

TEST(MultiResGrid, NearestHitIsOneAccess) {
  MultiResGrid g = unit_grid(2);
  Reference ref{constant(2, 0), {}};
  add(g, ref, point({0.5, 0.5}));  // cell (0, 0)
  add(g, ref, point({0.7, 0.2}));  // cell (0, 0)
  add(g, ref, point({5.5, 5.5}));  // cell (5, 5)
  GridLookup out;
  g.nearest_candidates(point({0.9, 0.9}), out);
  EXPECT_TRUE(out.hit);
  ASSERT_EQ(out.accesses.size(), 1u);
  EXPECT_TRUE(out.accesses[0].found);
  EXPECT_EQ(out.candidates, (Ids{0, 1}));  // insertion order
  g.nearest_candidates(point({5.1, 5.9}), out);
  EXPECT_TRUE(out.hit);
  EXPECT_EQ(out.accesses.size(), 1u);
  EXPECT_EQ(out.candidates, (Ids{2}));
}

TEST(MultiResGrid, NearestMissReturnsTheFirstNonEmptyRing2D) {
  MultiResGrid g = unit_grid(2);
  Reference ref{constant(2, 0), {}};
  add(g, ref, point({0.5, 2.5}));  // 0: cell (0, 2), distance 2 from (2, 2)
  add(g, ref, point({4.5, 2.5}));  // 1: cell (4, 2), distance 2
  add(g, ref, point({2.5, 5.5}));  // 2: cell (2, 5), distance 3
  add(g, ref, point({0.5, 0.5}));  // 3: cell (0, 0), distance 4
  add(g, ref, point({5.5, 5.5}));  // 4: cell (5, 5), distance 6; the AABB is cells [0, 5]^2
  GridLookup out;
  g.nearest_candidates(point({2.5, 2.5}), out);
  EXPECT_FALSE(out.hit);
  // Ring 2, in lexicographic order of offsets: (-2, 0) before (2, 0).
  EXPECT_EQ(out.candidates, (Ids{0, 1}));
  // The centre, the 4 cells of ring 1 and the 8 of ring 2, all inside the AABB.
  EXPECT_EQ(out.accesses.size(), 13u);
  EXPECT_EQ(std::count_if(out.accesses.begin(), out.accesses.end(),
                          [](const CellAccess& a) { return a.found; }),
            2);

  // From cell (2, 4): ring 1 holds node 2.
  g.nearest_candidates(point({2.2, 4.7}), out);
  EXPECT_FALSE(out.hit);
  EXPECT_EQ(out.candidates, (Ids{2}));
  EXPECT_EQ(out.accesses.size(), 5u);

  // From cell (5, 0): rings are cut by the AABB. Nodes 1 (distance 3) and 3 (distance 5).
  g.nearest_candidates(point({5.5, 0.5}), out);
  EXPECT_EQ(out.candidates, (Ids{1}));
  const ExpectedNearest e = expected_nearest(ref, point({5.5, 0.5}), 1.0);
  EXPECT_EQ(static_cast<int>(out.accesses.size()), e.accesses);
  EXPECT_EQ(e.accesses, 1 + 2 + 3 + 4);  // rings 1..3 within [0, 5]^2 from the corner
}

TEST(MultiResGrid, NearestMissReturnsTheFirstNonEmptyRing3D) {
  // Nodes 0 and 1 span the AABB (cells [0, 4]^3); the query cell is (2, 2, 2).
  const Config query = point({2.5, 2.5, 2.5});
  {
    MultiResGrid g = unit_grid(3);
    Reference ref{constant(3, 0), {}};
    add(g, ref, point({0.5, 0.5, 0.5}));
    add(g, ref, point({4.5, 4.5, 4.5}));
    add(g, ref, point({2.5, 2.5, 3.5}));  // 2: offset (0, 0, 1)
    add(g, ref, point({3.5, 2.5, 2.5}));  // 3: offset (1, 0, 0)
    add(g, ref, point({2.5, 4.5, 2.5}));  // 4: offset (0, 2, 0)
    GridLookup out;
    g.nearest_candidates(query, out);
    EXPECT_FALSE(out.hit);
    EXPECT_EQ(out.candidates, (Ids{2, 3}));  // ring 1 only; (0,0,1) comes before (1,0,0)
    EXPECT_EQ(out.accesses.size(), 7u);      // the centre and its 6 face neighbours
  }
  {
    MultiResGrid g = unit_grid(3);
    Reference ref{constant(3, 0), {}};
    add(g, ref, point({0.5, 0.5, 0.5}));
    add(g, ref, point({4.5, 4.5, 4.5}));
    add(g, ref, point({2.5, 4.5, 2.5}));  // 2: offset (0, 2, 0)
    add(g, ref, point({2.5, 4.9, 2.1}));  // 3: the same cell
    GridLookup out;
    g.nearest_candidates(query, out);
    EXPECT_FALSE(out.hit);
    EXPECT_EQ(out.candidates, (Ids{2, 3}));
    EXPECT_EQ(out.accesses.size(), 1u + 6u + 18u);  // rings 1 and 2 of a 3D grid: 6 and 18 cells

    // Outside the AABB: clamped to (4.5, 2.5, 2.5), cell (4, 2, 2). Nodes 2/3 and 1 are both
    // at distance 4 (offsets (-2, 2, 0) and (0, 2, 2)); node 0 at 8.
    g.nearest_candidates(point({100, 2.5, 2.5}), out);
    EXPECT_FALSE(out.hit);
    EXPECT_EQ(out.candidates, (Ids{2, 3, 1}));
    const ExpectedNearest e = expected_nearest(ref, point({100, 2.5, 2.5}), 1.0);
    EXPECT_EQ(static_cast<int>(out.accesses.size()), e.accesses);

    // Far below the AABB: clamped to node 0's corner, a hit.
    g.nearest_candidates(point({-100, -100, -100}), out);
    EXPECT_TRUE(out.hit);
    EXPECT_EQ(out.accesses.size(), 1u);
    EXPECT_EQ(out.candidates, (Ids{0}));
  }
}

TEST(MultiResGrid, NearestClampsQueriesIntoTheExploredRegion) {
  MultiResGrid g = unit_grid(2);
  Reference ref{constant(2, 0), {}};
  add(g, ref, point({3.5, 3.5}));
  add(g, ref, point({6.5, 3.2}));
  GridLookup out;
  // Without clamping, (0.5, 0.5) would be 6 rings from the nearest node's cell.
  g.nearest_candidates(point({0.5, 0.5}), out);
  EXPECT_TRUE(out.hit);  // clamped to (3.5, 3.2): cell (3, 3)
  EXPECT_EQ(out.candidates, (Ids{0}));
  g.nearest_candidates(point({50, -50}), out);  // outside the configuration space, too
  EXPECT_TRUE(out.hit);                         // (6.5, 3.2)
  EXPECT_EQ(out.candidates, (Ids{1}));
  // The cells between the two nodes are inside the AABB: the ring scan reaches one of them.
  g.nearest_candidates(point({5.5, 100}), out);  // clamped to (5.5, 3.5): cell (5, 3)
  EXPECT_FALSE(out.hit);
  EXPECT_EQ(out.candidates, (Ids{1}));  // ring 1 (node 0 is at distance 2)
  EXPECT_EQ(out.accesses.size(), 3u);   // (5,3), (4,3), (6,3): ring 1 within a one-row AABB
}

// ---------------------------------------------------------------------------------------------
// Nearest and range candidates on random data, against the reference

class MultiResGridRandom : public ::testing::TestWithParam<int> {};

TEST_P(MultiResGridRandom, NearestCandidatesAreTheHitCellOrTheFirstRing) {
  const int dims = GetParam();
  NodeGridConfig c;
  c.folding = false;
  const double extent = 40;  // cells of 10 / 20 / 40: 4 / 2 / 1 per side
  MultiResGrid g(constant(dims, 0), constant(dims, extent), c, 1.0, true, true);
  Reference ref{constant(dims, 0), {}};
  Rng rng(100 + static_cast<std::uint64_t>(dims));
  std::set<int> levels_seen;
  int hits = 0, misses = 0;
  GridLookup out;
  for (int n = 1; n <= 3000; ++n) {
    // A tree-like growth: new points near earlier ones, now and then a far one.
    Config q(dims);
    if (ref.q.empty() || rng.uniform() < 0.05) {
      for (int i = 0; i < dims; ++i) q[i] = rng.uniform(0, extent);
    } else {
      q = ref.q[static_cast<std::size_t>(rng.below(ref.q.size()))];
      for (int i = 0; i < dims; ++i) q[i] = std::clamp(q[i] + rng.uniform(-2, 2), 0.0, extent);
    }
    add(g, ref, q);
    if (n % 25 != 0 && n > 10) continue;
    MemoryCost fold;
    g.select_level(&fold);
    const int level = g.selected_level();
    levels_seen.insert(level);
    for (int k = 0; k < 6; ++k) {
      Config x(dims);
      for (int i = 0; i < dims; ++i) x[i] = rng.uniform(-10, extent + 10);
      g.nearest_candidates(x, out);
      const ExpectedNearest e = expected_nearest(ref, x, g.cell_size(level));
      ASSERT_EQ(out.hit, e.hit) << "n " << n;
      ASSERT_EQ(sorted(out.candidates), e.candidates) << "n " << n;
      ASSERT_EQ(static_cast<int>(out.accesses.size()), e.accesses) << "n " << n;
      (out.hit ? hits : misses) += 1;
    }
  }
  EXPECT_EQ(levels_seen.size(), 3u);  // the growth went through every level
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 50);
}

INSTANTIATE_TEST_SUITE_P(Dims, MultiResGridRandom, ::testing::Values(2, 3));

class MultiResGridRange : public ::testing::TestWithParam<int> {};

TEST_P(MultiResGridRange, RangeCandidatesMissNoNodeWithinR) {
  const int dims = GetParam();
  NodeGridConfig c;
  // 7D: [-3, 3]^7 has 2^7 cells of 4 at the coarsest level and 3^7 of 2 at the middle one; a
  // low threshold lets 4000 nodes reach the middle level.
  if (dims == 7) c.density_threshold = 1;
  const double stride = dims == 3 ? 1.0 : 0.1;
  const double extent = dims == 3 ? 50 : 3;
  MultiResGrid g(constant(dims, -extent), constant(dims, extent), c, stride, true, true);
  Reference ref{constant(dims, -extent), {}};
  Rng rng(7 + static_cast<std::uint64_t>(dims));
  GridLookup out;
  std::set<int> levels_seen;
  std::int64_t within = 0, candidates = 0, all = 0;
  for (int n = 1; n <= 4000; ++n) {
    Config q(dims);
    if (ref.q.empty() || rng.uniform() < 0.05) {
      for (int i = 0; i < dims; ++i) q[i] = rng.uniform(-extent, extent);
    } else {
      q = ref.q[static_cast<std::size_t>(rng.below(ref.q.size()))];
      for (int i = 0; i < dims; ++i)
        q[i] = std::clamp(q[i] + rng.uniform(-2, 2) * stride, -0.999 * extent, 0.999 * extent);
    }
    add(g, ref, q);
    if (n % 40 != 0) continue;
    MemoryCost fold;
    g.select_level(&fold);
    const int level = g.selected_level();
    levels_seen.insert(level);
    const double cell = g.cell_size(level);
    for (int k = 0; k < 5; ++k) {
      Config x(dims);
      if (k < 3) {
        x = ref.q[static_cast<std::size_t>(rng.below(ref.q.size()))];
        for (int i = 0; i < dims; ++i) x[i] += rng.uniform(-1, 1) * stride;
      } else {
        for (int i = 0; i < dims; ++i)
          x[i] = rng.uniform(-1.2 * extent, 1.2 * extent);  // also outside
      }
      const double r = rng.uniform(0, 4) * stride;
      g.range_candidates(x, r, out);
      const std::set<std::uint32_t> got(out.candidates.begin(), out.candidates.end());
      ASSERT_EQ(got.size(), out.candidates.size()) << "a node listed twice";
      for (std::size_t id = 0; id < ref.q.size(); ++id) {
        const double d = (ref.q[id] - x).norm();
        if (d <= r) {
          ++within;
          ASSERT_TRUE(got.count(static_cast<std::uint32_t>(id)))
              << "n " << n << " node " << id << " d " << d << " r " << r;
        }
      }
      // And every candidate comes from a cell the r-box overlaps.
      for (std::uint32_t id : out.candidates) {
        ASSERT_LE((ref.q[id] - x).cwiseAbs().maxCoeff(), r + cell + 1e-9);
      }
      candidates += static_cast<std::int64_t>(out.candidates.size());
      all += static_cast<std::int64_t>(ref.q.size());
    }
  }
  EXPECT_GT(within, 200);
  EXPECT_GE(levels_seen.size(), 2u);
  EXPECT_LT(candidates, all / 2);  // the r-box reads only part of the tree
}

INSTANTIATE_TEST_SUITE_P(Dims, MultiResGridRange, ::testing::Values(3, 7));

}  // namespace
}  // namespace scalempa
