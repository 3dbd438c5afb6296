// The fixed-point datapath's SAT (models/fixed/fixed_sat.h) against the double-precision one
// (models/geometry/sat.h): on random and near-touching OBB pairs, in a drone-sized and an
// arm-sized workspace, it never calls a pair free that the double test calls colliding (one
// million pairs at the paper's 16 bits, 200,000 at each other width), with its per-pair margin
// and with the worst-case one, and it calls fewer free pairs colliding the wider its words and
// with the per-pair margin.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "models/fixed/fixed_format.h"
#include "models/fixed/fixed_sat.h"
#include "models/geometry/sat.h"

namespace scalempa {
namespace {

TEST(FixedFormat, HoldsItsRangeRoundsAndSaturates) {
  const FixedFormat f = FixedFormat::for_range(16, 40.0);
  EXPECT_EQ(f.frac(), 16 - 1 - 6);  // 40 needs 6 integer bits
  EXPECT_GE(f.max_value(), 40.0);
  EXPECT_EQ(f.to_raw(1e9), f.max_raw());
  EXPECT_EQ(f.to_raw(-1e9), f.min_raw());
  EXPECT_EQ(f.to_raw(0.3, Rounding::kUp), static_cast<std::int64_t>(std::ceil(0.3 * 512)));
  EXPECT_EQ(f.to_raw(0.3, Rounding::kDown), static_cast<std::int64_t>(std::floor(0.3 * 512)));
  const FixedFormat unit = FixedFormat::for_range(16, 1.5);
  EXPECT_EQ(unit.frac(), 14);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-30, 30), r(-1, 1);
  for (int k = 0; k < 10000; ++k) {
    const std::int64_t a = f.to_raw(x(rng)), b = unit.to_raw(r(rng));
    const double exact = f.to_double(a) * unit.to_double(b);
    EXPECT_LE(std::abs(f.to_double(f.mul(a, f, b, unit)) - exact), f.ulp() / 2 + 1e-15);
  }
  EXPECT_THROW(FixedFormat(33, 0), std::invalid_argument);
}

Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

Obb random_box(std::mt19937_64& rng, double range, double max_half) {
  std::uniform_real_distribution<double> c(-range, range), h(0.05 * max_half, max_half);
  Obb o;
  o.center = Vec3(c(rng), c(rng), c(rng));
  o.rotation = random_rotation(rng);
  o.half_extents = Vec3(h(rng), h(rng), h(rng));
  // Now and then an axis-aligned box, whose edges are parallel to the other's.
  if (rng() % 8 == 0) o.rotation = Mat3::Identity();
  return o;
}

// b moved along a random direction to about where it starts touching a (double SAT), within
// +-2% of that distance.
Obb near_touching(std::mt19937_64& rng, const Obb& a, Obb b, double range) {
  std::normal_distribution<double> n;
  const Vec3 u = Vec3(n(rng), n(rng), n(rng)).normalized();
  double lo = 0, hi = 2 * std::sqrt(3.0) * (a.half_extents.maxCoeff() + b.half_extents.maxCoeff());
  for (int k = 0; k < 40; ++k) {
    const double mid = (lo + hi) / 2;
    b.center = a.center + mid * u;
    (obb_overlap(a, b) ? lo : hi) = mid;
  }
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  b.center = a.center + hi * (1 + jitter(rng)) * u;
  b.center = b.center.cwiseMax(Vec3::Constant(-range)).cwiseMin(Vec3::Constant(range));
  return b;
}

struct Tally {
  std::int64_t pairs = 0, colliding = 0, false_free = 0, false_collide = 0;
};

// The same pairs through the datapath's per-pair margin and through the worst-case margin.
struct Tallies {
  Tally per_pair, worst_case;
};

Tallies run(int bits, double range, double max_half, std::int64_t pairs, std::uint64_t seed) {
  const FixedSat sat(bits, range, max_half);
  const FixedSat worst(bits, range, max_half, FixedSat::Margin::kWorstCase);
  std::mt19937_64 rng(seed);
  Tallies t;
  auto tally = [](Tally& t, bool exact, bool fixed) {
    ++t.pairs;
    t.colliding += exact ? 1 : 0;
    t.false_free += exact && !fixed ? 1 : 0;
    t.false_collide += !exact && fixed ? 1 : 0;
  };
  for (std::int64_t k = 0; k < pairs; ++k) {
    const Obb a = random_box(rng, range, max_half);
    Obb b = random_box(rng, range, max_half);
    if (k % 2 == 1) b = near_touching(rng, a, b, range);
    const bool exact = obb_overlap(a, b);
    tally(t.per_pair, exact, sat.overlap(a, b));
    tally(t.worst_case, exact, worst.overlap(a, b));
  }
  return t;
}

struct Workspace {
  const char* name;
  double range, max_half;
};

TEST(FixedSat, NeverCallsACollidingPairFreeAndWiderWordsCallFewerFreePairsColliding) {
  for (const Workspace w : {Workspace{"drone", 40.0, 4.0}, Workspace{"arm", 1.5, 0.2}}) {
    SCOPED_TRACE(w.name);
    double previous = 2;
    for (const int bits : {12, 16, 20, 24, 32}) {
      SCOPED_TRACE(bits);
      const std::int64_t pairs = bits == 16 ? 500000 : 100000;  // both workspaces: 1 M at 16
      const Tallies both = run(bits, w.range, w.max_half, pairs, 11 + bits);
      const Tally& t = both.per_pair;
      EXPECT_EQ(t.false_free, 0);
      EXPECT_EQ(both.worst_case.false_free, 0);
      const double free = static_cast<double>(t.pairs - t.colliding);
      const double rate = static_cast<double>(t.false_collide) / free;
      const double worst_rate = static_cast<double>(both.worst_case.false_collide) / free;
      std::printf(
          "[fixed SAT] %-5s %2d bits: %lld pairs, %lld colliding, worst-case margin %.3g, free "
          "pairs called colliding %.4f (worst-case margin: %.4f)\n",
          w.name, bits, static_cast<long long>(t.pairs), static_cast<long long>(t.colliding),
          FixedSat(bits, w.range, w.max_half).margin(), rate, worst_rate);
      EXPECT_GT(t.colliding, pairs / 4);  // the near-touching half collides about half the time
      EXPECT_LE(rate, previous);
      // A pair's own margin is never above the worst case, and below it where rounding shows.
      EXPECT_LE(t.false_collide, both.worst_case.false_collide);
      if (bits <= 20) EXPECT_LT(t.false_collide, both.worst_case.false_collide);
      previous = rate;
    }
    EXPECT_LT(previous, 1e-3);  // at 32 bits almost exact
  }
}

TEST(FixedSat, RefusesBoxesOutsideItsRanges) {
  const FixedSat sat(16, 10.0, 1.0);
  Obb a, b;
  a.half_extents = b.half_extents = Vec3::Constant(0.5);
  b.center = Vec3(11, 0, 0);
  EXPECT_THROW(sat.overlap(a, b), std::invalid_argument);
  b.center = Vec3(0.5, 0, 0);
  b.half_extents = Vec3(2, 0.5, 0.5);
  EXPECT_THROW(sat.overlap(a, b), std::invalid_argument);
  EXPECT_THROW(FixedSat(16, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace scalempa
