#pragma once
// The transaction trace: one event per transaction per module, with its task and batch, written
// in the Chrome trace-event JSON format that Perfetto and chrome://tracing open. A window (one
// task, a batch range) keeps big runs from writing gigabytes; outside it nothing is stored.
//
// Every slice carries the batch whose work it is, given by the caller (with several batches in
// flight no single "current batch" is right). The JSON lists a task's slices in (batch, start)
// order, and each thread's slices nest or are disjoint: where several SC_THREADs record on one
// thread name, the overlapping ones go to sub-tracks of their own (plumbing/trace_tracks.h).
// Flow events link the points of a batch's critical chain, so Perfetto draws it as arrows.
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

// A point of a critical chain: the thread (module, unit) that did the work and the cycle.
struct TraceFlowPoint {
  std::string module, unit;
  std::int64_t cycle = 0;
};

class TraceRecorder {
 public:
  TraceRecorder(bool enabled, TraceWindow window) : enabled_(enabled), window_(window) {}

  // The task being planned (set by Tree Refinement at each task's first batch).
  void set_task(int task) { task_ = task; }
  bool active(std::int64_t batch) const { return active(task_, batch); }
  // Whether the trace keeps batch `batch` of task `task` (the window).
  bool in_window(int task, std::int64_t batch) const { return active(task, batch); }
  // A transaction of `batch` on `unit` (a thread of `module`) from cycle start to end. The batch
  // comes first so that a call written for the old argument order does not compile. Views, and
  // the window checked inline, so a call outside the window builds no string.
  void record(std::int64_t batch, std::string_view module, std::string_view unit,
              std::string_view name, std::int64_t start, std::int64_t end, int sample = -1) {
    if (active(batch)) store(batch, module, unit, name, start, end, sample);
  }
  // The critical chain of `batch` of `task`, in time order: stored only inside the window.
  void flow(int task, std::int64_t batch, const std::vector<TraceFlowPoint>& chain);
  std::size_t events() const { return events_.size(); }

  nlohmann::ordered_json to_json(double clock_mhz) const;

 private:
  bool active(int task, std::int64_t batch) const {
    return enabled_ && (window_.task < 0 || window_.task == task) && batch >= window_.first_batch &&
           batch <= window_.last_batch;
  }
  void store(std::int64_t batch, std::string_view module, std::string_view unit,
             std::string_view name, std::int64_t start, std::int64_t end, int sample);
  // The thread (pid, tid) of (module, unit), numbered in order of first use.
  std::pair<int, int> thread(std::string_view module, std::string_view unit);
  struct Event {
    int pid, tid;
    std::string name;
    std::int64_t start, end;
    int task;
    std::int64_t batch;
    int sample;
  };
  struct FlowPoint {
    int pid, tid;
    std::int64_t cycle;
  };
  struct Flow {
    int task;
    std::int64_t batch;
    std::vector<FlowPoint> points;
  };
  bool enabled_;
  TraceWindow window_;
  int task_ = 0;
  std::vector<Event> events_;
  std::vector<Flow> flows_;
  std::map<std::string, int> pids_;
  std::map<std::pair<int, std::string>, int> tids_;
};

}  // namespace scalempa
