#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/neighbor_search/neighbor_search_module.h"

#include <algorithm>

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

NeighborSearchModule::NeighborSearchModule(sc_core::sc_module_name name, BuildContext& ctx)
    : NeighborSearchIf(name, ctx) {
  const FifoDepthsConfig& f = ctx.arch.fifos;
  for (int l = 0; l < ctx.arch.neighbor_search.lanes; ++l) {
    const std::string p = "ns_lane" + std::to_string(l);
    // A job waiting in a lane's stage buffer waits for the lane's next stage.
    lanes_.push_back(
        {ctx.fifo<Item>(p + "_collect", f.ns_collect, {"ns_collect", "ns_lookup"}),
         ctx.fifo<Item>(p + "_distance", f.ns_distance, {"ns_distance_stage", "ns_distance"}),
         ctx.fifo<Item>(p + "_finish", f.ns_finish, {"ns_steer"}),
         ctx.unit(p + ".lookup", "ns_lookup"), ctx.unit(p + ".steer", "ns_steer"), p, p + ".lookup",
         ctx.stage("neighbor_search", p + ".collect"),
         ctx.stage("neighbor_search", p + ".distance"), p + ".steer"});
  }
  chunks_ = ctx.fifo<Chunk>("ns_chunks", f.ns_chunks, {"ns_distance"});
  for (int u = 0; u < ctx.arch.neighbor_search.distance_units; ++u)
    distance_units_.push_back(ctx.unit("ns_distance" + std::to_string(u), "ns_distance"));
  steered_ = ctx.fifo<SearchJob>("ns_dedup", f.ns_dedup, {"ns_dedup"});
  dedup_unit_ = ctx.unit("ns.dedup", "ns_dedup");
  dedup_stage_ = ctx.stage("neighbor_search", "dedup");
  // A distance: a difference per DOF squared and summed, one comparison with the best (or r_near);
  // the candidate passes through the candidate buffer and updates the lane registers. Steering: the
  // difference, the reciprocal norm (Newton), the scaled step and the sum. Deduplication: cell
  // tags compared word by word.
  const double dof = ctx.robot.dof();
  const double node_bits = kIdBits + dof * word_bits(ctx_.arch);
  OperationCounts distance, steer, dedup;
  distance.multiplies = dof;
  distance.additions = 2 * dof - 1;
  distance.comparisons = 1;
  distance.buffer_bits_written = node_bits;
  distance.buffer_bits_read = node_bits;
  distance.register_bits_written = 32.0 + kIdBits;
  steer.multiplies = dof + 2;
  steer.additions = 2 * dof + 1;
  steer.register_bits_written = dof * word_bits(ctx_.arch);
  dedup.comparisons = dof;
  distance_ = actions_.declare("distance_evals", distance);
  steer_ = actions_.declare("steers", steer);
  dedup_pair_ = actions_.declare("dedup_pairs", dedup);
  collect_entry_ = path_entry("ns_collect", PathKind::kService, "ns_lookup");
  chunks_full_ = path_entry("ns_chunks", PathKind::kFifoFull);
  dedup_order_ = path_entry("ns_dedup_order", PathKind::kQueue, "ns_lookup");
  for (int l = 0; l < ctx.arch.neighbor_search.lanes; ++l) {
    sc_core::sc_spawn([this, l] { lookup_stage(l); }, sc_core::sc_gen_unique_name("lookup"));
    sc_core::sc_spawn([this, l] { collect_stage(l); }, sc_core::sc_gen_unique_name("collect"));
    sc_core::sc_spawn([this, l] { distance_stage(l); }, sc_core::sc_gen_unique_name("distance"));
    sc_core::sc_spawn([this, l] { finish_stage(l); }, sc_core::sc_gen_unique_name("finish"));
  }
  for (int u = 0; u < ctx.arch.neighbor_search.distance_units; ++u)
    sc_core::sc_spawn([this, u] { distance_unit(u); }, sc_core::sc_gen_unique_name("unit"));
  sc_core::sc_spawn([this] { dedup_collect(); }, "dedup_collect");
  sc_core::sc_spawn([this] { dedup_stage(); }, "dedup");
}

std::vector<TunableResource> NeighborSearchModule::tunables() const {
  return {{"neighbor_search.lanes", {"ns_lookup", "ns_steer"}, ""},
          {"neighbor_search.distance_units", {"ns_distance"}, ""}};
}

ModuleDesign NeighborSearchModule::inventory() const {
  const int built_dof = ctx_.arch.max_dof;  // joints the datapath is built for
  const int config_bits = built_dof * word_bits(ctx_.arch);
  const auto& ns = ctx_.arch.neighbor_search;
  const auto& f = ctx_.arch.fifos;
  const std::int64_t lanes = ns.lanes;
  const std::int64_t units = ns.distance_units;
  const std::int64_t md = ns.distance_multipliers;
  const int lc = ctx_.arch.memories.multires_hash_grid.local_capacity;
  ModuleDesign m{"neighbor_search", "lanes, shared distance units, deduplication", {}, {}, {}};
  // Per distance unit: m multipliers, m subtractors, an m-input adder tree and an accumulator,
  // and two comparators (its distances against the best or r_near, and its task's result into
  // the lane's best). Per lane: a steering unit (a scaling multiplier per built joint, a Newton
  // reciprocal square root: 2 multipliers and 1 adder; the difference and the sum: two adders per
  // joint). Ours.
  m.parts.push_back({"distance multipliers", Primitive::kMultiplier, units * md});
  m.parts.push_back({"distance adders", Primitive::kAdder, units * 2 * md});
  m.parts.push_back({"nearest / radius comparators", Primitive::kComparator, units * 2});
  m.parts.push_back({"steering multipliers", Primitive::kMultiplier, lanes * (built_dof + 2)});
  m.parts.push_back({"steering adders", Primitive::kAdder, lanes * (2 * built_dof + 1)});
  // Lane registers: accumulator and best distance (32 bits each), best ID, x_new.
  m.parts.push_back(
      {"lane registers", Primitive::kRegisterBit, lanes * (2 * 32 + kIdBits + config_bits)});
  // The candidates of one Grid Memory entry, double-buffered between collection and distance:
  // 2 x local_capacity node records (ID + configuration).
  m.parts.push_back(
      {"candidate buffers", Primitive::kFifoBit, lanes * 2 * lc * (kIdBits + config_bits)});
  // Deduplication: one cell-tag compare of a word per joint per cycle.
  m.parts.push_back({"dedup tag comparators", Primitive::kComparator, built_dof});
  // A stage FIFO entry: the job (kind, candidate), the query, the nearest ID and its distance.
  const int stage_bits = kIdBits + config_bits + kIdBits + 32;
  for (int l = 0; l < ns.lanes; ++l) {
    const std::string lane = "ns_lane" + std::to_string(l);
    m.fifos.push_back({lane + "_collect", f.ns_collect, stage_bits});
    m.fifos.push_back({lane + "_distance", f.ns_distance, stage_bits});
    m.fifos.push_back({lane + "_finish", f.ns_finish, stage_bits});
  }
  m.fifos.push_back({"ns_dedup", f.ns_dedup, kIdBits});
  // A distance task: its lane, its first candidate in the lane's buffer and its count.
  m.fifos.push_back({"ns_chunks", f.ns_chunks, 8 + 2 * 16});
  return m;
}

void NeighborSearchModule::lookup_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item;
    item.job = search_jobs->read();
    item.start = ctx_.clock.now();
    {
      PathScope scope(ctx_.paths, item.job.path, L.lookup->service_entry(), &L.lookup->name());
      L.lookup->busy_flag() = true;
      item.found = find(item.job);
      L.lookup->busy_flag() = false;
      L.lookup->add_busy(ctx_.clock.now() - item.start);
    }
    ctx_.trace.record(
        item.job.candidate.batch, "neighbor_search", L.lookup_trace,
        item.job.kind == SearchJob::kNearest ? "nearest lookup" : "neighborhood lookup", item.start,
        ctx_.clock.now(), item.job.candidate.index);
    L.to_collect->write(std::move(item));
  }
}

void NeighborSearchModule::collect_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item = L.to_collect->read();
    const std::int64_t t0 = ctx_.clock.now();
    StageBusy busy(L.collect_trace);
    {
      PathScope scope(ctx_.paths, item.job.path, collect_entry_, L.collect_trace.where());
      // Candidate configurations are independent reads: a burst.
      tree_memory.access(ctx_.clock, 0, item.found.candidates, false, false);
    }
    ctx_.trace.record(item.job.candidate.batch, "neighbor_search", L.collect_trace,
                      "candidate collection", t0, ctx_.clock.now(), item.job.candidate.index);
    busy.end();
    L.to_distance->write(std::move(item));
  }
}

void NeighborSearchModule::distances(int lane, Item& item, int n) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  const int chunk = ctx_.arch.neighbor_search.distance_chunk;
  const int units_service = distance_units_.front()->service_entry();
  const int units_queue = distance_units_.front()->queue_entry();
  const std::int64_t t0 = ctx_.clock.now();
  // All tasks are counted before the first is queued, so a unit finishing the first cannot
  // see the job as done while the lane still queues the rest.
  L.pending = (n + chunk - 1) / chunk;
  L.ready = t0;
  L.last_taken = t0;
  for (int first = 0; first < n; first += chunk)
    chunks_->write(
        {lane, std::min(chunk, n - first), item.job.candidate.index, item.job.candidate.batch});
  item.job.path.charge(chunks_full_, ctx_.clock.now());
  while (L.pending > 0) sc_core::wait(*L.chunks_done);
  ctx_.clock.wait(L.ready - ctx_.clock.now());  // the last results leave the pipeline
  // The job's time is its last task's: waiting for a unit, then on it and its pipeline.
  item.job.path.charge(units_queue, L.last_taken);
  item.job.path.charge(units_service, ctx_.clock.now(), L.distance_trace.where());
}

void NeighborSearchModule::ball_phase(int lane, Item& item) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  const BallLookup& ball = item.found.ball;
  if (ball.cells.empty()) return;
  const std::int64_t t0 = ctx_.clock.now();
  {
    // The engine's service in this stage's thread: the lane's lookup unit is held meanwhile
    // only in the sense that this stage is (its next job waits in the FIFO before it).
    PathScope scope(ctx_.paths, item.job.path, L.lookup->service_entry(), &L.lookup->name());
    engine->ball_lookup(ball);
  }
  {
    PathScope scope(ctx_.paths, item.job.path, collect_entry_, L.collect_trace.where());
    tree_memory.access(ctx_.clock, 0, ball.candidates, false, false);
  }
  distances(lane, item, ball.candidates);
  ctx_.trace.record(item.job.candidate.batch, "neighbor_search", L.distance_trace, "ball search",
                    t0, ctx_.clock.now(), item.job.candidate.index);
}

void NeighborSearchModule::distance_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item = L.to_distance->read();
    const std::int64_t t0 = ctx_.clock.now();
    StageBusy busy(L.distance_trace);
    distances(lane, item, item.found.candidates);
    ctx_.trace.record(item.job.candidate.batch, "neighbor_search", L.distance_trace, "distance", t0,
                      ctx_.clock.now(), item.job.candidate.index);
    ball_phase(lane, item);
    busy.end();
    L.to_finish->write(std::move(item));
  }
}

void NeighborSearchModule::distance_unit(int unit) {
  UnitActivity* u = distance_units_[static_cast<std::size_t>(unit)];
  const auto& ns = ctx_.arch.neighbor_search;
  const int per_distance =
      (ctx_.robot.dof() + ns.distance_multipliers - 1) / ns.distance_multipliers;
  for (;;) {
    const Chunk c = chunks_->read();
    const std::int64_t t0 = ctx_.clock.now();
    actions_.count(distance_, c.count);
    u->work(ctx_.clock, static_cast<std::int64_t>(c.count) * per_distance);
    ctx_.trace.record(c.batch, "neighbor_search", u->name(), "distance task", t0, ctx_.clock.now(),
                      c.sample);
    Lane& L = lanes_[static_cast<std::size_t>(c.lane)];
    const std::int64_t ready = ctx_.clock.now() + ns.distance_pipeline;
    if (ready >= L.ready) {
      L.ready = ready;
      L.last_taken = t0;
    }
    if (--L.pending == 0) L.chunks_done->notify(sc_core::SC_ZERO_TIME);
  }
}

void NeighborSearchModule::finish_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item = L.to_finish->read();
    TaskContext& t = task();
    Candidate& c = item.job.candidate;
    if (item.job.kind == SearchJob::kNearest) {
      const std::int64_t t0 = ctx_.clock.now();
      t.kernel.steer(c, item.found.nearest);
      actions_.count(steer_);
      {
        PathScope scope(ctx_.paths, item.job.path, L.datapath->service_entry(),
                        &L.datapath->name());
        L.datapath->work(ctx_.clock, ctx_.arch.neighbor_search.steer_latency);
      }
      ctx_.trace.record(c.batch, "neighbor_search", L.steer_trace, "steer", t0, ctx_.clock.now(),
                        c.index);
      steered_->write(std::move(item.job));
    } else {
      t.kernel.set_near(c, std::move(item.found.near));
      RefineMessage m{RefineMessage::kReady, std::move(c)};
      m.path = std::move(item.job.path);
      refinement->write(std::move(m));
    }
  }
}

void NeighborSearchModule::dedup_collect() {
  // Takes every steered x_new at once into the batch buffer, so the lanes never wait on a
  // release blocked downstream (batches in flight bound what it holds: D x N candidates).
  for (;;) {
    SearchJob job = steered_->read();
    DedupBatch& b = dedup_[job.candidate.batch];
    b.size = job.batch_size;
    const int index = job.candidate.index;
    b.waiting.emplace(index, Extension{std::move(job.candidate), std::move(job.path)});
    dedup_arrived_.notify(sc_core::SC_ZERO_TIME);
  }
}

void NeighborSearchModule::dedup_stage() {
  // Releases candidates in sample order within each batch: candidate i leaves once every
  // earlier one of its batch is steered and released, compared against the earlier survivors
  // (the kernel's step 3). Batches are independent; the oldest ready one goes first.
  for (;;) {
    auto it = dedup_.begin();
    while (it != dedup_.end() && !it->second.waiting.count(it->second.next)) ++it;
    if (it == dedup_.end()) {
      sc_core::wait(dedup_arrived_);
      continue;
    }
    const std::int64_t batch = it->first;
    DedupBatch& b = it->second;
    auto w = b.waiting.find(b.next);
    Extension e = std::move(w->second);
    b.waiting.erase(w);
    Candidate& c = e.candidate;
    const std::int64_t t0 = ctx_.clock.now();
    // A candidate steered before an earlier one of its batch waited for that one's release.
    if (b.next > 0) e.path.follow(b.last_released);
    e.path.charge(dedup_order_, t0);
    StageBusy busy(dedup_stage_);
    {
      PathScope scope(ctx_.paths, e.path, dedup_unit_->service_entry(), dedup_stage_.where());
      const int compared = task().kernel.deduplicate_one(b.released, b.released.size(), c);
      actions_.count(dedup_pair_, compared);
      dedup_unit_->work(ctx_.clock, std::max(1, compared));  // one cell-tag compare per pair
    }
    ctx_.trace.record(batch, "neighbor_search", dedup_stage_, "deduplicate", t0, ctx_.clock.now(),
                      c.index);
    busy.end();
    b.released.push_back(c);
    b.last_released = e.path;
    const bool last = ++b.next == b.size;
    if (c.alive) {
      extensions->write(std::move(e));
    } else {
      RefineMessage m{RefineMessage::kDropped, std::move(c)};
      m.path = std::move(e.path);
      refinement->write(std::move(m));
    }
    if (last) dedup_.erase(batch);
  }
}

}  // namespace scalempa
