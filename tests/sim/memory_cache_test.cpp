// A memory with a backing store behind a cache (plumbing/ported_memory.h): the MOPED-like
// design's Exploration Tree Memory off chip. The cache adds time, never behaviour (the plans are
// those of the on-chip design and of the software planner); its misses come from the records the
// modules read and write; the backing channel is a bounded resource (less bandwidth, a slower
// run; more cache, fewer misses); the critical path names it; it costs area and energy.
#include <string>

#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

Overrides cached(int kb, int latency, int bytes_per_cycle) {
  const std::string m = "architecture.memories.exploration_tree.";
  return {{"architecture", "moped"},
          {m + "cache.kb", std::to_string(kb)},
          {m + "backing.latency", std::to_string(latency)},
          {m + "backing.bytes_per_cycle", std::to_string(bytes_per_cycle)}};
}

const MemoryStats& tree_memory(const SimRunResult& r) {
  for (const MemoryStats& m : r.memories)
    if (m.name.find("exploration_tree_memory") != std::string::npos) return m;
  throw std::logic_error("no exploration tree memory");
}

CacheStats total(const SimRunResult& r) {
  CacheStats t;
  for (const CacheStats& c : tree_memory(r).caches) {
    t.hits += c.hits;
    t.misses += c.misses;
    t.unaddressed += c.unaddressed;
    t.backing_bytes += c.backing_bytes;
  }
  return t;
}

std::int64_t stack_of(const SimRunResult& r, const std::string& resource) {
  std::int64_t n = 0;
  const CriticalPathResult& p = r.critical_path;
  for (std::size_t i = 0; i < p.entries.size(); ++i)
    if (p.entries[i].resource == resource) n += p.stack[i];
  return n;
}

class MemoryCacheTest : public SimTest {};

TEST_F(MemoryCacheTest, PlansAreTheOnChipDesignsAndTheSoftwarePlanners) {
  const RunConfig on_chip = load_config("drone", {{"architecture", "moped"}}, 2);
  const RunConfig off_chip = load_config("drone", cached(4, 100, 8), 2);
  const Workload workload = make_workload(on_chip);
  const SimRunResult a = run_sim(on_chip, workload);
  const SimRunResult b = run_sim(off_chip, workload);
  expect_same_plans(plans_of(b), plans_of(a));
  expect_sim_plans_as_software(off_chip, workload);
  // The records are off chip: misses, every tree-memory access of the design addressed, and
  // a slower run.
  const CacheStats c = total(b);
  EXPECT_GT(c.misses, 0);
  EXPECT_GT(c.hits, 0);
  EXPECT_EQ(c.unaddressed, 0);
  EXPECT_EQ(c.backing_bytes % 64, 0);
  EXPECT_GE(c.backing_bytes, 64 * c.misses);
  EXPECT_GT(b.total_cycles, a.total_cycles);
  EXPECT_TRUE(tree_memory(a).caches.empty());
}

TEST_F(MemoryCacheTest, HalvingTheBackingBandwidthSlowsARunWithMisses) {
  const RunConfig wide = load_config("drone", cached(4, 50, 8), 1);
  const RunConfig narrow = load_config("drone", cached(4, 50, 4), 1);
  const Workload workload = make_workload(wide);
  const SimRunResult w = run_sim(wide, workload);
  const SimRunResult n = run_sim(narrow, workload);
  ASSERT_GT(total(w).misses, 0);
  // The same stream (the order of its accesses may differ with the timing, so the misses may
  // by a few), each miss's line twice as long on the channel.
  EXPECT_NEAR(static_cast<double>(total(n).misses), static_cast<double>(total(w).misses),
              0.05 * static_cast<double>(total(w).misses));
  EXPECT_GT(n.total_cycles, w.total_cycles);
  // The critical path charges the backing store.
  EXPECT_GT(stack_of(w, "exploration_tree_memory.backing"), 0);
  EXPECT_GT(stack_of(n, "exploration_tree_memory.backing"),
            stack_of(w, "exploration_tree_memory.backing"));
}

TEST_F(MemoryCacheTest, ALargerCacheMissesLessAndCostsArea) {
  const RunConfig small = load_config("drone", cached(1, 100, 8), 1);
  const RunConfig large = load_config("drone", cached(64, 100, 8), 1);
  const Workload workload = make_workload(small);
  const SimRunResult s = run_sim(small, workload);
  const SimRunResult l = run_sim(large, workload);
  EXPECT_LT(total(l).misses, total(s).misses);
  EXPECT_LE(l.total_cycles, s.total_cycles);
  EXPECT_GT(l.area.area_um2, s.area.area_um2);
}

TEST_F(MemoryCacheTest, TheCacheReplacesTheTreeSram) {
  // Off chip the tree (and its MBR records) no longer sit in on-chip SRAM: a small cache takes
  // less SRAM than a 4,096-node tree memory.
  const RunConfig on_chip = load_config("drone", {{"architecture", "moped"}}, 1);
  const RunConfig off_chip = load_config("drone", cached(8, 100, 8), 1);
  const Workload workload = make_workload(on_chip);
  const SimRunResult a = run_sim(on_chip, workload);
  const SimRunResult b = run_sim(off_chip, workload);
  EXPECT_LT(b.area.sram_kb, a.area.sram_kb);
  bool tags = false;
  for (const ModuleArea& m : b.area.modules)
    for (const BankArea& bank : m.banks) tags = tags || bank.bank.bank == "nodes_tags";
  EXPECT_TRUE(tags);
}

}  // namespace
}  // namespace scalempa::simtest
