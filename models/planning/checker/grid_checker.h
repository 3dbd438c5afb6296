#pragma once
// Grid-based collision checking (Sec. III-A): a robot OBB's SAT candidates are the obstacles
// stored in the obstacle-grid cells its AABB overlaps, each once.
#include "models/grid/obstacle_grid.h"
#include "models/planning/collision_checker.h"

namespace scalempa {

// The grid's AABB test (ObstacleGridConfig::aabb_test): drops from candidates[first..] every
// obstacle whose AABB (obstacle_boxes, by ID) misses `link`, keeping the order of the rest.
// Returns the boxes tested. The timed Collision Check applies it after its OBB load.
std::int64_t keep_aabb_meeting(const std::vector<Aabb>& obstacle_boxes, const Aabb& link,
                               std::vector<int>& candidates, std::size_t first = 0);

class GridChecker : public CollisionChecker {
 public:
  GridChecker(const Robot& robot, const std::vector<Obb>& obstacles, const PlannerConfig& config,
              const Deadline& deadline = {});

  bool ready() const override { return grid_.ok(); }
  bool timed_out() const override { return grid_.timed_out(); }
  void finish(PlanStats& stats) const override;
  const ObstacleGrid& grid() const { return grid_; }

 protected:
  void candidates(const Obb& box, std::vector<int>& out, PlanStats& stats) override;

 private:
  // A cell's read as the grid gave it. The grid never changes during a task, so recent reads
  // are kept, direct-mapped by cell, to spare the host the hash probes of a cell the last check
  // points read (a motion's check points mostly share cells); the probes are counted all the same.
  struct CachedRead {
    CellKey cell;
    CellAccess access;
    std::vector<std::uint32_t> ids;
    bool valid = false;
  };
  const CachedRead& read(const CellKey& cell);

  ObstacleGrid grid_;
  std::vector<CellKey> cells_;
  std::vector<CachedRead> reads_;
  std::vector<std::uint32_t> seen_;  // per obstacle: the query stamp that last collected it
  std::uint32_t stamp_ = 0;
  std::vector<Aabb> boxes_;  // the obstacles' AABBs, with ObstacleGridConfig::aabb_test
};

}  // namespace scalempa
