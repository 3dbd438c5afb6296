#pragma once
// The Tree Refinement Module and the tree-update logic. Neighbour lists arrive in any order and
// wait in a batch buffer (N entries); each candidate gets its parent (cost-to-come over X_near,
// then collision checks in cost order until one is free) and its speculative rewires (all gaining
// x_near checked at once, at most as many in flight as the response FIFO holds). When the whole
// batch is in, the tree-update logic commits it in sample order: node write, insertion into every
// grid level, the rewires that survive the commit protocol with their cost propagation, and the
// goal connection. Then the next batch may start: this module also paces the batches.
#include <deque>
#include <map>
#include <vector>

#include "modules/tree_refinement/tree_refinement_if.h"

namespace scalempa {

class TreeRefinementModule : public TreeRefinementIf {
 public:
  // `max_in_flight`: collision checks outstanding at once (0: as many as cc_responses holds).
  TreeRefinementModule(sc_core::sc_module_name name, BuildContext& ctx, int max_in_flight = 0);

  ModuleDesign inventory() const override;
  void start_task(TaskContext& task) override;
  const sc_core::sc_event& task_done() const override { return task_done_; }

 private:
  void input_thread();
  void control_thread();
  RefineMessage next_message();
  void refine(Candidate& c);
  void commit(std::vector<Candidate>& batch);
  // Collision checks through Collision Check; results in the order of `motions`.
  std::vector<bool> check(const std::vector<std::pair<Config, Config>>& motions);

  std::deque<RefineMessage> buffer_;
  sc_core::sc_event buffered_, task_start_, task_done_;
  std::map<int, bool> responses_;
  int next_tag_ = 0;
  int max_in_flight_;
  UnitActivity* unit_;
  UnitActivity* commit_unit_;
  ActionCounter::Id cost_add_, cost_compare_, cost_update_;
};

}  // namespace scalempa
