#include "top/sweep/sweep_progress.h"

#include <unistd.h>

#include <cstdio>

namespace scalempa {
namespace {

constexpr double kPlainEverySeconds = 5;  // a plain line at most this often
constexpr double kBarEverySeconds = 0.2;  // the bar is redrawn at most this often
constexpr int kBarWidth = 24;

std::string seconds_text(double s) {
  char text[32];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%.1f s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(s) / 60,
                  static_cast<int>(s) % 60);
  } else {
    std::snprintf(text, sizeof text, "%dh%02dm", static_cast<int>(s) / 3600,
                  static_cast<int>(s) / 60 % 60);
  }
  return text;
}

}  // namespace

SweepProgress::SweepProgress(int total, int already)
    : total_(total),
      already_(already),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string SweepProgress::line(int done, int failed) const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Ended points of this session (complete or failed) give the rate.
  const int ran = done - already_ + failed;
  const int left = total_ - done - failed;
  std::string eta = "ETA ?";
  if (left <= 0) {
    eta = "ETA 0 s";
  } else if (ran > 0) {
    eta = "ETA " + seconds_text(elapsed * left / ran);
  }
  std::string text = "sweep: " + std::to_string(done) + "/" + std::to_string(total_) +
                     " points done, " + std::to_string(failed) + " failed, " +
                     seconds_text(elapsed) + ", " + eta;
  if (!tty_) return text;
  const int filled = total_ > 0 ? (done + failed) * kBarWidth / total_ : kBarWidth;
  return "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '-') + "] " + text;
}

void SweepProgress::update(int done, int failed) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? kBarEverySeconds : kPlainEverySeconds) && drawn_) return;
  if (!tty_ && !drawn_ && since < kPlainEverySeconds) return;  // short sweeps: only the final line
  last_ = now;
  drawn_ = true;
  print(line(done, failed), false);
}

void SweepProgress::finish(int done, int failed) {
  print(line(done, failed), true);
}

void SweepProgress::print(const std::string& text, bool last) {
  if (tty_) {
    std::string padded = text;
    if (padded.size() < last_line_.size())
      padded += std::string(last_line_.size() - padded.size(), ' ');
    std::fprintf(stderr, last ? "\r%s\n" : "\r%s", padded.c_str());
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  last_line_ = text;
  std::fflush(stderr);
}

}  // namespace scalempa
