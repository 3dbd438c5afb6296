#pragma once
// The shared part of the hash-grid memory tests (hash_grid_lookup_test.cpp,
// hash_grid_memory_test.cpp, cell_store_test.cpp): cell keys, the IDs of an entry, and a
// std::map reference of the cells' contents.
//
// A named namespace with inline definitions, so the files share one copy.
#include <cstdint>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "models/grid/cell_key.h"
#include "models/grid/hash_grid.h"
#include "models/util/rng.h"

namespace scalempa::hash_grid_test {

inline CellKey key(std::initializer_list<int> coords) {
  CellKey k;
  k.dims = static_cast<int>(coords.size());
  int i = 0;
  for (int c : coords) k[i++] = c;
  return k;
}

inline CellKey random_cell(Rng& rng, int dims, int spread) {
  CellKey k;
  k.dims = dims;
  for (int i = 0; i < dims; ++i)
    k[i] = static_cast<int>(rng.below(2 * static_cast<std::uint64_t>(spread) + 1)) - spread;
  return k;
}

inline std::vector<int> coords(const CellKey& k) {
  return std::vector<int>(k.c.begin(), k.c.begin() + k.dims);
}

inline std::vector<std::uint32_t> ids_of(const HashGrid& g, int entry, MemoryCost* cost = nullptr) {
  std::vector<std::uint32_t> out;
  g.for_each_id(
      entry, [&out](std::uint32_t id) { out.push_back(id); }, cost);
  return out;
}

using Reference = std::map<std::vector<int>, std::vector<std::uint32_t>>;

// Every cell of the reference is found with exactly its IDs, in insertion order.
inline void expect_matches(const HashGrid& g, const Reference& ref,
                           const std::map<std::vector<int>, CellKey>& keys) {
  for (const auto& [c, ids] : ref) {
    const int e = g.find(keys.at(c), nullptr);
    ASSERT_GE(e, 0);
    EXPECT_EQ(g.count(e), static_cast<int>(ids.size()));
    EXPECT_EQ(ids_of(g, e), ids);
  }
  EXPECT_EQ(g.occupied(), static_cast<int>(ref.size()));
}

}  // namespace scalempa::hash_grid_test
