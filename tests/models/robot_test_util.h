#pragma once
// The shared part of the robot tests (robot_kinematics_test.cpp, robot_obbs_and_limits_test.cpp):
// loading a shipped robot, configurations, frame origins and rotations, and the tolerances and
// comparisons of positions worked out by hand.
//
// A named namespace with inline definitions, so the files share one copy.
#include <string>

#include <gtest/gtest.h>

#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/util/rng.h"

namespace scalempa::robot_test {

constexpr double kPi = 3.14159265358979323846;
// The YAML files give pi/2 as 1.57079633 (3e-9 off) and limits to 8 decimals; over arm lengths of
// about a metre that is a few nm.
constexpr double kTol = 1e-7;

inline Robot load(const std::string& name, double workspace_side = 40.0) {
  return Robot::from_spec(load_robot_spec(name, SCALEMPA_CONFIGS), workspace_side);
}

inline Config zeros(const Robot& r) {
  return Config::Zero(r.dof());
}

inline Config random_within_limits(const Robot& r, Rng& rng) {
  Config q(r.dof());
  for (int i = 0; i < r.dof(); ++i) q[i] = rng.uniform(r.lower()[i], r.upper()[i]);
  return q;
}

inline Vec3 origin(const Robot& r, const Config& q, int frame) {
  return r.frames(q).at(static_cast<std::size_t>(frame)).translation();
}

inline Mat3 rot(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

#define EXPECT_VEC_NEAR(actual, expected, tol)                    \
  EXPECT_LE(((actual) - (expected)).cwiseAbs().maxCoeff(), (tol)) \
      << "actual   " << (actual).transpose() << "\nexpected " << (expected).transpose()

#define EXPECT_MAT_NEAR(actual, expected, tol)                                            \
  EXPECT_LE(((actual) - (expected)).cwiseAbs().maxCoeff(), (tol)) << (actual) << "\nvs\n" \
                                                                  << (expected)

}  // namespace scalempa::robot_test
