#include "top/cli/progress.h"

#include <cstdio>

namespace scalempa {
namespace {

constexpr double kQuietSeconds = 3;  // nothing is printed before this
constexpr double kEverySeconds = 5;  // then at most one line per this

}  // namespace

Progress::Progress(std::string what, int total, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(int done) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (elapsed < kQuietSeconds || (printed_ && since < kEverySeconds && done < total_)) return;
  if (!printed_ && done >= total_) return;  // finished before anything was said: stay quiet
  last_ = now;
  printed_ = true;
  const double left = done > 0 ? elapsed * (total_ - done) / done : 0;
  std::fprintf(stderr, "scalempa: %s: %d/%d %s, %.1f s, about %.0f s left\n", what_.c_str(), done,
               total_, unit_.c_str(), elapsed, left);
  std::fflush(stderr);
}

}  // namespace scalempa
