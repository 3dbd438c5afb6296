#include "models/fixed/config_words.h"

#include <algorithm>
#include <cmath>

namespace scalempa {
namespace {

double largest_limit(const Robot& robot) {
  return std::max(robot.lower().cwiseAbs().maxCoeff(), robot.upper().cwiseAbs().maxCoeff());
}

}  // namespace

ConfigWords::ConfigWords(const Robot& robot, int bits)
    : format_(FixedFormat::for_range(bits, largest_limit(robot))),
      lower_(robot.lower()),
      upper_(robot.upper()) {}

Config ConfigWords::round(const Config& q) const {
  Config out(q.size());
  for (int i = 0; i < q.size(); ++i) {
    double w = format_.to_double(format_.to_raw(q[i]));
    // The nearest word may lie past a limit by up to half an ulp: take the one inside.
    if (w > upper_[i]) w = format_.to_double(format_.to_raw(upper_[i], Rounding::kDown));
    if (w < lower_[i]) w = format_.to_double(format_.to_raw(lower_[i], Rounding::kUp));
    out[i] = w;
  }
  return out;
}

bool ConfigWords::is_word(const Config& q) const {
  for (int i = 0; i < q.size(); ++i) {
    if (format_.to_double(format_.to_raw(q[i])) != q[i]) return false;
  }
  return true;
}

double ConfigWords::edge(const Config& a, const Config& b) const {
  const double units = std::sqrt((b - a).squaredNorm()) / ulp();
  return std::nearbyint(units) * ulp();
}

}  // namespace scalempa
