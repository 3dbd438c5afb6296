#pragma once
// MOPED-like collision checking: a robot OBB's SAT candidates are the obstacles an
// ObstacleMbrTree query keeps (those whose AABB meets the OBB's AABB), in its order.
#include "models/config/planner_config.h"
#include "models/planning/checker/obstacle_mbr_tree.h"
#include "models/planning/collision_checker.h"

namespace scalempa {

class MbrTreeChecker : public CollisionChecker {
 public:
  // `fanout`: entries per node (architecture.collision_check.mbr_tree.fanout).
  MbrTreeChecker(const Robot& robot, const std::vector<Obb>& obstacles, const PlannerConfig& config,
                 int fanout)
      : CollisionChecker(robot, obstacles, config.resolution(), config.swept_margin,
                         config.datapath),
        tree_(obstacles, fanout) {}

  // What a query counts in the stats: its box tests and the records it read. The timed module
  // counts its queries with this too.
  static void count(const ObstacleMbrTree::Query& query, PlanStats& stats) {
    stats.obstacle_box_tests += query.entry_tests;
    stats.obstacle_records.add(query.records());
  }

 protected:
  void candidates(const Obb& box, std::vector<int>& out, PlanStats& stats) override {
    tree_.query(box.aabb(), out, query_);
    count(query_, stats);
  }

 private:
  ObstacleMbrTree tree_;
  ObstacleMbrTree::Query query_;
};

}  // namespace scalempa
