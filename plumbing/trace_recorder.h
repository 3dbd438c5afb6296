#pragma once
// The transaction trace: one event per transaction per module, with its task and batch, written
// in the Chrome trace-event JSON format that Perfetto and chrome://tracing open. A window (one
// task, a batch range) keeps big runs from writing gigabytes; outside it nothing is stored.
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace scalempa {

struct TraceWindow {
  int task = -1;  // -1: every task
  std::int64_t first_batch = 0;
  std::int64_t last_batch = std::numeric_limits<std::int64_t>::max();
};

class TraceRecorder {
 public:
  TraceRecorder(bool enabled, TraceWindow window) : enabled_(enabled), window_(window) {}

  // The batch being planned (set by the tree-update logic at each batch start).
  void set_context(int task, std::int64_t batch) {
    task_ = task;
    batch_ = batch;
  }
  // Whether the trace keeps batch `batch` of task `task` (the window).
  bool in_window(int task, std::int64_t batch) const {
    return enabled_ && (window_.task < 0 || window_.task == task) && batch >= window_.first_batch &&
           batch <= window_.last_batch;
  }
  bool active() const {
    return enabled_ && (window_.task < 0 || window_.task == task_) &&
           batch_ >= window_.first_batch && batch_ <= window_.last_batch;
  }
  // A transaction of `unit` (a thread of `module`) from cycle start to end. Views, and the
  // window checked inline, so a call outside the window builds no string.
  void record(std::string_view module, std::string_view unit, std::string_view name,
              std::int64_t start, std::int64_t end, int sample = -1) {
    if (active()) store(module, unit, name, start, end, sample);
  }
  std::size_t events() const { return events_.size(); }

  nlohmann::ordered_json to_json(double clock_mhz) const;

 private:
  void store(std::string_view module, std::string_view unit, std::string_view name,
             std::int64_t start, std::int64_t end, int sample);
  struct Event {
    int pid, tid;
    std::string name;
    std::int64_t start, end;
    int task;
    std::int64_t batch;
    int sample;
  };
  bool enabled_;
  TraceWindow window_;
  int task_ = 0;
  std::int64_t batch_ = 0;
  std::vector<Event> events_;
  std::map<std::string, int> pids_;
  std::map<std::pair<int, std::string>, int> tids_;
};

}  // namespace scalempa
