#pragma once
// No index at all: every query scans every node (the ablation baseline, and RTRBench's CPU RRT*).
#include "models/planning/neighbor_index.h"

namespace scalempa {

class BruteForceIndex : public NeighborIndex {
 public:
  explicit BruteForceIndex(const ExplorationTree& tree) : tree_(tree) {}
  bool insert(int, PlanStats&) override { return true; }
  int nearest(const Config& q, PlanStats& stats) override {
    return nearest(q, tree_.size(), stats);
  }
  void near(const Config& q, double r, std::vector<int>& out, PlanStats& stats) override {
    near(q, r, tree_.size(), out, stats);
  }
  // The same over nodes 0 .. visible - 1 only: a speculative batch's view of the tree (the
  // accelerator model's, whose batches overlap with the commits of earlier ones).
  int nearest(const Config& q, int visible, PlanStats& stats);
  void near(const Config& q, double r, int visible, std::vector<int>& out, PlanStats& stats);

 private:
  const ExplorationTree& tree_;
};

}  // namespace scalempa
