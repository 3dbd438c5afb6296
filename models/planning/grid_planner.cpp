#include "models/planning/grid_planner.h"

#include "models/planning/checker/brute_force_checker.h"
#include "models/planning/checker/grid_checker.h"
#include "models/planning/checker/mbr_tree_checker.h"
#include "models/planning/index/brute_force_index.h"
#include "models/planning/index/grid_index.h"
#include "models/planning/index/mbr_tree_index.h"
#include "models/planning/rrt_star.h"

namespace scalempa {

std::unique_ptr<Planner> make_grid_planner(const PlannerConfig& config, const Robot& robot) {
  const int batch = config.batch_size();
  IndexFactory index = [&robot,
                        config](const ExplorationTree& tree) -> std::unique_ptr<NeighborIndex> {
    // The index the Neighbor Search variant follows (models/config/neighbor_index_kind.h).
    switch (config.features.index()) {
      case NeighborIndexKind::kGrid:
        return std::make_unique<GridIndex>(tree, robot, config);
      case NeighborIndexKind::kMbrTree:
        return std::make_unique<MbrTreeIndex>(tree, config.mbr_fanout, config.mbr_nn_leaves);
      case NeighborIndexKind::kBrute:
      case NeighborIndexKind::kAuto:
        break;
    }
    return std::make_unique<BruteForceIndex>(tree);
  };
  CheckerFactory checker = [&robot, config](
                               const std::vector<Obb>& obstacles,
                               const Deadline& deadline) -> std::unique_ptr<CollisionChecker> {
    // The pre-filter the Collision Check variant follows (models/config/collision_filter_kind.h).
    switch (config.features.filter()) {
      case CollisionFilterKind::kGrid:
        return std::make_unique<GridChecker>(robot, obstacles, config, deadline);
      case CollisionFilterKind::kMbrTree:
        return std::make_unique<MbrTreeChecker>(robot, obstacles, config);
      case CollisionFilterKind::kBrute:
      case CollisionFilterKind::kAuto:
        break;
    }
    return std::make_unique<BruteForceChecker>(robot, obstacles, config.resolution(),
                                               config.swept_margin, config.datapath);
  };
  return std::make_unique<RrtStarPlanner>(config, robot, batch, std::move(index),
                                          std::move(checker));
}

}  // namespace scalempa
