// The mbr_tree Neighbor Search variant (modules/neighbor_search/mbr_tree_neighbor_search.cpp):
// the timed model plans exactly what the software grid planner plans when it follows the
// variant (an MBR-tree index, models/planning/index/mbr_tree_index.h), on the drone and the
// ViperX 300, at the default speculation depth and parallelism and at one sample per batch; and
// its lookups are chains of dependent record reads of the Exploration Tree Memory, taking the
// documented time on an idle lane.
#include <string>
#include <tuple>
#include <vector>

#include "models/planning/index/mbr_tree_index.h"
#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

using Param = std::tuple<std::string, bool>;  // robot, one sample per batch

class MbrTreeEquivalenceTest : public SimTest, public testing::WithParamInterface<Param> {};

TEST_P(MbrTreeEquivalenceTest, SimulatedPlanEqualsSoftwarePlan) {
  const auto& [robot, batch1] = GetParam();
  Overrides overrides = {{"architecture.neighbor_search.variant", "mbr_tree"}};
  if (batch1) overrides["planner.samples_per_batch"] = "1";
  const RunConfig config = load_config(robot, overrides, 3);
  // The variant decides the planner's index: T2 off, the MBR-tree.
  EXPECT_FALSE(config.planner.features.grid_neighbor_search);
  EXPECT_EQ(config.planner.features.index().name, "mbr_tree");
  const Workload workload = make_workload(config);
  const std::vector<PlanResult> sw = expect_sim_plans_as_software(config, workload);
  int solved = 0;
  for (const PlanResult& p : sw) {
    EXPECT_GT(p.nodes, 10);
    // The software planner searched an MBR-tree (its records were read).
    EXPECT_GT(p.stats.index_records.count(), 0);
    solved += p.success;
  }
  EXPECT_GT(solved, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, MbrTreeEquivalenceTest,
                         testing::Combine(testing::Values("drone", "viperx300"), testing::Bool()),
                         [](const testing::TestParamInfo<Param>& i) {
                           return std::get<0>(i.param) +
                                  (std::get<1>(i.param) ? "_batch1" : "_default");
                         });

// A burst of `words` independent reads on an idle memory: the ports each start one per cycle.
std::int64_t burst(const ArchitectureConfig& a, std::int64_t words) {
  return ceil_div(words, a.memories.exploration_tree.ports) - 1 +
         a.memories.exploration_tree.latency;
}

// The record words of the default design (max_dof 7: a 176-bit tree-memory word; a 24-bit
// header; fan-out 8 entries of 16 + 2 x 7 x 16 bits (internal) or 16 + 7 x 16 bits (leaf)).
constexpr int kInternalWords = (24 + 8 * (16 + 2 * 7 * 16) + 175) / 176;
constexpr int kLeafWords = (24 + 8 * (16 + 7 * 16) + 175) / 176;

// What the module documents for a traversal on an idle lane: nearest reads one record after
// another, each followed by its entries' evaluation; near reads depth by depth.
std::int64_t traversal_cycles(const ArchitectureConfig& a, int dof,
                              const std::vector<MbrTreeIndex::Read>& reads, bool nearest) {
  const int m = static_cast<int>(
      a.neighbor_search.variant_keys.of("mbr_tree").integer_value("bound_multipliers"));
  std::int64_t cycles = 0;
  std::size_t i = 0;
  while (i < reads.size()) {
    std::int64_t words = 0, entries = 0;
    const int depth = reads[i].depth;
    do {
      words += reads[i].leaf ? kLeafWords : kInternalWords;
      entries += reads[i].entries;
      ++i;
    } while (!nearest && i < reads.size() && reads[i].depth == depth);
    cycles += burst(a, words) + ceil_div(entries * dof, m);
  }
  return cycles;
}

struct Timed {
  std::int64_t first = 0;  // the first job: the inserts, then the lookup
  std::int64_t nearest = 0, near = 0;
  std::int64_t want_nearest = 0, want_near = 0;
  int nearest_reads = 0, near_depths = 0;
};

Timed time_lookups(int latency) {
  fresh_context();
  ModuleHarness h(
      load_config("drone",
                  {{"architecture.neighbor_search.variant", "mbr_tree"},
                   {"architecture.memories.exploration_tree.latency", std::to_string(latency)}},
                  1));
  grow_tree(h.task.kernel, 40);
  const BatchView view = h.task.kernel.begin_batch();
  int drawn = 0;
  const Candidate sample = h.task.kernel.draw_batch(&drawn).front();
  SearchBench bench(h, "mbr_tree");
  bench.engine.lookups_allowed = false;  // it searches its own MBR-tree, not a node grid
  auto& jobs = bench.jobs;
  auto& extensions = bench.extensions;
  // The same MBR-tree in software: the same nodes in the same order.
  MbrTreeIndex index(
      h.task.kernel.tree(),
      static_cast<int>(h.config.architecture.neighbor_search.variant_keys.of("mbr_tree")
                           .integer_value("fanout")));
  PlanStats unused;
  for (int id = 0; id < view.visible; ++id) index.insert(id, unused);
  const ArchitectureConfig& a = h.config.architecture;
  const int dof = h.workload.robot.dof();
  Timed out;
  EXPECT_TRUE(h.run([&] {
    std::int64_t t0 = h.now();
    jobs.write({SearchJob::kNearest, sample, 1});
    const Candidate extension = extensions.read().candidate;
    out.first = h.now() - t0;
    // Again, with the MBR-tree up to date: the traversal alone (plus steering and dedup).
    index.nearest(sample.x_rand, view.visible, unused);
    out.want_nearest = traversal_cycles(a, dof, index.last_traversal(), true);
    out.nearest_reads = static_cast<int>(index.last_traversal().size());
    t0 = h.now();
    jobs.write({SearchJob::kNearest, sample, 1});
    EXPECT_EQ(extensions.read().candidate.nearest, extension.nearest);
    out.nearest = h.now() - t0 - a.neighbor_search.steer_latency - 1;
    std::vector<int> near;
    index.near(extension.x_new, view.radius, view.visible, near, unused);
    out.want_near = traversal_cycles(a, dof, index.last_traversal(), false);
    out.near_depths = index.last_traversal().empty() ? 0 : index.last_traversal().back().depth + 1;
    t0 = h.now();
    jobs.write({SearchJob::kNeighborhood, extension, 0});
    const RefineMessage m = bench.refinement.read();
    EXPECT_EQ(m.kind, RefineMessage::kReady);
    EXPECT_EQ(m.candidate.near, near);
    out.near = h.now() - t0;
  }));
  // The module's answer is the kernel's exact one.
  EXPECT_EQ(index.nearest(sample.x_rand, view.visible, unused),
            BruteForceIndex(h.task.kernel.tree()).nearest(sample.x_rand, view.visible, unused));
  return out;
}

TEST_F(SimTest, MbrTreeNeighborSearchReadsRecordsAsDependentChains) {
  const Timed one = time_lookups(1);
  EXPECT_EQ(one.nearest, one.want_nearest);
  EXPECT_EQ(one.near, one.want_near);
  // Inserting the tree's nodes (path reads, record writes) cost the first job its time.
  EXPECT_GT(one.first - one.nearest, 40);
  ASSERT_GT(one.nearest_reads, 2);
  ASSERT_GT(one.near_depths, 2);
  // Three cycles of latency instead of one: two more per dependent round.
  const Timed three = time_lookups(3);
  EXPECT_EQ(three.nearest, three.want_nearest);
  EXPECT_EQ(three.near, three.want_near);
  EXPECT_EQ(three.nearest - one.nearest, 2 * one.nearest_reads);
  EXPECT_EQ(three.near - one.near, 2 * one.near_depths);
}

}  // namespace
}  // namespace scalempa::simtest
