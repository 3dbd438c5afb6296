#pragma once
// The Obstacle Hash-grid Memory (Sec. III-A, IV-B): the obstacle hash grid of the task, its Grid
// Memory (entries with a local buffer of obstacle IDs) and its Linked Memory (overflow chunks) as
// two banks. Built for each task from the obstacles; if they do not fit, the task ends
// memory_full as the software planner's does. Contents: contents<const ObstacleGrid>().
#include <memory>

#include "memories/memory_factory.h"
#include "models/grid/obstacle_grid.h"

namespace scalempa {

class ObstacleHashGridMemory : public PortedMemory {
 public:
  static constexpr const char* kName = "obstacle_hash_grid_memory";
  ObstacleHashGridMemory(sc_core::sc_module_name name, BuildContext& ctx);

  void start_task(TaskContext& task) override;
  void finish_task(PlanStats& stats) const override;
  ModuleDesign inventory() const override;
  std::any contents() override { return static_cast<const ObstacleGrid*>(grid_.get()); }

 private:
  const BuildContext& ctx_;
  std::unique_ptr<ObstacleGrid> grid_;
};

}  // namespace scalempa
