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
    lanes_.push_back(
        {ctx.fifo<Item>(p + "_collect", f.ns_collect),
         ctx.fifo<Item>(p + "_distance", f.ns_distance), ctx.fifo<Item>(p + "_finish", f.ns_finish),
         ctx.unit(p + ".lookup", "ns_lookup"), ctx.unit(p + ".datapath", "ns_datapath"), p});
  }
  steered_ = ctx.fifo<SearchJob>("ns_dedup", f.ns_dedup);
  dedup_unit_ = ctx.unit("ns.dedup", "ns_dedup");
  // A distance: D differences squared and summed, one comparison with the best (or r_near); the
  // candidate passes through the candidate buffer and updates the lane registers. Steering: the
  // difference, the reciprocal norm (Newton), the scaled step and the sum. Deduplication: cell
  // tags compared word by word.
  const double D = ctx.robot.dof();
  const double node_bits = kIdBits + D * kWord;
  OperationCounts distance, steer, dedup;
  distance.multiplies = D;
  distance.additions = 2 * D - 1;
  distance.comparisons = 1;
  distance.buffer_bits_written = node_bits;
  distance.buffer_bits_read = node_bits;
  distance.register_bits_written = 32.0 + kIdBits;
  steer.multiplies = D + 2;
  steer.additions = 2 * D + 1;
  steer.register_bits_written = D * kWord;
  dedup.comparisons = D;
  distance_ = actions_.declare("distance_evals", distance);
  steer_ = actions_.declare("steers", steer);
  dedup_pair_ = actions_.declare("dedup_pairs", dedup);
  for (int l = 0; l < ctx.arch.neighbor_search.lanes; ++l) {
    sc_core::sc_spawn([this, l] { lookup_stage(l); }, sc_core::sc_gen_unique_name("lookup"));
    sc_core::sc_spawn([this, l] { collect_stage(l); }, sc_core::sc_gen_unique_name("collect"));
    sc_core::sc_spawn([this, l] { distance_stage(l); }, sc_core::sc_gen_unique_name("distance"));
    sc_core::sc_spawn([this, l] { finish_stage(l); }, sc_core::sc_gen_unique_name("finish"));
  }
  sc_core::sc_spawn([this] { dedup_stage(); }, "dedup");
}

ModuleDesign NeighborSearchModule::inventory() const {
  const int D = ctx_.arch.max_dof;
  const int config_bits = D * kWord;
  const auto& ns = ctx_.arch.neighbor_search;
  const auto& f = ctx_.arch.fifos;
  const std::int64_t L = ns.lanes;
  const std::int64_t md = ns.distance_multipliers;
  const int lc = ctx_.arch.memories.multires_hash_grid.local_capacity;
  ModuleDesign m{"neighbor_search", "lanes, deduplication", {}, {}, {}};
  // Per lane: a distance unit (m multipliers, m subtractors, an m-input adder tree and an
  // accumulator, the nearest/radius comparators) and a steering unit (D scaling multipliers, a
  // Newton reciprocal square root: 2 multipliers and 1 adder; the difference and the sum: 2D
  // adders). Ours.
  m.parts.push_back({"distance multipliers", Primitive::kMultiplier, L * md});
  m.parts.push_back({"distance adders", Primitive::kAdder, L * 2 * md});
  m.parts.push_back({"nearest / radius comparators", Primitive::kComparator, L * 2});
  m.parts.push_back({"steering multipliers", Primitive::kMultiplier, L * (D + 2)});
  m.parts.push_back({"steering adders", Primitive::kAdder, L * (2 * D + 1)});
  // Lane registers: accumulator and best distance (32 bits each), best ID, x_new.
  m.parts.push_back(
      {"lane registers", Primitive::kRegisterBit, L * (2 * 32 + kIdBits + config_bits)});
  // The candidates of one Grid Memory entry, double-buffered between collection and distance:
  // 2 x local_capacity node records (ID + configuration).
  m.parts.push_back(
      {"candidate buffers", Primitive::kFifoBit, L * 2 * lc * (kIdBits + config_bits)});
  // Deduplication: one D-word cell-tag compare per cycle.
  m.parts.push_back({"dedup tag comparators", Primitive::kComparator, D});
  // A stage FIFO entry: the job (kind, candidate), the query, the nearest ID and its distance.
  const int stage_bits = kWord + config_bits + kIdBits + 32;
  for (int l = 0; l < ns.lanes; ++l) {
    const std::string lane = "ns_lane" + std::to_string(l);
    m.fifos.push_back({lane + "_collect", f.ns_collect, stage_bits});
    m.fifos.push_back({lane + "_distance", f.ns_distance, stage_bits});
    m.fifos.push_back({lane + "_finish", f.ns_finish, stage_bits});
  }
  m.fifos.push_back({"ns_dedup", f.ns_dedup, kIdBits});
  return m;
}

void NeighborSearchModule::lookup_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item;
    item.job = search_jobs->read();
    item.start = ctx_.clock.now();
    L.lookup->busy_flag() = true;
    item.found = find(item.job);
    L.lookup->busy_flag() = false;
    L.lookup->add_busy(ctx_.clock.now() - item.start);
    ctx_.trace.record(
        "neighbor_search", L.name + ".lookup",
        item.job.kind == SearchJob::kNearest ? "nearest lookup" : "neighborhood lookup", item.start,
        ctx_.clock.now(), item.job.candidate.index);
    L.to_collect->write(item);
  }
}

void NeighborSearchModule::collect_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item = L.to_collect->read();
    const std::int64_t t0 = ctx_.clock.now();
    // Candidate configurations are independent reads: a burst.
    tree_memory.access(ctx_.clock, 0, item.found.candidates, false, false);
    ctx_.trace.record("neighbor_search", L.name + ".collect", "candidate collection", t0,
                      ctx_.clock.now(), item.job.candidate.index);
    L.to_distance->write(item);
  }
}

void NeighborSearchModule::distance_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  const auto& ns = ctx_.arch.neighbor_search;
  const int per_distance =
      (ctx_.robot.dof() + ns.distance_multipliers - 1) / ns.distance_multipliers;
  for (;;) {
    Item item = L.to_distance->read();
    const std::int64_t t0 = ctx_.clock.now();
    actions_.count(distance_, item.found.candidates);
    // Distances issue one every per_distance cycles; the pipeline fills once.
    L.datapath->work(ctx_.clock, item.found.candidates * per_distance + ns.distance_pipeline);
    ctx_.trace.record("neighbor_search", L.name + ".distance", "distance", t0, ctx_.clock.now(),
                      item.job.candidate.index);
    L.to_finish->write(item);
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
      L.datapath->work(ctx_.clock, ctx_.arch.neighbor_search.steer_latency);
      ctx_.trace.record("neighbor_search", L.name + ".steer", "steer", t0, ctx_.clock.now(),
                        c.index);
      steered_->write(item.job);
    } else {
      t.kernel.set_near(c, std::move(item.found.near));
      refinement->write({RefineMessage::kReady, std::move(c)});
    }
  }
}

void NeighborSearchModule::dedup_stage() {
  std::vector<Candidate> batch;
  for (;;) {
    SearchJob job = steered_->read();
    batch.push_back(std::move(job.candidate));
    if (static_cast<int>(batch.size()) < job.batch_size) continue;
    // The kernel deduplicates in sample order, whatever order the lanes finished in.
    std::sort(batch.begin(), batch.end(),
              [](const Candidate& a, const Candidate& b) { return a.index < b.index; });
    const std::int64_t t0 = ctx_.clock.now();
    task().kernel.deduplicate(batch);
    const std::int64_t n = static_cast<std::int64_t>(batch.size());
    actions_.count(dedup_pair_, n * (n - 1) / 2);
    dedup_unit_->work(ctx_.clock, 1 + n * (n - 1) / 2);  // one cell-tag compare per pair
    ctx_.trace.record("neighbor_search", "dedup", "deduplicate", t0, ctx_.clock.now());
    for (Candidate& c : batch) {
      if (c.alive) {
        extensions->write(std::move(c));
      } else {
        refinement->write({RefineMessage::kDropped, std::move(c)});
      }
    }
    batch.clear();
  }
}

}  // namespace scalempa
