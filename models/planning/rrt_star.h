#pragma once
// The one RRT* core behind the tree and grid planners: the batch steps of RrtKernel (see
// rrt_kernel.h for their semantics) run back to back with a neighbour index and a collision
// checker chosen by the planner. With batch size 1 it is sequential RRT*.
#include <functional>
#include <memory>

#include "models/planning/collision_checker.h"
#include "models/planning/neighbor_index.h"
#include "models/planning/planner.h"
#include "models/util/deadline.h"

namespace scalempa {

using IndexFactory = std::function<std::unique_ptr<NeighborIndex>(const ExplorationTree&)>;
// A checker for a task's obstacles; what it builds stops at the task's deadline.
using CheckerFactory = std::function<std::unique_ptr<CollisionChecker>(
    const std::vector<Obb>& obstacles, const Deadline& deadline)>;

class RrtStarPlanner : public Planner {
 public:
  RrtStarPlanner(const PlannerConfig& config, const Robot& robot, int batch_size,
                 IndexFactory make_index, CheckerFactory make_checker);
  PlanResult plan(const Task& task, const PlanOptions& options) override;

  // r_near for a tree of n nodes in d dimensions.
  static double near_radius(const PlannerConfig& config, int n, int d);
  // x_new: one stride from `from` toward `to` (or `to` itself if closer).
  static Config steer(const Config& from, const Config& to, double stride);

 private:
  PlannerConfig config_;
  const Robot& robot_;
  int batch_size_;
  IndexFactory make_index_;
  CheckerFactory make_checker_;
};

}  // namespace scalempa
