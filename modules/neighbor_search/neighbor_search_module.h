#pragma once
// The Neighbor Search Module: `lanes` parallel lanes take jobs from one shared queue (dynamic
// scheduling: no fixed sample-to-lane mapping). A lane is four buffered pipeline stages:
//   lookup    find the candidate nodes (variant-specific: grid cells, or every node)
//   collect   read the candidates' configurations from the Exploration Tree Memory
//   distance  one distance per candidate on the lane's multipliers
//   finish    nearest: steer x_new; neighbourhood: hand the list to Tree Refinement
// Steered x_new wait in the deduplication stage until the whole batch is in.
#include <string>
#include <vector>

#include "modules/neighbor_search/neighbor_search_if.h"

namespace scalempa {

class NeighborSearchModule : public NeighborSearchIf {
 public:
  NeighborSearchModule(sc_core::sc_module_name name, BuildContext& ctx);

  ModuleDesign inventory() const override;

 protected:
  struct Found {
    int nearest = -1;
    std::vector<int> near;
    int candidates = 0;  // nodes whose configuration must be read and compared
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
  void finish_stage(int lane);
  void dedup_stage();

  struct Lane {
    BoundedFifo<Item>* to_collect;
    BoundedFifo<Item>* to_distance;
    BoundedFifo<Item>* to_finish;
    UnitActivity* lookup;
    UnitActivity* datapath;
    std::string name;
  };
  std::vector<Lane> lanes_;
  BoundedFifo<SearchJob>* steered_;
  UnitActivity* dedup_unit_;
  ActionCounter::Id distance_, steer_, dedup_pair_;
};

}  // namespace scalempa
