#pragma once
// The Obstacle OBB Memory: one OBB (centre, half extents, rotation: 15 words) per entry. Its
// contents are the task's obstacles (contents<const std::vector<Obb>>()); Collision Check loads
// its SAT candidates from it.
#include <vector>

#include "memories/memory_factory.h"
#include "models/geometry/obb.h"

namespace scalempa {

class ObstacleObbMemory : public PortedMemory {
 public:
  static constexpr const char* kName = "obstacle_obb_memory";
  ObstacleObbMemory(sc_core::sc_module_name name, BuildContext& ctx);

  void start_task(TaskContext& task) override;
  ModuleDesign inventory() const override;
  std::any contents() override { return obstacles_; }

 private:
  const BuildContext& ctx_;
  const std::vector<Obb>* obstacles_ = nullptr;
};

}  // namespace scalempa
