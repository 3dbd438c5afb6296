#pragma once
// The Neighbor Search Module: `lanes` parallel lanes take jobs from one shared queue (dynamic
// scheduling: no fixed sample-to-lane mapping). A lane is four buffered pipeline stages:
//   lookup    find the candidate nodes (variant-specific: grid cells, or every node)
//   collect   read the candidates' configurations from the Exploration Tree Memory
//   distance  cut the job's candidates into tasks of distance_chunk candidates and queue them to
//             the pool of distance_units distance units that all lanes share (Sec. IV-C2: a
//             big job spreads over the free units instead of straggling on one lane); the job
//             is done when its last task's results leave the pipeline
//   finish    nearest: steer x_new; neighbourhood: hand the list to Tree Refinement
// A distance unit takes the next task from the shared queue when it is free and issues one
// distance every ceil(D / distance_multipliers) cycles; its results come out distance_pipeline
// cycles after the last issue, while the unit already issues the next task.
// Steered x_new pass the deduplication stage in sample order, each as soon as the earlier ones
// of its batch have (batches are numbered; several may be in flight).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "modules/neighbor_search/neighbor_search_if.h"

namespace scalempa {

class NeighborSearchModule : public NeighborSearchIf {
 public:
  NeighborSearchModule(sc_core::sc_module_name name, BuildContext& ctx);

  ModuleDesign inventory() const override;
  // Its lanes and its shared distance units.
  std::vector<TunableResource> tunables() const override;

 protected:
  struct Found {
    int nearest = -1;
    std::vector<int> near;
    int candidates = 0;  // nodes whose configuration must be read and compared
    // A nearest lookup's ball phase (node_grid.nn_search "ball"): after the first ring's
    // candidates are compared, the distance stage looks its cells up, collects and compares
    // their nodes.
    BallLookup ball;
  };
  // The functional search for one job, plus any lookup time of its own (grid-memory accesses).
  virtual Found find(const SearchJob& job) = 0;

 private:
  struct Item {
    SearchJob job;
    Found found;
    std::int64_t start = 0;
  };
  void lookup_stage(int lane);
  void collect_stage(int lane);
  void distance_stage(int lane);
  // Queues `n` candidates of the job in the lane's distance stage to the shared units and waits
  // until the last results leave a unit's pipeline.
  void distances(int lane, Item& item, int n);
  // The ball phase of the job in the lane's distance stage, if it has one.
  void ball_phase(int lane, Item& item);
  void finish_stage(int lane);
  void dedup_collect();
  void dedup_stage();
  void distance_unit(int unit);

  // A distance task: `count` candidates of the job in `lane`'s candidate buffer.
  struct Chunk {
    int lane = 0;
    int count = 0;
    int sample = 0;  // the job's sample and batch, for the trace
    std::int64_t batch = 0;
  };
  struct Lane {
    BoundedFifo<Item>* to_collect;
    BoundedFifo<Item>* to_distance;
    BoundedFifo<Item>* to_finish;
    UnitActivity* lookup;
    UnitActivity* datapath;  // steering
    std::string name;
    // The stages' trace names, built once rather than per job (collection and distance are no
    // one unit's work: they carry their own busy signal).
    std::string lookup_trace;
    Stage collect_trace, distance_trace;
    std::string steer_trace;
    // The job in the distance stage: tasks still on the units, and the cycle its last results
    // leave a unit's pipeline.
    int pending = 0;
    std::int64_t ready = 0;
    std::int64_t last_taken = 0;  // when a unit took the task whose results are back last
    std::unique_ptr<sc_core::sc_event> chunks_done = std::make_unique<sc_core::sc_event>();
  };
  std::vector<Lane> lanes_;
  BoundedFifo<Chunk>* chunks_;  // the lanes' distance tasks, taken by whichever unit is free
  std::vector<UnitActivity*> distance_units_;
  BoundedFifo<SearchJob>* steered_;
  // The deduplication buffer, per batch in flight: candidates steered but not yet released (by
  // sample index), and those released, in sample order.
  struct DedupBatch {
    int size = 0;
    int next = 0;
    std::map<int, Extension> waiting;
    std::vector<Candidate> released;
    CriticalPath last_released;  // the path of the candidate released last
  };
  std::map<std::int64_t, DedupBatch> dedup_;
  sc_core::sc_event dedup_arrived_;
  UnitActivity* dedup_unit_;
  Stage dedup_stage_;
  ActionCounter::Id distance_, steer_, dedup_pair_;
  int collect_entry_ = 0, chunks_full_ = 0, dedup_order_ = 0;  // critical-path entries
};

}  // namespace scalempa
