// The hash-grid memory (Sec. IV-B), its capacity: local buffers overflowing into the shared
// Linked Memory pool of chunks, the full-memory statuses, resize/clear, and the pool's own
// allocation (hash_grid_test_util.h has the shared helpers).
#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hash_grid_test_util.h"
#include "models/grid/hash_grid.h"
#include "models/util/rng.h"

namespace scalempa {
namespace {
using namespace hash_grid_test;

// ---------------------------------------------------------------------------------------------
// Local buffer overflow into Linked Memory

TEST(HashGrid, OverflowGoesToLinkedChunksInInsertionOrder) {
  const int local = 4, chunk = 3;
  LinkedMemory linked(16, chunk);
  HashGrid grid(3, 16, local, &linked);
  const CellKey a = key({1, 2, 3});
  std::vector<std::uint32_t> expected;
  for (std::uint32_t n = 1; n <= 20; ++n) {
    const std::uint32_t id = 100 + n * 7;
    MemoryCost cost;
    ASSERT_EQ(grid.insert(a, id, &cost), InsertStatus::kOk);
    expected.push_back(id);
    const int overflow = std::max(0, static_cast<int>(n) - local);
    const int chunks = (overflow + chunk - 1) / chunk;
    // Writes: into the local buffer costs no hop; into a chunk one hop, plus one more to link a
    // new chunk behind an existing tail.
    if (static_cast<int>(n) <= local) {
      EXPECT_EQ(cost.hops, 0) << n;
    } else if ((overflow - 1) % chunk == 0 && chunks > 1) {
      EXPECT_EQ(cost.hops, 2) << n;
    } else {
      EXPECT_EQ(cost.hops, 1) << n;
    }
    EXPECT_EQ(linked.used(), chunks) << n;
    const int e = grid.find(a, nullptr);
    ASSERT_GE(e, 0);
    EXPECT_EQ(grid.count(e), static_cast<int>(n));
    MemoryCost read;
    EXPECT_EQ(ids_of(grid, e, &read), expected) << n;
    EXPECT_EQ(read.hops, chunks) << n;  // one hop per chunk in the chain
    EXPECT_EQ(read.probes, 0);
  }
  EXPECT_EQ(grid.occupied(), 1);
  EXPECT_EQ(linked.peak_used(), 6);  // 16 overflow IDs in chunks of 3
}

TEST(HashGrid, CellsShareTheLinkedMemoryPool) {
  LinkedMemory linked(8, 2);
  HashGrid g1(3, 8, 1, &linked), g2(2, 8, 1, &linked);
  for (std::uint32_t i = 0; i < 5; ++i) {  // 4 overflow IDs: 2 chunks each
    ASSERT_EQ(g1.insert(key({0, 0, 0}), i, nullptr), InsertStatus::kOk);
    ASSERT_EQ(g1.insert(key({5, 0, 0}), 10 + i, nullptr), InsertStatus::kOk);
    ASSERT_EQ(g2.insert(key({0, 0}), 20 + i, nullptr), InsertStatus::kOk);
  }
  EXPECT_EQ(linked.used(), 6);
  EXPECT_EQ(ids_of(g1, g1.find(key({0, 0, 0}), nullptr)),
            (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(ids_of(g1, g1.find(key({5, 0, 0}), nullptr)),
            (std::vector<std::uint32_t>{10, 11, 12, 13, 14}));
  EXPECT_EQ(ids_of(g2, g2.find(key({0, 0}), nullptr)),
            (std::vector<std::uint32_t>{20, 21, 22, 23, 24}));
}

// ---------------------------------------------------------------------------------------------
// Full memories

TEST(HashGrid, FullGridMemoryReturnsGridFullAndNeverOverwrites) {
  const int m = 8;
  LinkedMemory linked(4, 4);
  HashGrid grid(3, m, 2, &linked);
  Reference ref;
  std::map<std::vector<int>, CellKey> keys;
  for (int i = 0; i < m; ++i) {
    const CellKey k = key({i, -i, 3 * i});
    ASSERT_EQ(grid.insert(k, static_cast<std::uint32_t>(i), nullptr), InsertStatus::kOk);
    ref[coords(k)].push_back(static_cast<std::uint32_t>(i));
    keys[coords(k)] = k;
  }
  EXPECT_EQ(grid.occupied(), m);
  EXPECT_DOUBLE_EQ(grid.load_factor(), 1.0);
  for (int j = 0; j < 20; ++j) {
    MemoryCost cost;
    EXPECT_EQ(grid.insert(key({100 + j, 7, 7}), 999, &cost), InsertStatus::kGridFull);
    EXPECT_EQ(cost.probes, m);  // every entry was read, none matched
    EXPECT_EQ(cost.hops, 0);
  }
  expect_matches(grid, ref, keys);
  // An absent cell in a full table: the search reads every entry and gives up.
  MemoryCost miss;
  EXPECT_EQ(grid.find(key({55, 55, 55}), &miss), -1);
  EXPECT_EQ(miss.probes, m);
  // Existing cells still take IDs (in the local buffer, then Linked Memory).
  const CellKey k0 = key({0, 0, 0});
  ASSERT_EQ(grid.insert(k0, 500, nullptr), InsertStatus::kOk);
  ASSERT_EQ(grid.insert(k0, 501, nullptr), InsertStatus::kOk);
  ref[coords(k0)].push_back(500);
  ref[coords(k0)].push_back(501);
  expect_matches(grid, ref, keys);
}

TEST(HashGrid, FullLinkedMemoryReturnsLinkedFullAndKeepsTheData) {
  LinkedMemory linked(2, 2);
  HashGrid grid(3, 16, 2, &linked);
  const CellKey a = key({1, 1, 1}), b = key({2, 2, 2});
  for (std::uint32_t id = 0; id < 6; ++id)
    ASSERT_EQ(grid.insert(a, id, nullptr), InsertStatus::kOk);
  EXPECT_EQ(linked.used(), 2);
  MemoryCost cost;
  EXPECT_EQ(grid.insert(a, 6, &cost), InsertStatus::kLinkedFull);
  EXPECT_EQ(grid.insert(a, 7, nullptr), InsertStatus::kLinkedFull);
  const int e = grid.find(a, nullptr);
  EXPECT_EQ(grid.count(e), 6);
  EXPECT_EQ(ids_of(grid, e), (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  // Another cell still fits its local buffer, but cannot overflow.
  ASSERT_EQ(grid.insert(b, 10, nullptr), InsertStatus::kOk);
  ASSERT_EQ(grid.insert(b, 11, nullptr), InsertStatus::kOk);
  EXPECT_EQ(grid.insert(b, 12, nullptr), InsertStatus::kLinkedFull);
  EXPECT_EQ(ids_of(grid, grid.find(b, nullptr)), (std::vector<std::uint32_t>{10, 11}));
  EXPECT_EQ(ids_of(grid, e), (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(grid.occupied(), 2);
}

TEST(HashGrid, NoLinkedMemoryAtAll) {
  LinkedMemory linked(0, 4);
  HashGrid grid(3, 4, 1, &linked);
  ASSERT_EQ(grid.insert(key({0, 0, 0}), 1, nullptr), InsertStatus::kOk);
  EXPECT_EQ(grid.insert(key({0, 0, 0}), 2, nullptr), InsertStatus::kLinkedFull);
  EXPECT_EQ(ids_of(grid, grid.find(key({0, 0, 0}), nullptr)), (std::vector<std::uint32_t>{1}));
}

// ---------------------------------------------------------------------------------------------
// resize and clear

TEST(HashGrid, ResizeKeepsEveryIdAndShortensProbing) {
  Rng rng(5);
  LinkedMemory linked(512, 2);
  HashGrid grid(3, 128, 2, &linked);
  Reference ref;
  std::map<std::vector<int>, CellKey> keys;
  std::uint32_t id = 0;
  while (ref.size() < 112) {  // load factor 0.875
    const CellKey k = random_cell(rng, 3, 30);
    const int repeats = 1 + static_cast<int>(rng.below(6));  // some cells overflow
    for (int r = 0; r < repeats; ++r, ++id) {
      ASSERT_EQ(grid.insert(k, id, nullptr), InsertStatus::kOk);
      ref[coords(k)].push_back(id);
    }
    keys[coords(k)] = k;
  }
  const int chunks = linked.used();
  ASSERT_GT(chunks, 0);
  auto probes = [&]() {
    std::int64_t total = 0;
    for (const auto& [c, k] : keys) {
      MemoryCost cost;
      EXPECT_GE(grid.find(k, &cost), 0);
      total += cost.probes;
    }
    return total;
  };
  const std::int64_t before = probes();
  EXPECT_GT(before, static_cast<std::int64_t>(keys.size()));  // a loaded table probes

  MemoryCost resize_cost;
  ASSERT_EQ(grid.resize(2048, &resize_cost), InsertStatus::kOk);
  EXPECT_EQ(grid.entries(), 2048);
  EXPECT_EQ(linked.used(), chunks);  // the chains were rebuilt chunk for chunk
  expect_matches(grid, ref, keys);
  const std::int64_t after = probes();
  EXPECT_LT(after, before);
  EXPECT_LT(static_cast<double>(after) / static_cast<double>(keys.size()), 1.2);
  // Reading every entry and re-inserting every ID.
  EXPECT_GE(resize_cost.probes, static_cast<int>(keys.size() + id));
  EXPECT_GT(resize_cost.hops, 0);
  RecordProperty("mean_probes_before", std::to_string(static_cast<double>(before) / keys.size()));
  RecordProperty("mean_probes_after", std::to_string(static_cast<double>(after) / keys.size()));
  // The resized grid keeps working.
  ASSERT_EQ(grid.insert(key({1000, 1000, 1000}), 7777, nullptr), InsertStatus::kOk);
  EXPECT_EQ(ids_of(grid, grid.find(key({1000, 1000, 1000}), nullptr)),
            (std::vector<std::uint32_t>{7777}));
}

TEST(HashGrid, ClearReturnsChunksToThePool) {
  LinkedMemory linked(6, 2);
  HashGrid grid(3, 16, 1, &linked);
  for (std::uint32_t i = 0; i < 7; ++i)
    ASSERT_EQ(grid.insert(key({0, 1, 2}), i, nullptr), InsertStatus::kOk);
  for (std::uint32_t i = 0; i < 3; ++i)
    ASSERT_EQ(grid.insert(key({3, 4, 5}), i, nullptr), InsertStatus::kOk);
  EXPECT_EQ(linked.used(), 4);
  EXPECT_EQ(grid.occupied(), 2);
  grid.clear();
  EXPECT_EQ(linked.used(), 0);
  EXPECT_EQ(linked.peak_used(), 4);
  EXPECT_EQ(grid.occupied(), 0);
  EXPECT_EQ(grid.find(key({0, 1, 2}), nullptr), -1);
  EXPECT_EQ(grid.find(key({3, 4, 5}), nullptr), -1);
  // The whole pool is available again: one cell can now take 1 + 6 * 2 IDs.
  for (std::uint32_t i = 0; i < 13; ++i)
    ASSERT_EQ(grid.insert(key({9, 9, 9}), i, nullptr), InsertStatus::kOk);
  EXPECT_EQ(grid.insert(key({9, 9, 9}), 13, nullptr), InsertStatus::kLinkedFull);
  EXPECT_EQ(linked.used(), 6);
  EXPECT_EQ(ids_of(grid, grid.find(key({9, 9, 9}), nullptr)).size(), 13u);
}

TEST(LinkedMemory, AllocationIsDeterministicAndGrowable) {
  LinkedMemory linked(3, 4);
  EXPECT_EQ(linked.capacity(), 3);
  EXPECT_EQ(linked.allocate(), 0);
  EXPECT_EQ(linked.allocate(), 1);
  EXPECT_EQ(linked.allocate(), 2);
  EXPECT_EQ(linked.allocate(), -1);
  linked.grow(2);
  EXPECT_EQ(linked.capacity(), 5);
  EXPECT_EQ(linked.allocate(), 3);
  EXPECT_EQ(linked.allocate(), 4);
  EXPECT_EQ(linked.allocate(), -1);
  EXPECT_EQ(linked.used(), 5);
  linked.next(1) = 4;
  linked.release_chain(1);
  EXPECT_EQ(linked.used(), 3);
  EXPECT_EQ(linked.peak_used(), 5);
  const int a = linked.allocate(), b = linked.allocate();
  EXPECT_EQ(std::set<int>({a, b}), std::set<int>({1, 4}));
  EXPECT_EQ(linked.next(a), -1);
  EXPECT_EQ(linked.allocate(), -1);
  EXPECT_THROW(LinkedMemory(1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace scalempa
