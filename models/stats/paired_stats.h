#pragma once
// The statistics every A-against-B number of the simulator goes through (a design against
// another, a planner against another, a sweep point against its baseline), so that no table
// divides two means of different task mixes:
//   wilson95       a success rate with its 95% Wilson score interval;
//   paired_ratio   over the tasks both solved, the per-task ratio B/A, its geometric mean and a
//                  seeded 95% percentile bootstrap interval of that geometric mean;
//   paired_difference  over all the tasks, the mean of the per-task difference B - A (a success
//                  0/1 per task: the success difference) and the same bootstrap's interval.
// The bootstrap is deterministic: a fixed seed and the project's own generator (models/util/rng.h)
// draw the same resamples on every platform, so reruns print identical intervals.
// Plain C++, no SystemC.
#include <cstdint>
#include <optional>
#include <vector>

namespace scalempa {

struct Interval {
  double lo = 0, hi = 0;
  bool excludes(double x) const { return x < lo || x > hi; }
};

struct SuccessRate {
  int successes = 0, trials = 0;
  double rate = 0;  // successes / trials; 0 with no trials
  Interval ci95;    // Wilson score interval at z = 1.96; [0, 1] with no trials
};

SuccessRate wilson95(int successes, int trials);

// The bootstrap: 2000 resamples (the percentile interval's ends are then the 50th and 1950th
// order statistics of the resampled geometric means, with linear interpolation), seed fixed.
constexpr int kBootstrapResamples = 2000;
constexpr std::uint64_t kBootstrapSeed = 0x5ca1e3baULL;

struct PairedRatio {
  int n = 0;                      // the pairs the ratio is over
  std::optional<double> geomean;  // of B/A; none when n == 0
  std::optional<Interval> ci95;   // 95% percentile bootstrap interval of the geometric mean
  // The verdicts a table may print: B is smaller (larger) than A, the interval excluding 1.
  bool below_one() const { return ci95 && ci95->hi < 1.0; }
  bool above_one() const { return ci95 && ci95->lo > 1.0; }
  bool resolved() const { return below_one() || above_one(); }
};

// The geometric mean of b[i] / a[i] over the pairs given (the caller passes the tasks both
// solved, in task order). A pair enters when both values are positive and finite, or when they
// are equal (two zero counts: ratio 1); a pair with one zero has no finite ratio and is left out
// (it is not counted in n). Identical inputs give exactly 1 with interval [1, 1]; no pair gives
// no ratio.
PairedRatio paired_ratio(const std::vector<double>& a, const std::vector<double>& b,
                         std::uint64_t seed = kBootstrapSeed, int resamples = kBootstrapResamples);

struct PairedDifference {
  int n = 0;                     // the pairs the difference is over
  std::optional<double> mean;    // of b[i] - a[i]; none when n == 0
  std::optional<Interval> ci95;  // 95% percentile bootstrap interval of the mean
  // The verdicts a table may print: B is larger (smaller) than A, the interval excluding 0.
  bool above_zero() const { return ci95 && ci95->lo > 0.0; }
  bool below_zero() const { return ci95 && ci95->hi < 0.0; }
  bool resolved() const { return above_zero() || below_zero(); }
};

// The mean of b[i] - a[i] over every pair (the caller passes the tasks both ran, in task order;
// for success, 1 solved and 0 not), with a percentile bootstrap interval drawn as paired_ratio
// draws its (the same generator, seed and resamples, the pairs resampled with replacement).
// Every value must be finite. Identical inputs give exactly 0 with interval [0, 0]; no pair gives
// no difference.
PairedDifference paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                   std::uint64_t seed = kBootstrapSeed,
                                   int resamples = kBootstrapResamples);

// The indices of the tasks both solved.
std::vector<std::size_t> both_solved(const std::vector<bool>& a, const std::vector<bool>& b);

}  // namespace scalempa
