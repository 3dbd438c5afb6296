#include "models/planning/obstacle_sat.h"

#include <algorithm>

#include "models/geometry/sat.h"

namespace scalempa {

ObstacleSat::ObstacleSat(const RobotDatapath& datapath, const Robot& robot,
                         const std::vector<Obb>& obstacles, double resolution, bool swept_margin) {
  if (!datapath.fixed()) return;
  double range = robot.is_drone() ? robot.workspace_side() / 2
                                  : robot.reach_center().cwiseAbs().maxCoeff() + robot.reach();
  double half = 0;
  for (const Obb& o : obstacles) {
    range = std::max(range, o.center.cwiseAbs().maxCoeff());
    half = std::max(half, o.half_extents.maxCoeff());
  }
  // A check step moves no joint by more than the resolution (plus an ulp, its points being
  // words: RobotDatapath::motion_margin), so its swept margin is at most half the displacement
  // bound of that step on every joint; the kinematics grow each box by its error bound.
  const double step = resolution + datapath.words()->ulp();
  const double margin =
      swept_margin ? 0.5 * robot.displacement_bound(Config::Constant(robot.dof(), step)) : 0;
  const double growth = datapath.kinematics()->max_growth();
  range += growth;
  for (const Obb& l : robot.link_obbs(Config::Zero(robot.dof())))
    half = std::max(half, l.half_extents.maxCoeff() + margin + growth);
  fixed_.emplace(datapath.words()->format().bits(), range, half);
}

bool ObstacleSat::overlap(const Obb& link, const Obb& obstacle) const {
  if (!fixed_) return obb_overlap(link, obstacle);
  if (!fixed_->in_range(link) || !fixed_->in_range(obstacle)) return true;
  return fixed_->overlap(link, obstacle);
}

}  // namespace scalempa
