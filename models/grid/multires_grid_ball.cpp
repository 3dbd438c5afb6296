// The ball phase of a nearest lookup (node_grid.nn_search "ball", MultiResGrid::ball_search in
// multires_grid.h): after the first ring, the cells nearer to the query than the best node found.
#include "models/grid/multires_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace scalempa {

void MultiResGrid::ball_search(const Config& q, const GridView& view, int ring,
                               const Config& clamped, GridLookup& out) const {
  // Level 0 is never folded, so it is the finest active level of every view.
  const int l = ball_finest_ ? 0 : view.level;
  const double side = levels_[static_cast<std::size_t>(l)].cell;
  const double ring_side = levels_[static_cast<std::size_t>(view.level)].cell;
  const CellKey lo = cell_at(view.box_min, l), hi = cell_at(view.box_max, l);
  const CellKey center = cell_at(clamped, l);
  const CellKey ring_center = cell_at(clamped, view.level);
  const int dims = center.dims;
  // True if the first ring already read (or counted as empty) every node `cell` can hold: the
  // ring's level cells its box overlaps are all within `ring` of the ring's centre.
  const auto covered = [&](const CellKey& cell) {
    if (l == view.level) return manhattan(cell, ring_center) <= ring;
    int far = 0;
    for (int i = 0; i < dims; ++i) {
      const double a = cell[i] * side, b = (cell[i] + 1) * side;
      const int first = static_cast<int>(std::floor(a / ring_side));
      const int last = static_cast<int>(std::ceil(b / ring_side)) - 1;
      far += std::max(std::abs(first - ring_center[i]), std::abs(last - ring_center[i]));
      if (far > ring) return false;
    }
    return true;
  };
  BallPhase& ball = out.ball;
  ball.ran = true;
  ball.first_access = out.accesses.size();
  ball.first_candidate = out.candidates.size();
  double best = std::numeric_limits<double>::infinity();  // squared distances throughout
  const auto compare = [&](std::size_t from) {
    for (std::size_t i = from; i < out.candidates.size(); ++i)
      best = std::min(best, (positions_[out.candidates[i]] - q).squaredNorm());
  };
  compare(0);
  // The squared distance from q to the box of `cell`: per dimension, the gap to the cell's slab.
  const auto bound = [&](const CellKey& cell) {
    double b = 0;
    for (int i = 0; i < dims; ++i) {
      const double a = lower_[i] + cell[i] * side;
      const double g = std::max({0.0, a - q[i], q[i] - (a + side)});
      b += g * g;
    }
    ++ball.bounds;
    return b;
  };
  // An offset from `center` is reached from one parent only: the offset with its last non-zero
  // dimension one step nearer to 0. So its children step that dimension further out (same sign)
  // or start a later dimension at +-1; a child's box is never nearer than its parent's, and a
  // cell outside the explored box has every descendant outside it too.
  struct Entry {
    double bound;
    CellKey cell;
    int last;  // its last non-zero dimension (-1: the centre)
    int sign;
  };
  // The walk's queue, nearest entry last; ties in cell order, so the walk is deterministic.
  // Bounded as the hardware's is (nn_ball_queue entries): a push into a full queue drops its
  // farthest entry (or the pushed one, if that is the farthest).
  const auto farther = [](const Entry& a, const Entry& b) {
    if (a.bound != b.bound) return a.bound > b.bound;
    return std::lexicographical_compare(b.cell.c.begin(), b.cell.c.begin() + b.cell.dims,
                                        a.cell.c.begin(), a.cell.c.begin() + a.cell.dims);
  };
  std::vector<Entry> open;
  const auto capacity = static_cast<std::size_t>(config_.nn_ball_queue);
  const auto enqueue = [&](const Entry& e) {
    open.insert(std::upper_bound(open.begin(), open.end(), e, farther), e);
    if (open.size() > capacity) {
      open.erase(open.begin());
      ++ball.dropped;
    }
    ball.open_peak = std::max(ball.open_peak, static_cast<std::int64_t>(open.size()));
  };
  const auto push = [&](const CellKey& cell, int last, int sign) {
    if (cell[last] < lo[last] || cell[last] > hi[last]) return;
    const double b = bound(cell);
    if (b < best) enqueue({b, cell, last, sign});
  };
  enqueue({bound(center), center, -1, 0});
  int read = 0;
  std::int64_t popped = 0;
  while (!open.empty()) {
    const Entry e = open.back();
    open.pop_back();
    if (e.bound >= best) break;  // no unread cell can hold a nearer node
    if (++popped > kNodeEnumerationBudget) {
      ball.capped = true;  // a host bound, far beyond any cap a design would set
      break;
    }
    if (!covered(e.cell)) {
      if (read == config_.nn_ball_cells) {
        ball.capped = true;
        break;
      }
      const std::size_t first = out.candidates.size();
      read_cell(e.cell, l, view.visible, out);
      ++read;
      compare(first);
    }
    CellKey child = e.cell;
    if (e.last >= 0) {
      child[e.last] += e.sign;
      push(child, e.last, e.sign);
      child[e.last] = e.cell[e.last];
    }
    for (int j = e.last + 1; j < dims; ++j) {
      for (int sign : {-1, 1}) {
        child[j] = center[j] + sign;
        push(child, j, sign);
      }
      child[j] = e.cell[j];
    }
  }
}

}  // namespace scalempa
