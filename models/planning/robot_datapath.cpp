#include "models/planning/robot_datapath.h"

#include "models/planning/collision_checker.h"

namespace scalempa {

RobotDatapath::RobotDatapath(const DatapathConfig& datapath, const Robot& robot) : robot_(&robot) {
  if (!datapath.fixed()) return;
  words_.emplace(robot, datapath.bits);
  kinematics_.emplace(robot, datapath.bits);
}

Config RobotDatapath::check_point(const Config& a, const Config& b, int k, int points) const {
  const double s = static_cast<double>(k) / (points - 1);
  const Config q = a + s * (b - a);
  return words_ ? words_->round(q) : q;
}

double RobotDatapath::motion_margin(const Config& a, const Config& b, int points,
                                    bool swept) const {
  if (!words_ || !swept) return CollisionChecker::motion_margin(*robot_, a, b, points, swept);
  const Config step = ((b - a) / (points - 1)).cwiseAbs();
  return 0.5 * robot_->displacement_bound(step + Config::Constant(step.size(), words_->ulp()));
}

void RobotDatapath::link_obbs(const Config& q, std::vector<Obb>& out) const {
  if (kinematics_)
    kinematics_->link_obbs(q, out);
  else
    robot_->link_obbs(q, out);
}

}  // namespace scalempa
