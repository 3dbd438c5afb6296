// The grid planner's paths on small generated task sets, for the drone and the three arms:
// valid paths, re-checked independently with FCL at the planner's check points and at a ten
// times finer step (grid_planner_bench.h has the task sets and the cached plans).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include "grid_planner_bench.h"
#include "models/geometry/motion.h"
#include "models/planning/planner.h"
#include "models/robot/robot.h"

namespace scalempa {
namespace {
using namespace grid_planner_test;

bool has_planner(const std::string& name) {
  const auto names = planner_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

// ---------------------------------------------------------------------------------------------
// Independent collision check with FCL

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
std::vector<Config> segment_points(const Config& a, const Config& b, double resolution,
                                   int divisor) {
  const int n = divisor * (motion_check_points((b - a).norm(), resolution) - 1);
  std::vector<Config> out;
  for (int i = 1; i <= n; ++i) out.push_back(a + (static_cast<double>(i) / n) * (b - a));
  return out;
}

// Start and goal, joint limits, the cost, and every point of every segment (at the planner's
// check points, `divisor` times finer) free by FCL. Returns the number of segments with a
// colliding point.
int check_path(const Bench& s, const Task& task, const PlanResult& r, double resolution,
               int divisor) {
  EXPECT_TRUE(r.success);
  if (r.path.size() < 2) {
    ADD_FAILURE() << "path of " << r.path.size() << " points";
    return 1;
  }
  EXPECT_LE((r.path.front() - task.start).norm(), 1e-9);
  EXPECT_LE((r.path.back() - task.goal).norm(), 1e-9);
  const FclScene scene(s.robot, task.obstacles);
  EXPECT_FALSE(scene.collides(r.path.front())) << "start";
  double cost = 0;
  int bad_segments = 0;
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    EXPECT_TRUE(s.robot.within_limits(r.path[k])) << "waypoint " << k;
    cost += (r.path[k] - r.path[k - 1]).norm();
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

// ---------------------------------------------------------------------------------------------
// Paths

std::vector<std::string> path_planners() {
  std::vector<std::string> planners = {"grid", "tree-brute"};
  if (has_planner("tree")) planners.push_back("tree");
  return planners;
}

// Every solved task's path by FCL, at `divisor` check points per planner check point. Failed
// tasks must say why.
void check_paths(const std::string& robot, int divisor) {
  const Bench& s = setup(robot);
  for (const std::string& p : path_planners()) {
    const auto& rs = plans(robot, p);
    const double resolution = config_of(robot, p).resolution();
    int solved = 0, bad = 0;
    for (std::size_t t = 0; t < rs.size(); ++t) {
      SCOPED_TRACE(robot + " " + p + " task " + std::to_string(t));
      const PlanResult& r = rs[t];
      EXPECT_EQ(r.task_id, s.tasks.tasks[t].id);
      if (!r.success) {
        // The grid planner's node grid can fill up on a long search (viperx300 task 1, which no
        // planner solves within max_iterations).
        if (p == "grid") {
          EXPECT_TRUE(r.termination == "iteration_cap" || r.termination == "memory_full")
              << r.termination;
        } else {
          EXPECT_EQ(r.termination, "iteration_cap");
        }
        EXPECT_TRUE(r.path.empty());
        continue;
      }
      ++solved;
      EXPECT_EQ(r.termination, "solved");
      bad += check_path(s, s.tasks.tasks[t], r, resolution, divisor) > 0;
    }
    std::printf(
        "[ measured ] %s %s: %d of %zu tasks solved, %d paths with a colliding point at "
        "%d point(s) per planner check interval\n",
        robot.c_str(), p.c_str(), solved, rs.size(), bad, divisor);
    EXPECT_GE(solved, static_cast<int>(rs.size()) - 1) << robot << " " << p;
  }
}

// The planner's own guarantee, checked independently: FCL finds no collision at any point the
// planner's motion check visited on the path.
TEST_P(GridPlannerPaths, PathsAreFreeAtThePlannersCheckPointsByFcl) {
  check_paths(GetParam(), 1);
}

// Ten times finer than the planner checked (spacing resolution / 10 or less, the planner's points
// included): what lies between its check points. The planner only checks at its resolution, so a
// failure here while the test above passes is a motion that clips an obstacle between two check
// points (a discretisation miss, not a missed or wrong check).
TEST_P(GridPlannerPaths, PathsAreFreeAtATenTimesFinerStepByFcl) {
  check_paths(GetParam(), 10);
}

// The one instantiation of GridPlannerPaths: it also runs the TEST_Ps of
// grid_planner_variants_test.cpp.
INSTANTIATE_TEST_SUITE_P(Robots, GridPlannerPaths, ::testing::ValuesIn(kRobots),
                         [](const auto& i) { return i.param; });

}  // namespace
}  // namespace scalempa
