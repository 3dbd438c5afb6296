// The trace of a real run, as Perfetto shows it: on the default drone with two batches in flight
// (speculation_depth 2), in a 60-batch window, the slices on every thread nest or are disjoint,
// the trace lists each batch's slices before the next batch's, and every slice carries the batch
// whose work it is: none starts before its batch was drawn, Tree Refinement's refines end before
// its commit, and a batch is drawn only after the commit D batches earlier.
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

struct Slice {
  std::string process, thread, name;
  int tid = 0;
  std::int64_t batch = 0, start = 0, end = 0;
};

std::vector<Slice> slices_of(const nlohmann::ordered_json& trace) {
  std::map<int, std::string> process, thread;
  for (const auto& e : trace["traceEvents"]) {
    if (e["ph"] != "M") continue;
    const std::string name = e["args"]["name"];
    if (e["name"] == "process_name") process[e["pid"].get<int>()] = name;
    if (e["name"] == "thread_name") thread[e["tid"].get<int>()] = name;
  }
  std::vector<Slice> out;
  for (const auto& e : trace["traceEvents"]) {
    if (e["ph"] != "X") continue;
    const std::int64_t start = e["args"]["start_cycle"];
    const std::int64_t cycles = e["args"]["cycles"];
    out.push_back({process.at(e["pid"].get<int>()), thread.at(e["tid"].get<int>()),
                   e["name"].get<std::string>(), e["tid"].get<int>(),
                   e["args"]["batch"].get<std::int64_t>(), start, start + cycles});
  }
  return out;
}

TEST_F(SimTest, AWindowsSlicesNestAndComeInBatchOrderWithTheirOwnBatch) {
  const RunConfig config = load_config("drone", {}, 1);
  ASSERT_EQ(config.architecture.tree_refinement.speculation_depth, 2);
  const Workload workload = make_workload(config);
  const int task = workload.tasks.tasks[0].id;
  TraceRecorder trace(true, TraceWindow{task, 0, 59});
  ASSERT_FALSE(run_sim(config, workload, &trace).deadlock);
  const std::vector<Slice> slices = slices_of(trace.to_json(config.architecture.clock_mhz));
  ASSERT_GT(slices.size(), 1000u);

  // Nest or disjoint, per thread (sub-tracks included): by start, longer first, a stack of ends.
  std::map<int, std::vector<const Slice*>> per_tid;
  for (const Slice& s : slices) per_tid[s.tid].push_back(&s);
  int sub_tracks = 0;
  for (auto& [tid, list] : per_tid) {
    if (list.front()->thread.find(" #") != std::string::npos) ++sub_tracks;
    std::sort(list.begin(), list.end(), [](const Slice* a, const Slice* b) {
      return std::make_tuple(a->start, -a->end) < std::make_tuple(b->start, -b->end);
    });
    std::vector<std::int64_t> open;
    for (const Slice* s : list) {
      while (!open.empty() && open.back() <= s->start) open.pop_back();
      EXPECT_TRUE(open.empty() || s->end <= open.back())
          << s->process << "/" << s->thread << " " << s->name << " " << s->start << "-" << s->end
          << " overlaps a slice ending at " << open.back();
      open.push_back(s->end);
    }
  }
  EXPECT_GT(sub_tracks, 0) << "the refiners overlap: some refine slices need a sub-track";

  // Listed in (batch, start) order, every batch of the window present.
  for (std::size_t i = 1; i < slices.size(); ++i) {
    ASSERT_LE(std::make_tuple(slices[i - 1].batch, slices[i - 1].start),
              std::make_tuple(slices[i].batch, slices[i].start))
        << "slice " << i << " (" << slices[i].thread << ")";
  }
  EXPECT_EQ(slices.front().batch, 0);
  EXPECT_EQ(slices.back().batch, 59);

  // Per batch: the draw (one "batch" slice of Sampling) and the commit.
  std::map<std::int64_t, const Slice*> drawn, committed;
  for (const Slice& s : slices) {
    if (s.process == "sampling" && s.name == "batch") {
      EXPECT_EQ(drawn.count(s.batch), 0u) << "batch " << s.batch << " drawn twice";
      drawn[s.batch] = &s;
    }
    if (s.process == "tree_refinement" && s.name == "commit") committed[s.batch] = &s;
  }
  for (std::int64_t b = 0; b < 60; ++b) {
    ASSERT_EQ(drawn.count(b), 1u) << b;
    ASSERT_EQ(committed.count(b), 1u) << b;
    // Drawn once the commit two batches earlier is done (the kernel's order).
    if (b >= 2) {
      EXPECT_GE(drawn[b]->start, committed[b - 2]->end) << b;
    }
  }
  for (const Slice& s : slices) {
    EXPECT_GE(s.start, drawn[s.batch]->start)
        << s.process << "/" << s.thread << " " << s.name << " of batch " << s.batch
        << " starts before the batch was drawn";
    if (s.name == "parent + rewire") {
      EXPECT_LE(s.end, committed[s.batch]->start) << s.batch;
    }
  }
}

}  // namespace
}  // namespace scalempa::simtest
