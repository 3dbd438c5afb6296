#include "models/planning/grid_planner.h"

#include "models/planning/kernel_twins.h"
#include "models/planning/rrt_star.h"

namespace scalempa {

std::unique_ptr<Planner> make_grid_planner(const PlannerConfig& config, const Robot& robot) {
  const int batch = config.batch_size();
  // The twins the Neighbor Search and Collision Check variants name (models/config/kernel_twin.h).
  const NeighborIndexTwin index_twin = config.features.index();
  const CollisionFilterTwin filter_twin = config.features.filter();
  IndexFactory index = [&robot, config, index_twin](const ExplorationTree& tree) {
    return index_twin.make(tree, robot, config, index_twin.keys);
  };
  CheckerFactory checker = [&robot, config, filter_twin](const std::vector<Obb>& obstacles,
                                                         const Deadline& deadline) {
    return filter_twin.make(robot, obstacles, config, deadline, filter_twin.keys);
  };
  return std::make_unique<RrtStarPlanner>(config, robot, batch, std::move(index),
                                          std::move(checker));
}

}  // namespace scalempa
