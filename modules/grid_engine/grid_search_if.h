#pragma once
// The service the Grid Search Engine offers the modules bound to it (Neighbor Search lanes and
// the tree-update logic): called in the caller's thread, each call takes the engine's and its
// memory's time before it returns.
#include <cstdint>
#include <vector>

#include <systemc>

#include "models/geometry/types.h"

namespace scalempa {

class GridSearchIf : public virtual sc_core::sc_interface {
 public:
  // Level selection at a batch start (and folding, whose re-insertion is memory traffic).
  virtual void begin_batch() = 0;
  // Batch `batch`'s front runs again (RrtKernel::revalidate): it now sees the grid as it stands.
  virtual void replay_batch(std::int64_t batch) = 0;
  // The nearest node to q as batch `batch` sees the grid (its level, and the nodes committed
  // before it began: batches overlap, see RrtKernel); `candidates` gets the number of nodes
  // found in the cells read, whose configurations the caller compares.
  virtual int nearest(const Config& q, std::int64_t batch, int* candidates) = 0;
  // Nodes within r of q, as batch `batch` sees the grid; `candidates` as above.
  virtual std::vector<int> neighborhood(const Config& q, double r, std::int64_t batch,
                                        int* candidates) = 0;
  // Inserts a committed node into every level; false if the memory is full.
  virtual bool insert(int id) = 0;
};

}  // namespace scalempa
