#pragma once
// The shared part of the multi-resolution node grid tests (multires_grid_levels_test.cpp,
// multires_grid_candidates_test.cpp, multires_grid_storage_test.cpp): building configurations,
// and a reference that computes the expected nearest candidates from the node positions alone
// (cells by floor, rings by enumerating the AABB's cells), not by the grid.
//
// A named namespace with inline definitions, so the three files share one copy.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "models/grid/multires_grid.h"

namespace scalempa::multires_grid_test {

using Cell = std::vector<int>;
using Ids = std::vector<std::uint32_t>;

inline Config point(std::initializer_list<double> v) {
  Config q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

inline Config constant(int dims, double v) {
  return Config::Constant(dims, v);
}

inline Ids sorted(Ids v) {
  std::sort(v.begin(), v.end());
  return v;
}

// The reference: node positions, the grid's anchor, and which level's cell to use.
struct Reference {
  Config lower;
  std::vector<Config> q;  // by id

  Cell cell_of(const Config& p, double cell) const {
    Cell c(static_cast<std::size_t>(p.size()));
    for (int i = 0; i < p.size(); ++i)
      c[static_cast<std::size_t>(i)] = static_cast<int>(std::floor((p[i] - lower[i]) / cell));
    return c;
  }
  Config box_min() const {
    Config m = q.front();
    for (const Config& p : q) m = m.cwiseMin(p);
    return m;
  }
  Config box_max() const {
    Config m = q.front();
    for (const Config& p : q) m = m.cwiseMax(p);
    return m;
  }
  std::map<Cell, Ids> cells(double cell) const {
    std::map<Cell, Ids> out;
    for (std::size_t id = 0; id < q.size(); ++id)
      out[cell_of(q[id], cell)].push_back(static_cast<std::uint32_t>(id));
    return out;
  }
};

inline int manhattan(const Cell& a, const Cell& b) {
  int d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

// Calls f(cell) for every cell of the box [lo, hi].
template <class F>
void for_each_cell(const Cell& lo, const Cell& hi, F&& f) {
  Cell c = lo;
  for (;;) {
    f(c);
    std::size_t i = 0;
    for (; i < c.size(); ++i) {
      if (++c[i] <= hi[i]) break;
      c[i] = lo[i];
    }
    if (i == c.size()) return;
  }
}

struct ExpectedNearest {
  bool hit = false;
  Ids candidates;  // sorted
  int accesses = 0;
};

inline ExpectedNearest expected_nearest(const Reference& ref, const Config& query, double cell) {
  ExpectedNearest e;
  const Config bmin = ref.box_min(), bmax = ref.box_max();
  const Config clamped = query.cwiseMax(bmin).cwiseMin(bmax);
  const Cell center = ref.cell_of(clamped, cell);
  const Cell lo = ref.cell_of(bmin, cell), hi = ref.cell_of(bmax, cell);
  const auto cells = ref.cells(cell);
  const auto it = cells.find(center);
  if (it != cells.end()) {
    e.hit = true;
    e.candidates = it->second;
    e.accesses = 1;
    return e;
  }
  int ring = -1;
  for (const auto& [c, ids] : cells) {
    const int d = manhattan(c, center);
    if (ring < 0 || d < ring) ring = d;
  }
  for (const auto& [c, ids] : cells) {
    if (manhattan(c, center) == ring)
      e.candidates.insert(e.candidates.end(), ids.begin(), ids.end());
  }
  std::sort(e.candidates.begin(), e.candidates.end());
  e.accesses = 1;
  for_each_cell(lo, hi, [&](const Cell& c) {
    const int d = manhattan(c, center);
    if (d >= 1 && d <= ring) ++e.accesses;
  });
  return e;
}

// A one-level grid of unit cells over [0, 10]^dims.
inline MultiResGrid unit_grid(int dims) {
  NodeGridConfig c;
  c.finest_cell = 1;
  return MultiResGrid(constant(dims, 0), constant(dims, 10), c, 1.0, /*multi_resolution=*/false,
                      /*hashing=*/true);
}

inline void add(MultiResGrid& g, Reference& ref, const Config& q) {
  ASSERT_TRUE(g.insert(static_cast<std::uint32_t>(ref.q.size()), q, nullptr));
  ref.q.push_back(q);
}

}  // namespace scalempa::multires_grid_test
