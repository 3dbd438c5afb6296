#include "models/planning/checker/grid_checker.h"

#include <algorithm>

#include "models/grid/cell_key.h"

namespace scalempa {
namespace {

constexpr std::size_t kCachedReads = 256;

}  // namespace

GridChecker::GridChecker(const Robot& robot, const std::vector<Obb>& obstacles,
                         const PlannerConfig& config, const Deadline& deadline)
    : CollisionChecker(robot, obstacles, config.resolution(), config.swept_margin, config.datapath),
      grid_(obstacles, config.obstacle_grid,
            obstacle_cell_side(robot, obstacles, config.obstacle_grid), config.features.hashing,
            deadline),
      reads_(kCachedReads),
      seen_(obstacles.size(), 0) {
  if (config.obstacle_grid.aabb_test)
    for (const Obb& o : obstacles) boxes_.push_back(o.aabb());
}

std::int64_t keep_aabb_meeting(const std::vector<Aabb>& obstacle_boxes, const Aabb& link,
                               std::vector<int>& candidates, std::size_t first) {
  const auto begin = candidates.begin() + static_cast<std::ptrdiff_t>(first);
  const std::int64_t tested = candidates.end() - begin;
  candidates.erase(
      std::remove_if(
          begin, candidates.end(),
          [&](int id) { return !obstacle_boxes[static_cast<std::size_t>(id)].overlaps(link); }),
      candidates.end());
  return tested;
}

const GridChecker::CachedRead& GridChecker::read(const CellKey& cell) {
  CachedRead& r = reads_[cell_hash(cell, kCachedReads)];
  if (!r.valid || !(r.cell == cell)) {
    r.ids.clear();
    r.access = grid_.read(cell, r.ids);
    r.cell = cell;
    r.valid = true;
  }
  return r;
}

void GridChecker::candidates(const Obb& box, std::vector<int>& out, PlanStats& stats) {
  ++stamp_;
  const std::size_t first = out.size();
  cells_.clear();
  grid_.cells_of(box, cells_);
  for (const CellKey& c : cells_) {
    const CachedRead& r = read(c);
    stats.obstacle_probe_depth.add(r.access.cost.probes);
    stats.linked_hops += r.access.cost.hops;
    for (std::uint32_t id : r.ids) {
      if (seen_[id] == stamp_) continue;  // the obstacle collector merges repeated IDs
      seen_[id] = stamp_;
      out.push_back(static_cast<int>(id));
    }
  }
  if (!boxes_.empty())
    stats.obstacle_box_tests += keep_aabb_meeting(boxes_, box.aabb(), out, first);
}

void GridChecker::finish(PlanStats& stats) const {
  stats.obstacle_load_factor = std::max(stats.obstacle_load_factor, grid_.load_factor());
  stats.memory_kb_hashed += grid_.hashed_kb();
  stats.memory_kb_dense += grid_.dense_kb();
}

}  // namespace scalempa
