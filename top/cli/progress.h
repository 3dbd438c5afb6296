#pragma once
// Progress of a long command on stderr, so a slow run can be told from a stuck one: silent for
// the first few seconds (short runs print nothing), then a line at most every few seconds, e.g.
//   scalempa: run: 12/50 tasks, 8.1 s, about 25 s left
#include <chrono>
#include <string>

namespace scalempa {

class Progress {
 public:
  Progress(std::string what, int total, std::string unit = "tasks");
  // `done` of the total are finished.
  void update(int done);

 private:
  std::string what_, unit_;
  int total_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace scalempa
