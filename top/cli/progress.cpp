#include "top/cli/progress.h"

#include <algorithm>
#include <cstdio>

namespace scalempa {
namespace {

constexpr double kQuietSeconds = 3;  // nothing is printed before this
constexpr double kEverySeconds = 5;  // then at most one line per this

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

Progress::Progress(std::string what, int total, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      start_(Clock::now()),
      last_(start_),
      step_start_(start_),
      ticker_([this] { tick(); }) {}

Progress::~Progress() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  ticker_.join();
}

void Progress::update(int done) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  done_ = done;
  step_start_ = now;
  const double elapsed = seconds(now - start_);
  if (elapsed < kQuietSeconds ||
      (printed_ && seconds(now - last_) < kEverySeconds && done < total_))
    return;
  if (!printed_ && done >= total_) return;  // finished before anything was said: stay quiet
  print(now, false);
}

void Progress::print(Clock::time_point now, bool ticking) {
  last_ = now;
  printed_ = true;
  const double elapsed = seconds(now - start_);
  if (ticking) {
    // One step has run for a while with no update: say for how long.
    std::fprintf(stderr, "scalempa: %s: %d/%d %s, %.1f s, %.1f s on the current one\n",
                 what_.c_str(), done_, total_, unit_.c_str(), elapsed, seconds(now - step_start_));
  } else {
    const double left = done_ > 0 ? elapsed * (total_ - done_) / done_ : 0;
    std::fprintf(stderr, "scalempa: %s: %d/%d %s, %.1f s, about %.0f s left\n", what_.c_str(),
                 done_, total_, unit_.c_str(), elapsed, left);
  }
  std::fflush(stderr);
}

void Progress::tick() {
  const auto after = [](Clock::time_point t, double s) {
    return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  // A line is due kEverySeconds after the last line or update, and never in the quiet start.
  const auto due = [&] {
    return std::max(after(start_, kQuietSeconds),
                    after(std::max(last_, step_start_), kEverySeconds));
  };
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_until(lock, due(), [this] { return stopping_ || done_ >= total_; })) {
    // An update may have come while it slept: then the line is due later.
    if (Clock::now() >= due()) print(Clock::now(), true);
  }
}

}  // namespace scalempa
