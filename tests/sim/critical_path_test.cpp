// The critical path's cycle stack (plumbing/critical_path.h): every simulated cycle is charged to
// exactly one entry, on every robot and with every variant family's alternatives; within a trace
// window each batch's share is kept, and the batches the run's path goes through chain back from
// the task's last commit to its start.
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "tests/sim/sim_fixture.h"
#include "top/report/run_report.h"

namespace scalempa::simtest {
namespace {

std::int64_t stack_sum(const CriticalPathResult& p) {
  std::int64_t n = 0;
  for (std::int64_t c : p.stack) {
    EXPECT_GE(c, 0);
    n += c;
  }
  return n;
}

const std::map<std::string, Overrides>& variants() {
  static const std::map<std::string, Overrides> v = {
      {"default", {}},
      {"brute_cc", {{"architecture.collision_check.variant", "brute"}}},
      {"mbr_tree",
       {{"architecture", "moped"}, {"architecture.tree_refinement.reexecute", "false"}}},
      {"moped_reexecute", {{"architecture", "moped"}}},
      {"serial_tr", {{"architecture.tree_refinement.variant", "serial"}}},
      {"p4", {{"architecture", "scalempa-p4"}}},
  };
  return v;
}

using Param = std::tuple<std::string, std::string>;  // robot, variant

class CriticalPathStack : public SimTest, public testing::WithParamInterface<Param> {};

TEST_P(CriticalPathStack, SumsToTheSimulatedCycles) {
  const auto& [robot, variant] = GetParam();
  const RunConfig config = load_config(robot, variants().at(variant), robot == "drone" ? 3 : 1);
  const Workload workload = make_workload(config);
  const SimRunResult sim = run_sim(config, workload);
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  EXPECT_EQ(stack_sum(sim.critical_path), sim.total_cycles);
  // The report says so too, and names what it found latency-critical from the same stack.
  const auto report = run_report(config, workload, sim, ReportOptions{});
  EXPECT_EQ(report["critical_path"]["cycles"].get<std::int64_t>(),
            report["bounds"]["simulated_cycles"].get<std::int64_t>());
  double shares = 0;
  for (const auto& e : report["critical_path"]["stack"]) shares += e["share"].get<double>();
  EXPECT_NEAR(shares, 1.0, 1e-9);
  for (const auto& p : report["critical_path"]["parts"]) {
    bool named = false;
    for (const auto& n : report["bounds"]["latency_critical"]) named = named || n == p["part"];
    EXPECT_EQ(named, p["share"].get<double>() >= 0.10) << p.dump();
  }
  // Without its waiting the path is no longer than itself, and no shorter than nothing.
  const double dependence = report["bounds"]["dependence_bound_cycles"].get<double>();
  EXPECT_GT(dependence, 0);
  EXPECT_LE(dependence, static_cast<double>(sim.total_cycles));
  EXPECT_LE(report["bounds"]["latency_aware_efficiency"].get<double>(), 1.0 + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllRobots, CriticalPathStack,
                         testing::Combine(testing::Values("drone", "viperx300", "rozum", "baxter"),
                                          testing::Values("default", "brute_cc", "mbr_tree",
                                                          "moped_reexecute", "serial_tr", "p4")),
                         [](const testing::TestParamInfo<Param>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

TEST_F(SimTest, BatchSharesChainBackFromTheLastCommit) {
  const RunConfig config = load_config("drone", {}, 1);
  const Workload workload = make_workload(config);
  TraceRecorder trace(true, TraceWindow{0, 0, std::numeric_limits<std::int64_t>::max()});
  const SimRunResult sim = run_sim(config, workload, &trace);
  ASSERT_FALSE(sim.deadlock);
  const auto& records = sim.critical_path.batches;
  ASSERT_FALSE(records.empty());
  // One record per batch of the task, each its own cycles, continuing an earlier commit.
  std::map<std::int64_t, const BatchPathRecord*> by_batch;
  for (const BatchPathRecord& r : records) {
    EXPECT_EQ(r.task, 0);
    EXPECT_LT(r.after, r.batch);
    std::int64_t cycles = 0;
    for (const auto& ec : r.cycles) cycles += ec.second;
    EXPECT_EQ(cycles, r.end - r.start) << "batch " << r.batch;
    by_batch[r.batch] = &r;
  }
  EXPECT_EQ(static_cast<std::int64_t>(by_batch.size()), by_batch.rbegin()->first + 1);
  // The last commit is on the chain; walking back through `after` stays on it, down to the
  // task's start, and the shares on it tile the task up to that commit.
  const BatchPathRecord* r = by_batch.rbegin()->second;
  ASSERT_TRUE(r->on_chain);
  const std::int64_t last_commit = r->end;
  std::int64_t on_chain = 0, links = 0;
  while (true) {
    EXPECT_TRUE(r->on_chain) << "batch " << r->batch;
    on_chain += r->end - r->start;
    ++links;
    if (r->after < 0) break;
    r = by_batch.at(r->after);
  }
  EXPECT_EQ(on_chain, last_commit);  // the task started at cycle 0
  EXPECT_EQ(links, sim.critical_path.chain.batches);
  std::int64_t marked = 0;
  for (const BatchPathRecord& b : records) marked += b.on_chain ? 1 : 0;
  EXPECT_EQ(marked, links);
  // With speculation the path reaches some commits through a batch's front (after batch k - D).
  EXPECT_GT(sim.critical_path.chain.after_dependence, 0);
}

TEST_F(SimTest, EveryWindowedBatchDrawsItsChainAsFlowArrows) {
  const RunConfig config = load_config("drone", {}, 1);
  const Workload workload = make_workload(config);
  TraceRecorder trace(true, TraceWindow{0, 10, 14});
  const SimRunResult sim = run_sim(config, workload, &trace);
  ASSERT_FALSE(sim.deadlock);
  const auto json = trace.to_json(config.architecture.clock_mhz);
  std::map<std::int64_t, std::vector<const nlohmann::ordered_json*>> chains;
  std::map<std::pair<int, int>, std::vector<std::pair<double, double>>> slices;
  for (const auto& e : json["traceEvents"]) {
    if (e.value("cat", "") == "critical_path") chains[e["args"]["batch"]].push_back(&e);
    if (e["ph"] == "X")
      slices[{e["pid"], e["tid"]}].emplace_back(e["ts"].get<double>(),
                                                e["ts"].get<double>() + e["dur"].get<double>());
  }
  // One chain per batch of the window, from a start through steps to a finish, forward in time,
  // each point on a thread that has a slice around it (a stage or unit the path went through).
  ASSERT_EQ(chains.size(), 5u);
  for (const auto& [batch, points] : chains) {
    EXPECT_GE(batch, 10);
    EXPECT_LE(batch, 14);
    ASSERT_GE(points.size(), 2u);
    EXPECT_EQ((*points.front())["ph"], "s");
    EXPECT_EQ((*points.back())["ph"], "f");
    double ts = -1;
    int covered = 0;
    for (const auto* p : points) {
      EXPECT_GE((*p)["ts"].get<double>(), ts);
      ts = (*p)["ts"].get<double>();
      for (const auto& [a, b] : slices[{(*p)["pid"], (*p)["tid"]}])
        if (a <= ts + 1e-9 && ts <= b + 1e-9) {
          ++covered;
          break;
        }
    }
    EXPECT_GT(covered, 0) << "batch " << batch;
  }
}

TEST_F(SimTest, AFasterResourceTakesItsShareOffThePath) {
  // Doubling the Exploration Tree Memory's ports (the drone's binding memory) shortens the
  // path's time in that memory, and the stack still sums to the (fewer) cycles.
  const RunConfig base = load_config("drone", {}, 2);
  const RunConfig faster =
      load_config("drone", {{"architecture.memories.exploration_tree.ports", "4"}}, 2);
  const Workload workload = make_workload(base);
  const SimRunResult a = run_sim(base, workload);
  const SimRunResult b = run_sim(faster, workload);
  const auto part_cycles = [](const SimRunResult& r, const std::string& part) {
    std::int64_t n = 0;
    for (std::size_t e = 0; e < r.critical_path.stack.size(); ++e)
      if (r.critical_path.entries[e].part == part) n += r.critical_path.stack[e];
    return n;
  };
  EXPECT_LT(b.total_cycles, a.total_cycles);
  EXPECT_EQ(stack_sum(b.critical_path), b.total_cycles);
  EXPECT_LT(part_cycles(b, "exploration_tree_memory"), part_cycles(a, "exploration_tree_memory"));
}

}  // namespace
}  // namespace scalempa::simtest
