#pragma once
// Collision checking of robot configurations and motions against one task's obstacles.
// Implementations differ only in how they find the candidate obstacles of each robot OBB (all of
// them, an R-tree, the obstacle hash grid); every candidate is decided by SAT, so all of them
// give the same answers.
#include <vector>

#include "models/geometry/obb.h"
#include "models/planning/obstacle_sat.h"
#include "models/planning/plan_stats.h"
#include "models/planning/robot_datapath.h"
#include "models/robot/robot.h"

namespace scalempa {

class CollisionChecker {
 public:
  // `datapath`: the arithmetic of each SAT decision (ObstacleSat); the CPU baselines' default is
  // double precision.
  CollisionChecker(const Robot& robot, const std::vector<Obb>& obstacles, double resolution,
                   bool swept_margin = true, const DatapathConfig& datapath = {})
      : robot_(robot),
        obstacles_(obstacles),
        resolution_(resolution),
        swept_margin_(swept_margin),
        datapath_(datapath, robot),
        sat_(datapath_, robot, obstacles, resolution, swept_margin) {}
  virtual ~CollisionChecker() = default;

  // True if the robot at q, its link OBBs grown by `margin` on every side, overlaps no obstacle.
  bool config_free(const Config& q, PlanStats& stats, double margin = 0);
  // True if every check point of the motion a -> b except a itself is free (a is a tree node,
  // already known free). Stops at the first colliding point. With the swept margin, each point
  // is checked with the links grown by half the largest distance any robot point moves between
  // two check points (motion_margin), so the motion is free between the points too.
  bool motion_free(const Config& a, const Config& b, PlanStats& stats);

  // The check points of a -> b are a + k/(q-1) (b - a), k = 1 .. q-1 (RobotDatapath::check_point:
  // rounded to words in fixed mode). The margin here is double precision's.
  static int check_points(const Config& a, const Config& b, double resolution);
  static double motion_margin(const Robot& robot, const Config& a, const Config& b, int points,
                              bool swept);

  const Robot& robot() const { return robot_; }
  const std::vector<Obb>& obstacles() const { return obstacles_; }
  double resolution() const { return resolution_; }
  // False if the checker could not be built (its grid memory is full); the task cannot be planned.
  virtual bool ready() const { return true; }
  // True if building it ran into the task's time limit (then not ready(): the task ends
  // `time_limit`, not `memory_full`).
  virtual bool timed_out() const { return false; }
  // Memory figures for the report (grid checkers).
  virtual void finish(PlanStats& /*stats*/) const {}

 protected:
  // Appends the obstacle indices that may overlap `box`, each once.
  virtual void candidates(const Obb& box, std::vector<int>& out, PlanStats& stats) = 0;

 private:
  const Robot& robot_;
  const std::vector<Obb>& obstacles_;
  double resolution_;
  bool swept_margin_;
  RobotDatapath datapath_;
  ObstacleSat sat_;
  std::vector<Obb> links_;
  std::vector<int> scratch_;
};

}  // namespace scalempa
