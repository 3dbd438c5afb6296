// The hash-grid memory (Sec. IV-B), finding cells: HashGrid's Grid Memory round trip against a
// std::map reference, cells told apart by their tag, linear probing, and the same costs for the
// same sequence (hash_grid_test_util.h has the shared helpers).
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "hash_grid_test_util.h"
#include "models/grid/cell_key.h"
#include "models/grid/hash_grid.h"
#include "models/util/rng.h"

namespace scalempa {
namespace {
using namespace hash_grid_test;

// Two distinct cells (and more) hashing to the same entry of an M-entry table.
std::vector<CellKey> colliding_cells(std::uint64_t m, std::uint64_t target, int dims,
                                     int how_many) {
  std::vector<CellKey> out;
  Rng rng(1234);
  std::set<std::vector<int>> seen;
  while (static_cast<int>(out.size()) < how_many) {
    const CellKey k = random_cell(rng, dims, 1000);
    if (cell_hash(k, m) == target && seen.insert(coords(k)).second) out.push_back(k);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Round trip against a std::map reference

class HashGridRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(HashGridRoundTrip, InsertThenFindMatchesAMapReference) {
  const int dims = GetParam();
  LinkedMemory linked(4096, 4);
  HashGrid grid(dims, 4096, 3, &linked);
  Rng rng(77 + static_cast<std::uint64_t>(dims));
  Reference ref;
  std::map<std::vector<int>, CellKey> keys;
  // 1500 distinct cells at most (small spread: many repeats, so many local-buffer overflows),
  // negative coordinates included.
  for (std::uint32_t id = 0; id < 6000; ++id) {
    const CellKey k = random_cell(rng, dims, dims == 3 ? 6 : 1);
    MemoryCost cost;
    ASSERT_EQ(grid.insert(k, id, &cost), InsertStatus::kOk) << "id " << id;
    EXPECT_GE(cost.probes, 1);
    ref[coords(k)].push_back(id);
    keys[coords(k)] = k;
  }
  ASSERT_GT(ref.size(), 500u);
  ASSERT_LT(ref.size(), 4096u);
  expect_matches(grid, ref, keys);
  // Some cells overflowed into Linked Memory.
  EXPECT_GT(linked.used(), 0);
  // Cells never inserted are not found.
  int absent = 0;
  for (int i = 0; i < 2000; ++i) {
    const CellKey k = random_cell(rng, dims, 50);
    if (ref.count(coords(k))) continue;
    ++absent;
    MemoryCost cost;
    EXPECT_EQ(grid.find(k, &cost), -1);
    EXPECT_GE(cost.probes, 1);
    EXPECT_EQ(cost.hops, 0);
  }
  EXPECT_GT(absent, 1000);
}

INSTANTIATE_TEST_SUITE_P(Dims, HashGridRoundTrip, ::testing::Values(3, 7));

TEST(HashGrid, CellsDifferingOnlyInDimensionCountAreDistinct) {
  LinkedMemory linked(4, 4);
  HashGrid grid(3, 64, 4, &linked);
  CellKey a = key({0, 0, 0});
  EXPECT_EQ(grid.insert(a, 1, nullptr), InsertStatus::kOk);
  EXPECT_EQ(grid.find(key({0, 0, 1}), nullptr), -1);
  EXPECT_EQ(grid.find(key({0, 0}), nullptr), -1);  // same hash, different tag
  EXPECT_GE(grid.find(a, nullptr), 0);
}

// ---------------------------------------------------------------------------------------------
// Linear probing

TEST(HashGrid, LinearProbingResolvesCollidingCells) {
  const std::uint64_t m = 64;
  const std::uint64_t h = 20;
  const std::vector<CellKey> c = colliding_cells(m, h, 3, 4);  // c[0..3] all hash to entry 20
  LinkedMemory linked(4, 4);
  HashGrid grid(3, static_cast<int>(m), 4, &linked);

  MemoryCost first, second;
  ASSERT_EQ(grid.insert(c[0], 10, &first), InsertStatus::kOk);
  ASSERT_EQ(grid.insert(c[1], 11, &second), InsertStatus::kOk);
  EXPECT_EQ(first.probes, 1);
  EXPECT_EQ(second.probes, 2);
  EXPECT_EQ(first.hops, 0);
  EXPECT_EQ(second.hops, 0);

  MemoryCost f0, f1;
  EXPECT_EQ(grid.find(c[0], &f0), static_cast<int>(h));
  EXPECT_EQ(grid.find(c[1], &f1), static_cast<int>(h + 1));  // the next entry (fixed step 1)
  EXPECT_EQ(f0.probes, 1);
  EXPECT_EQ(f1.probes, 2);

  // A colliding cell that is absent: entries h, h+1 are read and rejected by tag, h+2 is empty.
  MemoryCost miss;
  EXPECT_EQ(grid.find(c[2], &miss), -1);
  EXPECT_EQ(miss.probes, 3);

  // A cell hashing to h+1 (occupied by c[1]) probes on to h+2.
  const CellKey next = colliding_cells(m, h + 1, 3, 1)[0];
  MemoryCost nc;
  ASSERT_EQ(grid.insert(next, 12, &nc), InsertStatus::kOk);
  EXPECT_EQ(nc.probes, 2);
  // Now the run h..h+2 is full: an absent cell of hash h reads three tags and the empty h+3.
  MemoryCost miss2;
  EXPECT_EQ(grid.find(c[2], &miss2), -1);
  EXPECT_EQ(miss2.probes, 4);
  // Appending to an existing cell probes to its entry.
  MemoryCost again;
  ASSERT_EQ(grid.insert(c[1], 13, &again), InsertStatus::kOk);
  EXPECT_EQ(again.probes, 2);
  EXPECT_EQ(ids_of(grid, grid.find(c[1], nullptr)), (std::vector<std::uint32_t>{11, 13}));
  EXPECT_EQ(ids_of(grid, grid.find(c[0], nullptr)), (std::vector<std::uint32_t>{10}));
  EXPECT_EQ(grid.occupied(), 3);
}

TEST(HashGrid, LinearProbingWrapsAroundTheTable) {
  const std::uint64_t m = 32;
  const std::vector<CellKey> c = colliding_cells(m, m - 1, 3, 3);
  LinkedMemory linked(4, 4);
  HashGrid grid(3, static_cast<int>(m), 4, &linked);
  ASSERT_EQ(grid.insert(c[0], 0, nullptr), InsertStatus::kOk);
  MemoryCost cost;
  ASSERT_EQ(grid.insert(c[1], 1, &cost), InsertStatus::kOk);
  EXPECT_EQ(cost.probes, 2);
  EXPECT_EQ(grid.find(c[0], nullptr), static_cast<int>(m - 1));
  EXPECT_EQ(grid.find(c[1], nullptr), 0);  // wrapped
  MemoryCost miss;
  EXPECT_EQ(grid.find(c[2], &miss), -1);
  EXPECT_EQ(miss.probes, 3);  // m-1, 0, then the empty entry 1
}

// ---------------------------------------------------------------------------------------------
// Determinism

TEST(HashGrid, SameInsertSequenceGivesTheSameCosts) {
  auto run = [](std::vector<MemoryCost>& costs, std::vector<int>& entries) {
    LinkedMemory linked(256, 3);
    HashGrid grid(7, 600, 2, &linked);
    Rng rng(42);
    for (std::uint32_t id = 0; id < 400; ++id) {
      MemoryCost c;
      EXPECT_EQ(grid.insert(random_cell(rng, 7, 1), id, &c), InsertStatus::kOk);
      costs.push_back(c);
    }
    Rng q(43);
    for (int i = 0; i < 500; ++i) {
      MemoryCost c;
      entries.push_back(grid.find(random_cell(q, 7, 1), &c));
      if (entries.back() >= 0) ids_of(grid, entries.back(), &c);
      costs.push_back(c);
    }
  };
  std::vector<MemoryCost> a, b;
  std::vector<int> ea, eb;
  run(a, ea);
  run(b, eb);
  ASSERT_EQ(a.size(), b.size());
  int deep = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].probes, b[i].probes) << i;
    EXPECT_EQ(a[i].hops, b[i].hops) << i;
    deep += a[i].probes > 1;
  }
  EXPECT_EQ(ea, eb);
  EXPECT_GT(deep, 0);  // the sequence did probe
}

}  // namespace
}  // namespace scalempa
