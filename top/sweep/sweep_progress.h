#pragma once
// A sweep's progress on stderr: points done of the total, how many failed, time so far and an
// estimate of the time left (from the points run in this session). On a terminal, one line
// redrawn in place with \r; otherwise (a log, a pipe) a plain line at most every few seconds,
// and always a final one.
#include <chrono>
#include <string>

namespace scalempa {

class SweepProgress {
 public:
  // `total` points, `already` of them complete before this session started.
  SweepProgress(int total, int already);
  // `done` complete (including those already), `failed` of the rest ended failed. Call as
  // often as convenient; it draws only when it should.
  void update(int done, int failed);
  void finish(int done, int failed);

 private:
  std::string line(int done, int failed) const;
  // Writes `text`: on a terminal over the previous line (padded, as that one may have been
  // longer), ending the line only if `last`; otherwise as a line of its own.
  void print(const std::string& text, bool last);
  int total_, already_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
  std::string last_line_;
};

}  // namespace scalempa
