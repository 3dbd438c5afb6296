#include "models/robot/robot.h"

#include <algorithm>
#include <cmath>

#include "models/geometry/sat.h"
#include "models/util/input_error.h"

namespace scalempa {

Eigen::Isometry3d spec_pose(const PoseSpec& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = spec_vec3(p.xyz);
  // URDF rpy: fixed-axis X (roll), then Y (pitch), then Z (yaw): R = Rz(y) Ry(p) Rx(r).
  t.linear() =
      (Eigen::AngleAxisd(p.rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(p.rpy[1], Vec3::UnitY()) *
       Eigen::AngleAxisd(p.rpy[0], Vec3::UnitX()))
          .toRotationMatrix();
  return t;
}

Obb link_box(const Vec3& a, const Vec3& b, double radius, const Mat3& frame) {
  Obb box;
  box.center = 0.5 * (a + b);
  const Vec3 d = b - a;
  const double length = d.norm();
  if (length < 1e-9) {
    box.rotation = frame;
    box.half_extents = Vec3::Constant(radius);
    return box;
  }
  const Vec3 u = d / length;
  // The frame axis least parallel to the segment, made orthogonal to it.
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(frame.col(k).dot(u)) < std::abs(frame.col(best).dot(u))) best = k;
  }
  const Vec3 v = (frame.col(best) - frame.col(best).dot(u) * u).normalized();
  box.rotation.col(0) = u;
  box.rotation.col(1) = v;
  box.rotation.col(2) = u.cross(v);
  box.half_extents = Vec3(0.5 * length + radius, radius, radius);
  return box;
}

Robot Robot::from_spec(const RobotSpec& spec, double workspace_side) {
  Robot r;
  r.spec_ = spec;
  r.workspace_side_ = workspace_side;
  if (spec.kind == "drone") {
    if (!(workspace_side > 0))
      throw KeyError("workload.workspace", "the drone's workspace side must be > 0");
    r.lower_.resize(3);
    r.upper_.resize(3);
    for (int k = 0; k < 3; ++k) {
      const double margin = spec.body_half_extents[static_cast<std::size_t>(k)];
      if (2 * margin >= workspace_side) {
        throw KeyError("workload.workspace", "robot " + spec.name +
                                                 ": its body does not fit a workspace of side " +
                                                 std::to_string(workspace_side));
      }
      r.lower_[k] = -0.5 * workspace_side + margin;
      r.upper_[k] = 0.5 * workspace_side - margin;
    }
    return r;
  }
  if (spec.links.empty()) throw KeyError("robot.links", "robot " + spec.name + " has zero links");
  const int n = static_cast<int>(spec.joints.size());
  if (n < 1 || n > kMaxDof)
    throw KeyError("robot.joints", "robot " + spec.name + ": need 1 to 8 joints");
  r.lower_.resize(n);
  r.upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    r.lower_[i] = spec.joints[static_cast<std::size_t>(i)].limits[0];
    r.upper_[i] = spec.joints[static_cast<std::size_t>(i)].limits[1];
  }
  // Lever of joint i: the chain from the frame before it (its axis passes through frame i-1's
  // origin with DH, frame i's with URDF origins) to the tool, plus the largest link box corner
  // and link-point offset. Consecutive frame origins are a fixed distance apart, so q = 0 will do.
  const auto f = r.frames(Config::Zero(n));
  double pad = 0;
  for (const LinkSpec& l : spec.links) {
    pad = std::max(pad, std::sqrt(3.0) * l.radius + std::max(spec_vec3(l.from.offset).norm(),
                                                             spec_vec3(l.to.offset).norm()));
  }
  r.levers_.assign(static_cast<std::size_t>(n), pad);
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = static_cast<std::size_t>(i); k + 1 < f.size(); ++k) {
      r.levers_[static_cast<std::size_t>(i)] +=
          (f[k + 1].translation() - f[k].translation()).norm();
    }
  }
  return r;
}

bool Robot::within_limits(const Config& q, double tol) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    if (!(q[i] >= lower_[i] - tol && q[i] <= upper_[i] + tol)) return false;
  }
  return true;
}

std::vector<Eigen::Isometry3d> Robot::frames(const Config& q) const {
  std::vector<Eigen::Isometry3d> f;
  if (is_drone()) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = q.head<3>();
    f.assign(2, t);
    return f;
  }
  const bool dh = spec_.convention == "dh";
  Eigen::Isometry3d t = spec_pose(spec_.base);
  f.push_back(t);
  for (int i = 0; i < dof(); ++i) {
    const JointSpec& j = spec_.joints[static_cast<std::size_t>(i)];
    if (dh) {
      t = t * Eigen::AngleAxisd(q[i] + j.dh.theta_offset, Vec3::UnitZ()) *
          Eigen::Translation3d(j.dh.a, 0, j.dh.d) * Eigen::AngleAxisd(j.dh.alpha, Vec3::UnitX());
    } else {
      t = t * spec_pose(j.origin) * Eigen::AngleAxisd(q[i], spec_vec3(j.axis).normalized());
    }
    f.push_back(t);
  }
  f.push_back(t * spec_pose(spec_.tool));
  return f;
}

std::vector<std::pair<Vec3, Vec3>> Robot::link_segments(const Config& q) const {
  std::vector<std::pair<Vec3, Vec3>> segs;
  if (is_drone()) {
    segs.emplace_back(q.head<3>(), q.head<3>());
    return segs;
  }
  const auto f = frames(q);
  for (const LinkSpec& l : spec_.links) {
    segs.emplace_back(f[static_cast<std::size_t>(l.from.frame)] * spec_vec3(l.from.offset),
                      f[static_cast<std::size_t>(l.to.frame)] * spec_vec3(l.to.offset));
  }
  return segs;
}

void Robot::link_obbs(const Config& q, std::vector<Obb>& out) const {
  if (is_drone()) {
    out.resize(1);
    out[0].center = q.head<3>();
    out[0].rotation = Mat3::Identity();
    out[0].half_extents = spec_vec3(spec_.body_half_extents);
    return;
  }
  const auto f = frames(q);
  out.resize(spec_.links.size());
  for (std::size_t k = 0; k < spec_.links.size(); ++k) {
    const LinkSpec& l = spec_.links[k];
    const auto& fa = f[static_cast<std::size_t>(l.from.frame)];
    const auto& fb = f[static_cast<std::size_t>(l.to.frame)];
    out[k] =
        link_box(fa * spec_vec3(l.from.offset), fb * spec_vec3(l.to.offset), l.radius, fa.linear());
  }
}

double Robot::reach() const {
  if (spec_.environment.reach > 0) return spec_.environment.reach;
  if (is_drone()) return 0.5 * workspace_side_;
  const auto f = frames(Config::Zero(dof()));
  double sum = 0;
  for (std::size_t i = 2; i < f.size(); ++i)
    sum += (f[i].translation() - f[i - 1].translation()).norm();
  return sum;
}

Vec3 Robot::reach_center() const {
  if (is_drone()) return Vec3::Zero();
  return frames(Config::Zero(dof()))[1].translation();
}

double Robot::displacement_bound(const Config& step) const {
  if (is_drone()) return step.norm();
  double d = 0;
  for (int i = 0; i < dof(); ++i) d += std::abs(step[i]) * levers_[static_cast<std::size_t>(i)];
  return d;
}

bool config_in_collision(const Robot& robot, const Config& q, const std::vector<Obb>& obstacles,
                         double margin) {
  std::vector<Obb> links = robot.link_obbs(q);
  for (Obb& l : links) {
    l.half_extents.array() += margin;
    for (const Obb& o : obstacles) {
      if (obb_overlap(l, o)) return true;
    }
  }
  return false;
}

}  // namespace scalempa
