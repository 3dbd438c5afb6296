#include "models/planning/collision_checker.h"

#include "models/geometry/motion.h"

namespace scalempa {

int CollisionChecker::check_points(const Config& a, const Config& b, double resolution) {
  return motion_check_points((b - a).norm(), resolution);
}

double CollisionChecker::motion_margin(const Robot& robot, const Config& a, const Config& b,
                                       int points, bool swept) {
  if (!swept) return 0;
  return 0.5 * robot.displacement_bound((b - a) / (points - 1));
}

bool CollisionChecker::config_free(const Config& q, PlanStats& stats, double margin) {
  ++stats.check_points;
  datapath_.link_obbs(q, links_);
  for (Obb& link : links_) {
    link.half_extents.array() += margin;
    scratch_.clear();
    candidates(link, scratch_, stats);
    stats.sat_candidates_per_obb.add(static_cast<std::int64_t>(scratch_.size()));
    for (int k : scratch_) {
      ++stats.sat_tests;
      if (sat_.overlap(link, obstacles_[static_cast<std::size_t>(k)])) return false;
    }
  }
  return true;
}

bool CollisionChecker::motion_free(const Config& a, const Config& b, PlanStats& stats) {
  ++stats.motions_checked;
  const int q = check_points(a, b, resolution_);
  const double margin = datapath_.motion_margin(a, b, q, swept_margin_);
  for (int k = 1; k < q; ++k) {
    if (!config_free(datapath_.check_point(a, b, k, q), stats, margin)) return false;
  }
  return true;
}

}  // namespace scalempa
