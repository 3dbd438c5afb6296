// Robot descriptions (configs/robots/*.yaml): degrees of freedom and link counts, joint limits
// from /work/shared/robots.md and their checks, the link OBBs of every robot, and the drone's
// body and workspace limits. robot_test_util.h has the shared helpers.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "models/robot/robot.h"
#include "models/util/input_error.h"
#include "models/util/rng.h"
#include "robot_test_util.h"

namespace scalempa {
namespace {
using namespace robot_test;

// ---------------------------------------------------------------------------------------------
// Dimensions

struct RobotCounts {
  const char* name;
  int dof;
  int links;
};

class RobotCountsTest : public ::testing::TestWithParam<RobotCounts> {};

TEST_P(RobotCountsTest, DofAndLinkObbCounts) {
  const RobotCounts& c = GetParam();
  const Robot r = load(c.name);
  EXPECT_EQ(r.name(), c.name);
  EXPECT_EQ(r.dof(), c.dof);
  EXPECT_EQ(r.lower().size(), c.dof);
  EXPECT_EQ(r.upper().size(), c.dof);
  EXPECT_EQ(r.link_count(), c.links);
  Rng rng(1);
  const Config q = random_within_limits(r, rng);
  EXPECT_EQ(static_cast<int>(r.link_obbs(q).size()), c.links);
  EXPECT_EQ(static_cast<int>(r.link_segments(q).size()), c.links);
  if (!r.is_drone()) {
    EXPECT_EQ(static_cast<int>(r.frames(q).size()), c.dof + 2);
  }
}

INSTANTIATE_TEST_SUITE_P(AllRobots, RobotCountsTest,
                         ::testing::Values(RobotCounts{"drone", 3, 1},
                                           RobotCounts{"viperx300", 5, 3},
                                           RobotCounts{"rozum", 6, 4}, RobotCounts{"baxter", 7, 7}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RobotLimits, MatchRobotsMd) {
  const double deg = kPi / 180;
  const Robot vx = load("viperx300");
  const Config vx_lo = (Config(5) << -kPi, -106 * deg, -101 * deg, -107 * deg, -kPi).finished();
  const Config vx_hi = (Config(5) << kPi, 72 * deg, 92 * deg, 128 * deg, kPi).finished();
  EXPECT_VEC_NEAR(vx.lower(), vx_lo, kTol);
  EXPECT_VEC_NEAR(vx.upper(), vx_hi, kTol);

  const Robot rz = load("rozum");  // no public limits: +-pi
  EXPECT_VEC_NEAR(rz.lower(), Config::Constant(6, -kPi), kTol);
  EXPECT_VEC_NEAR(rz.upper(), Config::Constant(6, kPi), kTol);

  const Robot bx = load("baxter");
  const Config bx_lo =
      (Config(7) << -1.70168, -2.147, -3.05418, -0.05, -3.059, -kPi / 2, -3.059).finished();
  const Config bx_hi =
      (Config(7) << 1.70168, 1.047, 3.05418, 2.618, 3.059, 2.094, 3.059).finished();
  EXPECT_VEC_NEAR(bx.lower(), bx_lo, kTol);
  EXPECT_VEC_NEAR(bx.upper(), bx_hi, kTol);
}

// ---------------------------------------------------------------------------------------------
// Link OBBs

class AllRobotsTest : public ::testing::TestWithParam<const char*> {};

TEST_P(AllRobotsTest, EveryLinkObbContainsItsSegment) {
  const Robot r = load(GetParam());
  Rng rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const Config q = random_within_limits(r, rng);
    ASSERT_TRUE(r.within_limits(q));
    const auto obbs = r.link_obbs(q);
    const auto segs = r.link_segments(q);
    ASSERT_EQ(obbs.size(), segs.size());
    for (std::size_t k = 0; k < obbs.size(); ++k) {
      for (int i = 0; i < 50; ++i) {
        const double t = i / 49.0;
        const Vec3 p = segs[k].first + t * (segs[k].second - segs[k].first);
        EXPECT_TRUE(obbs[k].contains(p)) << GetParam() << " link " << k << " t " << t;
      }
      // The segment runs along the box's long axis, padded by the radius beyond both ends.
      if (!r.is_drone()) {
        const double radius = r.spec().links[k].radius;
        const double length = (segs[k].second - segs[k].first).norm();
        EXPECT_NEAR(obbs[k].half_extents[0], 0.5 * length + radius, 1e-12);
        EXPECT_NEAR(obbs[k].half_extents[1], radius, 1e-12);
        EXPECT_NEAR(obbs[k].half_extents[2], radius, 1e-12);
        EXPECT_VEC_NEAR(obbs[k].center, 0.5 * (segs[k].first + segs[k].second), 1e-12);
      }
    }
  }
}

TEST_P(AllRobotsTest, ObbRotationsAreProperOrthonormal) {
  const Robot r = load(GetParam());
  Rng rng(43);
  for (int trial = 0; trial < 200; ++trial) {
    const Config q = random_within_limits(r, rng);
    for (const Obb& box : r.link_obbs(q)) {
      EXPECT_MAT_NEAR(box.rotation.transpose() * box.rotation, Mat3::Identity(), 1e-12);
      EXPECT_NEAR(box.rotation.determinant(), 1.0, 1e-12);
      EXPECT_TRUE((box.half_extents.array() > 0).all());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRobots, AllRobotsTest,
                         ::testing::Values("drone", "viperx300", "rozum", "baxter"),
                         [](const auto& info) { return std::string(info.param); });

// ---------------------------------------------------------------------------------------------
// Drone

TEST(Drone, ObbIsTheBodyTranslatedToQ) {
  const Robot r = load("drone");
  ASSERT_TRUE(r.is_drone());
  Rng rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Config q = random_within_limits(r, rng);
    const auto obbs = r.link_obbs(q);
    ASSERT_EQ(obbs.size(), 1u);
    EXPECT_EQ(obbs[0].center, Vec3(q[0], q[1], q[2]));
    EXPECT_EQ(obbs[0].rotation, Mat3::Identity());
    EXPECT_EQ(obbs[0].half_extents, Vec3(1, 1, 0.5));  // full size 2 x 2 x 1
  }
}

TEST(Drone, LimitsKeepTheBodyInsideTheWorkspaceCube) {
  for (double side : {40.0, 80.0, 160.0, 320.0, 640.0, 3.0}) {
    const Robot r = load("drone", side);
    EXPECT_EQ(r.workspace_side(), side);
    const double h = side / 2;
    EXPECT_VEC_NEAR(r.lower(), Vec3(-h + 1, -h + 1, -h + 0.5), 1e-12 * side);
    EXPECT_VEC_NEAR(r.upper(), Vec3(h - 1, h - 1, h - 0.5), 1e-12 * side);
    const Aabb cube{Vec3::Constant(-h), Vec3::Constant(h)};
    // Every corner of the limit box puts the body against the walls, never through them.
    for (int corner = 0; corner < 8; ++corner) {
      Config q(3);
      for (int k = 0; k < 3; ++k) q[k] = ((corner >> k) & 1) ? r.upper()[k] : r.lower()[k];
      const Aabb body = r.link_obbs(q)[0].aabb();
      EXPECT_TRUE(cube.contains(body.min) && cube.contains(body.max))
          << side << " " << q.transpose();
      // A little further out, the body would leave the cube and the limits reject it.
      Config out = q;
      out[0] += (corner & 1) ? 1e-6 : -1e-6;
      EXPECT_FALSE(r.within_limits(out));
      const Aabb outside = r.link_obbs(out)[0].aabb();
      EXPECT_FALSE(cube.contains(outside.min) && cube.contains(outside.max));
    }
    Rng rng(9);
    for (int trial = 0; trial < 100; ++trial) {
      const Aabb body = r.link_obbs(random_within_limits(r, rng))[0].aabb();
      EXPECT_TRUE(cube.contains(body.min) && cube.contains(body.max));
    }
  }
  // A workspace the body does not fit (2 wide, body 2 wide) is refused.
  EXPECT_THROW(load("drone", 2.0), InputError);
  EXPECT_THROW(load("drone", 0.0), InputError);
}

// ---------------------------------------------------------------------------------------------
// Limits

TEST(RobotLimits, WithinLimitsChecksRangeAndDimension) {
  for (const char* name : {"drone", "viperx300", "rozum", "baxter"}) {
    SCOPED_TRACE(name);
    const Robot r = load(name);
    EXPECT_TRUE(r.within_limits(r.lower()));  // the limits themselves are allowed
    EXPECT_TRUE(r.within_limits(r.upper()));
    EXPECT_TRUE(r.within_limits(0.5 * (r.lower() + r.upper())));
    for (int i = 0; i < r.dof(); ++i) {
      Config q = 0.5 * (r.lower() + r.upper());
      q[i] = r.upper()[i] + 1e-6;
      EXPECT_FALSE(r.within_limits(q)) << "joint " << i << " above";
      q[i] = r.lower()[i] - 1e-6;
      EXPECT_FALSE(r.within_limits(q)) << "joint " << i << " below";
      q[i] = std::nan("");
      EXPECT_FALSE(r.within_limits(q)) << "joint " << i << " NaN";
    }
    // Wrong dimension, one short and one long.
    const Config mid = 0.5 * (r.lower() + r.upper());
    EXPECT_FALSE(r.within_limits(mid.head(r.dof() - 1)));
    if (r.dof() < kMaxDof) {
      Config longer(r.dof() + 1);
      longer.head(r.dof()) = mid;
      longer[r.dof()] = 0;
      EXPECT_FALSE(r.within_limits(longer));
    }
  }
}

}  // namespace
}  // namespace scalempa
