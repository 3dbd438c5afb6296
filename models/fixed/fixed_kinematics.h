#pragma once
// Forward kinematics on the fixed-point datapath (architecture.datapath.format: fixed): the link
// boxes of a configuration word as a `bits`-wide datapath computes them, each grown by a bound
// on that computation's error, so that the box still holds the link (its segment and radius)
// where double-precision kinematics puts it. The SAT that follows (models/fixed/fixed_sat.h)
// rounds the box again, and bounds that rounding itself.
//
// Sine and cosine: a table of 2^T samples per turn (T = table_bits(); a quarter-wave ROM of
// 2^T / 4 + 1 words serves all four quadrants) read at the angle's phase, interpolated linearly
// between the two neighbouring entries (one multiply and two additions). Chosen over CORDIC
// because it answers in one table read and one multiply-add, where CORDIC needs one shift-add
// stage per bit of the word, in series (16 at 16 bits) or as a 3-adder-per-stage pipeline. T is
// the smallest that puts the interpolation error (h^2 / 8, h = 2 pi / 2^T) within half a
// rotation-entry ulp, at most 12 (a 1,025-word ROM); beyond, the error bound carries the rest.
//
// The chain: each joint's local transform (DH: Rz(theta) Trans(a, 0, d) Rx(alpha); URDF: the
// origin's pose times the axis rotation), then each frame as the previous one times it, with
// rotation entries rounded to a word for [-1.5, 1.5] and positions to a word for the chain's
// longest reach after every product (exact products, one rounding: a wide accumulator). The
// error bound follows the same steps in the 2-norm: a rotation product's error is
// e_A (1 + e_B) + e_B plus its rounding (1.5 ulps, nine entries off by half an ulp), a
// position's the previous one's plus the rotation error times the offset plus the roundings.
// Nothing saturates: the position word holds the sum of every offset of the chain.
#include <vector>

#include "models/fixed/fixed_format.h"
#include "models/geometry/obb.h"
#include "models/robot/robot.h"

namespace scalempa {

class FixedKinematics {
 public:
  FixedKinematics(const Robot& robot, int bits);

  // The link boxes at q (a configuration word, models/fixed/config_words.h), each link's box
  // grown by growth(link) on every side.
  void link_obbs(const Config& q, std::vector<Obb>& out) const;

  // sin and cos of `angle` as the table and interpolator give them.
  void sincos(double angle, double* s, double* c) const;
  // A bound on |sin - sin(angle)| and |cos - cos(angle)| of sincos().
  double trig_error() const { return trig_error_; }
  int table_bits() const { return table_bits_; }
  // The table a `bits`-wide datapath builds (whatever the robot: the chip is the same for all):
  // 2^T entries per turn, a quarter-wave ROM of 2^T / 4 + 1 words.
  static int table_bits_for(int bits);
  static int rom_words_for(int bits) { return (1 << table_bits_for(bits)) / 4 + 1; }
  // The error bound of link k's segment end points (0 for the drone, whose box is its word).
  double growth(int link) const { return growth_[static_cast<std::size_t>(link)]; }
  double max_growth() const;
  const FixedFormat& position_format() const { return position_; }

 private:
  struct Local {  // a joint's local transform, rounded
    Mat3 rotation;
    Vec3 translation;
  };
  Local local(int joint, double angle) const;
  Mat3 round_rotation(const Mat3& m) const;
  Vec3 round_position(const Vec3& v) const;

  const Robot* robot_;
  bool dh_ = false;  // DH parameters (else URDF origins and axes)
  FixedFormat unit_, position_;
  int table_bits_;
  std::vector<double> table_;  // sin(2 pi j / 2^T), j = 0 .. 2^T, rounded
  double trig_error_ = 0;
  std::vector<double> growth_;
  // The description's constants, rounded once (the ROM of the chain).
  Mat3 base_rotation_, tool_rotation_;
  Vec3 base_translation_, tool_translation_;
  std::vector<Mat3> joint_rotation_;     // DH: Rx(alpha); URDF: the origin's rotation
  std::vector<Vec3> joint_translation_;  // DH: (a, 0, d); URDF: the origin's translation
  std::vector<Vec3> axis_;               // URDF joint axes (unit)
};

}  // namespace scalempa
