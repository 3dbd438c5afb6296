#include "models/planning/distribution.h"

#include <algorithm>
#include <cmath>

#include <boost/accumulators/accumulators.hpp>
#include <boost/accumulators/statistics/max.hpp>
#include <boost/accumulators/statistics/mean.hpp>
#include <boost/accumulators/statistics/stats.hpp>

namespace scalempa {
namespace {

std::size_t rank(double p, std::size_t n) {
  const double r = std::ceil(p * static_cast<double>(n));
  return static_cast<std::size_t>(std::clamp(r, 1.0, static_cast<double>(n))) - 1;
}

}  // namespace

void IntDistribution::add_slow(std::int64_t value, std::int64_t times) {
  if (value >= 0 && value < kDense) {
    if (dense_.empty()) dense_.assign(kDense, 0);
    dense_[static_cast<std::size_t>(value)] += times;
  } else {
    sparse_[value] += times;
  }
  count_ += times;
  sum_ += value * times;
}

template <class F>
void IntDistribution::for_each(F&& f) const {
  auto s = sparse_.begin();
  for (; s != sparse_.end() && s->first < 0; ++s) f(s->first, s->second);
  for (std::size_t v = 0; v < dense_.size(); ++v)
    if (dense_[v] > 0) f(static_cast<std::int64_t>(v), dense_[v]);
  for (; s != sparse_.end(); ++s) f(s->first, s->second);
}

void IntDistribution::merge(const IntDistribution& other) {
  other.for_each([this](std::int64_t v, std::int64_t n) { add(v, n); });
}

std::int64_t IntDistribution::max() const {
  std::int64_t m = 0;
  bool any = false;
  for_each([&](std::int64_t v, std::int64_t) {
    m = v;
    any = true;
  });
  return any ? m : 0;
}

std::int64_t IntDistribution::quantile(double p) const {
  if (count_ == 0) return 0;
  const auto target = static_cast<std::int64_t>(rank(p, static_cast<std::size_t>(count_)));
  std::int64_t seen = 0, found = 0;
  bool done = false;
  for_each([&](std::int64_t v, std::int64_t n) {
    if (done) return;
    seen += n;
    found = v;
    done = seen > target;
  });
  return found;
}

nlohmann::ordered_json IntDistribution::summary() const {
  return {{"count", count_},      {"mean", mean()},        {"p50", quantile(0.5)},
          {"p90", quantile(0.9)}, {"p99", quantile(0.99)}, {"max", max()}};
}

double RealDistribution::mean() const {
  namespace acc = boost::accumulators;
  acc::accumulator_set<double, acc::stats<acc::tag::mean>> a;
  for (double v : values_) a(v);
  return values_.empty() ? 0.0 : acc::mean(a);
}

double RealDistribution::max() const {
  return values_.empty() ? 0.0 : *std::max_element(values_.begin(), values_.end());
}

double RealDistribution::quantile(double p) const {
  if (values_.empty()) return 0;
  std::vector<double> v = values_;
  const auto k = rank(p, v.size());
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

nlohmann::ordered_json RealDistribution::summary() const {
  return {{"count", values_.size()}, {"mean", mean()},        {"p50", quantile(0.5)},
          {"p90", quantile(0.9)},    {"p99", quantile(0.99)}, {"max", max()}};
}

}  // namespace scalempa
