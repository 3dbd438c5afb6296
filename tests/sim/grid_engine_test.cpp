// The Grid Search Engine alone. The test plays the engine's callers (Neighbor Search lanes and
// the tree-update logic) from its driver thread; the multires engine works on a real
// Multi-resolution Hash-grid Memory. Functionally it must answer exactly as a GridIndex over the
// same tree given the same calls; its time is grid_search_engine.cpp's: the address unit yields
// cell k's address (k + 1) x address_latency cycles into the call, and from then cell k's chain
// runs: its probe sequence, for an insert the write of the entry it found, and its overflow
// chain, as dependent accesses (latency each). The cells' chains are independent, so the call
// takes as long as its slowest chain (or the address unit), when no access waits for a port.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/planning/index/grid_index.h"
#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

std::int64_t lookup_cycles(const ArchitectureConfig& a, const std::vector<CellAccess>& accesses,
                           bool insert) {
  const std::int64_t address = a.neighbor_search.address_latency;
  std::int64_t done = static_cast<std::int64_t>(accesses.size()) * address;
  for (std::size_t k = 0; k < accesses.size(); ++k) {
    const CellAccess& c = accesses[k];
    const std::int64_t chained = c.cost.probes + c.cost.hops + (insert ? 1 : 0);
    done = std::max(done, static_cast<std::int64_t>(k + 1) * address +
                              chained * a.memories.multires_hash_grid.latency);
  }
  return done;
}

std::vector<Config> random_queries(const Robot& robot, int n) {
  Rng rng(7);
  std::vector<Config> out;
  for (int i = 0; i < n; ++i) {
    Config q = robot.lower();
    for (Eigen::Index k = 0; k < q.size(); ++k)
      q[k] = rng.uniform(robot.lower()[k], robot.upper()[k]);
    out.push_back(q);
  }
  return out;
}

struct EngineRun {
  int inserts_refused = 0;
  int nonempty_neighborhoods = 0;
  std::size_t most_cells = 0;  // cells one lookup read
  std::int64_t queue_cycles = 0;
};

// Inserts the whole tree, starts a batch and runs nearest and neighbourhood queries, checking
// every call against a GridIndex over the same tree, call by call.
EngineRun check_against_grid_index(const Overrides& overrides) {
  fresh_context();
  ModuleHarness h(load_config("drone", overrides, 1));
  const ArchitectureConfig& a = h.config.architecture;
  grow_tree(h.task.kernel, 200);
  const ExplorationTree& tree = h.task.kernel.tree();
  auto engine = builtin_variants().grid_engine.find("multires").make("grid_search_engine", h.ctx);
  h.bind_memories(*engine);
  h.start_task({engine.get()});
  GridIndex reference(tree, h.workload.robot, h.config.planner);
  PlanStats stats;
  // Random points (mostly far from the tree: ring scans) and some nodes (full neighbourhoods).
  std::vector<Config> queries = random_queries(h.workload.robot, 30);
  for (int id = 0; id < tree.size(); id += 5) queries.push_back(tree.q(id));
  const double r = h.config.planner.radius_max();
  EngineRun out;
  EXPECT_TRUE(h.run([&] {
    for (int id = 0; id < tree.size(); ++id) {
      SCOPED_TRACE("insert " + std::to_string(id));
      const bool want = reference.insert(id, stats);
      out.inserts_refused += want ? 0 : 1;
      const std::int64_t t0 = h.now();
      EXPECT_EQ(engine->insert(id), want);
      EXPECT_EQ(h.now() - t0, lookup_cycles(a, reference.last_insert(), true));
    }
    const std::int64_t folds = stats.folds;
    reference.begin_batch(stats);
    const std::int64_t t0 = h.now();
    engine->begin_batch();
    if (stats.folds == folds) {  // level selection: one cycle per level
      EXPECT_EQ(h.now() - t0, reference.grid().levels());
    }
    for (std::size_t i = 0; i < queries.size(); ++i) {
      SCOPED_TRACE("query " + std::to_string(i));
      const Config& q = queries[i];
      const int want = reference.nearest(q, stats);
      const GridLookup lookup = reference.last_lookup();
      std::int64_t t = h.now();
      int candidates = -1;
      BallLookup ball;
      EXPECT_EQ(engine->nearest(q, 0, &candidates, &ball), want);  // batch 0, the one begun
      EXPECT_EQ(candidates, static_cast<int>(lookup.candidates.size()));
      EXPECT_EQ(h.now() - t, lookup_cycles(a, lookup.accesses, false));
      std::vector<int> near;
      reference.near(q, r, near, stats);
      const GridLookup range = reference.last_lookup();
      t = h.now();
      EXPECT_EQ(engine->neighborhood(q, r, 0, &candidates), near);
      EXPECT_EQ(candidates, static_cast<int>(range.candidates.size()));
      EXPECT_EQ(h.now() - t, lookup_cycles(a, range.accesses, false));
      out.nonempty_neighborhoods += near.empty() ? 0 : 1;
      out.most_cells = std::max({out.most_cells, lookup.accesses.size(), range.accesses.size()});
    }
  }));
  out.queue_cycles = h.memory("multires_hash_grid_memory").queue_cycles();
  return out;
}

// The paper's memory (1-cycle latency, 2 ports): every insert fits, and with one caller no
// access ever waits for a port, so the documented time is exact.
TEST_F(SimTest, GridEngineAnswersAsGridIndexInTheDocumentedTime) {
  const EngineRun r =
      check_against_grid_index({{"architecture.memories.multires_hash_grid.latency", "1"},
                                {"architecture.memories.multires_hash_grid.ports", "2"}});
  EXPECT_EQ(r.inserts_refused, 0);
  EXPECT_EQ(r.queue_cycles, 0);
  EXPECT_GT(r.nonempty_neighborhoods, 0);
  EXPECT_GT(r.most_cells, 1u);
}

// A slower memory: each dependent access now costs its latency.
TEST_F(SimTest, GridEngineLookupTimeScalesWithMemoryLatency) {
  const EngineRun r =
      check_against_grid_index({{"architecture.memories.multires_hash_grid.latency", "3"}});
  EXPECT_EQ(r.queue_cycles, 0);
}

// A memory too small for the tree: the engine refuses the same inserts the index refuses (Tree
// Refinement then ends the task memory_full, as the software planner does).
TEST_F(SimTest, GridEngineRefusesInsertsWhenTheMemoryIsFull) {
  const EngineRun r =
      check_against_grid_index({{"architecture.memories.multires_hash_grid.entries", "4"},
                                {"architecture.memories.multires_hash_grid.linked_chunks", "0"},
                                {"architecture.memories.multires_hash_grid.ports", "8"}});
  EXPECT_GT(r.inserts_refused, 0);
  EXPECT_EQ(r.queue_cycles, 0);
}

// The engine of a brute-force design: no memory, inserts and level selection take no time, and
// a lookup is a wiring error.
TEST_F(SimTest, NoGridEngineAcceptsInsertsAndRefusesLookups) {
  ModuleHarness h(load_config("drone", {{"architecture.neighbor_search.variant", "brute"}}, 1));
  auto engine = builtin_variants().grid_engine.find("none").make("grid_search_engine", h.ctx);
  EXPECT_TRUE(engine->memory_links().empty());
  h.start_task({engine.get()});
  EXPECT_TRUE(h.run([&] {
    const std::int64_t t0 = h.now();
    EXPECT_TRUE(engine->insert(0));
    engine->begin_batch();
    EXPECT_EQ(h.now(), t0);
    int candidates = 0;
    BallLookup ball;
    EXPECT_THROW(engine->nearest(h.task.task.start, 0, &candidates, &ball), std::logic_error);
    EXPECT_THROW(engine->neighborhood(h.task.task.start, 1.0, 0, &candidates), std::logic_error);
  }));
}

}  // namespace
}  // namespace scalempa::simtest
