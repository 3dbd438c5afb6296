#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/tree_refinement/tree_refinement_module.h"

#include <algorithm>
#include <cmath>

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

TreeRefinementModule::TreeRefinementModule(sc_core::sc_module_name name, BuildContext& ctx,
                                           int max_in_flight)
    : TreeRefinementIf(name, ctx),
      max_in_flight_(max_in_flight > 0 ? max_in_flight : ctx.arch.fifos.cc_responses),
      unit_(ctx.unit("tr.refine", "tr_refine")),
      commit_unit_(ctx.unit("tr.update", "tr_update", PathKind::kCommit)),
      validate_unit_(ctx.planner.reexecute_stale ? ctx.unit("tr.validate", "tr_validate")
                                                 : nullptr),
      refine_stage_(ctx.stage("tree_refinement", "refine", std::max(1, ctx.planner.batch_size()))),
      update_stage_(ctx.stage("tree_refinement", "tree-update")),
      validate_stage_(ctx.planner.reexecute_stale ? ctx.stage("tree_refinement", "validate")
                                                  : Stage{}) {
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
  // A check waiting for a credit waits for room in cc_responses; the checks abandoned at a
  // task's end are Collision Check's.
  credit_entry_ = path_entry("cc_responses", PathKind::kFifoFull);
  requests_full_ = path_entry("cc_requests", PathKind::kFifoFull);
  drain_entry_ = path_entry("cc_drain", PathKind::kQueue, "cc_kinematics");
  if (ctx.planner.reexecute_stale) {
    // A stale check: a squared distance over the robot's DOF and its compare (with x_nearest's
    // distance or r_near^2), on the validation unit.
    OperationCounts pair;
    pair.multiplies = ctx.robot.dof();
    pair.additions = 2.0 * ctx.robot.dof() - 1;
    pair.comparisons = 1;
    stale_check_ = actions_.declare("stale_checks", pair);
  }
  sc_core::sc_spawn([this] { input_thread(); }, "input");
  sc_core::sc_spawn([this] { response_thread(); }, "responses");
  sc_core::sc_spawn([this] { control_thread(); }, "control");
  // One refiner per candidate of a batch: a candidate's parent and rewire checks do not wait for
  // another's (its choices read costs no commit changes until the batch's own commit).
  for (int r = 0; r < std::max(1, ctx.planner.batch_size()); ++r)
    sc_core::sc_spawn([this] { refiner_thread(); }, sc_core::sc_gen_unique_name("refiner"));
}

ModuleDesign TreeRefinementModule::inventory() const {
  const int built_dof = ctx_.arch.max_dof;
  const int config_bits = built_dof * word_bits(ctx_.arch);
  const int lc = ctx_.arch.memories.multires_hash_grid.local_capacity;
  // The batch buffer holds every candidate in flight: a batch's samples (batch_size(): one for
  // the serial variant, whose planner draws one sample per batch) for each of the
  // speculation_depth batches started before the oldest commits.
  const std::int64_t buffered = static_cast<std::int64_t>(ctx_.planner.batch_size()) *
                                ctx_.arch.tree_refinement.speculation_depth;
  const int cost_units = ctx_.arch.tree_refinement.cost_units;
  ModuleDesign m{"tree_refinement", "cost units, batch buffer, tree-update logic", {}, {}, {}};
  m.parts.push_back({"cost adders", Primitive::kAdder, cost_units});
  m.parts.push_back({"cost comparators", Primitive::kComparator, cost_units});
  m.parts.push_back({"parent / cost registers", Primitive::kRegisterBit, 2 * 32 + kIdBits});
  // Each buffered candidate: x_new, x_nearest, its cost and its neighbour list (2 x
  // local_capacity IDs with their costs).
  m.parts.push_back({"batch buffer", Primitive::kFifoBit,
                     buffered * (config_bits + kIdBits + 32 + 2 * lc * (kIdBits + 32))});
  if (ctx_.planner.reexecute_stale) {
    // The validation unit: one squared distance over the built DOF per cycle (a multiplier and
    // a subtractor per joint, an adder tree) and its comparator. Ours: MOPED does not describe
    // its check.
    m.parts.push_back({"validation multipliers", Primitive::kMultiplier, built_dof});
    m.parts.push_back({"validation adders", Primitive::kAdder, 2 * built_dof - 1});
    m.parts.push_back({"validation comparator", Primitive::kComparator, 1});
  }
  return m;
}

void TreeRefinementModule::start_task(TaskContext& t) {
  TreeRefinementIf::start_task(t);
  headers_ = 0;
  task_start_.notify(sc_core::SC_ZERO_TIME);
}

void TreeRefinementModule::input_thread() {
  for (;;) {
    RefineMessage m = refinement->read();
    // Sampling answers BatchStarts in order, so headers arrive in batch order; a candidate
    // carries its batch.
    const std::int64_t batch = m.kind == RefineMessage::kBatch ? headers_++ : m.candidate.batch;
    BatchBuffer& b = batches_[batch];
    if (m.kind == RefineMessage::kBatch) {
      b.header = true;
      b.count = m.count;
      b.drawn = m.drawn;
      b.header_path = std::move(m.path);
    } else {
      b.messages.push_back(std::move(m));
    }
    buffered_.notify(sc_core::SC_ZERO_TIME);
  }
}

RefineMessage TreeRefinementModule::next_message(BatchBuffer& b) {
  while (b.messages.empty()) sc_core::wait(buffered_);
  RefineMessage m = std::move(b.messages.front());
  b.messages.pop_front();
  return m;
}

int TreeRefinementModule::issue(const std::pair<Config, Config>& motion, CriticalPath& path,
                                std::int64_t batch) {
  const int tag = next_tag_++;
  // Time since the path last moved went waiting for a credit.
  path.charge(credit_entry_, ctx_.clock.now());
  cc_requests->write({motion.first, motion.second, tag, path, batch});
  path.charge(requests_full_, ctx_.clock.now());
  ++outstanding_;
  return tag;
}

void TreeRefinementModule::response_thread() {
  for (;;) {
    MotionResponse r = cc_responses->read();
    --outstanding_;
    if (abandoned_.erase(r.tag) == 0) responses_[r.tag] = {r.free, std::move(r.path)};
    responded_.notify(sc_core::SC_ZERO_TIME);
  }
}

void TreeRefinementModule::take_response() {
  // Callers look for their tags in responses_ first; this waits for the next one to land.
  sc_core::wait(responded_);
}

void TreeRefinementModule::refiner_thread() {
  for (;;) {
    while (to_refine_.empty()) sc_core::wait(refine_queued_);
    const auto [c, path] = to_refine_.front();
    to_refine_.pop_front();
    {
      PathScope scope(ctx_.paths, *path, unit_->service_entry(), refine_stage_.where());
      refine(*c, *path);
    }
    --refining_;
    refined_.notify(sc_core::SC_ZERO_TIME);
  }
}

std::vector<bool> TreeRefinementModule::check(const std::vector<std::pair<Config, Config>>& motions,
                                              CriticalPath& path, std::int64_t batch) {
  std::vector<int> tags;
  std::vector<bool> result(motions.size(), false);
  std::size_t done = 0;
  while (done < motions.size()) {
    while (tags.size() < motions.size() && outstanding_ < max_in_flight_)
      tags.push_back(issue(motions[tags.size()], path, batch));
    // Other refiners may hold every credit: then there is nothing of ours to look for yet.
    const auto r = done < tags.size() ? responses_.find(tags[done]) : responses_.end();
    if (r == responses_.end()) {
      take_response();
      continue;
    }
    result[done++] = r->second.free;
    path.follow(r->second.path);
    responses_.erase(r);
  }
  return result;
}

std::size_t TreeRefinementModule::first_free(const std::vector<std::pair<Config, Config>>& motions,
                                             CriticalPath& path, std::int64_t batch) {
  std::vector<int> tags;
  std::size_t decided = 0;  // motions before it are known to collide
  while (decided < motions.size()) {
    // The verdict first: a credit freed by the parent's own response must not issue a check
    // past it (with one credit this is the serial search exactly).
    const auto r = decided < tags.size() ? responses_.find(tags[decided]) : responses_.end();
    if (r != responses_.end()) {
      const bool free = r->second.free;
      path.follow(r->second.path);
      responses_.erase(r);
      if (free) break;
      ++decided;
      continue;
    }
    if (tags.size() < motions.size() && outstanding_ < max_in_flight_) {
      tags.push_back(issue(motions[tags.size()], path, batch));
      continue;
    }
    take_response();
  }
  // Checks issued past the parent are speculative: the software planner, checking one by one,
  // never makes them. Counted apart, so motions_checked stays the planner's.
  const std::size_t needed = std::min(decided + 1, motions.size());
  for (std::size_t i = needed; i < tags.size(); ++i) {
    if (responses_.erase(tags[i]) == 0) abandoned_.insert(tags[i]);
  }
  const auto speculative = static_cast<std::int64_t>(tags.size() - needed);
  task().stats.speculative_motions += speculative;
  task().stats.motions_checked -= speculative;
  return decided;
}

void TreeRefinementModule::drain_checks() {
  while (outstanding_ > 0) take_response();
  abandoned_.clear();
  responses_.clear();
}

std::vector<std::int64_t> TreeRefinementModule::node_words(const std::vector<int>& ids) {
  return {ids.begin(), ids.end()};  // a node is one word of the Exploration Tree Memory
}

void TreeRefinementModule::rewrite_words(const std::vector<int>& rewires, int updated,
                                         std::vector<std::int64_t>& words) {
  // Each rewire's parent pointer, then each node whose cost changed, read and written: the
  // rewired nodes and their subtrees, breadth first (the kernel gives their count, not which).
  words.assign(rewires.begin(), rewires.end());
  const ExplorationTree& tree = task().kernel.tree();
  std::vector<int> queue(rewires.begin(), rewires.end());
  for (std::size_t i = 0; i < queue.size() && static_cast<int>(i) < updated; ++i) {
    words.push_back(queue[i]);
    words.push_back(queue[i]);
    for (int child : tree[queue[i]].children) queue.push_back(child);
  }
  // Counts the kernel's; a node it counted twice (in two rewired subtrees) is not found twice.
  while (words.size() < rewires.size() + 2 * static_cast<std::size_t>(updated))
    words.push_back(SlotCalendar::kNoAddress);
}

void TreeRefinementModule::refine(Candidate& c, CriticalPath& path) {
  TaskContext& t = task();
  const std::int64_t t0 = ctx_.clock.now();
  StageBusy busy(refine_stage_);
  const int k = static_cast<int>(c.near.size());
  const int width = ctx_.arch.tree_refinement.cost_units;
  // Costs of X_near from the Exploration Tree Memory, cost-to-come adds, and the ordering.
  tree_memory.access_words(ctx_.clock, 0, node_words(c.near), false, false);
  const int log_k = k > 1 ? static_cast<int>(std::ceil(std::log2(k))) : 1;
  // Cost-to-come and ordering; then per neighbour the rewire cost and its comparison.
  actions_.count(cost_add_, 2 * k);
  actions_.count(cost_compare_, static_cast<std::int64_t>(k) * log_k + k);
  cost_unit_.lock();
  unit_->work(ctx_.clock, 1 + (k + width - 1) / width + (k * log_k + width - 1) / width);
  cost_unit_.unlock();
  // The parent: the options cheaper than x_nearest (whose motion is known free) are checked
  // together, and the first free one in cost order is the kernel's choice.
  const std::vector<ParentOption> options = t.kernel.parent_options(c);
  std::vector<std::pair<Config, Config>> motions;
  for (const ParentOption& o : options) {
    if (o.known_free) break;
    motions.emplace_back(t.kernel.tree().q(o.id), c.x_new);
  }
  t.kernel.take_parent(c, options[first_free(motions, path, c.batch)]);
  const std::vector<int> gains = t.kernel.rewire_gains(c);
  cost_unit_.lock();
  unit_->work(ctx_.clock, 1 + (k + width - 1) / width);
  cost_unit_.unlock();
  motions.clear();
  for (int id : gains) motions.emplace_back(c.x_new, t.kernel.tree().q(id));
  const std::vector<bool> free = check(motions, path, c.batch);
  c.rewires.clear();
  for (std::size_t i = 0; i < gains.size(); ++i) {
    if (free[i]) c.rewires.push_back(gains[i]);
  }
  ctx_.trace.record(c.batch, "tree_refinement", refine_stage_, "parent + rewire", t0,
                    ctx_.clock.now(), c.index);
}

void TreeRefinementModule::commit(std::int64_t index, std::vector<Candidate>& batch) {
  TaskContext& t = task();
  const std::int64_t t0 = ctx_.clock.now();
  StageBusy busy(update_stage_);
  // The Exploration Tree Memory's writes are only booked: the node record goes in while the
  // Grid Search Engine inserts the node into the node grid (another memory), and nothing of
  // the commit reads them back. The commit ends when the last write is done.
  std::int64_t written = t0;
  MemoryLink::Booking last_write;   // the write whose data is done last
  std::vector<std::int64_t> words;  // the nodes each booking writes (a cached memory's lines)
  const auto book_write = [&](int count) {
    const std::int64_t done = tree_memory.reserve(ctx_.clock, 0, count, false, true, &words);
    if (done >= written) {
      written = done;
      last_write = tree_memory.last_booking();
    }
  };
  for (Candidate& c : batch) {
    if (!c.alive) continue;
    const int id = t.kernel.add_node(c);
    if (id < 0) break;  // the Exploration Tree Memory is full (the kernel ends the task)
    words.assign(1, id);
    book_write(1);
    if (!engine->insert(id)) {
      t.kernel.report_memory_full();
      break;
    }
    const int updated = t.kernel.apply_rewires(c);
    actions_.count(cost_update_, updated);
    // Each rewire writes a parent pointer; each node whose cost changed is read and written.
    const int rewrites = static_cast<int>(c.rewires.size()) + 2 * updated;
    if (rewrites > 0) {
      rewrite_words(c.rewires, updated, words);
      book_write(rewrites);
    }
    commit_unit_->work(ctx_.clock, 1 + static_cast<std::int64_t>(c.rewires.size()));
    if (t.kernel.near_goal(c))
      t.kernel.connect_goal(c, check({{c.x_new, t.kernel.task().goal}}, control_path_, c.batch)[0]);
  }
  ctx_.clock.wait(written - ctx_.clock.now());
  if (written > t0) tree_memory.charge(ctx_.clock, last_write);
  ctx_.trace.record(index, "tree_refinement", update_stage_, "commit", t0, ctx_.clock.now());
}

bool TreeRefinementModule::window_ahead(std::int64_t batch) const {
  for (std::int64_t b = batch; b < batch + kLoggedAhead; ++b)
    if (ctx_.trace.in_window(task().task.id, b)) return true;
  return false;
}

bool TreeRefinementModule::start_batch() {
  TaskContext& t = task();
  if (t.kernel.finished()) return false;
  BatchBuffer& b = batches_[t.batch_index];
  b.start = ctx_.clock.now();
  b.sat_before = t.stats.sat_tests;
  b.dist_before = t.stats.distance_evals;
  ctx_.trace.set_task(t.task.id);
  engine->begin_batch();
  t.kernel.begin_batch();
  // The batch's front continues the path of the commit that let it start.
  go->write({t.batch_index, {}, control_path_});
  ++t.batch_index;
  return true;
}

void TreeRefinementModule::collect(BatchBuffer& b, std::vector<Candidate>& candidates,
                                   std::vector<CriticalPath>& paths, bool refine_now) {
  // The batch buffer, in sample order: a candidate stays where its sample was drawn.
  for (int processed = 0; processed < b.count; ++processed) {
    RefineMessage m = next_message(b);
    const auto i = static_cast<std::size_t>(m.candidate.index);
    Candidate& slot = candidates[i];
    slot = std::move(m.candidate);
    paths[i] = std::move(m.path);
    paths[i].set_replaying(false, 0);  // a replayed sample is back
    if (refine_now && m.kind == RefineMessage::kReady) queue_refine(slot, paths[i]);
  }
}

void TreeRefinementModule::queue_refine(Candidate& c, CriticalPath& path) {
  path.follow(control_path_);
  to_refine_.emplace_back(&c, &path);
  ++refining_;
  refine_queued_.notify(sc_core::SC_ZERO_TIME);
}

bool TreeRefinementModule::revalidate(std::int64_t batch, std::vector<Candidate>& candidates) {
  TaskContext& t = task();
  const std::int64_t t0 = ctx_.clock.now();
  StageBusy busy(validate_stage_);
  const int fresh = t.kernel.tree().size() - t.kernel.view(batch).visible;
  const std::int64_t checks_before = t.stats.stale_checks;
  const bool stale = t.kernel.revalidate(candidates);
  const std::int64_t pairs = t.stats.stale_checks - checks_before;
  // The nodes committed since the view are read once and streamed past every candidate: one
  // distance per cycle on the validation unit.
  std::vector<std::int64_t> words;
  for (int id = t.kernel.view(batch).visible; id < t.kernel.tree().size(); ++id)
    words.push_back(id);
  tree_memory.access_words(ctx_.clock, 0, words, false, false);
  actions_.count(stale_check_, pairs);
  validate_unit_->work(ctx_.clock, std::max<std::int64_t>(1, pairs));
  ctx_.trace.record(batch, "tree_refinement", validate_stage_, stale ? "stale: replay" : "fresh",
                    t0, ctx_.clock.now());
  busy.end();
  if (!stale) return false;
  engine->replay_batch(batch);
  BatchStart replay{batch, candidates, control_path_};
  replay.path.set_replaying(true, ctx_.paths.replay_entry());
  go->write(std::move(replay));
  return true;
}

void TreeRefinementModule::back(std::int64_t batch, bool discard) {
  TaskContext& t = task();
  BatchBuffer& b = batches_[batch];
  while (!b.header) sc_core::wait(buffered_);
  std::vector<Candidate> candidates(static_cast<std::size_t>(b.count));
  std::vector<CriticalPath> paths(static_cast<std::size_t>(b.count));
  // The commit waits for every message of the batch, the header included.
  const auto wait_for_all = [&] {
    control_path_.follow(b.header_path);
    for (const CriticalPath& p : paths) control_path_.follow(p);
  };
  // With re-execution nothing is refined before the batch is known fresh.
  const bool validate = !discard && t.kernel.reexecutes();
  collect(b, candidates, paths, !discard && !validate);
  if (validate) {
    wait_for_all();
    if (revalidate(batch, candidates)) {
      collect(b, candidates, paths, false);
      wait_for_all();
    }
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (candidates[i].alive) queue_refine(candidates[i], paths[i]);
    }
  }
  while (refining_ > 0) sc_core::wait(refined_);
  wait_for_all();
  if (!discard) commit(batch, candidates);
  ctx_.paths.committed(t.task.id, batch, control_path_, ctx_.trace.in_window(t.task.id, batch));
  // Hops are logged for the batches whose records the trace window keeps: this path leads to
  // the next commits (a queue a later job waited in may hand it on further than D batches).
  control_path_.log_hops(window_ahead(batch + 1));
  t.kernel.end_batch(b.drawn, b.sat_before, b.dist_before, false);
  t.batch_cycles.add(ctx_.clock.now() - b.start);
  batches_.erase(batch);
}

void TreeRefinementModule::control_thread() {
  for (;;) {
    sc_core::wait(task_start_);
    TaskContext& t = task();
    control_path_.start(ctx_.clock.now());
    const int depth = t.kernel.speculation_depth();
    control_path_.log_hops(window_ahead(0));
    PathScope scope(ctx_.paths, control_path_, commit_unit_->service_entry(),
                    update_stage_.where());
    // The root goes into the node grid first (unless a memory already ended the task).
    if (!t.kernel.finished() && !engine->insert(0)) t.kernel.report_memory_full();
    while (t.batch_index < depth && start_batch()) {
    }
    // Commit the oldest batch, then start the one D later: the kernel's order.
    for (std::int64_t oldest = 0; oldest < t.batch_index; ++oldest) {
      back(oldest, t.kernel.memory_full());
      start_batch();
    }
    drain_checks();
    control_path_.charge(drain_entry_, ctx_.clock.now());
    ctx_.paths.task_done(control_path_);
    task_done_.notify(sc_core::SC_ZERO_TIME);
  }
}

std::unique_ptr<TreeRefinementIf> make_speculative_tree_refinement(const char* name,
                                                                   BuildContext& ctx) {
  return std::make_unique<TreeRefinementModule>(name, ctx);
}

}  // namespace scalempa
