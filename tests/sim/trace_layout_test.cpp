// How the transaction trace lays its slices out for Perfetto: slices on one thread nest or are
// disjoint (overlapping ones move to sub-tracks of their own), a task's slices are listed in
// (batch, start) order, the window keeps a slice by the batch it is given, and a batch's critical
// chain becomes flow events bound to the threads it names.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "plumbing/trace_recorder.h"
#include "plumbing/trace_tracks.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

// tid -> thread name, from the metadata events.
std::map<int, std::string> thread_names(const Json& trace) {
  std::map<int, std::string> names;
  for (const auto& e : trace["traceEvents"])
    if (e["ph"] == "M" && e["name"] == "thread_name")
      names[e["tid"].get<int>()] = e["args"]["name"].get<std::string>();
  return names;
}

std::vector<Json> of_phase(const Json& trace, const std::string& ph) {
  std::vector<Json> out;
  for (const auto& e : trace["traceEvents"])
    if (e["ph"] == ph) out.push_back(e);
  return out;
}

TEST(TraceTracks, OverlapsThatDoNotNestGoToTheFirstSubTrackTheyFit) {
  // [0,10) holds [2,5); [3,12) overlaps [2,5) without nesting, so it goes to sub-track 1;
  // [10,11) and [12,20) are back on 0, where [0,10) has ended.
  const std::vector<int> track = assign_tracks({{0, 10}, {3, 12}, {2, 5}, {10, 11}, {12, 20}});
  EXPECT_EQ(track, (std::vector<int>{0, 1, 0, 0, 0}));
  // A tie in start puts the longer one first, so the shorter nests in it whichever order they
  // were given; three staggered overlaps need three sub-tracks.
  EXPECT_EQ(assign_tracks({{5, 6}, {5, 9}}), (std::vector<int>{0, 0}));
  EXPECT_EQ(assign_tracks({{0, 4}, {1, 5}, {2, 6}}), (std::vector<int>{0, 1, 2}));
}

TEST(TraceLayout, SlicesOnOneThreadNestOrAreDisjoint) {
  TraceRecorder r(true, TraceWindow{});
  // Two refiners on one thread name, as Tree Refinement records them.
  r.record(0, "tree_refinement", "refine", "parent + rewire", 3098, 3196, 0);
  r.record(0, "tree_refinement", "refine", "parent + rewire", 3120, 3206, 1);
  r.record(0, "tree_refinement", "refine", "parent + rewire", 3210, 3300, 2);
  r.record(0, "tree_refinement", "tree-update", "commit", 3300, 3320);
  const Json j = r.to_json(1000);
  const auto names = thread_names(j);
  std::map<int, std::vector<std::pair<std::int64_t, std::int64_t>>> slices;
  for (const Json& e : of_phase(j, "X")) {
    const std::int64_t s = e["args"]["start_cycle"], d = e["args"]["cycles"];
    slices[e["tid"].get<int>()].push_back({s, s + d});
  }
  for (const auto& [tid, list] : slices) {
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b) {
        const auto& x = list[a];
        const auto& y = list[b];
        const bool disjoint = x.second <= y.first || y.second <= x.first;
        const bool nested = (x.first <= y.first && y.second <= x.second) ||
                            (y.first <= x.first && x.second <= y.second);
        EXPECT_TRUE(disjoint || nested) << names.at(tid) << " " << x.first << "-" << x.second
                                        << " and " << y.first << "-" << y.second;
      }
  }
  // The second refiner's slice is on a sub-track named after the thread; the third fits back on
  // the first.
  std::map<std::int64_t, std::string> thread_of;
  for (const Json& e : of_phase(j, "X"))
    thread_of[e["args"]["start_cycle"].get<std::int64_t>()] = names.at(e["tid"].get<int>());
  EXPECT_EQ(thread_of.at(3098), "refine");
  EXPECT_EQ(thread_of.at(3120), "refine #2");
  EXPECT_EQ(thread_of.at(3210), "refine");
  EXPECT_EQ(thread_of.at(3300), "tree-update");
  // The same slices give the same JSON.
  TraceRecorder again(true, TraceWindow{});
  again.record(0, "tree_refinement", "refine", "parent + rewire", 3098, 3196, 0);
  again.record(0, "tree_refinement", "refine", "parent + rewire", 3120, 3206, 1);
  again.record(0, "tree_refinement", "refine", "parent + rewire", 3210, 3300, 2);
  again.record(0, "tree_refinement", "tree-update", "commit", 3300, 3320);
  EXPECT_EQ(again.to_json(1000).dump(), j.dump());
}

TEST(TraceLayout, ATasksSlicesAreListedInBatchThenStartOrder) {
  TraceRecorder r(true, TraceWindow{});
  r.set_task(0);
  // Recorded as a speculative schedule records them: batch 1's front before batch 0's back.
  r.record(1, "sampling", "lfsr+filter", "batch", 50, 60);
  r.record(0, "tree_refinement", "tree-update", "commit", 70, 80);
  r.record(0, "sampling", "lfsr+filter", "batch", 0, 10);
  r.record(1, "tree_refinement", "tree-update", "commit", 120, 130);
  r.set_task(5);
  r.record(0, "sampling", "lfsr+filter", "batch", 200, 210);
  std::vector<std::pair<int, std::int64_t>> order;
  for (const Json& e : of_phase(r.to_json(1000), "X"))
    order.push_back({e["args"]["task"].get<int>(), e["args"]["start_cycle"].get<std::int64_t>()});
  EXPECT_EQ(order, (std::vector<std::pair<int, std::int64_t>>{
                       {0, 0}, {0, 70}, {0, 50}, {0, 120}, {5, 200}}));
}

TEST(TraceLayout, TheWindowKeepsASliceByTheBatchItIsGiven) {
  TraceRecorder r(true, TraceWindow{0, 2, 3});
  r.set_task(0);
  for (std::int64_t b = 0; b < 6; ++b) r.record(b, "sampling", "lfsr+filter", "batch", b, b + 1);
  r.set_task(1);
  r.record(2, "sampling", "lfsr+filter", "batch", 10, 11);  // another task
  std::vector<std::int64_t> kept;
  for (const Json& e : of_phase(r.to_json(1000), "X"))
    kept.push_back(e["args"]["batch"].get<std::int64_t>());
  EXPECT_EQ(kept, (std::vector<std::int64_t>{2, 3}));
}

TEST(TraceFlow, ACriticalChainIsAFlowBoundToTheThreadsItNames) {
  TraceRecorder r(true, TraceWindow{0, 1, 2});
  r.set_task(0);
  r.record(1, "sampling", "lfsr+filter", "batch", 100, 110);
  r.record(1, "tree_refinement", "refine", "parent + rewire", 200, 300);
  r.record(1, "tree_refinement", "refine", "parent + rewire", 210, 320);  // goes to "refine #2"
  r.record(1, "tree_refinement", "tree-update", "commit", 330, 340);
  r.flow(0, 1,
         {{"sampling", "lfsr+filter", 105},
          {"tree_refinement", "refine", 310},  // only the second refiner's slice covers 310
          {"neighbor_search", "dedup", 315},   // a thread with no slice at all
          {"tree_refinement", "tree-update", 340}});
  r.flow(0, 2, {{"sampling", "lfsr+filter", 400}, {"tree_refinement", "tree-update", 500}});
  r.flow(0, 7, {{"sampling", "lfsr+filter", 900}, {"tree_refinement", "tree-update", 990}});
  r.flow(1, 1, {{"sampling", "lfsr+filter", 900}, {"tree_refinement", "tree-update", 990}});
  const Json j = r.to_json(1000);
  const auto names = thread_names(j);
  std::map<int, std::string> process;
  for (const auto& e : j["traceEvents"])
    if (e["ph"] == "M" && e["name"] == "process_name")
      process[e["pid"].get<int>()] = e["args"]["name"].get<std::string>();

  std::vector<Json> flow;
  for (const auto& e : j["traceEvents"])
    if (e.contains("cat") && e["cat"] == "critical_path") flow.push_back(e);
  // Batch 7 and task 1 are outside the window: 4 + 2 points.
  ASSERT_EQ(flow.size(), 6u);
  const std::vector<std::string> phases = {"s", "t", "t", "f", "s", "f"};
  const std::vector<std::string> threads = {"lfsr+filter", "refine #2",   "dedup",
                                            "tree-update", "lfsr+filter", "tree-update"};
  const std::vector<std::string> processes = {"sampling",        "tree_refinement",
                                              "neighbor_search", "tree_refinement",
                                              "sampling",        "tree_refinement"};
  const std::vector<double> ts = {0.105, 0.310, 0.315, 0.340, 0.400, 0.500};
  for (std::size_t i = 0; i < flow.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(flow[i]["ph"], phases[i]);
    EXPECT_EQ(names.at(flow[i]["tid"].get<int>()), threads[i]);
    EXPECT_EQ(process.at(flow[i]["pid"].get<int>()), processes[i]);
    EXPECT_DOUBLE_EQ(flow[i]["ts"].get<double>(), ts[i]);
    const bool first = i < 4;
    EXPECT_EQ(flow[i]["name"], first ? "critical path batch 1" : "critical path batch 2");
    EXPECT_EQ(flow[i]["args"]["batch"].get<int>(), first ? 1 : 2);
    EXPECT_EQ(flow[i].contains("bp"), phases[i] == "f");
    if (phases[i] == "f") {
      EXPECT_EQ(flow[i]["bp"], "e");
    }
  }
  // One id per chain, a different one for each.
  for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(flow[i]["id"], flow[0]["id"]);
  EXPECT_EQ(flow[5]["id"], flow[4]["id"]);
  EXPECT_NE(flow[4]["id"], flow[0]["id"]);
}

TEST(TraceFlow, NothingIsStoredWhenTracingIsOff) {
  TraceRecorder off(false, TraceWindow{});
  off.flow(0, 0, {{"sampling", "lfsr+filter", 1}, {"tree_refinement", "tree-update", 2}});
  const Json j = off.to_json(1000);
  for (const auto& e : j["traceEvents"]) EXPECT_NE(e["ph"], "s");
}

}  // namespace
}  // namespace scalempa
