// The fuzz suite's tallies and failure reports: counts per test and in all, each failure with
// how to reproduce it, and the escaping that keeps a mutated input printable.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_harness.h"

namespace scalempa::fuzz {

Tally& total() {
  static Tally t;
  return t;
}
double& total_seconds() {
  static double s = 0;
  return s;
}

fs::path failure_dir() {
  const fs::path d = fs::temp_directory_path() / "scalempa-fuzz-failures";
  fs::create_directories(d);
  return d;
}

std::string printable(const std::string& s, std::size_t limit) {
  std::string o;
  for (unsigned char c : s) {
    if (o.size() >= limit) {
      o += "...";
      break;
    }
    if (c == '\n') {
      o += "\\n";
    } else if (c < 0x20 || c >= 0x7f) {
      char h[8];
      std::snprintf(h, sizeof h, "\\x%02x", c);
      o += h;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o;
}

void Fuzz::report(const std::string& what, const std::vector<Outcome>& results,
                  const std::function<std::string(int)>& reproduce, double seconds) {
  Tally t;
  for (std::size_t i = 0; i < results.size(); ++i) {
    ++t.cases;
    const Outcome& o = results[i];
    if (std::getenv("SCALEMPA_FUZZ_VERBOSE") && o.kind != 2) {
      std::printf("%s case %zu: %s: %s\n", what.c_str(), i, o.kind ? "error" : "ok",
                  printable(o.detail, 200).c_str());
    }
    if (o.kind == 0) {
      ++t.ok;
    } else if (o.kind == 1) {
      ++t.clean;
    } else {
      ++t.failures;
      ADD_FAILURE() << what << " case " << i << ": " << o.detail
                    << "\n  reproduce: " << reproduce(static_cast<int>(i));
    }
  }
  total().add(t);
  total_seconds() += seconds;
  std::printf("%s (%.1f s)\n", t.line("fuzz " + what).c_str(), seconds);
}

}  // namespace scalempa::fuzz
