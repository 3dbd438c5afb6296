#include "models/stats/paired_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/util/rng.h"

namespace scalempa {
namespace {

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 97.5% quantile

// Linear interpolation between order statistics (Hyndman and Fan's type 7).
double quantile_sorted(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// The percentile bootstrap interval of the mean of `values`: `resamples` resamples of
// values.size() draws with replacement, then the 2.5% and 97.5% quantiles of their means.
Interval bootstrap_mean_interval(const std::vector<double>& values, std::uint64_t seed,
                                 int resamples) {
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  const auto n = static_cast<std::uint64_t>(values.size());
  for (double& m : means) {
    double sum = 0;
    for (std::uint64_t k = 0; k < n; ++k) sum += values[rng.below(n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {quantile_sorted(means, 0.025), quantile_sorted(means, 0.975)};
}

}  // namespace

SuccessRate wilson95(int successes, int trials) {
  if (successes < 0 || trials < 0 || successes > trials)
    throw std::invalid_argument("wilson95: successes must be within 0..trials");
  SuccessRate s;
  s.successes = successes;
  s.trials = trials;
  if (trials == 0) {
    s.ci95 = {0.0, 1.0};
    return s;
  }
  const double n = trials;
  const double p = successes / n;
  const double z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = kZ95 / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  s.rate = p;
  // At p = 0 or 1 one end is exactly the bound; rounding must not put it past.
  s.ci95 = {successes == 0 ? 0.0 : std::max(0.0, centre - half),
            successes == trials ? 1.0 : std::min(1.0, centre + half)};
  return s;
}

PairedRatio paired_ratio(const std::vector<double>& a, const std::vector<double>& b,
                         std::uint64_t seed, int resamples) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_ratio: lists of unequal length");
  if (resamples < 1) throw std::invalid_argument("paired_ratio: resamples must be >= 1");
  std::vector<double> logs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) {
      logs.push_back(0.0);  // exactly: identical inputs give exactly 1
    } else if (a[i] > 0 && b[i] > 0 && std::isfinite(a[i]) && std::isfinite(b[i])) {
      logs.push_back(std::log(b[i] / a[i]));
    }
  }
  PairedRatio r;
  r.n = static_cast<int>(logs.size());
  if (logs.empty()) return r;
  r.geomean = std::exp(mean(logs));
  const Interval log_ci = bootstrap_mean_interval(logs, seed, resamples);
  r.ci95 = Interval{std::exp(log_ci.lo), std::exp(log_ci.hi)};
  return r;
}

PairedDifference paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                   std::uint64_t seed, int resamples) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired_difference: lists of unequal length");
  if (resamples < 1) throw std::invalid_argument("paired_difference: resamples must be >= 1");
  std::vector<double> diffs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i]))
      throw std::invalid_argument("paired_difference: a value is not finite");
    diffs.push_back(b[i] - a[i]);
  }
  PairedDifference d;
  d.n = static_cast<int>(diffs.size());
  if (diffs.empty()) return d;
  d.mean = mean(diffs);
  d.ci95 = bootstrap_mean_interval(diffs, seed, resamples);
  return d;
}

std::vector<std::size_t> both_solved(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("both_solved: lists of unequal length");
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] && b[i]) out.push_back(i);
  return out;
}

}  // namespace scalempa
