#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/neighbor_search/neighbor_search_module.h"

namespace scalempa {

NeighborSearchModule::NeighborSearchModule(sc_core::sc_module_name name, Netlist& net)
    : sc_core::sc_module(name), tree_memory("tree_memory"), net_(net) {
  tree_memory.socket.bind(net.tree_memory->socket);
  const FifoDepthsConfig& f = net.arch.fifos;
  for (int l = 0; l < net.arch.neighbor_search.lanes; ++l) {
    const std::string p = "ns_lane" + std::to_string(l);
    lanes_.push_back({net.own_fifo<Item>((p + "_collect").c_str(), f.ns_collect),
                      net.own_fifo<Item>((p + "_distance").c_str(), f.ns_distance),
                      net.own_fifo<Item>((p + "_finish").c_str(), f.ns_finish),
                      net.unit(p + ".lookup", "ns_lookup"),
                      net.unit(p + ".datapath", "ns_datapath"), p});
  }
  steered_ = net.own_fifo<int>("ns_dedup", f.ns_dedup);
  dedup_unit_ = net.unit("ns.dedup", "ns_dedup");
  for (int l = 0; l < net.arch.neighbor_search.lanes; ++l) {
    sc_core::sc_spawn([this, l] { lookup_stage(l); }, sc_core::sc_gen_unique_name("lookup"));
    sc_core::sc_spawn([this, l] { collect_stage(l); }, sc_core::sc_gen_unique_name("collect"));
    sc_core::sc_spawn([this, l] { distance_stage(l); }, sc_core::sc_gen_unique_name("distance"));
    sc_core::sc_spawn([this, l] { finish_stage(l); }, sc_core::sc_gen_unique_name("finish"));
  }
  sc_core::sc_spawn([this] { dedup_stage(); }, "dedup");
}

void NeighborSearchModule::lookup_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item;
    item.job = net_.search_jobs->read();
    item.start = net_.clock.now();
    L.lookup->busy_flag() = true;
    item.found = find(item.job);
    L.lookup->busy_flag() = false;
    L.lookup->add_busy(net_.clock.now() - item.start);
    net_.trace.record(
        "neighbor_search", L.name + ".lookup",
        item.job.kind == SearchJob::kNearest ? "nearest lookup" : "neighborhood lookup", item.start,
        net_.clock.now(), item.job.candidate);
    L.to_collect->write(item);
  }
}

void NeighborSearchModule::collect_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item = L.to_collect->read();
    const std::int64_t t0 = net_.clock.now();
    // Candidate configurations are independent reads: a burst.
    tree_memory.access(net_.clock, 0, item.found.candidates, false, false);
    net_.trace.record("neighbor_search", L.name + ".collect", "candidate collection", t0,
                      net_.clock.now(), item.job.candidate);
    L.to_distance->write(item);
  }
}

void NeighborSearchModule::distance_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  const auto& ns = net_.arch.neighbor_search;
  const int per_distance =
      (net_.robot.dof() + ns.distance_multipliers - 1) / ns.distance_multipliers;
  for (;;) {
    Item item = L.to_distance->read();
    const std::int64_t t0 = net_.clock.now();
    net_.activity.neighbor_search.distance_evals += item.found.candidates;
    // Distances issue one every per_distance cycles; the pipeline fills once.
    L.datapath->work(net_.clock, item.found.candidates * per_distance + ns.distance_pipeline);
    net_.trace.record("neighbor_search", L.name + ".distance", "distance", t0, net_.clock.now(),
                      item.job.candidate);
    L.to_finish->write(item);
  }
}

void NeighborSearchModule::finish_stage(int lane) {
  Lane& L = lanes_[static_cast<std::size_t>(lane)];
  for (;;) {
    Item item = L.to_finish->read();
    SimTask& t = *net_.task;
    Candidate& c = t.batch[static_cast<std::size_t>(item.job.candidate)];
    if (item.job.kind == SearchJob::kNearest) {
      const std::int64_t t0 = net_.clock.now();
      t.kernel.steer(c, item.found.nearest);
      ++net_.activity.neighbor_search.steers;
      L.datapath->work(net_.clock, net_.arch.neighbor_search.steer_latency);
      net_.trace.record("neighbor_search", L.name + ".steer", "steer", t0, net_.clock.now(),
                        c.index);
      steered_->write(c.index);
    } else {
      t.kernel.set_near(c, std::move(item.found.near));
      net_.refinement->write({RefineMessage::kReady, c.index});
    }
  }
}

void NeighborSearchModule::dedup_stage() {
  int received = 0;
  for (;;) {
    steered_->read();
    SimTask& t = *net_.task;
    if (++received < static_cast<int>(t.batch.size())) continue;
    received = 0;
    const std::int64_t t0 = net_.clock.now();
    t.kernel.deduplicate(t.batch);
    const std::int64_t n = static_cast<std::int64_t>(t.batch.size());
    net_.activity.neighbor_search.dedup_pairs += n * (n - 1) / 2;
    dedup_unit_->work(net_.clock, 1 + n * (n - 1) / 2);  // one cell-tag compare per pair
    net_.trace.record("neighbor_search", "dedup", "deduplicate", t0, net_.clock.now());
    for (const Candidate& c : t.batch) {
      if (c.alive) {
        net_.extensions->write(c.index);
      } else {
        net_.refinement->write({RefineMessage::kDropped, c.index});
      }
    }
  }
}

}  // namespace scalempa
