#pragma once
// The service the Grid Search Engine offers the modules bound to it (Neighbor Search lanes and
// the tree-update logic): called in the caller's thread, each call takes the engine's and its
// memory's time before it returns.
#include <cstdint>
#include <vector>

#include <systemc>

#include "models/geometry/types.h"
#include "models/grid/multires_grid.h"

namespace scalempa {

// A nearest lookup's ball phase (node_grid.nn_search "ball"), handed to the caller: its radius is
// the first ring's best distance, so it can begin only once the caller has compared those nodes.
struct BallLookup {
  std::vector<CellAccess> cells;  // the cells it reads, in order
  int candidates = 0;             // the nodes found in them, for the caller to compare
  std::int64_t bounds = 0;        // cell-to-query distance bounds computed
};

class GridSearchIf : public virtual sc_core::sc_interface {
 public:
  // Level selection at a batch start (and folding, whose re-insertion is memory traffic).
  virtual void begin_batch() = 0;
  // Batch `batch`'s front runs again (RrtKernel::revalidate): it now sees the grid as it stands.
  virtual void replay_batch(std::int64_t batch) = 0;
  // The nearest node to q as batch `batch` sees the grid (its level, and the nodes committed
  // before it began: batches overlap, see RrtKernel); `candidates` gets the number of nodes
  // found in the cells read, whose configurations the caller compares. Its time is the first
  // ring's; `ball` gets the ball phase (empty without one), which the caller times with
  // ball_lookup once it has compared the first ring's nodes.
  virtual int nearest(const Config& q, std::int64_t batch, int* candidates, BallLookup* ball) = 0;
  // The ball phase's cells: the address unit's bounds and addresses, and their memory accesses.
  virtual void ball_lookup(const BallLookup& ball) = 0;
  // Nodes within r of q, as batch `batch` sees the grid; `candidates` as above.
  virtual std::vector<int> neighborhood(const Config& q, double r, std::int64_t batch,
                                        int* candidates) = 0;
  // Inserts a committed node into every level; false if the memory is full.
  virtual bool insert(int id) = 0;
};

}  // namespace scalempa
