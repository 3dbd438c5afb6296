#include "models/config/key_suggestions.h"

#include <algorithm>
#include <tuple>

namespace scalempa {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string last_part(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string section_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

}  // namespace

std::vector<std::string> closest_keys(const std::string& typed,
                                      const std::vector<std::string>& known, std::size_t most) {
  // Long keys from the command line are cut (the paths of a config are short).
  if (typed.size() > 200) return {};
  const std::string last = last_part(typed);
  // A typo's reach: one edit in a short name, up to three in a long one.
  const std::size_t reach = std::max<std::size_t>(1, std::min<std::size_t>(3, last.size() / 3));
  std::vector<std::tuple<std::size_t, std::string>> scored;
  for (const std::string& k : known) {
    if (k == typed) continue;
    std::size_t score = edit_distance(typed, k);
    // The right name in another section: one step further than a typo in the name.
    if (section_of(k) != section_of(typed))
      score = std::min(score, edit_distance(last, last_part(k)) + 1);
    if (score <= reach) scored.emplace_back(score, k);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (const auto& [score, k] : scored) {
    if (std::find(out.begin(), out.end(), k) != out.end()) continue;
    out.push_back(k);
    if (out.size() == most) break;
  }
  return out;
}

std::string did_you_mean(const std::vector<std::string>& suggestions) {
  if (suggestions.empty()) return {};
  std::string s = "did you mean ";
  for (std::size_t i = 0; i < suggestions.size(); ++i) {
    if (i > 0) s += i + 1 == suggestions.size() ? " or " : ", ";
    s += suggestions[i];
  }
  return s + "?";
}

}  // namespace scalempa
