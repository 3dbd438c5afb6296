// Mutations of a config or task set as text: truncation, bit flips, inserted bytes that mean
// something to YAML, and deleted, copied, swapped or re-indented lines.
#include <string>
#include <utility>
#include <vector>

#include "fuzz_harness.h"

namespace scalempa::fuzz {
namespace {

// The lines of `t`, each with its newline (the last one without, if `t` does not end in one).
std::vector<std::string> split_lines(const std::string& t) {
  std::vector<std::string> lines;
  std::size_t s = 0;
  while (s < t.size()) {
    const auto e = t.find('\n', s);
    if (e == std::string::npos) {
      lines.push_back(t.substr(s));
      break;
    }
    lines.push_back(t.substr(s, e - s + 1));
    s = e + 1;
  }
  return lines;
}

}  // namespace

std::string mutate_text(Rng& rng, std::string t, std::string& desc) {
  static const std::vector<std::string> inserts = {"\xff",
                                                   std::string(1, '\0'),
                                                   "\t",
                                                   ":",
                                                   ": ",
                                                   "- ",
                                                   "[",
                                                   "{",
                                                   "&a ",
                                                   "*a",
                                                   "!!",
                                                   "%YAML 1.2\n",
                                                   "---\n",
                                                   "...\n",
                                                   "\n",
                                                   "  ",
                                                   "#",
                                                   "\"",
                                                   "'",
                                                   "\r",
                                                   "\xef\xbb\xbf",
                                                   "\xc3",
                                                   "? ",
                                                   "|\n",
                                                   "<<: *a\n"};
  const int ops = 1 + static_cast<int>(rng.below(2));
  for (int op = 0; op < ops; ++op) {
    auto lines = split_lines(t);
    const int which = static_cast<int>(rng.below(8));
    const bool line_op = which >= 3;
    switch (which) {
      case 0: {
        const std::size_t at = rng.below(t.size() + 1);
        t.resize(at);
        desc += "truncate at byte " + std::to_string(at) + "; ";
        break;
      }
      case 1: {
        if (t.empty()) break;
        const std::size_t at = rng.below(t.size());
        const int bit = static_cast<int>(rng.below(8));
        t[at] = static_cast<char>(t[at] ^ (1 << bit));
        desc += "flip bit " + std::to_string(bit) + " of byte " + std::to_string(at) + "; ";
        break;
      }
      case 2: {
        const std::size_t at = rng.below(t.size() + 1);
        const std::string s = rng.pick(inserts);
        t.insert(at, s);
        desc += "insert '" + printable(s) + "' at byte " + std::to_string(at) + "; ";
        break;
      }
      case 3: {
        if (lines.empty()) break;
        const std::size_t l = rng.below(lines.size());
        lines.erase(lines.begin() + static_cast<long>(l));
        desc += "delete line " + std::to_string(l + 1) + "; ";
        break;
      }
      case 4:
      case 5: {  // duplicate a line: for "key: value" lines, a duplicate key
        if (lines.empty()) break;
        const std::size_t l = rng.below(lines.size());
        const std::size_t to = rng.chance(0.6) ? l + 1 : rng.below(lines.size() + 1);
        std::string line = lines[l];
        if (!line.empty() && line.back() != '\n') line += '\n';
        lines.insert(lines.begin() + static_cast<long>(to), line);
        desc += "copy line " + std::to_string(l + 1) + " to line " + std::to_string(to + 1) + "; ";
        break;
      }
      case 6: {
        if (lines.size() < 2) break;
        const std::size_t a = rng.below(lines.size()), b = rng.below(lines.size());
        std::swap(lines[a], lines[b]);
        desc += "swap lines " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + "; ";
        break;
      }
      default: {
        if (lines.empty()) break;
        const std::size_t l = rng.below(lines.size());
        const int by = static_cast<int>(rng.below(4)) - 2;
        if (by > 0) {
          lines[l] = std::string(static_cast<std::size_t>(by), ' ') + lines[l];
        } else if (by < 0 && lines[l].rfind("  ", 0) == 0) {
          lines[l] = lines[l].substr(static_cast<std::size_t>(-by));
        }
        desc += "indent line " + std::to_string(l + 1) + " by " + std::to_string(by) + "; ";
        break;
      }
    }
    if (line_op) {
      std::string joined;
      for (const auto& l : lines) joined += l;
      t = joined;
    }
  }
  return t;
}

}  // namespace scalempa::fuzz
