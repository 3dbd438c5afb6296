#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/tree_refinement/tree_refinement_module.h"

#include <cmath>

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

TreeRefinementModule::TreeRefinementModule(sc_core::sc_module_name name, BuildContext& ctx,
                                           int max_in_flight)
    : TreeRefinementIf(name, ctx),
      max_in_flight_(max_in_flight > 0 ? max_in_flight : ctx.arch.fifos.cc_responses),
      unit_(ctx.unit("tr.refine", "tr_refine")),
      commit_unit_(ctx.unit("tr.update", "tr_update")) {
  // Cost-to-come and rewire-cost additions; the comparisons ordering parents and deciding
  // rewires (each reads a neighbour's ID and cost from the batch buffer); a descendant whose cost
  // a committed rewire changed.
  OperationCounts add, compare, update;
  add.additions = 1;
  add.buffer_bits_read = kIdBits + 32.0;
  compare.comparisons = 1;
  update.additions = 1;
  cost_add_ = actions_.declare("cost_adds", add);
  cost_compare_ = actions_.declare("cost_compares", compare);
  cost_update_ = actions_.declare("cost_updates", update);
  sc_core::sc_spawn([this] { input_thread(); }, "input");
  sc_core::sc_spawn([this] { control_thread(); }, "control");
}

ModuleDesign TreeRefinementModule::inventory() const {
  const int config_bits = ctx_.arch.max_dof * kWord;
  const int lc = ctx_.arch.memories.multires_hash_grid.local_capacity;
  const std::int64_t N = ctx_.planner.samples_per_batch;  // the batch buffer's candidates
  const int cost_units = ctx_.arch.tree_refinement.cost_units;
  ModuleDesign m{"tree_refinement", "cost units, batch buffer, tree-update logic", {}, {}, {}};
  m.parts.push_back({"cost adders", Primitive::kAdder, cost_units});
  m.parts.push_back({"cost comparators", Primitive::kComparator, cost_units});
  m.parts.push_back({"parent / cost registers", Primitive::kRegisterBit, 2 * 32 + kIdBits});
  // The batch buffer: N candidates, each x_new, x_nearest, its cost and its neighbour list
  // (2 x local_capacity IDs with their costs).
  m.parts.push_back({"batch buffer", Primitive::kFifoBit,
                     N * (config_bits + kIdBits + 32 + 2 * lc * (kIdBits + 32))});
  return m;
}

void TreeRefinementModule::start_task(TaskContext& t) {
  TreeRefinementIf::start_task(t);
  task_start_.notify(sc_core::SC_ZERO_TIME);
}

void TreeRefinementModule::input_thread() {
  for (;;) {
    buffer_.push_back(refinement->read());
    buffered_.notify(sc_core::SC_ZERO_TIME);
  }
}

RefineMessage TreeRefinementModule::next_message() {
  while (buffer_.empty()) sc_core::wait(buffered_);
  const RefineMessage m = buffer_.front();
  buffer_.pop_front();
  return m;
}

std::vector<bool> TreeRefinementModule::check(
    const std::vector<std::pair<Config, Config>>& motions) {
  const int credits = max_in_flight_;
  std::vector<int> tags;
  std::vector<bool> result(motions.size(), false);
  std::size_t issued = 0, done = 0;
  int outstanding = 0;
  while (done < motions.size()) {
    while (issued < motions.size() && outstanding < credits) {
      const int tag = next_tag_++;
      tags.push_back(tag);
      cc_requests->write({motions[issued].first, motions[issued].second, tag});
      ++issued;
      ++outstanding;
    }
    const MotionResponse r = cc_responses->read();
    responses_[r.tag] = r.free;
    --outstanding;
    while (done < motions.size() && responses_.count(tags[done])) {
      result[done] = responses_[tags[done]];
      responses_.erase(tags[done]);
      ++done;
    }
  }
  return result;
}

void TreeRefinementModule::refine(Candidate& c) {
  TaskContext& t = task();
  const std::int64_t t0 = ctx_.clock.now();
  const int k = static_cast<int>(c.near.size());
  const int width = ctx_.arch.tree_refinement.cost_units;
  // Costs of X_near from the Exploration Tree Memory, cost-to-come adds, and the ordering.
  tree_memory.access(ctx_.clock, 0, k, false, false);
  const int log_k = k > 1 ? static_cast<int>(std::ceil(std::log2(k))) : 1;
  // Cost-to-come and ordering; then per neighbour the rewire cost and its comparison.
  actions_.count(cost_add_, 2 * k);
  actions_.count(cost_compare_, static_cast<std::int64_t>(k) * log_k + k);
  unit_->work(ctx_.clock, 1 + (k + width - 1) / width + (k * log_k + width - 1) / width);
  // -> bool: a vector<bool> element is a proxy into the temporary vector.
  t.kernel.choose_parent(c, [this](const Config& a, const Config& b) -> bool {
    return check({{a, b}})[0];
  });
  const std::vector<int> gains = t.kernel.rewire_gains(c);
  unit_->work(ctx_.clock, 1 + (k + width - 1) / width);
  std::vector<std::pair<Config, Config>> motions;
  for (int id : gains) motions.emplace_back(c.x_new, t.kernel.tree().q(id));
  const std::vector<bool> free = check(motions);
  c.rewires.clear();
  for (std::size_t i = 0; i < gains.size(); ++i) {
    if (free[i]) c.rewires.push_back(gains[i]);
  }
  ctx_.trace.record("tree_refinement", "refine", "parent + rewire", t0, ctx_.clock.now(), c.index);
}

void TreeRefinementModule::commit(std::vector<Candidate>& batch) {
  TaskContext& t = task();
  const std::int64_t t0 = ctx_.clock.now();
  for (Candidate& c : batch) {
    if (!c.alive) continue;
    const int id = t.kernel.add_node(c);
    tree_memory.access(ctx_.clock, 0, 1, false, true);
    if (!engine->insert(id)) {
      t.kernel.report_memory_full();
      break;
    }
    const int updated = t.kernel.apply_rewires(c);
    actions_.count(cost_update_, updated);
    // Each rewire writes a parent pointer; each node whose cost changed is read and written.
    tree_memory.access(ctx_.clock, 0, static_cast<int>(c.rewires.size()) + 2 * updated, false,
                       true);
    commit_unit_->work(ctx_.clock, 1 + static_cast<std::int64_t>(c.rewires.size()));
    if (t.kernel.near_goal(c)) t.kernel.connect_goal(c, check({{c.x_new, t.task.goal}})[0]);
  }
  ctx_.trace.record("tree_refinement", "tree-update", "commit", t0, ctx_.clock.now());
}

void TreeRefinementModule::control_thread() {
  for (;;) {
    sc_core::wait(task_start_);
    TaskContext& t = task();
    // The root goes into the node grid first (unless a memory already ended the task).
    if (!t.kernel.finished() && !engine->insert(0)) t.kernel.report_memory_full();
    std::vector<Candidate> batch;
    while (!t.kernel.finished()) {
      const std::int64_t t0 = ctx_.clock.now();
      const std::int64_t sat_before = t.stats.sat_tests;
      const std::int64_t dist_before = t.stats.distance_evals;
      ctx_.trace.set_context(t.task.id, t.batch_index);
      engine->begin_batch();
      t.kernel.begin_batch();
      go->write({t.batch_index});
      const RefineMessage header = next_message();
      // The batch buffer, in sample order: a candidate stays where its sample was drawn.
      batch.assign(static_cast<std::size_t>(header.count), Candidate{});
      for (int processed = 0; processed < header.count; ++processed) {
        RefineMessage m = next_message();
        Candidate& slot = batch[static_cast<std::size_t>(m.candidate.index)];
        slot = std::move(m.candidate);
        if (m.kind == RefineMessage::kReady) refine(slot);
      }
      commit(batch);
      t.kernel.end_batch(header.drawn, sat_before, dist_before, false);
      t.batch_cycles.add(ctx_.clock.now() - t0);
      ++t.batch_index;
    }
    task_done_.notify(sc_core::SC_ZERO_TIME);
  }
}

std::unique_ptr<TreeRefinementIf> make_speculative_tree_refinement(const char* name,
                                                                   BuildContext& ctx) {
  return std::make_unique<TreeRefinementModule>(name, ctx);
}

}  // namespace scalempa
