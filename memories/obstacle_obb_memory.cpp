#include "memories/obstacle_obb_memory.h"

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

ObstacleObbMemory::ObstacleObbMemory(sc_core::sc_module_name name, BuildContext& ctx)
    : PortedMemory(name, ctx.arch.memories.obstacle_obb, ctx.clock, {"obbs"}), ctx_(ctx) {}

void ObstacleObbMemory::start_task(TaskContext& task) {
  PortedMemory::start_task(task);
  obstacles_ = &task.task.obstacles;
}

ModuleDesign ObstacleObbMemory::inventory() const {
  // With the grid's AABB test the entry also holds the obstacle's AABB (six words).
  const bool aabb = ctx_.planner.obstacle_grid.aabb_test;
  ModuleDesign m{
      "obstacle_obb_memory",
      aabb ? "one OBB and its AABB (21 words) per entry" : "one OBB (15 words) per entry",
      {},
      {},
      {}};
  m.banks.push_back({kName, "obbs", ctx_.arch.memories.obstacle_obb.entries,
                     obb_bits(ctx_.arch) + (aabb ? 6 * word_bits(ctx_.arch) : 0),
                     "architecture.memories.obstacle_obb.entries"});
  // The obstacle grid's buffers hold OBB IDs.
  check_id_width(ctx_.arch.memories.obstacle_obb.entries, kIdBits,
                 "architecture.memories.obstacle_obb.entries", "obstacles");
  return ported(std::move(m), "architecture.memories.obstacle_obb");
}

}  // namespace scalempa
