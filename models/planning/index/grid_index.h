#pragma once
// Grid-based neighbour search (Sec. III-A, IV-A) over the multi-resolution node grid: the nearest
// node among the candidates of the hit cell or first non-empty ring (approximate by design), and
// the neighbourhood from the cells overlapping the r-box.
#include <cstdint>
#include <deque>

#include "models/grid/multires_grid.h"
#include "models/planning/neighbor_index.h"
#include "models/robot/robot.h"

namespace scalempa {

class GridIndex : public NeighborIndex {
 public:
  GridIndex(const ExplorationTree& tree, const Robot& robot, const PlannerConfig& config);

  bool insert(int id, PlanStats& stats) override;
  // Against the grid as it stands: the software planner queries a batch right after it begins,
  // before anything newer is inserted, so that is the latest batch's view; or it replays one.
  int nearest(const Config& q, PlanStats& stats) override;
  void near(const Config& q, double r, std::vector<int>& out, PlanStats& stats) override;
  // The same for a given batch's view (the accelerator model, whose batches overlap).
  int nearest(const Config& q, const GridView& view, PlanStats& stats);
  void near(const Config& q, double r, const GridView& view, std::vector<int>& out,
            PlanStats& stats);
  // Selects the level for the next batch (never folding a level a batch in flight, one of the
  // speculation_depth - 1 before it, still looks up) and keeps the batch's view.
  void begin_batch(PlanStats& stats) override;
  // The view of batch `batch` (batches are numbered by begin_batch calls, from 0); only the
  // last speculation_depth batches are kept, the ones that can still be in flight.
  const GridView& batch_view(std::int64_t batch) const;
  void replay_batch(std::int64_t batch) override;
  void finish(PlanStats& stats) const override;

  const MultiResGrid& grid() const { return grid_; }
  // What the last query or insertion read and wrote (for the accelerator model's timing).
  const GridLookup& last_lookup() const { return lookup_; }
  const std::vector<CellAccess>& last_insert() const { return accesses_; }
  // What the last begin_batch's folding re-hashed (entries read and probed, chunks read and
  // written); zero if it folded nothing.
  const MemoryCost& last_fold() const { return fold_; }

 private:
  void record(const GridLookup& lookup, PlanStats& stats) const;

  const ExplorationTree& tree_;
  MultiResGrid grid_;
  GridLookup lookup_;
  std::vector<CellAccess> accesses_;
  MemoryCost fold_;
  int depth_;                   // speculation depth D: batches in flight at once
  std::deque<GridView> views_;  // of batches first_view_ .. first_view_ + size - 1
  std::int64_t first_view_ = 0;
};

// The nearest of `candidates` to q (ties: the lowest id). Shared with the accelerator model.
int nearest_of(const ExplorationTree& tree, const std::vector<std::uint32_t>& candidates,
               const Config& q);

}  // namespace scalempa
