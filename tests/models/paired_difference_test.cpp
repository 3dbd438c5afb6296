// The paired difference behind every success difference: the mean of B - A over the tasks with
// the same seeded percentile bootstrap as paired_ratio, on cases whose answer is known.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "models/stats/paired_stats.h"

namespace scalempa {
namespace {

TEST(PairedDifference, IdenticalInputsGiveExactlyZero) {
  const std::vector<double> a = {1, 0, 1, 1, 0, 1, 0, 0, 1, 1};
  const PairedDifference d = paired_difference(a, a);
  EXPECT_EQ(d.n, 10);
  ASSERT_TRUE(d.mean && d.ci95);
  EXPECT_EQ(*d.mean, 0.0);
  EXPECT_EQ(d.ci95->lo, 0.0);
  EXPECT_EQ(d.ci95->hi, 0.0);
  EXPECT_FALSE(d.resolved());
  EXPECT_FALSE(d.ci95->excludes(0.0));
}

TEST(PairedDifference, NoPairsGiveNoDifference) {
  const PairedDifference d = paired_difference({}, {});
  EXPECT_EQ(d.n, 0);
  EXPECT_FALSE(d.mean);
  EXPECT_FALSE(d.ci95);
  EXPECT_FALSE(d.resolved());
  EXPECT_THROW(paired_difference({1.0}, {}), std::invalid_argument);
  EXPECT_THROW(paired_difference({1.0}, {std::nan("")}), std::invalid_argument);
  EXPECT_THROW(paired_difference({std::numeric_limits<double>::infinity()}, {1.0}),
               std::invalid_argument);
  EXPECT_THROW(paired_difference({1.0}, {1.0}, kBootstrapSeed, 0), std::invalid_argument);
}

TEST(PairedDifference, KnownMeansAndIntervals) {
  // One task of two gained: a resample of two tasks has mean 0, 1/2 or 1 with chances 1/4, 1/2,
  // 1/4, so the 2.5% and 97.5% percentiles are the extremes.
  const PairedDifference half = paired_difference({0, 0}, {0, 1});
  EXPECT_DOUBLE_EQ(*half.mean, 0.5);
  EXPECT_DOUBLE_EQ(half.ci95->lo, 0.0);
  EXPECT_DOUBLE_EQ(half.ci95->hi, 1.0);
  EXPECT_FALSE(half.resolved());  // the interval reaches 0
  // Every task the same shift: the interval collapses on it.
  const PairedDifference shift = paired_difference({1, 2, 3}, {0.5, 1.5, 2.5});
  EXPECT_DOUBLE_EQ(*shift.mean, -0.5);
  EXPECT_DOUBLE_EQ(shift.ci95->lo, -0.5);
  EXPECT_DOUBLE_EQ(shift.ci95->hi, -0.5);
  EXPECT_TRUE(shift.below_zero());
  // B - A against A - B: opposite means and mirrored intervals (the same resamples).
  const std::vector<double> a = {1, 0, 1, 1, 0, 1}, b = {0, 0, 1, 0, 1, 0};
  const PairedDifference ab = paired_difference(a, b), ba = paired_difference(b, a);
  EXPECT_DOUBLE_EQ(*ab.mean, -*ba.mean);
  EXPECT_DOUBLE_EQ(ab.ci95->lo, -ba.ci95->hi);
  EXPECT_DOUBLE_EQ(ab.ci95->hi, -ba.ci95->lo);
}

TEST(PairedDifference, AClearShiftInSuccessExcludesZero) {
  // 40 tasks: A solves 10, B solves those and 20 more: +50 points.
  std::vector<double> a(40, 0.0), b(40, 0.0);
  for (int i = 0; i < 10; ++i) a[i] = b[i] = 1;
  for (int i = 10; i < 30; ++i) b[i] = 1;
  const PairedDifference up = paired_difference(a, b);
  EXPECT_DOUBLE_EQ(*up.mean, 0.5);
  EXPECT_TRUE(up.above_zero());
  EXPECT_TRUE(up.ci95->excludes(0.0));
  EXPECT_LT(up.ci95->lo, 0.5);
  EXPECT_GT(up.ci95->hi, 0.5);
  const PairedDifference down = paired_difference(b, a);
  EXPECT_TRUE(down.below_zero());
  // One task of 40 lost: not resolved.
  std::vector<double> c = a;
  c[0] = 0;
  EXPECT_FALSE(paired_difference(a, c).resolved());
}

TEST(PairedDifference, BootstrapIsSeededAndSharedWithPairedRatio) {
  std::vector<double> a, b;
  for (int i = 0; i < 25; ++i) {
    a.push_back(100.0 + 7 * i);
    b.push_back((100.0 + 7 * i) * (0.6 + 0.05 * (i % 9)));
  }
  std::vector<double> zeros(a.size(), 0.0), logs;
  for (std::size_t i = 0; i < a.size(); ++i) logs.push_back(std::log(b[i] / a[i]));
  const PairedDifference d1 = paired_difference(zeros, logs), d2 = paired_difference(zeros, logs);
  EXPECT_EQ(*d1.mean, *d2.mean);  // reruns identical
  EXPECT_EQ(d1.ci95->lo, d2.ci95->lo);
  EXPECT_EQ(d1.ci95->hi, d2.ci95->hi);
  // The same generator, seed and resamples as paired_ratio: its interval is exp of this one.
  const PairedRatio r = paired_ratio(a, b);
  EXPECT_DOUBLE_EQ(std::exp(d1.ci95->lo), r.ci95->lo);
  EXPECT_DOUBLE_EQ(std::exp(d1.ci95->hi), r.ci95->hi);
  EXPECT_NEAR(std::exp(*d1.mean), *r.geomean, 1e-12);
  const PairedDifference other = paired_difference(zeros, logs, kBootstrapSeed + 1);
  EXPECT_EQ(*other.mean, *d1.mean);
  EXPECT_NE(other.ci95->lo, d1.ci95->lo);  // the seed is what fixes the resamples
}

}  // namespace
}  // namespace scalempa
