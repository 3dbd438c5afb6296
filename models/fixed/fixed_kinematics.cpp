#include "models/fixed/fixed_kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace scalempa {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kMaxTableBits = 12;
// Covers what the double evaluation of an exact product adds at 32 bits (relative 2^-52) and the
// phase's own round-off: far below any ulp of the formats, but the bound must hold.
constexpr double kSlack = 1e-12;

Mat3 cross_matrix(const Vec3& k) {
  Mat3 m;
  m << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return m;
}

// Orthonormal columns spanning what `m` (a rounded rotation) spans: Gram-Schmidt. The link box's
// axes must be orthonormal for the SAT; any orthonormal cross-section of the grown box still
// holds the link.
Mat3 orthonormal(const Mat3& m) {
  Mat3 q;
  q.col(0) = m.col(0).normalized();
  q.col(1) = (m.col(1) - m.col(1).dot(q.col(0)) * q.col(0)).normalized();
  q.col(2) = q.col(0).cross(q.col(1));
  return q;
}

}  // namespace

FixedKinematics::FixedKinematics(const Robot& robot, int bits)
    : robot_(&robot),
      unit_(FixedFormat::for_range(bits, 1.5)),
      position_(FixedFormat(bits, 0)),
      table_bits_(0) {
  const RobotSpec& spec = robot.spec();
  growth_.assign(static_cast<std::size_t>(robot.link_count()), 0.0);
  if (robot.is_drone()) return;  // the box is the configuration word itself: nothing to grow

  const double u = unit_.ulp();
  table_bits_ = table_bits_for(bits);
  const int n = 1 << table_bits_;
  const double h = kTwoPi / n;
  table_.resize(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j <= n; ++j)
    table_[static_cast<std::size_t>(j)] = unit_.to_double(unit_.to_raw(std::sin(h * j)));
  // Interpolation, the entries' rounding (a convex combination of them), the fraction's rounding
  // to `bits` bits times the step between entries, the output's rounding.
  trig_error_ = h * h / 8 + 0.5 * u + (h + u) * std::ldexp(1.0, -(bits + 1)) + 0.5 * u + kSlack;

  // The position word holds every point of the chain: no sum of offsets exceeds this.
  dh_ = spec.convention == "dh";
  double reach = spec_vec3(spec.base.xyz).norm() + spec_vec3(spec.tool.xyz).norm();
  for (const JointSpec& j : spec.joints)
    reach += dh_ ? Vec3(j.dh.a, 0, j.dh.d).norm() : spec_vec3(j.origin.xyz).norm();
  double offset = 0;
  for (const LinkSpec& l : spec.links)
    offset = std::max({offset, spec_vec3(l.from.offset).norm(), spec_vec3(l.to.offset).norm()});
  position_ = FixedFormat::for_range(bits, reach + offset + 1);

  const Eigen::Isometry3d base = spec_pose(spec.base), tool = spec_pose(spec.tool);
  base_rotation_ = round_rotation(base.linear());
  base_translation_ = round_position(base.translation());
  tool_rotation_ = round_rotation(tool.linear());
  tool_translation_ = round_position(tool.translation());
  for (const JointSpec& j : spec.joints) {
    if (dh_) {
      joint_rotation_.push_back(
          round_rotation(Eigen::AngleAxisd(j.dh.alpha, Vec3::UnitX()).toRotationMatrix()));
      joint_translation_.push_back(round_position(Vec3(j.dh.a, 0, j.dh.d)));
      axis_.push_back(Vec3::UnitZ());
    } else {
      const Eigen::Isometry3d o = spec_pose(j.origin);
      joint_rotation_.push_back(round_rotation(o.linear()));
      joint_translation_.push_back(round_position(o.translation()));
      axis_.push_back(spec_vec3(j.axis).normalized());
    }
  }

  // The error bound, step by step as link_obbs computes (2-norms; e_R of rotations, e_p of
  // positions).
  const double p = position_.ulp(), s3 = std::sqrt(3.0);
  const double constant_rotation = 1.5 * u, position_rounding = 0.5 * s3 * p + kSlack;
  const auto product = [&](double ea, double eb) { return ea * (1 + eb) + eb + 1.5 * u + kSlack; };
  std::vector<double> eR{constant_rotation}, ep{position_rounding};
  for (std::size_t i = 0; i < spec.joints.size(); ++i) {
    const JointSpec& j = spec.joints[i];
    double mu, tau, t;
    if (dh_) {
      const double ez = 2 * trig_error_;  // Rz: four entries off by the trig error
      t = Vec3(j.dh.a, 0, j.dh.d).norm();
      mu = product(ez, constant_rotation);
      tau = ez * t + (1 + ez) * position_rounding + position_rounding;
    } else {
      const Mat3 K = cross_matrix(axis_[i]), K2 = K * K;
      double sum = 0;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double e =
              trig_error_ * (std::abs(K(r, c)) + std::abs(K2(r, c))) + 0.5 * u + kSlack;
          sum += e * e;
        }
      t = spec_vec3(j.origin.xyz).norm();
      mu = product(constant_rotation, std::sqrt(sum));
      tau = position_rounding;
    }
    const double er = eR.back(), e = ep.back();
    ep.push_back(e + er * t + (1 + er) * tau + position_rounding);
    eR.push_back(product(er, mu));
  }
  {
    const double er = eR.back(), e = ep.back(), t = spec_vec3(spec.tool.xyz).norm();
    ep.push_back(e + er * t + (1 + er) * position_rounding + position_rounding);
    eR.push_back(product(er, constant_rotation));
  }
  const auto point_error = [&](const LinkPointSpec& lp) {
    const auto f = static_cast<std::size_t>(lp.frame);
    const double o = spec_vec3(lp.offset).norm();
    return ep[f] + eR[f] * o + (1 + eR[f]) * position_rounding + position_rounding;
  };
  for (std::size_t k = 0; k < spec.links.size(); ++k)
    growth_[k] = std::max(point_error(spec.links[k].from), point_error(spec.links[k].to));
}

int FixedKinematics::table_bits_for(int bits) {
  // The smallest T with h^2 / 8 <= u / 2 (u the rotation entries' ulp), capped.
  const double u = FixedFormat::for_range(bits, 1.5).ulp();
  int t = 2;
  while (t < kMaxTableBits && std::pow(kTwoPi / std::ldexp(1.0, t), 2) / 8 > 0.5 * u) ++t;
  return t;
}

Mat3 FixedKinematics::round_rotation(const Mat3& m) const {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = unit_.to_double(unit_.to_raw(m(r, c)));
  return out;
}

Vec3 FixedKinematics::round_position(const Vec3& v) const {
  return Vec3(position_.to_double(position_.to_raw(v.x())),
              position_.to_double(position_.to_raw(v.y())),
              position_.to_double(position_.to_raw(v.z())));
}

void FixedKinematics::sincos(double angle, double* s, double* c) const {
  const int n = 1 << table_bits_;
  const int bits = unit_.bits();
  const auto lookup = [&](double phase) {
    phase = std::fmod(phase, n);
    if (phase < 0) phase += n;
    int j = static_cast<int>(std::floor(phase));
    double f = phase - j;
    if (j >= n) j -= n;
    f = std::ldexp(std::nearbyint(std::ldexp(f, bits)), -bits);  // the fraction's word
    const double a = table_[static_cast<std::size_t>(j)];
    const double b = table_[static_cast<std::size_t>(j) + 1];
    return unit_.to_double(unit_.to_raw(a + f * (b - a)));
  };
  const double phase = angle / kTwoPi * n;
  *s = lookup(phase);
  *c = lookup(phase + n / 4.0);
}

FixedKinematics::Local FixedKinematics::local(int joint, double angle) const {
  const auto i = static_cast<std::size_t>(joint);
  double s, c;
  sincos(angle, &s, &c);
  Local l;
  if (dh_) {
    Mat3 rz;
    rz << c, -s, 0, s, c, 0, 0, 0, 1;
    l.rotation = round_rotation(rz * joint_rotation_[i]);
    l.translation = round_position(rz * joint_translation_[i]);
  } else {
    const Mat3 K = cross_matrix(axis_[i]);
    const Mat3 a = round_rotation(Mat3::Identity() + s * K + (1 - c) * K * K);
    l.rotation = round_rotation(joint_rotation_[i] * a);
    l.translation = joint_translation_[i];
  }
  return l;
}

void FixedKinematics::link_obbs(const Config& q, std::vector<Obb>& out) const {
  // The drone's box is its configuration word: double precision's box is already the datapath's.
  if (robot_->is_drone()) {
    robot_->link_obbs(q, out);
    return;
  }
  const RobotSpec& spec = robot_->spec();
  // Frames 0 (base) .. dof (after each joint) and dof + 1 (tool), as Robot::frames numbers them.
  std::array<Mat3, kMaxDof + 2> R;
  std::array<Vec3, kMaxDof + 2> P;
  R[0] = base_rotation_;
  P[0] = base_translation_;
  const int n = robot_->dof();
  for (int i = 0; i < n; ++i) {
    const double angle =
        q[i] + (dh_ ? spec.joints[static_cast<std::size_t>(i)].dh.theta_offset : 0);
    const Local l = local(i, angle);
    P[i + 1] = round_position(P[i] + R[i] * l.translation);
    R[i + 1] = round_rotation(R[i] * l.rotation);
  }
  P[n + 1] = round_position(P[n] + R[n] * tool_translation_);
  R[n + 1] = round_rotation(R[n] * tool_rotation_);
  out.resize(spec.links.size());
  for (std::size_t k = 0; k < spec.links.size(); ++k) {
    const LinkSpec& l = spec.links[k];
    const auto fa = static_cast<std::size_t>(l.from.frame),
               fb = static_cast<std::size_t>(l.to.frame);
    const Vec3 a = round_position(P[fa] + R[fa] * spec_vec3(l.from.offset));
    const Vec3 b = round_position(P[fb] + R[fb] * spec_vec3(l.to.offset));
    out[k] = link_box(a, b, l.radius + growth_[k], orthonormal(R[fa]));
  }
}

double FixedKinematics::max_growth() const {
  return growth_.empty() ? 0.0 : *std::max_element(growth_.begin(), growth_.end());
}

}  // namespace scalempa
