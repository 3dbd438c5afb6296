#include "plumbing/trace_recorder.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "plumbing/trace_tracks.h"

namespace scalempa {
namespace {

// Most events a trace keeps: some 80 MB of JSON (a drone task of the default config records about
// 75,000). A trace without a window on a long run would otherwise grow with tasks x batches in
// memory and on disk; past this the events are dropped, and the trace says so (to_json).
constexpr std::size_t kMaxTraceEvents = 1 << 19;

}  // namespace

std::pair<int, int> TraceRecorder::thread(std::string_view module, std::string_view unit) {
  const int pid =
      pids_.emplace(std::string(module), static_cast<int>(pids_.size()) + 1).first->second;
  const auto key = std::make_pair(pid, std::string(unit));
  const int tid = tids_.emplace(key, static_cast<int>(tids_.size()) + 1).first->second;
  return {pid, tid};
}

void TraceRecorder::store(std::int64_t batch, std::string_view module, std::string_view unit,
                          std::string_view name, std::int64_t start, std::int64_t end, int sample) {
  if (events_.size() >= kMaxTraceEvents) return;
  const auto [pid, tid] = thread(module, unit);
  events_.push_back({pid, tid, std::string(name), start, end, task_, batch, sample});
}

void TraceRecorder::flow(int task, std::int64_t batch, const std::vector<TraceFlowPoint>& chain) {
  // One point draws no arrow.
  if (!active(task, batch) || chain.size() < 2) return;
  Flow f{task, batch, {}};
  for (const TraceFlowPoint& p : chain) {
    const auto [pid, tid] = thread(p.module, p.unit);
    f.points.push_back({pid, tid, p.cycle});
  }
  flows_.push_back(std::move(f));
}

nlohmann::ordered_json TraceRecorder::to_json(double clock_mhz) const {
  using Json = nlohmann::ordered_json;
  // Sub-tracks: each thread's slices are laid out on their own, then every sub-track past the
  // first gets a tid after all the recorded ones, in thread order (deterministic).
  const int threads = static_cast<int>(tids_.size());
  std::vector<std::vector<std::size_t>> of_thread(static_cast<std::size_t>(threads) + 1);
  for (std::size_t i = 0; i < events_.size(); ++i)
    of_thread[static_cast<std::size_t>(events_[i].tid)].push_back(i);
  std::vector<int> tid_of(events_.size());
  // Per recorded tid: the tid of each of its sub-tracks, and (for flows) its slices by sub-track.
  std::vector<std::vector<int>> track_tids(of_thread.size());
  int next_tid = threads + 1;
  for (std::size_t t = 1; t < of_thread.size(); ++t) {
    std::vector<TrackSlice> slices;
    for (std::size_t i : of_thread[t]) slices.push_back({events_[i].start, events_[i].end});
    const std::vector<int> track = assign_tracks(slices);
    const int tracks = track.empty() ? 1 : *std::max_element(track.begin(), track.end()) + 1;
    track_tids[t].push_back(static_cast<int>(t));
    for (int k = 1; k < tracks; ++k) track_tids[t].push_back(next_tid++);
    for (std::size_t j = 0; j < track.size(); ++j)
      tid_of[of_thread[t][j]] = track_tids[t][static_cast<std::size_t>(track[j])];
  }

  Json events = Json::array();
  for (const auto& [name, pid] : pids_) {
    events.push_back(
        {{"name", "process_name"}, {"ph", "M"}, {"pid", pid}, {"args", {{"name", name}}}});
  }
  for (const auto& [key, tid] : tids_) {
    const auto& sub = track_tids[static_cast<std::size_t>(tid)];
    for (std::size_t k = 0; k < sub.size(); ++k) {
      const std::string name = k == 0 ? key.second : key.second + " #" + std::to_string(k + 1);
      events.push_back({{"name", "thread_name"},
                        {"ph", "M"},
                        {"pid", key.first},
                        {"tid", sub[k]},
                        {"args", {{"name", name}}}});
    }
  }

  // A task's slices in (batch, start) order; tasks in the order they ran.
  std::map<int, int> task_rank;
  for (const Event& e : events_) task_rank.emplace(e.task, static_cast<int>(task_rank.size()));
  for (const Flow& f : flows_) task_rank.emplace(f.task, static_cast<int>(task_rank.size()));
  std::vector<std::size_t> order(events_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Event& x = events_[a];
    const Event& y = events_[b];
    const int rx = task_rank.at(x.task), ry = task_rank.at(y.task);
    if (rx != ry) return rx < ry;
    if (x.batch != y.batch) return x.batch < y.batch;
    return x.start < y.start;
  });
  const double us_per_cycle = 1.0 / clock_mhz;
  for (std::size_t i : order) {
    const Event& e = events_[i];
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
                      {"tid", tid_of[i]},
                      {"args", args}});
  }

  // A flow point binds to the slice around it on its thread: it goes on the first sub-track
  // with a slice covering its cycle (the thread itself if none does).
  auto point_tid = [&](const FlowPoint& p) {
    const auto t = static_cast<std::size_t>(p.tid);
    for (int sub : track_tids[t]) {
      for (std::size_t i : of_thread[t]) {
        if (tid_of[i] == sub && events_[i].start <= p.cycle && p.cycle <= events_[i].end)
          return sub;
      }
    }
    return p.tid;
  };
  std::vector<std::size_t> flow_order(flows_.size());
  std::iota(flow_order.begin(), flow_order.end(), std::size_t{0});
  std::stable_sort(flow_order.begin(), flow_order.end(), [&](std::size_t a, std::size_t b) {
    const int ra = task_rank.at(flows_[a].task), rb = task_rank.at(flows_[b].task);
    return ra != rb ? ra < rb : flows_[a].batch < flows_[b].batch;
  });
  for (std::size_t n = 0; n < flow_order.size(); ++n) {
    const Flow& f = flows_[flow_order[n]];
    const std::string name = "critical path batch " + std::to_string(f.batch);
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      const bool last = k + 1 == f.points.size();
      Json e = {{"name", name},
                {"cat", "critical_path"},
                {"ph", k == 0 ? "s"
                       : last ? "f"
                              : "t"},
                {"id", static_cast<int>(n) + 1},
                {"ts", static_cast<double>(f.points[k].cycle) * us_per_cycle},
                {"pid", f.points[k].pid},
                {"tid", point_tid(f.points[k])}};
      if (last) e["bp"] = "e";  // binds to the slice around it, not the next one to begin
      e["args"] = {{"task", f.task}, {"batch", f.batch}};
      events.push_back(std::move(e));
    }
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
