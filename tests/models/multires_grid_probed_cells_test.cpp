// The cells a nearest lookup charges (Sec. III-A: an empty-cell miss expands ring by ring, each
// probed cell a memory access): the closed-form ring counts against an enumeration of the box,
// and a lookup past the host's enumeration budget, which still reports every cell the hardware
// probes though it takes its candidates from the occupied cells.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "models/grid/multires_grid.h"
#include "multires_grid_test_util.h"

namespace scalempa {
namespace {
using namespace multires_grid_test;

CellKey key(const Cell& c) {
  CellKey k;
  k.dims = static_cast<int>(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) k[static_cast<int>(i)] = c[i];
  return k;
}

// Per distance 1 .. k, the box's cells at that Manhattan distance from `center`, by enumeration.
std::vector<std::int64_t> enumerated_rings(const Cell& center, const Cell& lo, const Cell& hi,
                                           int k) {
  std::vector<std::int64_t> n(static_cast<std::size_t>(k), 0);
  for_each_cell(lo, hi, [&](const Cell& c) {
    const int d = manhattan(c, center);
    if (d >= 1 && d <= k) ++n[static_cast<std::size_t>(d - 1)];
  });
  return n;
}

TEST(RingCellCounts, MatchAnEnumerationOfTheBox) {
  // Off-centre queries in boxes cut on every side, a corner, a flat dimension, and k beyond the
  // farthest cell (the counts then drop to 0).
  const std::vector<std::vector<Cell>> cases = {
      {{2, 1, 7}, {0, 0, 0}, {6, 4, 9}},
      {{0, 0, 0, 0}, {0, 0, 0, 0}, {3, 5, 2, 4}},
      {{-3, 4, 10}, {-5, 4, 8}, {1, 4, 13}},
      {{5, 5}, {0, 0}, {9, 9}},
  };
  for (const auto& c : cases) {
    int far = 0;
    for (std::size_t i = 0; i < c[0].size(); ++i)
      far += std::max(c[0][i] - c[1][i], c[2][i] - c[0][i]);
    const int k = far + 2;
    EXPECT_EQ(ring_cell_counts(key(c[0]), key(c[1]), key(c[2]), k),
              enumerated_rings(c[0], c[1], c[2], k))
        << "centre " << ::testing::PrintToString(c[0]);
  }
}

TEST(RingCellCounts, SaturateInsteadOfOverflowing) {
  // 7 dimensions of 2^20 cells each side: ring 10^6 holds far more than 2^40 cells.
  CellKey c, lo, hi;
  c.dims = lo.dims = hi.dims = 7;
  for (int i = 0; i < 7; ++i) {
    c[i] = 0;
    lo[i] = -(1 << 20);
    hi[i] = 1 << 20;
  }
  const std::vector<std::int64_t> n = ring_cell_counts(c, lo, hi, 1000);
  EXPECT_EQ(n.front(), 14);  // +-1 along each dimension
  EXPECT_EQ(n.back(), kMaxProbedCells);
}

// A 4-D grid whose two nodes sit in opposite corners of a 40^4-cell box: a query near the middle
// scans far more than the 65,536-cell enumeration budget before it reaches the nearer (node 1,
// 76 cells away; node 0 is 80).
TEST(MultiResGridProbedCells, PastTheBudgetEveryRingCellIsCharged) {
  NodeGridConfig config;
  config.finest_cell = 1;
  MultiResGrid g(constant(4, 0), constant(4, 40), config, 1.0, /*multi_resolution=*/false,
                 /*hashing=*/true);
  Reference ref{constant(4, 0), {}};
  add(g, ref, point({0.5, 0.5, 0.5, 0.5}));
  add(g, ref, point({39.5, 39.5, 39.5, 39.5}));
  const Config q = point({20.5, 20.5, 20.5, 20.5});
  GridLookup out;
  g.select_level(nullptr);
  g.nearest_candidates(q, out);
  const ExpectedNearest e = expected_nearest(ref, q, 1.0);
  ASSERT_GT(e.accesses, 1 << 16) << "the test needs a lookup past the budget";
  EXPECT_FALSE(out.hit);
  EXPECT_EQ(sorted(out.candidates), e.candidates);
  // Every cell of rings 1 .. nearest inside the box, and the query cell: the reference's count.
  EXPECT_EQ(out.cells_probed(), e.accesses);
  EXPECT_GT(out.unlisted.cells, 0);
  // Each counted miss probes the Grid Memory at least once.
  EXPECT_GE(out.unlisted.probes, out.unlisted.cells);
  // Charged: far more cells than the occupied ones the candidates came from.
  const auto found = std::count_if(out.accesses.begin(), out.accesses.end(),
                                   [](const CellAccess& a) { return a.found; });
  EXPECT_EQ(e.candidates, (Ids{1}));
  EXPECT_EQ(found, 1);
  EXPECT_GT(out.cells_probed(), 1000 * found);
}

// Queries on the diagonal towards node 1: some stop enumerating before the first non-empty ring,
// some inside it (its cells then come from the occupied cells, the rings before it counted).
TEST(MultiResGridProbedCells, EveryStopOfTheEnumerationCountsTheSameCells) {
  NodeGridConfig config;
  config.finest_cell = 1;
  MultiResGrid g(constant(4, 0), constant(4, 40), config, 1.0, /*multi_resolution=*/false,
                 /*hashing=*/true);
  Reference ref{constant(4, 0), {}};
  add(g, ref, point({0.5, 0.5, 0.5, 0.5}));
  add(g, ref, point({39.5, 39.5, 39.5, 39.5}));
  g.select_level(nullptr);
  int inside_the_ring = 0, before_the_ring = 0;
  // Cells (6, 6, 6, 3) and (34, 34, 34, 33) are 21 from a node, the budget running out in ring
  // 21; from (20, 20, 20, 19) and (15, 15, 15, 15) it runs out rings before.
  for (const Cell& at :
       std::vector<Cell>{{6, 6, 6, 3}, {34, 34, 34, 33}, {20, 20, 20, 19}, {15, 15, 15, 15}}) {
    const Config q = point({at[0] + 0.5, at[1] + 0.5, at[2] + 0.5, at[3] + 0.5});
    SCOPED_TRACE("query cell " + ::testing::PrintToString(at));
    GridLookup out;
    g.nearest_candidates(q, out);
    const ExpectedNearest e = expected_nearest(ref, q, 1.0);
    EXPECT_EQ(sorted(out.candidates), e.candidates);
    EXPECT_EQ(out.cells_probed(), e.accesses);
    if (e.accesses <= (1 << 16) + 1) {
      EXPECT_EQ(out.unlisted.cells, 0);
      continue;
    }
    // The cells before the first non-empty ring, by the reference: within the budget or not.
    const Cell center = ref.cell_of(q, 1.0);
    const auto cells = ref.cells(1.0);
    int ring = 1 << 30;
    for (const auto& [c, ids] : cells) ring = std::min(ring, manhattan(c, center));
    std::int64_t before = 0;
    for_each_cell({0, 0, 0, 0}, {39, 39, 39, 39},
                  [&](const Cell& c) { before += manhattan(c, center) < ring ? 1 : 0; });
    (before <= (1 << 16) ? inside_the_ring : before_the_ring) += 1;
  }
  EXPECT_GT(inside_the_ring, 0);
  EXPECT_GT(before_the_ring, 0);
}

// Within the budget nothing is counted instead of listed: the lookup is the enumeration.
TEST(MultiResGridProbedCells, WithinTheBudgetEveryCellIsListed) {
  MultiResGrid g = unit_grid(3);
  Reference ref{constant(3, 0), {}};
  add(g, ref, point({0.5, 0.5, 0.5}));
  add(g, ref, point({9.5, 9.5, 9.5}));
  const Config q = point({5.5, 4.5, 5.5});
  GridLookup out;
  g.nearest_candidates(q, out);
  const ExpectedNearest e = expected_nearest(ref, q, 1.0);
  EXPECT_EQ(out.unlisted.cells, 0);
  EXPECT_EQ(static_cast<int>(out.accesses.size()), e.accesses);
  EXPECT_EQ(out.cells_probed(), e.accesses);
}

}  // namespace
}  // namespace scalempa
