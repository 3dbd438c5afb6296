#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/tree_refinement/tree_refinement_module.h"

#include <cmath>

#include "modules/collision_check/collision_check_module.h"
#include "modules/common/module_factory.h"
#include "modules/grid_engine/grid_search_engine.h"

namespace scalempa {

TreeRefinementModule::TreeRefinementModule(sc_core::sc_module_name name, Netlist& net,
                                           int max_in_flight)
    : sc_core::sc_module(name),
      tree_memory("tree_memory"),
      net_(net),
      max_in_flight_(max_in_flight > 0 ? max_in_flight : net.arch.fifos.cc_responses),
      unit_(net.unit("tr.refine", "tr_refine")),
      commit_unit_(net.unit("tr.update", "tr_update")) {
  tree_memory.socket.bind(net.tree_memory->socket);
  sc_core::sc_spawn([this] { input_thread(); }, "input");
  sc_core::sc_spawn([this] { control_thread(); }, "control");
}

void TreeRefinementModule::input_thread() {
  for (;;) {
    buffer_.push_back(net_.refinement->read());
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
      net_.cc_requests->write({motions[issued].first, motions[issued].second, tag});
      ++issued;
      ++outstanding;
    }
    const MotionResponse r = net_.cc_responses->read();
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
  SimTask& t = *net_.task;
  const std::int64_t t0 = net_.clock.now();
  const int k = static_cast<int>(c.near.size());
  const int width = net_.arch.tree_refinement.cost_units;
  // Costs of X_near from the Exploration Tree Memory, cost-to-come adds, and the ordering.
  tree_memory.access(net_.clock, 0, k, false, false);
  const int log_k = k > 1 ? static_cast<int>(std::ceil(std::log2(k))) : 1;
  // Cost-to-come and ordering; then per neighbour the rewire cost and its comparison.
  net_.activity.tree_refinement.cost_adds += 2 * k;
  net_.activity.tree_refinement.cost_compares += static_cast<std::int64_t>(k) * log_k + k;
  unit_->work(net_.clock, 1 + (k + width - 1) / width + (k * log_k + width - 1) / width);
  // -> bool: a vector<bool> element is a proxy into the temporary vector.
  t.kernel.choose_parent(c, [this](const Config& a, const Config& b) -> bool {
    return check({{a, b}})[0];
  });
  const std::vector<int> gains = t.kernel.rewire_gains(c);
  unit_->work(net_.clock, 1 + (k + width - 1) / width);
  std::vector<std::pair<Config, Config>> motions;
  for (int id : gains) motions.emplace_back(c.x_new, t.kernel.tree().q(id));
  const std::vector<bool> free = check(motions);
  c.rewires.clear();
  for (std::size_t i = 0; i < gains.size(); ++i) {
    if (free[i]) c.rewires.push_back(gains[i]);
  }
  net_.trace.record("tree_refinement", "refine", "parent + rewire", t0, net_.clock.now(), c.index);
}

void TreeRefinementModule::commit() {
  SimTask& t = *net_.task;
  const std::int64_t t0 = net_.clock.now();
  for (Candidate& c : t.batch) {
    if (!c.alive) continue;
    const int id = t.kernel.add_node(c);
    tree_memory.access(net_.clock, 0, 1, false, true);
    if (!net_.engine->insert(id)) {
      t.kernel.report_memory_full();
      break;
    }
    const int updated = t.kernel.apply_rewires(c);
    net_.activity.tree_refinement.cost_updates += updated;
    // Each rewire writes a parent pointer; each node whose cost changed is read and written.
    tree_memory.access(net_.clock, 0, static_cast<int>(c.rewires.size()) + 2 * updated, false,
                       true);
    commit_unit_->work(net_.clock, 1 + static_cast<std::int64_t>(c.rewires.size()));
    if (t.kernel.near_goal(c)) t.kernel.connect_goal(c, check({{c.x_new, t.task.goal}})[0]);
  }
  net_.trace.record("tree_refinement", "tree-update", "commit", t0, net_.clock.now());
}

void TreeRefinementModule::control_thread() {
  for (;;) {
    sc_core::wait(task_start);
    SimTask& t = *net_.task;
    auto* cc = dynamic_cast<CollisionCheckModule*>(net_.collision_check);
    if (!cc->ready() || !net_.engine->insert(0)) t.kernel.report_memory_full();
    while (!t.kernel.finished()) {
      const std::int64_t t0 = net_.clock.now();
      const std::int64_t sat_before = t.stats.sat_tests;
      const std::int64_t dist_before = t.stats.distance_evals;
      net_.trace.set_context(t.task.id, t.batch_index);
      net_.engine->begin_batch();
      t.kernel.begin_batch();
      net_.go->write(1);
      const RefineMessage header = next_message();
      for (int processed = 0; processed < header.candidate; ++processed) {
        const RefineMessage m = next_message();
        if (m.kind == RefineMessage::kReady) refine(t.batch[static_cast<std::size_t>(m.candidate)]);
      }
      commit();
      t.kernel.end_batch(t.drawn, sat_before, dist_before, false);
      t.batch_cycles.add(net_.clock.now() - t0);
      ++t.batch_index;
    }
    task_done.notify(sc_core::SC_ZERO_TIME);
  }
}

std::unique_ptr<sc_core::sc_module> make_speculative_tree_refinement(const char* name,
                                                                     Netlist& net) {
  return std::make_unique<TreeRefinementModule>(name, net);
}

}  // namespace scalempa
