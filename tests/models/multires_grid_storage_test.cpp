// The multi-resolution node grid (Sec. IV-A), its storage: folding coarse levels' entries into
// the finest, and the dense variant against the hashed one (multires_grid_test_util.h has the
// shared helpers).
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
// Folding

NodeGridConfig folding_config(bool folding) {
  NodeGridConfig c;
  c.levels = 3;
  c.finest_cell = 1;
  c.entries = 16;
  c.fold_load = 0.5;
  c.density_threshold = 1e-6;  // always the finest level, so the coarser ones are unused
  c.folding = folding;
  return c;
}

TEST(MultiResGrid, FoldingGivesCoarseLevelsEntriesToTheFinestAndLosesNoNode) {
  MultiResGrid g(constant(2, 0), constant(2, 100), folding_config(true), 1.0, true, true);
  std::vector<Config> nodes;
  std::vector<int> levels_after;
  for (int i = 0; i < 40; ++i) {
    const Config q = point({i + 0.5, 0.5});  // a new finest cell every time (cells 2 and 4 share)
    ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(i), q, nullptr)) << i;
    nodes.push_back(q);
    const double load = g.load_factor();
    MemoryCost cost;
    const int folded = g.select_level(&cost);
    EXPECT_EQ(g.selected_level(), 0);
    if (i == 7) {  // 8 of 16 entries: fold_load reached, the coarsest level goes
      EXPECT_EQ(folded, 1);
      EXPECT_DOUBLE_EQ(load, 0.5);
      EXPECT_DOUBLE_EQ(g.load_factor(), 8.0 / 32);  // the finest level now has 32 entries
      EXPECT_GT(cost.probes, 8);                    // read and re-inserted
    } else if (i == 15) {                           // 16 of 32: the middle level goes too
      EXPECT_EQ(folded, 1);
      EXPECT_DOUBLE_EQ(g.load_factor(), 16.0 / 48);
    } else {
      EXPECT_EQ(folded, 0) << i;
      EXPECT_EQ(cost.probes, 0);
    }
    levels_after.push_back(g.levels());
  }
  EXPECT_EQ(levels_after[6], 3);
  EXPECT_EQ(levels_after[7], 2);
  EXPECT_EQ(levels_after[15], 1);
  EXPECT_EQ(g.levels(), 1);
  EXPECT_EQ(g.active_levels(), 1);
  EXPECT_DOUBLE_EQ(g.load_factor(), 40.0 / 48);  // more cells than one level of 16 could hold
  EXPECT_EQ(g.nodes(), 40);
  // Every node is still in its finest cell.
  GridLookup out;
  for (int i = 0; i < 40; ++i) {
    g.nearest_candidates(nodes[static_cast<std::size_t>(i)], out);
    EXPECT_TRUE(out.hit) << i;
    EXPECT_EQ(out.candidates, (Ids{static_cast<std::uint32_t>(i)}));
    g.range_candidates(nodes[static_cast<std::size_t>(i)], 0.1, out);
    EXPECT_EQ(out.candidates, (Ids{static_cast<std::uint32_t>(i)}));
  }
  // With a single level left there is nothing more to fold.
  MemoryCost cost;
  EXPECT_EQ(g.select_level(&cost), 0);
}

TEST(MultiResGrid, WithoutFoldingNothingChanges) {
  MultiResGrid g(constant(2, 0), constant(2, 100), folding_config(false), 1.0, true, true);
  for (int i = 0; i < 16; ++i) {
    ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(i), point({i + 0.5, 0.5}), nullptr));
    MemoryCost cost;
    EXPECT_EQ(g.select_level(&cost), 0);
    EXPECT_EQ(cost.probes, 0);
    EXPECT_EQ(g.levels(), 3);
  }
  EXPECT_DOUBLE_EQ(g.load_factor(), 1.0);
  // The 17th finest cell does not fit the finest level's 16 entries.
  EXPECT_FALSE(g.insert(16, point({16.5, 0.5}), nullptr));
  GridLookup out;
  for (int i = 0; i < 16; ++i) {
    g.nearest_candidates(point({i + 0.5, 0.5}), out);
    EXPECT_EQ(out.candidates, (Ids{static_cast<std::uint32_t>(i)}));
  }
}

TEST(MultiResGrid, FoldingDoesNotFoldTheLevelInUse) {
  NodeGridConfig c = folding_config(true);
  c.density_threshold = 1e9;  // no level is dense enough: the coarsest is used
  MultiResGrid g(constant(2, 0), constant(2, 100), c, 1.0, true, true);
  for (int i = 0; i < 16; ++i) {
    ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(i), point({i + 0.5, 0.5}), nullptr));
    MemoryCost cost;
    EXPECT_EQ(g.select_level(&cost), 0);
    EXPECT_EQ(g.selected_level(), 2);
  }
  EXPECT_EQ(g.levels(), 3);
}

// A folded level's Linked Memory chunks go back to the shared pool.
TEST(MultiResGrid, FoldingReleasesTheFoldedLevelsChunks) {
  NodeGridConfig c;
  c.levels = 2;
  c.finest_cell = 1;
  c.entries = 4;
  c.fold_load = 0.25;
  c.density_threshold = 1e-6;
  c.local_capacity = 1;
  c.chunk_capacity = 1;
  c.linked_chunks = 10;
  MultiResGrid g(constant(2, 0), constant(2, 100), c, 1.0, true, true);
  // Six nodes in one cell at both levels: 5 overflow chunks per level, the whole pool.
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(i), point({0.5 + 0.01 * i, 0.5}), nullptr));
  }
  EXPECT_FALSE(g.insert(6, point({0.5, 0.6}), nullptr));  // level 0 needs a sixth chunk
  MultiResGrid h(constant(2, 0), constant(2, 100), c, 1.0, true, true);
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(h.insert(static_cast<std::uint32_t>(i), point({0.5 + 0.01 * i, 0.5}), nullptr));
  }
  MemoryCost cost;
  ASSERT_EQ(h.select_level(&cost), 1);
  ASSERT_EQ(h.levels(), 1);
  // Level 1's five chunks are free again: five more nodes fit, then the pool is full.
  for (int i = 6; i < 11; ++i) {
    EXPECT_TRUE(h.insert(static_cast<std::uint32_t>(i), point({0.5, 0.5 + 0.01 * i}), nullptr))
        << i;
  }
  EXPECT_FALSE(h.insert(11, point({0.5, 0.9}), nullptr));
  GridLookup out;
  h.nearest_candidates(point({0.5, 0.5}), out);
  EXPECT_EQ(out.candidates, (Ids{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
}

// ---------------------------------------------------------------------------------------------
// Dense storage

TEST(MultiResGrid, DenseGivesTheSameCandidatesAsHashed) {
  NodeGridConfig c;
  c.entries = 4096;
  MultiResGrid hashed(constant(3, 0), constant(3, 40), c, 1.0, true, true);
  MultiResGrid dense(constant(3, 0), constant(3, 40), c, 1.0, true, false);
  Rng rng(21);
  std::vector<Config> nodes;
  GridLookup a, b;
  std::set<int> levels_seen;
  int compared = 0;
  for (int n = 0; n < 3000; ++n) {
    Config q(3);
    if (nodes.empty() || rng.uniform() < 0.05) {
      q = point({rng.uniform(0, 40), rng.uniform(0, 40), rng.uniform(0, 40)});
    } else {
      q = nodes[static_cast<std::size_t>(rng.below(nodes.size()))];
      for (int i = 0; i < 3; ++i) q[i] = std::clamp(q[i] + rng.uniform(-2, 2), 0.0, 40.0);
    }
    nodes.push_back(q);
    std::vector<CellAccess> ah, ad;
    ASSERT_TRUE(hashed.insert(static_cast<std::uint32_t>(n), q, &ah));
    ASSERT_TRUE(dense.insert(static_cast<std::uint32_t>(n), q, &ad));
    ASSERT_EQ(ah.size(), ad.size());
    if (n % 30 != 0) continue;
    MemoryCost fh, fd;
    ASSERT_EQ(hashed.select_level(&fh), 0);
    ASSERT_EQ(dense.select_level(&fd), 0);
    ASSERT_EQ(hashed.selected_level(), dense.selected_level());
    levels_seen.insert(hashed.selected_level());
    for (int k = 0; k < 5; ++k) {
      const Config x = point({rng.uniform(-5, 45), rng.uniform(-5, 45), rng.uniform(-5, 45)});
      hashed.nearest_candidates(x, a);
      dense.nearest_candidates(x, b);
      ASSERT_EQ(a.candidates, b.candidates);
      ASSERT_EQ(a.hit, b.hit);
      ASSERT_EQ(a.accesses.size(), b.accesses.size());
      for (std::size_t i = 0; i < a.accesses.size(); ++i) {
        ASSERT_EQ(a.accesses[i].found, b.accesses[i].found);
        ASSERT_EQ(b.accesses[i].cost.probes, 1);  // dense: one access per cell
      }
      const double r = rng.uniform(0, 5);
      hashed.range_candidates(x, r, a);
      dense.range_candidates(x, r, b);
      ASSERT_EQ(a.candidates, b.candidates);
      ASSERT_EQ(a.accesses.size(), b.accesses.size());
      ++compared;
    }
  }
  EXPECT_EQ(levels_seen.size(), 3u);
  EXPECT_GT(compared, 400);
  EXPECT_GT(hashed.load_factor(), 0);
  EXPECT_DOUBLE_EQ(dense.load_factor(), 1.0);
}

TEST(MultiResGrid, HashedFootprintIsFarBelowDense) {
  NodeGridConfig c;
  const MultiResGrid arm(constant(7, -3.1), constant(7, 3.1), c, 0.1, true, true);
  EXPECT_LT(arm.hashed_kb(), arm.dense_kb() / 100);
}

}  // namespace
}  // namespace scalempa
