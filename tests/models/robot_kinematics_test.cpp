// Forward kinematics of the three arms, checked against positions worked out by hand from
// /work/shared/robots.md: URDF joints are
//   child = parent * Translation(xyz) * Rz(yaw) Ry(pitch) Rx(roll) * Rot(axis, q),
// standard DH joints are Rz(theta) Tz(d) Tx(a) Rx(alpha). robot_test_util.h has the shared
// helpers.
#include <cmath>

#include <gtest/gtest.h>

#include "models/robot/robot.h"
#include "robot_test_util.h"

namespace scalempa {
namespace {
using namespace robot_test;

// ---------------------------------------------------------------------------------------------
// ViperX 300 (URDF). Frames: 0 base, 1 waist, 2 shoulder, 3 elbow, 4 wrist_angle,
// 5 wrist_rotate, 6 tool.

constexpr double kVxShoulderZ = 0.079 + 0.04805;  // shoulder joint height
constexpr double kVxWrist = 0.069744 + 0.042825;  // wrist_angle -> tool point

TEST(ViperX, ForwardKinematicsAtZero) {
  const Robot r = load("viperx300");
  const Config q = zeros(r);
  EXPECT_VEC_NEAR(origin(r, q, 0), Vec3(0, 0, 0), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 1), Vec3(0, 0, 0.079), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 2), Vec3(0, 0, kVxShoulderZ), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(0.05955, 0, kVxShoulderZ + 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 4), Vec3(0.05955 + 0.3, 0, kVxShoulderZ + 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 5), Vec3(0.05955 + 0.3 + 0.069744, 0, kVxShoulderZ + 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.05955 + 0.3 + kVxWrist, 0, kVxShoulderZ + 0.3), kTol);
  for (const auto& f : r.frames(q)) EXPECT_MAT_NEAR(f.linear(), Mat3::Identity(), kTol);

  // The three OBBs enclose shoulder -> elbow, elbow -> wrist_angle, wrist_angle -> tool.
  const auto segs = r.link_segments(q);
  EXPECT_VEC_NEAR(segs[0].first, origin(r, q, 2), kTol);
  EXPECT_VEC_NEAR(segs[0].second, origin(r, q, 3), kTol);
  EXPECT_VEC_NEAR(segs[1].second, origin(r, q, 4), kTol);
  EXPECT_VEC_NEAR(segs[2].second, origin(r, q, 6), kTol);
  EXPECT_NEAR((segs[0].second - segs[0].first).norm(), std::hypot(0.05955, 0.3), kTol);
}

TEST(ViperX, WaistQuarterTurnRotatesTheArmIntoPlusY) {
  const Robot r = load("viperx300");
  Config q = zeros(r);
  q[0] = kPi / 2;  // Rz(pi/2): +x -> +y
  EXPECT_VEC_NEAR(origin(r, q, 2), Vec3(0, 0, kVxShoulderZ), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(0, 0.05955, kVxShoulderZ + 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 4), Vec3(0, 0.05955 + 0.3, kVxShoulderZ + 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0, 0.05955 + 0.3 + kVxWrist, kVxShoulderZ + 0.3), kTol);
  q[0] = -kPi / 2;
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0, -(0.05955 + 0.3 + kVxWrist), kVxShoulderZ + 0.3), kTol);
}

TEST(ViperX, ShoulderPitchFollowsTheUrdfAxisConvention) {
  // Rotation about +y by q: Ry(q) (x, 0, z) = (x cos q + z sin q, 0, -x sin q + z cos q).
  // q = -pi/2 tips the arm backwards (the URDF allows -106 deg back, 72 deg forward):
  // the upper arm's 0.3 m along z goes to -x, its 0.05955 m along x goes up.
  const Robot r = load("viperx300");
  Config q = zeros(r);
  q[1] = -kPi / 2;
  const double elbow_z = kVxShoulderZ + 0.05955;
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(-0.3, 0, elbow_z), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 4), Vec3(-0.3, 0, elbow_z + 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(-0.3, 0, elbow_z + 0.3 + kVxWrist), kTol);

  // A general positive angle leans the arm forward and down.
  q[1] = 0.5;
  const double c = std::cos(0.5), s = std::sin(0.5);
  EXPECT_VEC_NEAR(origin(r, q, 3),
                  Vec3(0.05955 * c + 0.3 * s, 0, kVxShoulderZ - 0.05955 * s + 0.3 * c), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6),
                  Vec3((0.05955 + 0.3 + kVxWrist) * c + 0.3 * s, 0,
                       kVxShoulderZ - (0.05955 + 0.3 + kVxWrist) * s + 0.3 * c),
                  kTol);

  // Waist and shoulder together: the backward-tipped arm turned into -y.
  q[0] = kPi / 2;
  q[1] = -kPi / 2;
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(0, -0.3, elbow_z), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0, -0.3, elbow_z + 0.3 + kVxWrist), kTol);
}

TEST(ViperX, ElbowAndWristJoints) {
  const Robot r = load("viperx300");
  Config q = zeros(r);
  q[2] = kPi / 2;  // elbow: the forearm (+x) turns to -z
  const double elbow_z = kVxShoulderZ + 0.3;
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(0.05955, 0, elbow_z), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 4), Vec3(0.05955, 0, elbow_z - 0.3), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.05955, 0, elbow_z - 0.3 - kVxWrist), kTol);

  q = zeros(r);
  q[3] = -kPi / 2;  // wrist_angle: the gripper (+x) turns to +z
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.05955 + 0.3, 0, elbow_z + kVxWrist), kTol);

  // wrist_rotate turns about the gripper's own axis: the tool point stays, the frame rolls.
  q = zeros(r);
  q[4] = 1.0;
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.05955 + 0.3 + kVxWrist, 0, elbow_z), kTol);
  EXPECT_MAT_NEAR(r.frames(q)[6].linear(), rot(1.0, Vec3::UnitX()), kTol);
}

// ---------------------------------------------------------------------------------------------
// ROZUM Pulse 75 (standard DH). Frames 0 base .. 6 after J6, 7 tool (= 6).

TEST(Rozum, ForwardKinematicsAtZeroFromTheDhTable) {
  // T1 = Tz(0.2325) Rx(pi/2): frame 1 has x = +x, y = +z, z = -y.
  // T2, T3: Tx(a) along x = +x.  T4: Tz(0.1205) along z3 = -y, then Rx(pi/2): z4 = -z.
  // T5: Tz(0.1711) along -z, then Rx(-pi/2): z5 = -y.  T6: Tz(0.1226) along -y.
  const Robot r = load("rozum");
  const Config q = zeros(r);
  const double z1 = 0.2325, x3 = -0.375 - 0.295;
  EXPECT_VEC_NEAR(origin(r, q, 0), Vec3(0, 0, 0), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 1), Vec3(0, 0, z1), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 2), Vec3(-0.375, 0, z1), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(x3, 0, z1), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 4), Vec3(x3, -0.1205, z1), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 5), Vec3(x3, -0.1205, z1 - 0.1711), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(x3, -0.1205 - 0.1226, z1 - 0.1711), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 7), origin(r, q, 6), kTol);

  const auto f = r.frames(q);
  EXPECT_MAT_NEAR(f[1].linear(), rot(kPi / 2, Vec3::UnitX()), kTol);
  EXPECT_MAT_NEAR(f[3].linear(), rot(kPi / 2, Vec3::UnitX()), kTol);
  EXPECT_MAT_NEAR(f[4].linear(), rot(kPi, Vec3::UnitX()), kTol);
  EXPECT_MAT_NEAR(f[6].linear(), rot(kPi / 2, Vec3::UnitX()), kTol);

  // The link OBBs enclose frames 1 -> 2, 2 -> 3, 3 -> 5, 5 -> 6.
  const auto segs = r.link_segments(q);
  EXPECT_VEC_NEAR(segs[0].first, origin(r, q, 1), kTol);
  EXPECT_VEC_NEAR(segs[2].second, origin(r, q, 5), kTol);
  EXPECT_VEC_NEAR(segs[3].second, origin(r, q, 6), kTol);
}

TEST(Rozum, J1TurnsTheWholeArmAboutTheBaseAxis) {
  const Robot r = load("rozum");
  Config q = zeros(r);
  q[0] = kPi / 2;  // Rz(pi/2) (x, y, z) = (-y, x, z)
  const double z1 = 0.2325, x3 = -0.375 - 0.295;
  EXPECT_VEC_NEAR(origin(r, q, 1), Vec3(0, 0, z1), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(0, x3, z1), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.1205 + 0.1226, x3, z1 - 0.1711), kTol);
  // Any J1 angle: a rotation about world z of the zero pose.
  q[0] = -0.8;
  const Config q0 = zeros(r);
  for (int k = 0; k <= 7; ++k) {
    EXPECT_VEC_NEAR(origin(r, q, k), rot(-0.8, Vec3::UnitZ()) * origin(r, q0, k), kTol);
  }
}

TEST(Rozum, DhPoseWorkedOnPaper) {
  // J2 = pi/2: T2 = Rz(pi/2) Tx(-0.375) in frame 1 (x1 = +x, y1 = +z, z1 = -y), so
  // x2 = y1 = +z, y2 = -x1 = -x, z2 = -y: the upper arm hangs 0.375 below the shoulder.
  // T3 = Tx(-0.295) along x2 = +z.  T4 = Tz(0.1205) along z3 = -y; Rx(pi/2): z4 = -y3 = +x.
  // T5 = Tz(0.1711) along +x; Rx(-pi/2): z5 = y4 = z3 = -y.  T6 = Tz(0.1226) along -y.
  const Robot r = load("rozum");
  Config q = zeros(r);
  q[1] = kPi / 2;
  const double z1 = 0.2325;
  EXPECT_VEC_NEAR(origin(r, q, 2), Vec3(0, 0, z1 - 0.375), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(0, 0, z1 - 0.375 - 0.295), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 4), Vec3(0, -0.1205, z1 - 0.67), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 5), Vec3(0.1711, -0.1205, z1 - 0.67), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.1711, -0.1205 - 0.1226, z1 - 0.67), kTol);
  const Mat3 r6 = (Mat3() << 0, -1, 0,  // columns x6 = +z, y6 = -x, z6 = -y
                   0, 0, -1,            //
                   1, 0, 0)
                      .finished();
  EXPECT_MAT_NEAR(r.frames(q)[6].linear(), r6, kTol);

  // With J1 = pi/2 as well, the same pose turned by Rz(pi/2): (x, y, z) -> (-y, x, z).
  q[0] = kPi / 2;
  EXPECT_VEC_NEAR(origin(r, q, 6), Vec3(0.1205 + 0.1226, 0.1711, z1 - 0.67), kTol);

  // J3 = pi/2 alone: the forearm (a3 along x3 = y2 = +z) points down from the elbow.
  q = zeros(r);
  q[2] = kPi / 2;
  EXPECT_VEC_NEAR(origin(r, q, 3), Vec3(-0.375, 0, z1 - 0.295), kTol);
}

// ---------------------------------------------------------------------------------------------
// Baxter right arm (URDF, every joint about its local z). Frames: 0 mount, 1 s0, 2 s1, 3 e0,
// 4 e1, 5 w0, 6 w1, 7 w2, 8 hand.
//
// At q = 0 the frames alternate between Rz(yaw) Rx(-pi/2) (frames 2, 4, 6) and Rz(yaw) Ry(pi/2)
// (frames 3, 5, 7), with yaw = -0.7854 from the mount, so every offset (x, 0, z) of the table
// lands in the vertical plane through the mount's x axis u = (cos 0.7854, -sin 0.7854, 0).

struct BaxterZero {
  double c = std::cos(0.7854), s = std::sin(0.7854);
  Vec3 along(double horizontal, double vertical) const {
    return {horizontal * c, -horizontal * s, vertical};
  }
  Vec3 mount{0.024645, -0.219645, 0.118588};
  Vec3 s0 = mount + along(0.055695, 0.011038);
  Vec3 s1 = s0 + along(0.069, 0.27035);
  Vec3 e0 = s1 + along(0.102, 0);
  Vec3 e1 =
      e0 + along(0.26242, -0.069);  // Ry(pi/2) maps (0.069, 0, 0.26242) to (0.26242, 0, -0.069)
  Vec3 w0 = e1 + along(0.10359, 0);
  Vec3 w1 = w0 + along(0.2707, -0.01);
  Vec3 w2 = w1 + along(0.115975, 0);
  Vec3 hand = w2 + along(0.11355, 0);  // the hand's +z is u
};

TEST(Baxter, ForwardKinematicsAtZero) {
  const Robot r = load("baxter");
  const Config q = zeros(r);
  const BaxterZero b;
  const auto f = r.frames(q);
  ASSERT_EQ(f.size(), 9u);
  EXPECT_VEC_NEAR(f[0].translation(), b.mount, kTol);
  EXPECT_MAT_NEAR(f[0].linear(), rot(-0.7854, Vec3::UnitZ()), kTol);
  EXPECT_VEC_NEAR(f[1].translation(), b.s0, kTol);
  EXPECT_VEC_NEAR(f[2].translation(), b.s1, kTol);
  EXPECT_MAT_NEAR(f[2].linear(), rot(-0.7854, Vec3::UnitZ()) * rot(-kPi / 2, Vec3::UnitX()), kTol);
  EXPECT_VEC_NEAR(f[3].translation(), b.e0, kTol);
  EXPECT_MAT_NEAR(f[3].linear(), rot(-0.7854, Vec3::UnitZ()) * rot(kPi / 2, Vec3::UnitY()), kTol);
  EXPECT_VEC_NEAR(f[4].translation(), b.e1, kTol);
  EXPECT_VEC_NEAR(f[5].translation(), b.w0, kTol);
  EXPECT_VEC_NEAR(f[6].translation(), b.w1, kTol);
  EXPECT_VEC_NEAR(f[7].translation(), b.w2, kTol);
  EXPECT_VEC_NEAR(f[8].translation(), b.hand, kTol);
  // One OBB per moving link, between consecutive joint origins (frames 1..8).
  const auto segs = r.link_segments(q);
  for (int k = 0; k < 7; ++k) {
    EXPECT_VEC_NEAR(segs[k].first, f[k + 1].translation(), kTol);
    EXPECT_VEC_NEAR(segs[k].second, f[k + 2].translation(), kTol);
  }
}

TEST(Baxter, S0TurnsTheArmAboutTheVerticalThroughS0) {
  const Robot r = load("baxter");
  const BaxterZero b;
  Config q = zeros(r);
  q[0] = 0.5;
  const Mat3 turn = rot(0.5, Vec3::UnitZ());
  EXPECT_VEC_NEAR(origin(r, q, 1), b.s0, kTol);
  EXPECT_VEC_NEAR(origin(r, q, 2), b.s0 + turn * (b.s1 - b.s0), kTol);
  EXPECT_VEC_NEAR(origin(r, q, 8), b.s0 + turn * (b.hand - b.s0), kTol);
}

TEST(Baxter, S1RaisesTheArm) {
  // s1 turns about frame 2's z = Rz(yaw) Rx(-pi/2) z = (sin 0.7854, cos 0.7854, 0), horizontal
  // and perpendicular to u. At s1 = -pi/2 the upper arm points straight up.
  const Robot r = load("baxter");
  const BaxterZero b;
  Config q = zeros(r);
  q[1] = -kPi / 2;
  EXPECT_VEC_NEAR(origin(r, q, 2), b.s1, kTol);
  EXPECT_VEC_NEAR(origin(r, q, 3), b.s1 + Vec3(0, 0, 0.102), kTol);
  // Frame 3 is then plain Rz(yaw): e1's offset (0.069, 0, 0.26242) is 0.069 along u, 0.26242 up.
  EXPECT_VEC_NEAR(origin(r, q, 4), b.s1 + Vec3(0, 0, 0.102) + b.along(0.069, 0.26242), kTol);
  const Mat3 turn = rot(-kPi / 2, Vec3(b.s, b.c, 0));
  EXPECT_VEC_NEAR(origin(r, q, 8), b.s1 + turn * (b.hand - b.s1), kTol);
}

}  // namespace
}  // namespace scalempa
