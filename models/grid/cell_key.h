#pragma once
// Integer cell coordinates of a grid in up to kMaxDof dimensions, and the paper's hash
// h = (sum x_i * p_i) mod M.
#include <array>
#include <cstdint>
#include <cstdlib>

#include "models/geometry/types.h"

namespace scalempa {

struct CellKey {
  std::array<std::int32_t, kMaxDof> c{};
  int dims = 0;

  bool operator==(const CellKey& o) const {
    if (dims != o.dims) return false;
    for (int i = 0; i < dims; ++i)
      if (c[static_cast<std::size_t>(i)] != o.c[static_cast<std::size_t>(i)]) return false;
    return true;
  }
  std::int32_t& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
  std::int32_t operator[](int i) const { return c[static_cast<std::size_t>(i)]; }
};

// Large primes, one per dimension (Teschner et al.'s three, with 19349663 -- not prime -- replaced
// by the prime 19349669, then primes from the classic hash-table size list).
constexpr std::array<std::uint64_t, kMaxDof> kHashPrimes = {73856093ull,  19349669ull, 83492791ull,
                                                            25165843ull,  50331653ull, 100663319ull,
                                                            201326611ull, 402653189ull};

// (sum x_i p_i) mod m, in 64-bit wrap-around arithmetic (negative coordinates are fine).
inline std::uint64_t cell_hash(const CellKey& k, std::uint64_t m) {
  std::uint64_t h = 0;
  for (int i = 0; i < k.dims; ++i) {
    h += static_cast<std::uint64_t>(static_cast<std::int64_t>(k[i])) *
         kHashPrimes[static_cast<std::size_t>(i)];
  }
  return h % m;
}

// The cell of point p in a grid of cell size `cell` anchored at `origin`.
inline CellKey cell_of(const Config& p, const Config& origin, double cell) {
  CellKey k;
  k.dims = static_cast<int>(p.size());
  for (int i = 0; i < k.dims; ++i) {
    k[i] = static_cast<std::int32_t>(std::floor((p[i] - origin[i]) / cell));
  }
  return k;
}

// The Manhattan distance between two cells, in cells.
inline int manhattan(const CellKey& a, const CellKey& b) {
  int d = 0;
  for (int i = 0; i < a.dims; ++i) d += std::abs(a[i] - b[i]);
  return d;
}

}  // namespace scalempa
