#include "plumbing/trace_recorder.h"

#include <string>

namespace scalempa {
namespace {

// Most events a trace keeps: some 80 MB of JSON (a drone task of the default config records about
// 75,000). A trace without a window on a long run would otherwise grow with tasks x batches in
// memory and on disk; past this the events are dropped, and the trace says so (to_json).
constexpr std::size_t kMaxTraceEvents = 1 << 19;

}  // namespace

void TraceRecorder::store(std::string_view module, std::string_view unit, std::string_view name,
                          std::int64_t start, std::int64_t end, int sample) {
  if (events_.size() >= kMaxTraceEvents) return;
  const int pid =
      pids_.emplace(std::string(module), static_cast<int>(pids_.size()) + 1).first->second;
  const auto key = std::make_pair(pid, std::string(unit));
  const int tid = tids_.emplace(key, static_cast<int>(tids_.size()) + 1).first->second;
  events_.push_back({pid, tid, std::string(name), start, end, task_, batch_, sample});
}

nlohmann::ordered_json TraceRecorder::to_json(double clock_mhz) const {
  using Json = nlohmann::ordered_json;
  Json events = Json::array();
  for (const auto& [name, pid] : pids_) {
    events.push_back(
        {{"name", "process_name"}, {"ph", "M"}, {"pid", pid}, {"args", {{"name", name}}}});
  }
  for (const auto& [key, tid] : tids_) {
    events.push_back({{"name", "thread_name"},
                      {"ph", "M"},
                      {"pid", key.first},
                      {"tid", tid},
                      {"args", {{"name", key.second}}}});
  }
  const double us_per_cycle = 1.0 / clock_mhz;
  for (const Event& e : events_) {
    Json args = {{"task", e.task},
                 {"batch", e.batch},
                 {"start_cycle", e.start},
                 {"cycles", e.end - e.start}};
    if (e.sample >= 0) args["sample"] = e.sample;
    events.push_back({{"name", e.name},
                      {"cat", "transaction"},
                      {"ph", "X"},
                      {"ts", static_cast<double>(e.start) * us_per_cycle},
                      {"dur", static_cast<double>(e.end - e.start) * us_per_cycle},
                      {"pid", e.pid},
                      {"tid", e.tid},
                      {"args", args}});
  }
  Json trace = {{"displayTimeUnit", "ns"}, {"traceEvents", events}};
  if (events_.size() >= kMaxTraceEvents) {
    // Trace viewers show otherData as the trace's metadata.
    trace["otherData"] = {{"truncated", "the first " + std::to_string(kMaxTraceEvents) +
                                            " events only; choose fewer with --trace-window "
                                            "TASK:FIRST-LAST"}};
  }
  return trace;
}

}  // namespace scalempa
