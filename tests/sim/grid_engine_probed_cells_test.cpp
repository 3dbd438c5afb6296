// The Grid Search Engine charges every cell a nearest lookup probes, those the host only counted
// past its enumeration budget included (GridLookup::unlisted.cells): the address unit yields
// each one's address and the Grid Memory serves each one's probes, so such a lookup takes at
// least as long as the address unit over all of them, far longer than its listed cells alone.
#include <algorithm>
#include <string>
#include <vector>

#include "models/planning/index/grid_index.h"
#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

TEST_F(SimTest, GridEngineChargesTheCellsPastTheEnumerationBudget) {
  fresh_context();
  // One level of cells far smaller than the tree's spread: misses scan hundreds of rings.
  ModuleHarness h(load_config(
      "drone",
      {{"planner.features.multi_resolution", "false"}, {"planner.node_grid.finest_cell", "0.05"}},
      1));
  const ArchitectureConfig& a = h.config.architecture;
  const std::int64_t address = a.neighbor_search.address_latency;
  grow_tree(h.task.kernel, 60);
  const ExplorationTree& tree = h.task.kernel.tree();
  auto engine = builtin_variants().grid_engine.find("multires").make("grid_search_engine", h.ctx);
  h.bind_memories(*engine);
  h.start_task({engine.get()});
  GridIndex reference(tree, h.workload.robot, h.config.planner);
  PlanStats stats;
  // Points between the nodes: the middle of pairs of nodes far apart.
  std::vector<Config> queries;
  for (int i = 0; i + 1 < tree.size() && queries.size() < 12; i += 7)
    queries.push_back((tree.q(i) + tree.q(tree.size() - 1 - i)) / 2);
  int past_budget = 0;
  EXPECT_TRUE(h.run([&] {
    for (int id = 0; id < tree.size(); ++id) {
      reference.insert(id, stats);
      engine->insert(id);
    }
    reference.begin_batch(stats);
    engine->begin_batch();
    for (std::size_t i = 0; i < queries.size(); ++i) {
      SCOPED_TRACE("query " + std::to_string(i));
      const int want = reference.nearest(queries[i], stats);
      const GridLookup lookup = reference.last_lookup();
      const std::int64_t t = h.now();
      int candidates = -1;
      BallLookup ball;
      EXPECT_EQ(engine->nearest(queries[i], 0, &candidates, &ball), want);
      EXPECT_EQ(candidates, static_cast<int>(lookup.candidates.size()));
      const std::int64_t took = h.now() - t;
      // The address unit over every probed cell, listed or counted.
      EXPECT_GE(took, lookup.cells_probed() * address);
      if (lookup.unlisted.cells == 0) continue;
      ++past_budget;
      EXPECT_GT(took, static_cast<std::int64_t>(lookup.accesses.size()) * address +
                          lookup.unlisted.cells);
    }
  }));
  EXPECT_GT(past_budget, 0) << "no lookup went past the enumeration budget";
}

}  // namespace
}  // namespace scalempa::simtest
