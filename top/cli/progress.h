#pragma once
// Progress of a long command on stderr, so a slow run can be told from a stuck one: silent for
// the first few seconds (short runs print nothing), then a line at most every few seconds, e.g.
//   scalempa: run: 12/50 tasks, 8.1 s, about 25 s left
// A line also comes while one step is long (a task planning up to its time limit, a hard
// certification): a ticker thread prints the count so far every few seconds without an update,
//   scalempa: plan: 12/50 tasks, 68.4 s, 60.2 s on the current one
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace scalempa {

class Progress {
 public:
  Progress(std::string what, int total, std::string unit = "tasks");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // `done` of the total are finished.
  void update(int done);

 private:
  using Clock = std::chrono::steady_clock;
  void print(Clock::time_point now, bool ticking);  // with mutex_ held
  void tick();

  std::string what_, unit_;
  int total_;
  int done_ = 0;
  Clock::time_point start_, last_, step_start_;
  bool printed_ = false;
  bool stopping_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
};

}  // namespace scalempa
