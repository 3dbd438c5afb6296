#include "models/grid/obstacle_grid.h"

#include <algorithm>
#include <cmath>

namespace scalempa {
namespace {

// Cell coordinates are clamped to +-2^30: monotonic, so boxes that overlap still share cells and
// the filter stays conservative, and far-away coordinates cannot overflow the key.
CellKey cell3(const Vec3& p, double cell) {
  constexpr double kMax = 1 << 30;
  CellKey k;
  k.dims = 3;
  for (int i = 0; i < 3; ++i)
    k[i] = static_cast<std::int32_t>(std::clamp(std::floor(p[i] / cell), -kMax, kMax));
  return k;
}

// z slowest, x fastest: the order cells_of enumerates in.
bool enumeration_order(const CellKey& a, const CellKey& b) {
  for (int i = 2; i >= 0; --i) {
    if (a[i] != b[i]) return a[i] < b[i];
  }
  return false;
}

// Calls f(cell) for every cell of [lo, hi], x fastest, until f returns false.
template <class F>
void for_each_cell(const CellKey& lo, const CellKey& hi, F&& f) {
  CellKey c = lo;
  for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2])
    for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
      for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0])
        if (!f(c)) return;
}

// Cells visited between two looks at the deadline: a look costs a clock read, a cell a few
// nanoseconds to a hash insert.
constexpr std::int64_t kCellsPerDeadlineCheck = 1 << 14;

double cell_count(const CellKey& lo, const CellKey& hi) {
  double n = 1;
  for (int i = 0; i < 3; ++i) n *= static_cast<double>(hi[i]) - lo[i] + 1;
  return n;
}

}  // namespace

ObbCellTest::ObbCellTest(const Obb& box, double side) : center_(box.center), side_(side) {
  const double h = side / 2;
  for (int i = 0; i < 3; ++i) {
    axis_[i] = box.rotation.col(i);
    // A relative slack keeps rounding from rejecting a cell the box only just touches.
    reach_[i] = (box.half_extents[i] + h * axis_[i].cwiseAbs().sum()) * (1 + 1e-9) + 1e-12;
  }
}

bool ObbCellTest::meets(const CellKey& cell) const {
  constexpr int kClamped = 1 << 30;  // cell3's clamp: such a cell's extent is unknown
  for (int i = 0; i < 3; ++i)
    if (std::abs(cell[i]) >= kClamped) return true;
  const double h = side_ / 2;
  const Vec3 d = Vec3(cell[0] * side_ + h, cell[1] * side_ + h, cell[2] * side_ + h) - center_;
  for (int i = 0; i < 3; ++i)
    if (std::abs(axis_[i].dot(d)) > reach_[i]) return false;
  return true;
}

double obstacle_cell_side(const Robot& robot, const std::vector<Obb>& obstacles,
                          const ObstacleGridConfig& config) {
  if (config.cell > 0) return config.cell;
  // A link box's size is its largest full extent: a long arm link's length, the drone's width.
  // A link's AABB then spans at most two cells per axis, which bounds obstacle-cell generation;
  // the thickness, tried first, made a link span 14 cells on the arms and bound their runs on
  // cell generation.
  double cell = 0;
  for (const Obb& b : robot.link_obbs(Config::Zero(robot.dof())))
    cell = std::max(cell, 2 * b.half_extents.maxCoeff());
  if (obstacles.empty() || !(cell > 0)) return cell > 0 ? cell : 1;
  // Cells much smaller than the obstacles copy each obstacle into many cells and make a link's
  // cell generation long; the mean obstacle's largest full extent is the floor.
  double obstacle_size = 0;
  for (const Obb& o : obstacles) obstacle_size += 2 * o.half_extents.maxCoeff();
  cell = std::max(cell, obstacle_size / static_cast<double>(obstacles.size()));
  // Grow the cell until the obstacles' AABB cells (an upper bound on what they store) fill at
  // most kTargetLoad of the Grid Memory: beyond that, linear probes lengthen faster than finer
  // cells filter.
  constexpr double kTargetLoad = 0.5;
  const double budget = kTargetLoad * config.entries;
  // Past the obstacles' common extent every obstacle spans at most 8 cells, and growing no longer
  // helps (a memory too small for that fills up: ok() is false and the task ends).
  Aabb all = obstacles.front().aabb();
  for (const Obb& o : obstacles) all = all.merged(o.aabb());
  const double largest = (all.max - all.min).maxCoeff();
  for (; cell < largest; cell *= 1.25) {
    double cells = 0;
    for (const Obb& o : obstacles) {
      const Aabb box = o.aabb();
      const CellKey lo = cell3(box.min, cell), hi = cell3(box.max, cell);
      double n = 1;
      for (int i = 0; i < 3; ++i) n *= static_cast<double>(hi[i]) - lo[i] + 1;
      cells += n;
      if (cells > budget) break;
    }
    if (cells <= budget) return cell;
  }
  return cell;
}

ObstacleGridExtent obstacle_grid_extent(const std::vector<Obb>& obstacles, double cell) {
  ObstacleGridExtent e;
  if (obstacles.empty()) return e;
  Aabb all = obstacles.front().aabb();
  for (const Obb& o : obstacles) {
    const Aabb box = o.aabb();
    all = all.merged(box);
    e.obstacle_cells += cell_count(cell3(box.min, cell), cell3(box.max, cell));
  }
  e.bounding_cells = cell_count(cell3(all.min, cell), cell3(all.max, cell));
  return e;
}

ObstacleGrid::ObstacleGrid(const std::vector<Obb>& obstacles, const ObstacleGridConfig& config,
                           double cell, bool hashing, const Deadline& deadline)
    : config_(config), cell_(cell), obb_test_(config.cell_test == "obb") {
  linked_ = std::make_unique<LinkedMemory>(config.linked_chunks, config.chunk_capacity);
  if (hashing) {
    store_ =
        std::make_unique<HashCellStore>(3, config.entries, config.local_capacity, linked_.get());
  } else {
    store_ = std::make_unique<DenseCellStore>();
  }
  // Cells are visited one at a time, so a huge obstacle fills the memory (ok() false) rather than
  // a list of its cells; the deadline is looked at every kCellsPerDeadlineCheck cells, so cells
  // the OBB test rejects by the billion cannot run past the task's time limit either.
  std::int64_t visited = 0;
  for (std::size_t k = 0; k < obstacles.size() && ok_; ++k) {
    const Aabb box = obstacles[k].aabb();
    bounds_ = k == 0 ? box : bounds_.merged(box);
    const ObbCellTest test(obstacles[k], cell_);
    for_each_cell(cell3(box.min, cell_), cell3(box.max, cell_), [&](const CellKey& c) {
      if (++visited % kCellsPerDeadlineCheck == 0 && deadline.passed()) {
        timed_out_ = true;
        ok_ = false;
        return false;
      }
      if (obb_test_ && !test.meets(c)) return true;
      if (store_->insert(c, static_cast<std::uint32_t>(k), nullptr) != InsertStatus::kOk) {
        ok_ = false;
      } else {
        occupied_.push_back(c);
      }
      return ok_;
    });
  }
  lo_all_ = cell3(bounds_.min, cell_);
  hi_all_ = cell3(bounds_.max, cell_);
  std::sort(occupied_.begin(), occupied_.end(), enumeration_order);
  occupied_.erase(std::unique(occupied_.begin(), occupied_.end()), occupied_.end());
}

template <class F>
void ObstacleGrid::for_each_cell_of(const Aabb& box, F&& f) const {
  if (occupied_.empty()) return;
  CellKey lo = cell3(box.min, cell_), hi = cell3(box.max, cell_);
  double count = 1;
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::max(lo[i], lo_all_[i]);
    hi[i] = std::min(hi[i], hi_all_[i]);
    if (lo[i] > hi[i]) return;
    count *= static_cast<double>(hi[i]) - lo[i] + 1;
  }
  if (count <= kEnumerationBudget || count <= static_cast<double>(occupied_.size())) {
    for_each_cell(lo, hi, [&f](const CellKey& c) {
      f(c);
      return true;
    });
    return;
  }
  for (const CellKey& c : occupied_) {
    bool inside = true;
    for (int i = 0; i < 3 && inside; ++i) inside = c[i] >= lo[i] && c[i] <= hi[i];
    if (inside) f(c);
  }
}

void ObstacleGrid::cells_of(const Aabb& box, std::vector<CellKey>& out) const {
  for_each_cell_of(box, [&out](const CellKey& c) { out.push_back(c); });
}

std::int64_t ObstacleGrid::cells_of(const Obb& box, std::vector<CellKey>& out) const {
  std::int64_t examined = 0;
  // An axis-aligned box (the drone's, always) is its own AABB: every cell of its AABB meets it,
  // so the cell test would keep them all (its slack covers the floors' rounding).
  if (!obb_test_ || box.rotation == Mat3::Identity()) {
    for_each_cell_of(box.aabb(), [&](const CellKey& c) {
      ++examined;
      out.push_back(c);
    });
    return examined;
  }
  const ObbCellTest test(box, cell_);
  for_each_cell_of(box.aabb(), [&](const CellKey& c) {
    ++examined;
    if (test.meets(c)) out.push_back(c);
  });
  return examined;
}

CellAccess ObstacleGrid::read(const CellKey& cell, std::vector<std::uint32_t>& out) const {
  CellAccess a;
  const int h = store_->find(cell, &a.cost);
  a.found = h >= 0;
  if (a.found) store_->ids(h, out, &a.cost);
  return a;
}

double ObstacleGrid::hashed_kb() const {
  const double entry_bits =
      3 * kCoordBits + kCountBits + config_.local_capacity * kIdBits + kPointerBits;
  return config_.entries * entry_bits / 8 / 1024 + linked_->size_kb();
}

double ObstacleGrid::dense_kb() const {
  const double entry_bits = kCountBits + config_.local_capacity * kIdBits + kPointerBits;
  double cells = 1;
  const CellKey lo = cell3(bounds_.min, cell_), hi = cell3(bounds_.max, cell_);
  for (int i = 0; i < 3; ++i) cells *= static_cast<double>(hi[i]) - lo[i] + 1;
  return cells * entry_bits / 8 / 1024 + linked_->size_kb();
}

}  // namespace scalempa
