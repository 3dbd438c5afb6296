#pragma once
// Exact sample distributions for reports: an integer histogram (probe depths, visited cells,
// candidate counts: small integers, millions of samples) and a list of reals (times, ratios).
// Quantiles are nearest-rank, so p50 of {1,2,2,9} is 2: exact and bit-reproducible, where a
// streaming estimator (P-square) would give fractional, order-dependent values.
#include <cstdint>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

namespace scalempa {

class IntDistribution {
 public:
  // Inline: the planners add a small count per lookup, millions of times a run.
  void add(std::int64_t value, std::int64_t times = 1) {
    if (times <= 0) return;
    if (value >= 0 && value < kDense && !dense_.empty()) {
      dense_[static_cast<std::size_t>(value)] += times;
      count_ += times;
      sum_ += value * times;
      return;
    }
    add_slow(value, times);
  }
  void merge(const IntDistribution& other);
  std::int64_t count() const { return count_; }
  double mean() const {
    return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0;
  }
  std::int64_t max() const;
  // Nearest-rank quantile, p in (0, 1]; 0 when empty.
  std::int64_t quantile(double p) const;
  nlohmann::ordered_json summary() const;  // count, mean, p50, p90, p99, max

 private:
  // Counts of 0 .. kDense - 1 in an array (the planner adds small counts per lookup, millions of
  // times a run), the rest in a map.
  static constexpr std::int64_t kDense = 64;
  void add_slow(std::int64_t value, std::int64_t times);
  template <class F>
  void for_each(F&& f) const;  // f(value, times), values increasing
  std::vector<std::int64_t> dense_;
  std::map<std::int64_t, std::int64_t> sparse_;
  std::int64_t count_ = 0;
  std::int64_t sum_ = 0;
};

class RealDistribution {
 public:
  void add(double value) { values_.push_back(value); }
  void merge(const RealDistribution& other) {
    values_.insert(values_.end(), other.values_.begin(), other.values_.end());
  }
  std::size_t count() const { return values_.size(); }
  double mean() const;
  double quantile(double p) const;
  double max() const;
  nlohmann::ordered_json summary() const;

 private:
  std::vector<double> values_;
};

}  // namespace scalempa
