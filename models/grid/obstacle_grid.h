#pragma once
// The obstacle hash grid (Sec. III-A): the 3D workspace cut into cells about the size of the
// robot's OBBs; each obstacle's ID is stored in every cell its AABB overlaps. A robot OBB's
// candidates are the obstacles of the cells its AABB overlaps.
#include <memory>
#include <vector>

#include "models/config/planner_config.h"
#include "models/geometry/obb.h"
#include "models/grid/cell_store.h"
#include "models/grid/multires_grid.h"
#include "models/robot/robot.h"
#include "models/util/deadline.h"

namespace scalempa {

// Most cells one lookup enumerates before it turns to the list of occupied cells.
inline constexpr double kEnumerationBudget = 1 << 16;

class ObstacleGrid {
 public:
  // Building stops at `deadline` (the task's time limit): timed_out() is then true and ok() false.
  ObstacleGrid(const std::vector<Obb>& obstacles, const ObstacleGridConfig& config, double cell,
               bool hashing, const Deadline& deadline = {});

  // False if the Grid or Linked Memory filled up while the obstacles were stored, or the
  // deadline passed first.
  bool ok() const { return ok_; }
  bool timed_out() const { return timed_out_; }
  double cell() const { return cell_; }
  // The cells `box` overlaps within the obstacles' bounding box (cells outside it are empty), x
  // fastest. A box over more than kEnumerationBudget cells gets only its occupied cells, in the
  // same order: the same obstacles, without a walk over millions of empty cells.
  void cells_of(const Aabb& box, std::vector<CellKey>& out) const;
  // The same for an OBB under the configured cell test (ObstacleGridConfig::cell_test): its
  // AABB's cells, less those its own axes separate from it with cell_test "obb". Returns how many
  // of its AABB's cells it examined (the cell generator tests each one).
  std::int64_t cells_of(const Obb& box, std::vector<CellKey>& out) const;
  // Looks one cell up, appending its obstacle IDs.
  CellAccess read(const CellKey& cell, std::vector<std::uint32_t>& out) const;

  double load_factor() const { return store_->load_factor(); }
  double hashed_kb() const;
  double dense_kb() const;  // one entry per cell of the obstacles' bounding box

 private:
  ObstacleGridConfig config_;
  double cell_;
  std::unique_ptr<LinkedMemory> linked_;
  std::unique_ptr<CellStore> store_;
  // Calls f(cell) for each cell cells_of(box) gives, in its order.
  template <class F>
  void for_each_cell_of(const Aabb& box, F&& f) const;

  Aabb bounds_;
  CellKey lo_all_, hi_all_;        // bounds_'s cells
  std::vector<CellKey> occupied_;  // every cell holding an obstacle, z slowest, x fastest
  bool obb_test_;
  bool ok_ = true;
  bool timed_out_ = false;
};

// What storing obstacles at a cell side takes, known before a grid is built: the cells of their
// bounding box (the entries of the dense grid, one per cell) and the sum of the cells of each
// one's AABB (what the constructor visits, and an upper bound on the IDs it stores).
struct ObstacleGridExtent {
  double bounding_cells = 0;
  double obstacle_cells = 0;
};
ObstacleGridExtent obstacle_grid_extent(const std::vector<Obb>& obstacles, double cell);

// The cell side: `config.cell` if set, otherwise (the paper, Sec. III-A: "approximately matching
// robot OBB dimensions"): the robot's OBB size (the largest full extent of its link OBBs at q = 0:
// the longest arm link's length, the drone's width), at least the mean obstacle's largest full
// extent, grown by steps of 1.25 until the cells of the obstacles' AABBs take at most half of the
// Grid Memory's entries, so large obstacles and a small memory still fit.
double obstacle_cell_side(const Robot& robot, const std::vector<Obb>& obstacles,
                          const ObstacleGridConfig& config);

// The "obb" cell test: false only if one of the box's own axes separates it from a cube cell
// (conservative: a cell the box touches is never rejected; the world axes are the caller's,
// through the box's AABB). Set up once per box, then asked per cell.
class ObbCellTest {
 public:
  ObbCellTest(const Obb& box, double side);
  bool meets(const CellKey& cell) const;

 private:
  Vec3 center_;
  Vec3 axis_[3];
  double reach_[3];
  double side_;
};

}  // namespace scalempa
