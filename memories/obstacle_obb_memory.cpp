#include "memories/obstacle_obb_memory.h"

#include "models/power/datapath_widths.h"

namespace scalempa {

ObstacleObbMemory::ObstacleObbMemory(sc_core::sc_module_name name, BuildContext& ctx)
    : PortedMemory(name, ctx.arch.memories.obstacle_obb, ctx.clock, {"obbs"}), ctx_(ctx) {}

void ObstacleObbMemory::start_task(TaskContext& task) {
  HardwarePart::start_task(task);
  obstacles_ = &task.task.obstacles;
}

ModuleDesign ObstacleObbMemory::inventory() const {
  ModuleDesign m{"obstacle_obb_memory", "one OBB (15 words) per entry", {}, {}, {}};
  m.banks.push_back({kName, "obbs", ctx_.arch.memories.obstacle_obb.entries, kObbBits,
                     "architecture.memories.obstacle_obb.entries"});
  return m;
}

}  // namespace scalempa
