#pragma once
// The Multi-resolution Hash-grid Memory (Sec. IV-A, IV-B): the node hash grid of every level in
// one Grid Memory bank and the Linked Memory the levels share. Its contents are the task's grid
// index over the tree (contents<GridIndex>()), which the Grid Search Engine looks cells up in and
// inserts committed nodes into; the engine pays each lookup's probes and overflow hops here.
#include <memory>

#include "memories/memory_factory.h"
#include "models/planning/index/grid_index.h"

namespace scalempa {

class MultiresHashGridMemory : public PortedMemory {
 public:
  static constexpr const char* kName = "multires_hash_grid_memory";
  MultiresHashGridMemory(sc_core::sc_module_name name, BuildContext& ctx);

  void start_task(TaskContext& task) override;
  void finish_task(PlanStats& stats) const override;
  ModuleDesign inventory() const override;
  std::any contents() override { return index_.get(); }

 private:
  const BuildContext& ctx_;
  std::unique_ptr<GridIndex> index_;
};

}  // namespace scalempa
