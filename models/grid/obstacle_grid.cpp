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

}  // namespace

double default_obstacle_cell(const Robot& robot, const std::vector<Obb>& obstacles) {
  // A link box's size is its middle full extent: its thickness for a long arm link, its width
  // for the drone's body.
  double robot_size = 0;
  for (const Obb& b : robot.link_obbs(Config::Zero(robot.dof()))) {
    Vec3 e = 2 * b.half_extents;
    std::sort(e.data(), e.data() + 3);
    robot_size = std::max(robot_size, e[1]);
  }
  double obstacle_size = 0;
  for (const Obb& o : obstacles) obstacle_size += 2 * o.half_extents.maxCoeff();
  if (!obstacles.empty()) obstacle_size /= static_cast<double>(obstacles.size());
  return std::max(robot_size, obstacle_size);
}

ObstacleGrid::ObstacleGrid(const std::vector<Obb>& obstacles, const ObstacleGridConfig& config,
                           double cell, bool hashing)
    : config_(config), cell_(cell) {
  linked_ = std::make_unique<LinkedMemory>(config.linked_chunks, config.chunk_capacity);
  if (hashing) {
    store_ =
        std::make_unique<HashCellStore>(3, config.entries, config.local_capacity, linked_.get());
  } else {
    store_ = std::make_unique<DenseCellStore>();
  }
  // Cells are visited one at a time, so a huge obstacle fills the memory (ok() false) rather than
  // a list of its cells.
  for (std::size_t k = 0; k < obstacles.size() && ok_; ++k) {
    const Aabb box = obstacles[k].aabb();
    bounds_ = k == 0 ? box : Aabb{bounds_.min.cwiseMin(box.min), bounds_.max.cwiseMax(box.max)};
    for_each_cell(cell3(box.min, cell_), cell3(box.max, cell_), [&](const CellKey& c) {
      if (store_->insert(c, static_cast<std::uint32_t>(k), nullptr) != InsertStatus::kOk) {
        ok_ = false;
      } else {
        occupied_.push_back(c);
      }
      return ok_;
    });
  }
  std::sort(occupied_.begin(), occupied_.end(), enumeration_order);
  occupied_.erase(std::unique(occupied_.begin(), occupied_.end()), occupied_.end());
}

void ObstacleGrid::cells_of(const Aabb& box, std::vector<CellKey>& out) const {
  if (occupied_.empty()) return;
  CellKey lo = cell3(box.min, cell_), hi = cell3(box.max, cell_);
  const CellKey lo_all = cell3(bounds_.min, cell_), hi_all = cell3(bounds_.max, cell_);
  double count = 1;
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::max(lo[i], lo_all[i]);
    hi[i] = std::min(hi[i], hi_all[i]);
    if (lo[i] > hi[i]) return;
    count *= static_cast<double>(hi[i]) - lo[i] + 1;
  }
  if (count <= kEnumerationBudget || count <= static_cast<double>(occupied_.size())) {
    for_each_cell(lo, hi, [&out](const CellKey& c) {
      out.push_back(c);
      return true;
    });
    return;
  }
  for (const CellKey& c : occupied_) {
    bool inside = true;
    for (int i = 0; i < 3 && inside; ++i) inside = c[i] >= lo[i] && c[i] <= hi[i];
    if (inside) out.push_back(c);
  }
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
