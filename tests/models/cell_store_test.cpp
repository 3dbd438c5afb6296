// The cell stores: the dense store that stands for "hashing off" holds what the hash-grid store
// holds (hash_grid_test_util.h has the shared helpers).
#include <cstdint>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "hash_grid_test_util.h"
#include "models/grid/cell_key.h"
#include "models/grid/cell_store.h"
#include "models/util/rng.h"

namespace scalempa {
namespace {
using namespace hash_grid_test;

// ---------------------------------------------------------------------------------------------
// Dense store

TEST(CellStore, DenseAgreesWithHashOnContents) {
  Rng rng(3);
  LinkedMemory linked(1024, 4);
  HashCellStore hashed(4, 4096, 2, &linked);
  DenseCellStore dense;
  std::map<std::vector<int>, CellKey> keys;
  for (std::uint32_t id = 0; id < 3000; ++id) {
    const CellKey k = random_cell(rng, 4, 3);
    ASSERT_EQ(hashed.insert(k, id, nullptr), InsertStatus::kOk);
    MemoryCost dc;
    ASSERT_EQ(dense.insert(k, id, &dc), InsertStatus::kOk);
    EXPECT_EQ(dc.probes, 1);
    keys[coords(k)] = k;
  }
  EXPECT_EQ(hashed.occupied(), dense.occupied());
  EXPECT_EQ(dense.occupied(), static_cast<int>(keys.size()));
  for (const auto& [c, k] : keys) {
    const int hh = hashed.find(k, nullptr);
    MemoryCost dc;
    const int dh = dense.find(k, &dc);
    ASSERT_GE(hh, 0);
    ASSERT_GE(dh, 0);
    EXPECT_EQ(dc.probes, 1);  // a dense grid is indexed directly
    EXPECT_EQ(hashed.count(hh), dense.count(dh));
    std::vector<std::uint32_t> a, b;
    hashed.ids(hh, a, nullptr);
    dense.ids(dh, b, nullptr);
    EXPECT_EQ(a, b);
  }
  for (int i = 0; i < 500; ++i) {
    const CellKey k = random_cell(rng, 4, 10);
    if (keys.count(coords(k))) continue;
    EXPECT_EQ(hashed.find(k, nullptr), -1);
    EXPECT_EQ(dense.find(k, nullptr), -1);
  }
  // The dense store is unbounded and has nothing to resize.
  EXPECT_EQ(dense.resize(1, nullptr), InsertStatus::kOk);
  EXPECT_EQ(dense.occupied(), static_cast<int>(keys.size()));
}

}  // namespace
}  // namespace scalempa
