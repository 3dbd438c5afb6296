#pragma once
// Nearest-neighbour and neighbourhood search over the nodes of an exploration tree. Planners own
// one; its results may be approximate (the grid index is, by design).
#include <memory>
#include <string>
#include <vector>

#include "models/planning/exploration_tree.h"
#include "models/planning/plan_stats.h"

namespace scalempa {

class NeighborIndex {
 public:
  virtual ~NeighborIndex() = default;
  // Adds tree node `id`. Returns false if the index's memory is full (the task must stop).
  virtual bool insert(int id, PlanStats& stats) = 0;
  // The nearest node to q (by the index's own search); the tree is never empty here.
  virtual int nearest(const Config& q, PlanStats& stats) = 0;
  // Nodes within distance r of q, in increasing id order.
  virtual void near(const Config& q, double r, std::vector<int>& out, PlanStats& stats) = 0;
  // Called once per batch, before its queries (the grid index selects its level here).
  virtual void begin_batch(PlanStats& /*stats*/) {}
  // Batch `batch`'s front runs again (RrtKernel::revalidate): its view becomes the index as it
  // stands. The planner's queries always search the index as it stands.
  virtual void replay_batch(std::int64_t /*batch*/) {}
  // Final memory figures for the report.
  virtual void finish(PlanStats& /*stats*/) const {}
};

// An index that can search any prefix of the tree's nodes: a speculative batch's view, nodes
// 0 .. visible - 1, for the accelerator model, whose batches overlap with the commits of earlier
// ones. The planner's queries search the whole tree.
class PrefixSearchIndex : public NeighborIndex {
 public:
  explicit PrefixSearchIndex(const ExplorationTree& tree) : tree_(tree) {}
  int nearest(const Config& q, PlanStats& stats) override {
    return nearest(q, tree_.size(), stats);
  }
  void near(const Config& q, double r, std::vector<int>& out, PlanStats& stats) override {
    near(q, r, tree_.size(), out, stats);
  }
  virtual int nearest(const Config& q, int visible, PlanStats& stats) = 0;
  virtual void near(const Config& q, double r, int visible, std::vector<int>& out,
                    PlanStats& stats) = 0;

 protected:
  const ExplorationTree& tree_;
};

}  // namespace scalempa
