#include "memories/multires_hash_grid_memory.h"

#include "models/grid/hash_grid.h"

namespace scalempa {

MultiresHashGridMemory::MultiresHashGridMemory(sc_core::sc_module_name name, BuildContext& ctx)
    : PortedMemory(name, ctx.arch.memories.multires_hash_grid, ctx.clock, {"grid", "linked"}),
      ctx_(ctx) {}

void MultiresHashGridMemory::start_task(TaskContext& task) {
  PortedMemory::start_task(task);
  index_ = std::make_unique<GridIndex>(task.kernel.tree(), ctx_.robot, ctx_.planner);
}

void MultiresHashGridMemory::finish_task(PlanStats& stats) const {
  index_->finish(stats);
}

ModuleDesign MultiresHashGridMemory::inventory() const {
  const auto& g = ctx_.arch.memories.multires_hash_grid;
  const int levels = ctx_.planner.features.multi_resolution ? ctx_.planner.node_grid.levels : 1;
  const int D = ctx_.arch.max_dof;
  ModuleDesign m{
      "multires_hash_grid_memory", "Grid Memory (all levels) and Linked Memory", {}, {}, {}};
  // An entry: the cell's D-dimensional tag, a count, the local buffer and an overflow pointer.
  m.banks.push_back({kName, "grid", static_cast<std::int64_t>(levels) * g.entries,
                     D * kCoordBits + kCountBits + g.local_capacity * kIdBits + kPointerBits,
                     "architecture.memories.multires_hash_grid.entries"});
  m.banks.push_back({kName, "linked", g.linked_chunks, g.chunk_capacity * kIdBits + kPointerBits,
                     "architecture.memories.multires_hash_grid.linked_chunks"});
  // An overflow pointer names a Linked Memory chunk.
  check_id_width(g.linked_chunks, kPointerBits,
                 "architecture.memories.multires_hash_grid.linked_chunks", "chunks");
  return ported(std::move(m), "architecture.memories.multires_hash_grid");
}

}  // namespace scalempa
