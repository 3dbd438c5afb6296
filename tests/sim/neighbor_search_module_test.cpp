// The Neighbor Search Module alone: the test plays Sampling and Collision Check (it writes the
// nearest and neighbourhood jobs) and Tree Refinement (it reads the drops and the neighbour
// lists), with a real Exploration Tree Memory and a stub Grid Search Engine. The module must
// steer and deduplicate exactly as the kernel does in software, route alive candidates to
// Collision Check and dead ones to Tree Refinement, and take the time neighbor_search_module.h
// documents for one job on an idle lane:
//   lookup    the engine's time (brute force: none)
//   collect   a burst of `candidates` tree-memory reads: ceil(candidates / ports) - 1 + latency
//   distance  the candidates cut into tasks of distance_chunk, list-scheduled in order on the
//             distance_units idle units, each issuing one distance per ceil(D /
//             distance_multipliers) cycles, plus distance_pipeline (distance_cycles below)
//   finish    nearest: steer_latency, then deduplication (1 + n (n - 1) / 2 for a batch of n)
#include <algorithm>
#include <string>
#include <vector>

#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

// The searches need a tree of a few dozen nodes to work on, and r_near for it.
void prepare_tree(ModuleHarness& h) {
  grow_tree(h.task.kernel, 10);
  h.task.kernel.begin_batch();
  ASSERT_GT(h.task.kernel.tree().size(), 10);
}

// One job's distance stage on an idle pool: task i starts in round i / U, so the last round
// ends with its longest task (a full one, unless the round's only task is the short last one).
std::int64_t distance_cycles(const ModuleHarness& h, int candidates) {
  const NeighborSearchConfig& ns = h.config.architecture.neighbor_search;
  if (candidates == 0) return 0;
  const std::int64_t per = ceil_div(h.workload.robot.dof(), ns.distance_multipliers);
  const std::int64_t k = ns.distance_chunk;
  const std::int64_t tasks = ceil_div(candidates, k);
  const std::int64_t last_round = (tasks - 1) / ns.distance_units;
  const std::int64_t last_task = candidates - (tasks - 1) * k;
  const bool full_in_last_round = (tasks - 1) % ns.distance_units > 0;
  return (last_round * k + (full_in_last_round ? k : last_task)) * per + ns.distance_pipeline;
}

std::int64_t lane_cycles(const ModuleHarness& h, int candidates) {
  const ArchitectureConfig& a = h.config.architecture;
  // A burst: the tree memory's ports each start one read per cycle.
  const std::int64_t collect = candidates > 0
                                   ? ceil_div(candidates, a.memories.exploration_tree.ports) - 1 +
                                         a.memories.exploration_tree.latency
                                   : 0;
  return collect + distance_cycles(h, candidates);
}

// What the kernel does with `batch` in software when the index found `nearest` for each sample.
template <class Nearest>
std::vector<Candidate> steered(RrtKernel& kernel, std::vector<Candidate> batch, Nearest nearest) {
  for (Candidate& c : batch) kernel.steer(c, nearest(c));
  kernel.deduplicate(batch);
  return batch;
}

void expect_same_candidates(const std::vector<Candidate>& got, const std::vector<Candidate>& want) {
  ASSERT_EQ(got.size(), want.size());
  std::vector<Config> got_x, want_x;
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].index, want[i].index);
    EXPECT_EQ(got[i].nearest, want[i].nearest);
    EXPECT_EQ(got[i].alive, want[i].alive);
    got_x.push_back(got[i].x_new);
    want_x.push_back(want[i].x_new);
  }
  EXPECT_TRUE(same_configs(got_x, want_x));
}

TEST_F(SimTest, NeighborSearchModuleBruteSteersAndDeduplicatesAsTheKernel) {
  ModuleHarness h(load_config("drone", {{"architecture.parallelism", "4"}}, 1));
  prepare_tree(h);
  RrtKernel& kernel = h.task.kernel;
  int drawn = 0;
  std::vector<Candidate> batch = kernel.draw_batch(&drawn);
  // A repeated sample steers to the same x_new, so deduplication must drop the copy.
  Candidate copy = batch.front();
  copy.index = static_cast<int>(batch.size());
  batch.push_back(copy);
  // steer and deduplicate leave the tree as it is, so the task's own kernel can be the software
  // reference, before the module runs on the same tree.
  PlanStats unused;
  const std::vector<Candidate> want = steered(kernel, batch, [&](const Candidate& c) {
    return BruteForceIndex(kernel.tree()).nearest(c.x_rand, unused);
  });
  std::vector<Candidate> want_alive, want_dropped;
  for (const Candidate& c : want) (c.alive ? want_alive : want_dropped).push_back(c);
  ASSERT_FALSE(want_dropped.empty());
  ASSERT_FALSE(want_alive.empty());

  SearchBench b(h, "brute");
  b.engine.lookups_allowed = false;
  std::vector<Candidate> got_alive, got_dropped, got_ready;
  EXPECT_TRUE(h.run([&] {
    // Last sample first: deduplication must still go by sample order and drop the copy, not
    // the original.
    for (auto it = batch.rbegin(); it != batch.rend(); ++it)
      b.jobs.write({SearchJob::kNearest, *it, static_cast<int>(batch.size())});
    for (std::size_t i = 0; i < want_alive.size(); ++i)
      got_alive.push_back(b.extensions.read().candidate);
    for (std::size_t i = 0; i < want_dropped.size(); ++i) {
      const RefineMessage m = b.refinement.read();
      EXPECT_EQ(m.kind, RefineMessage::kDropped);
      got_dropped.push_back(m.candidate);
    }
    // As Collision Check would for free extensions: their neighbourhoods.
    for (const Candidate& c : got_alive) b.jobs.write({SearchJob::kNeighborhood, c, 0});
    for (std::size_t i = 0; i < got_alive.size(); ++i) {
      const RefineMessage m = b.refinement.read();
      EXPECT_EQ(m.kind, RefineMessage::kReady);
      got_ready.push_back(m.candidate);
    }
    h.ctx.clock.wait(1000);  // anything more it sends arrives by now
  })) << "the module sent fewer payloads than the kernel keeps or drops";
  EXPECT_EQ(b.extensions.size(), 0);
  EXPECT_EQ(b.refinement.size(), 0);
  expect_same_candidates(got_alive, want_alive);
  expect_same_candidates(got_dropped, want_dropped);
  // Neighbourhoods come back in the order lanes finish; each is the brute-force X_near.
  std::sort(got_ready.begin(), got_ready.end(),
            [](const Candidate& a, const Candidate& c) { return a.index < c.index; });
  ASSERT_EQ(got_ready.size(), want_alive.size());
  for (std::size_t i = 0; i < got_ready.size(); ++i) {
    Candidate expected = want_alive[i];
    std::vector<int> near;
    BruteForceIndex(kernel.tree()).near(expected.x_new, kernel.near_radius(), near, unused);
    kernel.set_near(expected, near);
    EXPECT_EQ(got_ready[i].index, expected.index);
    EXPECT_FALSE(expected.near.empty());  // x_nearest is one stride away, inside r_near
    EXPECT_EQ(got_ready[i].near, expected.near);
    EXPECT_EQ(got_ready[i].near_distance, expected.near_distance);
  }
  EXPECT_EQ(b.engine.nearest_calls + b.engine.neighborhood_calls, 0);
}

// Brute force compares every node: one job on an idle lane takes the documented stage times
// with candidates = the tree's size.
TEST_F(SimTest, NeighborSearchModuleBruteTakesTheDocumentedTimePerJob) {
  ModuleHarness h(load_config("drone", {}, 1));
  prepare_tree(h);
  int drawn = 0;
  const Candidate sample = h.task.kernel.draw_batch(&drawn).front();
  SearchBench b(h, "brute");
  b.engine.lookups_allowed = false;
  const int n = h.task.kernel.tree().size();
  const auto& ns = h.config.architecture.neighbor_search;
  EXPECT_TRUE(h.run([&] {
    std::int64_t t0 = h.now();
    b.jobs.write({SearchJob::kNearest, sample, 1});  // a batch of one: deduplication takes 1
    const Candidate extension = b.extensions.read().candidate;
    EXPECT_EQ(h.now() - t0, lane_cycles(h, n) + ns.steer_latency + 1);
    t0 = h.now();
    b.jobs.write({SearchJob::kNeighborhood, extension, 0});
    EXPECT_EQ(b.refinement.read().kind, RefineMessage::kReady);
    EXPECT_EQ(h.now() - t0, lane_cycles(h, n));
  }));
  // Nothing else used the memory, so no access waited for a port.
  EXPECT_EQ(h.memory("exploration_tree_memory").queue_cycles(), 0);
}

// The grid variant searches only through the engine: whatever the engine answers is the nearest
// node and the neighbourhood, and the engine's candidate count (not the tree's size) drives the
// collect and distance stages; the engine's own time adds to the lookup stage.
TEST_F(SimTest, NeighborSearchModuleGridUsesTheEnginesAnswersAndCandidateCounts) {
  ModuleHarness h(load_config("drone", {{"architecture.parallelism", "4"}}, 1));
  prepare_tree(h);
  RrtKernel& kernel = h.task.kernel;
  SearchBench b(h, "grid");
  // A node that is not the nearest for most samples: the module must not look for a better one.
  b.engine.nearest_id = kernel.tree().size() - 1;
  b.engine.neighbors = {0, 2, 5};
  b.engine.candidates = 5;
  b.engine.lookup_cycles = 7;
  int drawn = 0;
  const std::vector<Candidate> batch = kernel.draw_batch(&drawn);
  ASSERT_GE(batch.size(), 2u);
  PlanStats unused;
  int elsewhere = 0;  // samples whose true nearest is another node
  for (const Candidate& c : batch)
    elsewhere += BruteForceIndex(kernel.tree()).nearest(c.x_rand, unused) != b.engine.nearest_id;
  ASSERT_GT(elsewhere, 0);
  const std::vector<Candidate> want =
      steered(kernel, batch, [&](const Candidate&) { return b.engine.nearest_id; });
  const int want_alive = static_cast<int>(
      std::count_if(want.begin(), want.end(), [](const Candidate& c) { return c.alive; }));
  const auto& ns = h.config.architecture.neighbor_search;
  std::vector<Candidate> got(batch.size());
  EXPECT_TRUE(h.run([&] {
    // One job alone, timed.
    std::int64_t t0 = h.now();
    b.jobs.write({SearchJob::kNearest, batch.front(), 1});
    const Candidate single = b.extensions.read().candidate;
    EXPECT_EQ(h.now() - t0,
              b.engine.lookup_cycles + lane_cycles(h, b.engine.candidates) + ns.steer_latency + 1);
    EXPECT_EQ(single.nearest, b.engine.nearest_id);
    // The whole batch: steered from the engine's node and deduplicated.
    for (const Candidate& c : batch)
      b.jobs.write({SearchJob::kNearest, c, static_cast<int>(batch.size())});
    for (int i = 0; i < want_alive; ++i) {
      Candidate c = b.extensions.read().candidate;
      got[static_cast<std::size_t>(c.index)] = c;
    }
    for (std::size_t i = static_cast<std::size_t>(want_alive); i < batch.size(); ++i) {
      const RefineMessage m = b.refinement.read();
      EXPECT_EQ(m.kind, RefineMessage::kDropped);
      got[static_cast<std::size_t>(m.candidate.index)] = m.candidate;
    }
    // A neighbourhood: the engine's list, with the distances the kernel computes for it.
    t0 = h.now();
    b.jobs.write({SearchJob::kNeighborhood, single, 0});
    const RefineMessage ready = b.refinement.read();
    EXPECT_EQ(h.now() - t0, b.engine.lookup_cycles + lane_cycles(h, b.engine.candidates));
    EXPECT_EQ(ready.kind, RefineMessage::kReady);
    EXPECT_EQ(ready.candidate.near, b.engine.neighbors);
    Candidate expected = single;
    kernel.set_near(expected, b.engine.neighbors);
    EXPECT_EQ(ready.candidate.near_distance, expected.near_distance);
  }));
  expect_same_candidates(got, want);
  EXPECT_EQ(b.engine.nearest_calls, 1 + static_cast<int>(batch.size()));
  EXPECT_EQ(b.engine.neighborhood_calls, 1);
  EXPECT_TRUE(b.engine.inserted.empty());  // Neighbor Search never commits
}

// Cycles from writing `jobs` nearest jobs of `candidates` candidates each (all at once) to the
// last extension, and the busy cycles of the distance units.
struct PoolRun {
  std::int64_t cycles = 0;
  std::int64_t distance_busy = 0;
  int distance_units = 0;
};
PoolRun run_pool(Overrides overrides, int jobs, int candidates) {
  fresh_context();
  overrides.emplace("architecture.parallelism", "4");  // a batch with room for the jobs
  ModuleHarness h(load_config("drone", overrides, 1));
  prepare_tree(h);
  SearchBench b(h, "grid");
  b.engine.candidates = candidates;
  b.engine.nearest_id = 0;
  int drawn = 0;
  std::vector<Candidate> batch = h.task.kernel.draw_batch(&drawn);
  EXPECT_GE(static_cast<int>(batch.size()), jobs);
  batch.resize(static_cast<std::size_t>(jobs));
  PoolRun r;
  EXPECT_TRUE(h.run([&] {
    const std::int64_t t0 = h.now();
    for (const Candidate& c : batch) b.jobs.write({SearchJob::kNearest, c, jobs});
    for (int i = 0; i < jobs; ++i) {
      // Alive to Collision Check, or dropped by deduplication: either way the job is done.
      while (b.extensions.size() == 0 && b.refinement.size() == 0) h.ctx.clock.wait(1);
      if (b.extensions.size() > 0) {
        b.extensions.read();
      } else {
        b.refinement.read();
      }
    }
    r.cycles = h.now() - t0;
  }));
  for (const UnitActivity* u : h.ctx.units()) {
    if (u->kind() != "ns_distance") continue;
    r.distance_busy += u->busy_cycles();
    ++r.distance_units;
  }
  return r;
}

// A job with many candidates spreads over the pool: one job of 200 candidates (25 tasks of 8)
// takes 25, 13 and 7 task rounds on 1, 2 and 4 units; everything else about the job is the same,
// so the cycles differ by exactly the rounds saved. The units do every distance, as
// transactions of their own (drone: one cycle per distance).
TEST_F(SimTest, NeighborSearchModuleBigJobFinishesFasterWithMoreDistanceUnits) {
  const int n = 200;
  std::int64_t cycles[3];
  const int units[3] = {1, 2, 4};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(units[i]);
    const PoolRun r =
        run_pool({{"architecture.neighbor_search.distance_units", std::to_string(units[i])}}, 1, n);
    EXPECT_EQ(r.distance_units, units[i]);
    EXPECT_EQ(r.distance_busy, n);
    cycles[i] = r.cycles;
  }
  const int k = NeighborSearchConfig{}.distance_chunk;
  ASSERT_EQ(k, 8);
  EXPECT_EQ(cycles[0] - cycles[1], (25 - 13) * k);
  EXPECT_EQ(cycles[1] - cycles[2], (13 - 7) * k);
}

// The ball phase (node_grid.nn_search ball) begins only once the first ring's candidates are
// compared, its radius being their best distance: on an idle lane a nearest job takes the ring's
// collection and distances, then the engine's ball time, then the ball nodes' collection and
// distances, one after the other.
TEST_F(SimTest, NeighborSearchModuleBallPhaseFollowsTheRingsDistances) {
  ModuleHarness h(load_config("drone", {}, 1));
  prepare_tree(h);
  int drawn = 0;
  const Candidate sample = h.task.kernel.draw_batch(&drawn).front();
  SearchBench b(h, "grid");
  b.engine.nearest_id = 0;
  b.engine.candidates = 12;
  b.engine.lookup_cycles = 5;
  const auto& ns = h.config.architecture.neighbor_search;
  std::int64_t without = 0;
  EXPECT_TRUE(h.run([&] {
    const std::int64_t t0 = h.now();
    b.jobs.write({SearchJob::kNearest, sample, 1});
    b.extensions.read();
    without = h.now() - t0;
    EXPECT_EQ(without, 5 + lane_cycles(h, 12) + ns.steer_latency + 1);
    EXPECT_TRUE(b.engine.ball_starts.empty());  // no ball phase: the engine is not asked
    b.engine.ball.cells.resize(3);
    b.engine.ball.candidates = 20;
    b.engine.ball_cycles = 9;
    const std::int64_t t1 = h.now();
    b.jobs.write({SearchJob::kNearest, sample, 1});
    b.extensions.read();
    ASSERT_EQ(b.engine.ball_starts.size(), 1u);
    EXPECT_EQ(b.engine.ball_starts[0] - t1, 5 + lane_cycles(h, 12));
    EXPECT_EQ(h.now() - t1, without + 9 + lane_cycles(h, 20));
  }));
}

// The pool is shared by the lanes: two lanes' jobs on one unit queue behind each other (the
// unit does both jobs' distances), on two units they run side by side. Two jobs on one unit
// take about twice one job's distance time; with two units the second job costs little.
TEST_F(SimTest, NeighborSearchModuleLanesShareTheDistanceUnits) {
  const int n = 200;
  const Overrides one_unit{{"architecture.neighbor_search.lanes", "2"},
                           {"architecture.neighbor_search.distance_units", "1"}};
  const Overrides two_units{{"architecture.neighbor_search.lanes", "2"},
                            {"architecture.neighbor_search.distance_units", "2"}};
  const PoolRun single1 = run_pool(one_unit, 1, n);
  const PoolRun pair1 = run_pool(one_unit, 2, n);
  const PoolRun single2 = run_pool(two_units, 1, n);
  const PoolRun pair2 = run_pool(two_units, 2, n);
  EXPECT_EQ(pair1.distance_units, 1);
  EXPECT_EQ(pair1.distance_busy, 2 * n);  // both lanes' distances ran on the one unit
  EXPECT_EQ(pair2.distance_busy, 2 * n);
  // Contention: the second lane's job waits for the first's distances on the one unit.
  EXPECT_GE(pair1.cycles - single1.cycles, n - 8);
  // Two units: each job gets about one unit, so the pair takes about one job on one unit.
  EXPECT_LT(pair2.cycles, pair1.cycles - n / 2);
  EXPECT_LT(single2.cycles, single1.cycles);
}

}  // namespace
}  // namespace scalempa::simtest
