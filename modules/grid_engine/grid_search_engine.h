#pragma once
// The Multi-resolution Grid Search Engine (Sec. IV-A): the node counter, the AABB tracker and
// level selection, and the clamped lookup of cells in the Multi-resolution Hash-grid Memory. Its
// service is called by the Neighbor Search lanes and the tree-update logic from their own
// threads; each cell costs an address computation and the memory accesses of its probe sequence
// and overflow chain, so probe depth and port contention become time.
#include <vector>

#include "models/planning/index/grid_index.h"
#include "modules/grid_engine/grid_engine_if.h"
#include "plumbing/access_chains.h"

namespace scalempa {

class GridSearchEngine : public GridEngineIf {
 public:
  GridSearchEngine(sc_core::sc_module_name name, BuildContext& ctx);

  MemoryLink memory;  // the Multi-resolution Hash-grid Memory

  ModuleDesign inventory() const override;
  void begin_batch() override;
  // The grid's view is a register copy: no memory traffic.
  void replay_batch(std::int64_t batch) override { index().replay_batch(batch); }
  int nearest(const Config& q, std::int64_t batch, int* candidates, BallLookup* ball) override;
  void ball_lookup(const BallLookup& ball) override;
  std::vector<int> neighborhood(const Config& q, double r, std::int64_t batch,
                                int* candidates) override;
  bool insert(int id) override;

 private:
  GridIndex& index() { return memory.contents<GridIndex>(); }
  // `unlisted`: a nearest lookup's cells the host only counted (GridLookup::unlisted).
  void timed_accesses(const std::vector<CellAccess>& accesses, bool write,
                      const UnlistedCells& unlisted = {});

  ActionCounter::Id cell_address_ = 0, node_insert_ = 0, level_select_ = 0;
  ActionCounter::Id ball_bound_ = 0;         // declared only with nn_search ball
  int address_entry_ = 0, level_entry_ = 0;  // critical-path entries
  AccessChains chains_;                      // the call's chains (kept to reuse its storage)
};

}  // namespace scalempa
