#pragma once
// An independent re-check of a planned path with FCL (its box-box test, not our SAT): start,
// goal, joint limits, cost, and every point of every segment at the planner's check points or a
// `divisor` times finer step. Shared by the software planners' path tests and the accelerator
// designs' (tests/sim).
#include <memory>
#include <string>
#include <vector>

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include "models/fixed/config_words.h"
#include "models/geometry/motion.h"
#include "models/planning/planner.h"
#include "models/robot/robot.h"

namespace scalempa {

class FclScene {
 public:
  FclScene(const Robot& robot, const std::vector<Obb>& obstacles) : robot_(robot) {
    for (const Obb& o : obstacles) obstacles_.push_back(object(o));
  }

  // True if any link OBB at q overlaps any obstacle (FCL's box-box test).
  bool collides(const Config& q) const {
    for (const Obb& link : robot_.link_obbs(q)) {
      const auto l = object(link);
      for (const auto& o : obstacles_) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(l.get(), o.get(), request, result);
        if (result.isCollision()) return true;
      }
    }
    return false;
  }

 private:
  static std::unique_ptr<fcl::CollisionObjectd> object(const Obb& box) {
    auto shape = std::make_shared<fcl::Boxd>(2.0 * box.half_extents);  // full side lengths
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = box.rotation;
    tf.translation() = box.center;
    return std::make_unique<fcl::CollisionObjectd>(shape, tf);
  }

  const Robot& robot_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles_;
};

// The points of the segment a -> b that the planner's motion check visits (Q of them, spacing at
// most `resolution`), each interval cut into `divisor` equal parts; b included, a not.
inline std::vector<Config> segment_points(const Config& a, const Config& b, double resolution,
                                          int divisor) {
  const int n = divisor * (motion_check_points((b - a).norm(), resolution) - 1);
  std::vector<Config> out;
  for (int i = 1; i <= n; ++i) out.push_back(a + (static_cast<double>(i) / n) * (b - a));
  return out;
}

// Start and goal, joint limits, the cost, and every point of every segment (at the planner's
// check points, `divisor` times finer) free by FCL. With `words` (a fixed datapath) the path is
// of configuration words from the rounded start to the rounded goal, and its cost the sum of
// its edges as the datapath rounds them. Returns the number of segments with a colliding point.
inline int check_path(const Robot& robot, const Task& task, const PlanResult& r, double resolution,
                      int divisor, const ConfigWords* words = nullptr) {
  EXPECT_TRUE(r.success);
  if (r.path.size() < 2) {
    ADD_FAILURE() << "path of " << r.path.size() << " points";
    return 1;
  }
  const Config start = words ? words->round(task.start) : task.start;
  const Config goal = words ? words->round(task.goal) : task.goal;
  EXPECT_LE((r.path.front() - start).norm(), 1e-9);
  EXPECT_LE((r.path.back() - goal).norm(), 1e-9);
  const FclScene scene(robot, task.obstacles);
  EXPECT_FALSE(scene.collides(r.path.front())) << "start";
  double cost = 0;
  int bad_segments = 0;
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    EXPECT_TRUE(robot.within_limits(r.path[k])) << "waypoint " << k;
    if (words) EXPECT_TRUE(words->is_word(r.path[k])) << "waypoint " << k;
    cost += words ? words->edge(r.path[k - 1], r.path[k]) : (r.path[k] - r.path[k - 1]).norm();
    const std::vector<Config> points =
        segment_points(r.path[k - 1], r.path[k], resolution, divisor);
    int first = -1, last = -1;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      if (!scene.collides(points[static_cast<std::size_t>(i)])) continue;
      if (first < 0) first = i + 1;
      last = i + 1;
    }
    if (first > 0) {
      ++bad_segments;
      ADD_FAILURE() << "segment " << k << " of " << r.path.size() - 1 << " (length "
                    << (r.path[k] - r.path[k - 1]).norm() << "): points " << first << ".." << last
                    << " of " << points.size() << " (planner's check "
                    << "points cut " << divisor << " times finer) collide";
    }
  }
  EXPECT_NEAR(r.path_cost, cost, 1e-9 * (1 + cost));
  return bad_segments;
}

// check_path, `divisor` times finer, for every solved result of `results` (those of `tasks`, in
// order), each under a trace naming its task. Returns how many were solved.
inline int expect_solved_paths_free(const Robot& robot, const std::vector<Task>& tasks,
                                    const std::vector<PlanResult>& results, double resolution,
                                    int divisor, const ConfigWords* words = nullptr) {
  int solved = 0;
  for (std::size_t t = 0; t < results.size(); ++t) {
    if (!results[t].success) continue;
    ++solved;
    SCOPED_TRACE("task " + std::to_string(t));
    EXPECT_EQ(check_path(robot, tasks[t], results[t], resolution, divisor, words), 0);
  }
  return solved;
}

}  // namespace scalempa
