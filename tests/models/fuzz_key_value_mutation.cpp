// The --set assignments of the fuzz cases: a key path (known, or a near miss) and a value
// (near the shipped one, scaled, or raw).
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "fuzz_harness.h"

namespace scalempa::fuzz {
namespace {

// Keys whose large valid values would make a legitimately long run: only invalid or small
// values for these.
bool is_size_key(const std::string& k) {
  static const std::set<std::string> size = {"workload.tasks", "workload.obstacles",
                                             "workload.max_tries", "planner.max_iterations",
                                             "planner.refine_iterations"};
  return size.count(k) > 0;
}

std::string small_or_invalid(Rng& rng) {
  static const std::vector<std::string> v = {"0",    "-1",  "1",      "2",    "0.5",  "1e999",
                                             ".nan", "abc", "[]",     "{}",   "-0",   "~",
                                             "''",   "1.5", "-1e999", "true", "\xff", "3"};
  return rng.pick(v);
}

}  // namespace

// A mutated key path: known, or a near miss.
std::string mutate_key(Rng& rng, const std::vector<std::string>& keys) {
  std::string k = pick_spread(rng, keys, '.');
  if (!rng.chance(0.12)) return k;
  switch (rng.below(7)) {
    case 0:
      return k + "x";
    case 1:
      return k + ".extra";
    case 2:
      return "planner.time_limit_s";
    case 3:
      return k.substr(0, k.size() / 2);
    case 4:
      return k + "\n";
    case 5:
      return "robot.joints.99.limits";
    default:
      return "." + k;
  }
}

// A value of the right kind near the shipped one (so that more mutated commands run).
std::string plausible_value(Rng& rng, const std::string& key, const Json& resolved,
                            const std::vector<std::string>& raws) {
  std::string ptr;
  for (char c : key) ptr += c == '.' ? '/' : c;
  const Json::json_pointer p("/" + ptr);
  if (!resolved.contains(p)) return rng.pick(raws);
  const Json& v = resolved[p];
  static const double factors[] = {0, 2, 0.5, 10, 0.1, -1, 3, 0.25, 1.5, 100};
  const double f = factors[rng.below(10)];
  char b[64];
  if (v.is_boolean()) return v.get<bool>() ? "false" : "true";
  if (v.is_number_integer()) {
    if (is_size_key(key)) return std::to_string(1 + rng.below(3));
    std::snprintf(b, sizeof b, "%lld", static_cast<long long>(std::llround(v.get<double>() * f)));
    return b;
  }
  if (v.is_number()) {
    std::snprintf(b, sizeof b, "%.6g", v.get<double>() * f);
    return b;
  }
  if (v.is_array() && !v.empty() && v[0].is_number()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      std::snprintf(b, sizeof b, "%.6g", v[i].get<double>() * f);
      s += (i ? ", " : "") + std::string(b);
    }
    return s + "]";
  }
  return rng.pick(raws);
}

std::string mutate_value(Rng& rng, const std::string& key, const Json& resolved,
                         const std::vector<std::string>& raws) {
  if (is_size_key(key)) return small_or_invalid(rng);
  // The original value, scaled, sometimes.
  std::string ptr;
  for (char c : key) ptr += c == '.' ? '/' : c;
  const Json::json_pointer p("/" + ptr);
  if (rng.chance(0.35) && resolved.contains(p) && resolved[p].is_number()) {
    return scaled(rng, resolved[p].get<double>());
  }
  return rng.pick(raws);
}

}  // namespace scalempa::fuzz
