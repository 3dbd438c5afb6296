#pragma once
// A robot: its configuration space (dimension, joint limits) and the forward kinematics that
// turn a configuration into world-space link OBBs.
#include <string>
#include <vector>

#include "models/geometry/obb.h"
#include "models/robot/robot_spec.h"

namespace scalempa {

class Robot {
 public:
  // Builds a robot from its description. For a drone, `workspace_side` sets the limits: the body
  // stays inside the cube [-side/2, side/2]^3. Throws InputError if the description is unusable.
  static Robot from_spec(const RobotSpec& spec, double workspace_side = 40.0);

  const std::string& name() const { return spec_.name; }
  const RobotSpec& spec() const { return spec_; }
  bool is_drone() const { return spec_.kind == "drone"; }
  int dof() const { return static_cast<int>(lower_.size()); }
  int link_count() const { return is_drone() ? 1 : static_cast<int>(spec_.links.size()); }
  const Config& lower() const { return lower_; }
  const Config& upper() const { return upper_; }
  double workspace_side() const { return workspace_side_; }

  bool within_limits(const Config& q, double tol = 1e-9) const;

  // World poses of frames 0 (base) .. dof (after each joint) and dof+1 (tool).
  std::vector<Eigen::Isometry3d> frames(const Config& q) const;

  // The link OBBs at q; `out` is resized to link_count().
  void link_obbs(const Config& q, std::vector<Obb>& out) const;
  std::vector<Obb> link_obbs(const Config& q) const {
    std::vector<Obb> out;
    link_obbs(q, out);
    return out;
  }

  // The segment each link OBB encloses, at q (for tests and for drawing).
  std::vector<std::pair<Vec3, Vec3>> link_segments(const Config& q) const;

  // Radius of the ball around frame 1's origin that the chain can reach (environment.reach, or
  // the sum of the distances between consecutive frame origins, which no pose can exceed).
  double reach() const;
  Vec3 reach_center() const;

  // A bound on how far any point of the robot moves when the configuration changes by `step`:
  // |step| for the drone; for an arm, sum_i |step_i| x lever_i, where lever_i bounds the distance
  // from joint i's axis to any point of the links it moves.
  double displacement_bound(const Config& step) const;

 private:
  RobotSpec spec_;
  Config lower_, upper_;
  double workspace_side_ = 0;
  std::vector<double> levers_;
};

// A 3-vector of the robot description (an offset, an axis, an xyz) as a Vec3.
inline Vec3 spec_vec3(const std::vector<double>& v) {
  return Vec3(v[0], v[1], v[2]);
}

// A pose of the robot description (URDF xyz and fixed-axis rpy) as a transform.
Eigen::Isometry3d spec_pose(const PoseSpec& p);

// The OBB of a link: the segment a-b grown by `radius` on every side, its cross-section axes
// taken from `frame` (orthonormal), so that the box turns with the link.
Obb link_box(const Vec3& a, const Vec3& b, double radius, const Mat3& frame);

// True if any link OBB at q, grown by `margin` on every side, overlaps any obstacle (brute force
// SAT; the reference check).
bool config_in_collision(const Robot& robot, const Config& q, const std::vector<Obb>& obstacles,
                         double margin = 0);

}  // namespace scalempa
