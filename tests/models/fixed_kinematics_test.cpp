// The fixed-point datapath's configurations and kinematics (models/fixed/config_words.h,
// models/fixed/fixed_kinematics.h): a squared distance between words is the exact integer sum a
// wide accumulator makes; the table's sine and cosine stay within their error bound; and on
// every arm, at every width, the grown link box holds the link where double-precision
// kinematics puts it (its segment, and the radius around it).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/fixed/config_words.h"
#include "models/fixed/fixed_kinematics.h"
#include "tests/models/robot_test_util.h"

namespace scalempa {
namespace {

using robot_test::load;
using robot_test::random_within_limits;

TEST(ConfigWords, RoundsIntoTheLimitsAndSquaredDistancesAreExactIntegers) {
  const Robot r = load("baxter");
  Rng rng(5);
  for (int bits : {12, 16, 20, 24}) {
    const ConfigWords w(r, bits);
    for (int k = 0; k < 20000; ++k) {
      const Config a = w.round(random_within_limits(r, rng));
      const Config b = w.round(random_within_limits(r, rng));
      ASSERT_TRUE(w.is_word(a));
      ASSERT_TRUE(r.within_limits(a, 0));
      __int128 sum = 0;
      for (int i = 0; i < a.size(); ++i) {
        const auto d = static_cast<__int128>(w.format().to_raw(a[i]) - w.format().to_raw(b[i]));
        sum += d * d;
      }
      ASSERT_EQ((a - b).squaredNorm(), std::ldexp(static_cast<double>(sum), -2 * w.format().frac()))
          << bits << " bits";
      const double e = w.edge(a, b);
      EXPECT_LE(std::abs(e - (a - b).norm()), w.ulp() / 2 + 1e-15);
    }
    // A limit is never left, even where the nearest word lies past it.
    EXPECT_TRUE(r.within_limits(w.round(r.upper()), 0));
    EXPECT_TRUE(r.within_limits(w.round(r.lower()), 0));
  }
}

TEST(FixedKinematics, TableSineAndCosineStayWithinTheirBound) {
  const Robot r = load("viperx300");
  for (int bits : {12, 16, 24, 32}) {
    const FixedKinematics fk(r, bits);
    Rng rng(7);
    double worst = 0;
    for (int k = 0; k < 200000; ++k) {
      const double a = rng.uniform(-7, 7);
      double s, c;
      fk.sincos(a, &s, &c);
      worst = std::max({worst, std::abs(s - std::sin(a)), std::abs(c - std::cos(a))});
    }
    EXPECT_LE(worst, fk.trig_error()) << bits << " bits";
    EXPECT_GT(worst, 0.25 * fk.trig_error()) << bits << " bits: the bound is not loose";
    std::printf("%d bits: table 2^%d per turn, trig error %.3g (bound %.3g)\n", bits,
                fk.table_bits(), worst, fk.trig_error());
  }
}

// Distance of x outside `box` shrunk by `radius` on every side (<= 0: inside).
double outside_shrunk(const Obb& box, const Vec3& x, double radius) {
  const Vec3 local = box.rotation.transpose() * (x - box.center);
  return (local.cwiseAbs() - (box.half_extents - Vec3::Constant(radius))).maxCoeff();
}

class FixedKinematicsRobots : public testing::TestWithParam<std::string> {};

TEST_P(FixedKinematicsRobots, GrownLinkBoxesHoldTheLinksOfDoubleKinematics) {
  const Robot r = load(GetParam());
  Rng rng(11);
  double previous = 1e9;
  for (int bits : {12, 16, 20, 24, 32}) {
    const ConfigWords w(r, bits);
    const FixedKinematics fk(r, bits);
    std::vector<Obb> boxes;
    double worst = -1e9;  // the tightest a segment end gets to its box's shrunk face
    for (int k = 0; k < 20000; ++k) {
      const Config q = w.round(random_within_limits(r, rng));
      fk.link_obbs(q, boxes);
      const auto segments = r.link_segments(q);
      ASSERT_EQ(boxes.size(), segments.size());
      for (std::size_t l = 0; l < boxes.size(); ++l) {
        const double radius = r.spec().links[l].radius;
        const double out = std::max(outside_shrunk(boxes[l], segments[l].first, radius),
                                    outside_shrunk(boxes[l], segments[l].second, radius));
        ASSERT_LE(out, 1e-12) << bits << " bits, link " << l << ", growth " << fk.growth(l);
        worst = std::max(worst, out + fk.growth(static_cast<int>(l)));
      }
    }
    EXPECT_LT(fk.max_growth(), previous) << "wider words, tighter boxes";
    previous = fk.max_growth();
    std::printf("%s %d bits: largest growth %.3g m, tightest use of it %.3g m\n",
                GetParam().c_str(), bits, fk.max_growth(), worst);
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, FixedKinematicsRobots,
                         testing::Values("viperx300", "rozum", "baxter"));

}  // namespace
}  // namespace scalempa
