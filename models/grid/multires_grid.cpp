#include "models/grid/multires_grid.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace scalempa {

MultiResGrid::MultiResGrid(const Config& lower, const Config& upper, const NodeGridConfig& config,
                           double stride, bool multi_resolution, bool hashing)
    : lower_(lower),
      upper_(upper),
      config_(config),
      hashing_(hashing),
      range_finest_(config.range_level == "finest"),
      ball_(config.ball()),
      ball_finest_(config.nn_ball_level == "finest") {
  const int n = multi_resolution ? config.levels : 1;
  const int dims = static_cast<int>(lower.size());
  linked_ = std::make_unique<LinkedMemory>(config.linked_chunks, config.chunk_capacity);
  double cell = config.cell(stride);
  for (int l = 0; l < n; ++l) {
    Level level;
    level.cell = cell;
    if (hashing) {
      level.store = std::make_unique<HashCellStore>(dims, config.entries, config.local_capacity,
                                                    linked_.get());
    } else {
      level.store = std::make_unique<DenseCellStore>();
    }
    levels_.push_back(std::move(level));
    cell *= config.level_ratio;
  }
  configured_levels_ = n;
  active_ = n;
  selected_ = n - 1;
}

CellKey MultiResGrid::cell_at(const Config& q, int level) const {
  return cell_of(q, lower_, levels_[static_cast<std::size_t>(level)].cell);
}

double MultiResGrid::density(int level) const {
  double cells = 1;
  const CellKey lo = cell_at(box_min_, level), hi = cell_at(box_max_, level);
  for (int i = 0; i < lo.dims; ++i) cells *= static_cast<double>(hi[i] - lo[i] + 1);
  return nodes_ / cells;
}

int MultiResGrid::select_level(MemoryCost* fold_cost, int level_in_use) {
  int chosen = active_ - 1;
  if (nodes_ > 0) {
    for (int l = 0; l < active_; ++l) {
      if (density(l) >= config_.density_threshold) {
        chosen = l;
        break;
      }
    }
  }
  selected_ = chosen;
  if (!config_.folding || !hashing_) return 0;
  // Fold the coarsest level when the finest level runs short of entries and the coarsest is not
  // the one in use: its Grid Memory is worth more to the finest level.
  int folded = 0;
  while (active_ > 1 && chosen < active_ - 1 && level_in_use < active_ - 1 &&
         levels_[0].store->load_factor() >= config_.fold_load) {
    const int freed = levels_[static_cast<std::size_t>(active_ - 1)].store->entries();
    levels_.pop_back();
    --active_;
    ++folded;
    // The finest level only grows, so re-inserting cannot run out of Grid Memory; Linked Memory
    // chunks are reused one for one.
    levels_[0].store->resize(levels_[0].store->entries() + freed, fold_cost);
  }
  return folded;
}

GridView MultiResGrid::view() const {
  return {selected_, static_cast<std::uint32_t>(nodes_), box_min_, box_max_};
}

bool MultiResGrid::insert(std::uint32_t id, const Config& q, std::vector<CellAccess>* accesses) {
  for (int l = 0; l < active_; ++l) {
    CellAccess a;
    const InsertStatus s =
        levels_[static_cast<std::size_t>(l)].store->insert(cell_at(q, l), id, &a.cost);
    a.found = true;
    if (accesses) accesses->push_back(a);
    if (s != InsertStatus::kOk) return false;
  }
  if (ball_) {
    if (positions_.size() <= id) positions_.resize(id + 1);
    positions_[id] = q;
  }
  if (nodes_ == 0) {
    box_min_ = q;
    box_max_ = q;
  } else {
    box_min_ = box_min_.cwiseMin(q);
    box_max_ = box_max_.cwiseMax(q);
  }
  ++nodes_;
  return true;
}

void MultiResGrid::read_cell(const CellKey& cell, int level, std::uint32_t visible,
                             GridLookup& out) const {
  const CellStore& store = *levels_[static_cast<std::size_t>(level)].store;
  CellAccess a;
  const int h = store.find(cell, &a.cost);
  a.found = h >= 0;
  if (a.found) {
    const std::size_t first = out.candidates.size();
    store.ids(h, out.candidates, &a.cost);
    // Nodes committed after the view was taken are not the batch's to see.
    out.candidates.erase(
        std::remove_if(out.candidates.begin() + static_cast<std::ptrdiff_t>(first),
                       out.candidates.end(), [visible](std::uint32_t id) { return id >= visible; }),
        out.candidates.end());
  }
  out.accesses.push_back(a);
}

bool MultiResGrid::holds_visible(const CellKey& cell, int level, std::uint32_t visible) const {
  const CellStore& store = *levels_[static_cast<std::size_t>(level)].store;
  const int h = store.find(cell, nullptr);
  if (h < 0) return false;
  std::vector<std::uint32_t> ids;
  store.ids(h, ids, nullptr);
  return std::any_of(ids.begin(), ids.end(), [visible](std::uint32_t id) { return id < visible; });
}

void MultiResGrid::read_occupied(const std::vector<CellKey>& cells, int level,
                                 std::uint32_t visible, GridLookup& out) const {
  for (const CellKey& c : cells) read_cell(c, level, visible, out);
}

void MultiResGrid::nearest_candidates(const Config& q, const GridView& view,
                                      GridLookup& out) const {
  out.clear();
  const int ring = first_ring(q, view, out);
  if (!ball_ || out.candidates.empty()) return;
  const Config clamped = q.cwiseMax(view.box_min).cwiseMin(view.box_max);
  ball_search(q, view, ring, clamped, out);
}

int MultiResGrid::first_ring(const Config& q, const GridView& view, GridLookup& out) const {
  const int l = view.level;
  const std::uint32_t visible = view.visible;
  const Config clamped = q.cwiseMax(view.box_min).cwiseMin(view.box_max);
  const CellKey center = cell_at(clamped, l);
  const CellKey lo = cell_at(view.box_min, l), hi = cell_at(view.box_max, l);
  read_cell(center, l, visible, out);
  out.hit = !out.candidates.empty();
  if (out.hit) return 0;
  int max_ring = 0;
  for (int i = 0; i < center.dims; ++i) max_ring += std::max(center[i] - lo[i], hi[i] - center[i]);
  // Cells at exactly Manhattan distance k from `center`, inside [lo, hi], in lexicographic order
  // of their offsets. Stops early (`over`) once the budget of cells is spent.
  CellKey cell = center;
  bool over = false;
  std::function<void(int, int)> ring = [&](int dim, int remaining) {
    if (over) return;
    if (dim == center.dims - 1) {
      for (int sign : {-1, 1}) {
        const int c = center[dim] + sign * remaining;
        if (c >= lo[dim] && c <= hi[dim]) {
          cell[dim] = c;
          read_cell(cell, l, visible, out);
        }
        if (remaining == 0) break;
      }
      cell[dim] = center[dim];
      over = static_cast<std::int64_t>(out.accesses.size()) > kNodeEnumerationBudget;
      return;
    }
    for (int o = -remaining; o <= remaining && !over; ++o) {
      const int c = center[dim] + o;
      if (c < lo[dim] || c > hi[dim]) continue;
      cell[dim] = c;
      ring(dim + 1, remaining - std::abs(o));
    }
    cell[dim] = center[dim];
  };
  int enumerated_ring = 0;  // the ring the enumeration was in when it stopped
  for (int k = 1; k <= max_ring && out.candidates.empty() && !over; ++k) {
    enumerated_ring = k;
    ring(0, k);
  }
  if (!over) return enumerated_ring;
  // The first ring with nodes, from the occupied cells: those nearest to `center` in Manhattan
  // distance, in the ring's order (lexicographic in their offsets, as cell coordinates).
  std::vector<CellKey> cells;
  levels_[static_cast<std::size_t>(l)].store->occupied_cells(cells);
  // Only cells with a visible node count, as in the ring scan.
  std::vector<CellKey> seen;
  for (const CellKey& c : cells)
    if (holds_visible(c, l, visible)) seen.push_back(c);
  int nearest = std::numeric_limits<int>::max();
  for (const CellKey& c : seen) nearest = std::min(nearest, manhattan(c, center));
  if (seen.empty()) nearest = max_ring;  // nothing visible: every ring is scanned
  std::vector<CellKey> ring_cells;
  for (const CellKey& c : seen)
    if (manhattan(c, center) == nearest) ring_cells.push_back(c);
  std::sort(ring_cells.begin(), ring_cells.end(), [](const CellKey& a, const CellKey& b) {
    return std::lexicographical_compare(a.c.begin(), a.c.begin() + a.dims, b.c.begin(),
                                        b.c.begin() + b.dims);
  });
  // What the hardware probes: the query cell, every cell of rings 1 .. nearest inside the box
  // (it scans the whole first non-empty ring before it compares). The host listed the query
  // cell and the cells it enumerated of the rings before `nearest` (all misses: no visible
  // node); it reads the non-empty ring's occupied cells again below; the rest it counts.
  std::size_t kept = 1;
  if (enumerated_ring < nearest) {
    kept = out.accesses.size();
  } else {
    // The enumeration stopped inside ring `nearest`: keep only its rings before.
    const std::vector<std::int64_t> before = ring_cell_counts(center, lo, hi, nearest - 1);
    std::int64_t n = 1;
    for (std::int64_t c : before) n = std::min(kMaxProbedCells, n + c);
    kept = static_cast<std::size_t>(std::min<std::int64_t>(n, out.accesses.size()));
  }
  std::vector<CellAccess> listed(out.accesses.begin(),
                                 out.accesses.begin() + static_cast<std::ptrdiff_t>(kept));
  std::int64_t miss_probes = 0, miss_hops = 0;
  for (std::size_t i = 1; i < listed.size(); ++i) {
    miss_probes += listed[i].cost.probes;
    miss_hops += listed[i].cost.hops;
  }
  const auto misses = static_cast<std::int64_t>(listed.size()) - 1;
  std::int64_t total = 1;
  for (std::int64_t c : ring_cell_counts(center, lo, hi, nearest))
    total = std::min(kMaxProbedCells, total + c);
  out.clear();
  out.accesses = std::move(listed);
  read_occupied(ring_cells, l, visible, out);
  out.unlisted.cells = std::max<std::int64_t>(
      0, total - static_cast<std::int64_t>(kept) - static_cast<std::int64_t>(ring_cells.size()));
  if (misses > 0) {
    // The mean miss's cost, rounded up per cell count (a miss probes at least once).
    const long double u = static_cast<long double>(out.unlisted.cells);
    out.unlisted.probes = static_cast<std::int64_t>(std::ceil(u * miss_probes / misses));
    out.unlisted.hops = static_cast<std::int64_t>(std::ceil(u * miss_hops / misses));
  } else {
    out.unlisted.probes = out.unlisted.cells;
  }
  return nearest;
}

std::vector<std::int64_t> ring_cell_counts(const CellKey& center, const CellKey& lo,
                                           const CellKey& hi, int k) {
  if (k <= 0) return {};
  // ways[r]: offsets of the dimensions so far with |offsets| summing to r, inside the box. A
  // dimension with `near` cells on its nearer side and `far` on the other offers one offset of
  // each size 1 .. near on both sides, one of each size near+1 .. far: a convolution with a
  // step kernel, done with prefix sums (O(dims k)). Counts saturate at kMaxProbedCells, so the
  // sums stay exact in a long double.
  const auto n = static_cast<std::size_t>(k) + 1;
  const long double cap = static_cast<long double>(kMaxProbedCells);
  std::vector<long double> ways(n, 0), next(n), prefix(n + 1);
  ways[0] = 1;
  for (int i = 0; i < center.dims; ++i) {
    const long long below = center[i] - lo[i], above = hi[i] - center[i];
    const long long near = std::max(0LL, std::min(below, above));
    const long long far = std::max(0LL, std::max(below, above));
    prefix[0] = 0;
    for (std::size_t r = 0; r < n; ++r) prefix[r + 1] = prefix[r] + ways[r];
    // Sum of ways[r - a] for a in [from, to] (clipped to r - a >= 0).
    auto window = [&](long long r, long long from, long long to) -> long double {
      const long long top = r - from, bottom = std::max(0LL, r - to);
      if (top < bottom) return 0;
      return prefix[static_cast<std::size_t>(top) + 1] - prefix[static_cast<std::size_t>(bottom)];
    };
    for (std::size_t r = 0; r < n; ++r) {
      const auto rr = static_cast<long long>(r);
      const long double v = ways[r] + 2 * window(rr, 1, near) + window(rr, near + 1, far);
      next[r] = std::min(cap, v);
    }
    ways.swap(next);
  }
  std::vector<std::int64_t> out;
  for (std::size_t r = 1; r < n; ++r) out.push_back(static_cast<std::int64_t>(ways[r]));
  return out;
}

void MultiResGrid::range_candidates(const Config& q, double r, const GridView& view,
                                    GridLookup& out) const {
  out.clear();
  // Level 0 is never folded, so it is the finest active level of every view.
  const int l = range_finest_ ? 0 : view.level;
  const CellKey lo_box = cell_at(view.box_min, l), hi_box = cell_at(view.box_max, l);
  CellKey lo = cell_at(q - Config::Constant(q.size(), r), l);
  CellKey hi = cell_at(q + Config::Constant(q.size(), r), l);
  double count = 1;
  for (int i = 0; i < lo.dims; ++i) {
    lo[i] = std::max(lo[i], lo_box[i]);
    hi[i] = std::min(hi[i], hi_box[i]);
    if (lo[i] > hi[i]) return;  // the box misses the explored region: no node can be near
    count *= static_cast<double>(hi[i]) - lo[i] + 1;
  }
  const CellStore& store = *levels_[static_cast<std::size_t>(l)].store;
  if (count > kNodeEnumerationBudget && count > store.occupied()) {
    // The occupied cells inside [lo, hi], in the enumeration's order (dimension 0 fastest).
    std::vector<CellKey> cells, inside;
    store.occupied_cells(cells);
    for (const CellKey& c : cells) {
      bool in = true;
      for (int i = 0; i < c.dims && in; ++i) in = c[i] >= lo[i] && c[i] <= hi[i];
      if (in) inside.push_back(c);
    }
    std::sort(inside.begin(), inside.end(), [](const CellKey& a, const CellKey& b) {
      for (int i = a.dims - 1; i >= 0; --i) {
        if (a[i] != b[i]) return a[i] < b[i];
      }
      return false;
    });
    read_occupied(inside, l, view.visible, out);
    return;
  }
  CellKey cell = lo;
  for (;;) {
    read_cell(cell, l, view.visible, out);
    int i = 0;
    for (; i < cell.dims; ++i) {
      if (++cell[i] <= hi[i]) break;
      cell[i] = lo[i];
    }
    if (i == cell.dims) break;
  }
}

double MultiResGrid::load_factor() const {
  return levels_[0].store->load_factor();
}

double MultiResGrid::hashed_kb() const {
  const int dims = static_cast<int>(lower_.size());
  const double entry_bits =
      dims * kCoordBits + kCountBits + config_.local_capacity * kIdBits + kPointerBits;
  return static_cast<double>(config_.entries) * configured_levels_ * entry_bits / 8 / 1024 +
         linked_->size_kb();
}

double MultiResGrid::dense_kb() const {
  // A dense grid needs no tag: the entry's address is its cell.
  const double entry_bits = kCountBits + config_.local_capacity * kIdBits + kPointerBits;
  double kb = linked_->size_kb();
  double cell = levels_[0].cell;
  for (int l = 0; l < configured_levels_; ++l) {
    double cells = 1;
    for (int i = 0; i < lower_.size(); ++i) cells *= std::ceil((upper_[i] - lower_[i]) / cell);
    kb += cells * entry_bits / 8 / 1024;
    cell *= config_.level_ratio;
  }
  return kb;
}

}  // namespace scalempa
