#include "memories/obstacle_hash_grid_memory.h"

#include <algorithm>

#include "models/grid/hash_grid.h"

namespace scalempa {

ObstacleHashGridMemory::ObstacleHashGridMemory(sc_core::sc_module_name name, BuildContext& ctx)
    : PortedMemory(name, ctx.arch.memories.obstacle_hash_grid, ctx.clock, {"grid", "linked"}),
      ctx_(ctx) {}

void ObstacleHashGridMemory::start_task(TaskContext& task) {
  PortedMemory::start_task(task);
  const auto& cfg = ctx_.planner.obstacle_grid;
  const double cell = obstacle_cell_side(ctx_.robot, task.task.obstacles, cfg);
  grid_ = std::make_unique<ObstacleGrid>(task.task.obstacles, cfg, cell,
                                         ctx_.planner.features.hashing, task.kernel.deadline());
  if (grid_->timed_out())
    task.kernel.report_time_limit();
  else if (!grid_->ok())
    task.kernel.report_memory_full();
}

void ObstacleHashGridMemory::finish_task(PlanStats& stats) const {
  stats.obstacle_load_factor = std::max(stats.obstacle_load_factor, grid_->load_factor());
  stats.memory_kb_hashed += grid_->hashed_kb();
  stats.memory_kb_dense += grid_->dense_kb();
}

ModuleDesign ObstacleHashGridMemory::inventory() const {
  const auto& g = ctx_.arch.memories.obstacle_hash_grid;
  ModuleDesign m{"obstacle_hash_grid_memory", "Grid Memory and Linked Memory", {}, {}, {}};
  // An entry: the cell's 3D tag, a count, the local buffer and an overflow pointer.
  m.banks.push_back({kName, "grid", g.entries,
                     3 * kCoordBits + kCountBits + g.local_capacity * kIdBits + kPointerBits,
                     "architecture.memories.obstacle_hash_grid.entries"});
  m.banks.push_back({kName, "linked", g.linked_chunks, g.chunk_capacity * kIdBits + kPointerBits,
                     "architecture.memories.obstacle_hash_grid.linked_chunks"});
  // An overflow pointer names a Linked Memory chunk.
  check_id_width(g.linked_chunks, kPointerBits,
                 "architecture.memories.obstacle_hash_grid.linked_chunks", "chunks");
  return ported(std::move(m), "architecture.memories.obstacle_hash_grid");
}

}  // namespace scalempa
