// The walk-through of docs/extending/variant.md, built and run: a Neighbor Search variant with
// one key of its own and a software twin, defined only in this file and registered with one
// line on a copy of the built-in registry. `recent` searches for a sample's nearest node among
// the root and the `window` nodes committed last (an approximate search, as MOPED's is), and
// neighbourhoods among all nodes. Its key is architecture.neighbor_search.recent.window; the
// config path checks it; the software planner plans with its twin, RecentIndex, so `run` plans
// what `plan` plans; and the key changes the plan in both (the twin is no decoration).
#include <algorithm>
#include <string>
#include <vector>

#include "models/planning/neighbor_index.h"
#include "models/util/input_error.h"
#include "modules/neighbor_search/neighbor_search_module.h"
#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

// ---- The software twin (kernel side, no SystemC) ----

// Nearest among node 0 and the last `window` nodes of the view; near over the whole view.
class RecentIndex : public PrefixSearchIndex {
 public:
  RecentIndex(const ExplorationTree& tree, int window) : PrefixSearchIndex(tree), window_(window) {}
  using PrefixSearchIndex::near;
  using PrefixSearchIndex::nearest;
  bool insert(int, PlanStats&) override { return true; }
  static int first(int visible, int window) { return std::max(1, visible - window); }
  int nearest(const Config& q, int visible, PlanStats& stats) override {
    ++stats.nn_queries;
    int best = 0;
    double best_d = (tree_.q(0) - q).squaredNorm();
    for (int i = first(visible, window_); i < visible; ++i) {
      const double d = (tree_.q(i) - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    stats.distance_evals += 1 + visible - first(visible, window_);
    return best;
  }
  void near(const Config& q, double r, int visible, std::vector<int>& out,
            PlanStats& stats) override {
    out.clear();
    for (int i = 0; i < visible; ++i)
      if ((tree_.q(i) - q).squaredNorm() <= r * r) out.push_back(i);
    stats.distance_evals += visible;
  }

 private:
  int window_;
};

// The twin as the registration hands it over: its key, declared once, and how to build it.
NeighborIndexTwin recent_twin() {
  NeighborIndexTwin t;
  t.name = "recent";
  t.declared.integer("window", 64, between(1, 1 << 20),
                     "nodes committed last that a nearest query compares (with the root)");
  t.keys = t.declared;
  t.make = [](const ExplorationTree& tree, const Robot&, const PlannerConfig&,
              const VariantKeys& keys) {
    return std::make_unique<RecentIndex>(tree, static_cast<int>(keys.integer_value("window")));
  };
  return t;
}

// ---- The timed module (SystemC side) ----

// The stock lanes, distance units and steering (NeighborSearchModule); the lookup names the
// candidates: node 0 and the window for a nearest job, every visible node for a neighbourhood.
class RecentNeighborSearch : public NeighborSearchModule {
 public:
  RecentNeighborSearch(sc_core::sc_module_name name, BuildContext& ctx)
      : NeighborSearchModule(name, ctx),
        window_(static_cast<int>(
            ctx.arch.neighbor_search.variant_keys.of("recent").integer_value("window"))) {}

 protected:
  Found find(const SearchJob& job) override {
    TaskContext& t = task();
    RecentIndex index(t.kernel.tree(), window_);
    const BatchView& view = t.kernel.view(job.candidate.batch);
    Found f;
    if (job.kind == SearchJob::kNearest) {
      f.candidates = 1 + view.visible - RecentIndex::first(view.visible, window_);
      f.nearest = index.nearest(job.candidate.x_rand, view.visible, t.stats);
    } else {
      f.candidates = view.visible;
      index.near(job.candidate.x_new, view.radius, view.visible, f.near, t.stats);
    }
    return f;
  }

 private:
  int window_;
};

std::unique_ptr<NeighborSearchIf> make_recent_neighbor_search(const char* name, BuildContext& ctx) {
  return std::make_unique<RecentNeighborSearch>(name, ctx);
}

// ---- The registration: one line ----

VariantRegistry with_recent() {
  VariantRegistry r = builtin_variants();
  r.neighbor_search.add("recent", &make_recent_neighbor_search, index_twin(recent_twin()));
  return r;
}

// ---- Using it ----

RunConfig load_with(const VariantRegistry& variants, Overrides sets, int tasks = 2) {
  sets.emplace("workload.tasks", std::to_string(tasks));
  return load_checked_config(std::string(SCALEMPA_CONFIGS) + "/drone.yaml", sets, &variants);
}

std::string load_error(const VariantRegistry* variants, const Overrides& sets) {
  try {
    load_checked_config(std::string(SCALEMPA_CONFIGS) + "/drone.yaml", sets, variants);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST_F(SimTest, ExampleVariantKeyIsReadFromItsOwnSectionAndChecked) {
  const VariantRegistry variants = with_recent();
  const RunConfig c = load_with(variants, {{"architecture.neighbor_search.variant", "recent"},
                                           {"architecture.neighbor_search.recent.window", "5"}});
  EXPECT_EQ(c.architecture.neighbor_search.variant_keys.of("recent").integer_value("window"), 5);
  // The planner got the twin with the loaded key, and T2 is off (no node grid: grid engine none).
  EXPECT_EQ(c.planner.features.index().name, "recent");
  EXPECT_EQ(c.planner.features.neighbor_index.keys.integer_value("window"), 5);
  EXPECT_FALSE(c.planner.features.grid_neighbor_search);
  EXPECT_EQ(variants.grid_engine_for(c.architecture), "none");
  // Unset, the key has its declared default; the resolved config shows it under the variant.
  const RunConfig d = load_with(variants, {{"architecture.neighbor_search.variant", "recent"}});
  EXPECT_EQ(d.planner.features.neighbor_index.keys.integer_value("window"), 64);
  const auto resolved = resolved_config_json(d);
  EXPECT_EQ(resolved["architecture"]["neighbor_search"]["recent"]["window"], 64);
  // A design that selects another variant does not print this one's section.
  const auto stock = resolved_config_json(load_with(variants, {}));
  EXPECT_FALSE(stock["architecture"]["neighbor_search"].contains("recent"));

  // The config path checks it: range, unknown key beside it, and a registry that lacks it.
  const std::string range =
      load_error(&variants, {{"architecture.neighbor_search.recent.window", "0"}});
  EXPECT_NE(range.find("--set architecture.neighbor_search.recent.window=0"), std::string::npos)
      << range;
  EXPECT_NE(range.find("architecture.neighbor_search.recent.window: "), std::string::npos) << range;
  const std::string typo =
      load_error(&variants, {{"architecture.neighbor_search.recent.windw", "5"}});
  EXPECT_NE(typo.find("architecture.neighbor_search.recent.windw"), std::string::npos) << typo;
  EXPECT_EQ(range.find('\n'), std::string::npos);
  const std::string builtin =
      load_error(nullptr, {{"architecture.neighbor_search.recent.window", "5"}});
  EXPECT_NE(builtin.find("architecture.neighbor_search.recent"), std::string::npos) << builtin;
  EXPECT_NE(builtin.find("unknown"), std::string::npos) << builtin;
}

TEST_F(SimTest, ExampleVariantPlansLikeItsTwinAndItsKeyChangesThePlan) {
  const VariantRegistry variants = with_recent();
  SimOptions options;
  options.variants = &variants;
  const RunConfig narrow =
      load_with(variants, {{"architecture.neighbor_search.variant", "recent"},
                           {"architecture.neighbor_search.recent.window", "4"}});
  const Workload workload = make_workload(narrow);
  const SimRunResult run = run_sim(narrow, workload, nullptr, options);
  ASSERT_FALSE(run.deadlock) << run.deadlock_report;
  const std::vector<PlanResult> plan = run_software(narrow, workload);
  expect_same_plans(plans_of(run), plan);

  // A window as large as any tree searches every node: brute force's plan. A window of 4 does
  // not, so its plans differ, in the software planner as in the model.
  const RunConfig wide =
      load_with(variants, {{"architecture.neighbor_search.variant", "recent"},
                           {"architecture.neighbor_search.recent.window", "1048576"}});
  const RunConfig brute = load_with(variants, {{"architecture.neighbor_search.variant", "brute"}});
  const std::vector<PlanResult> wide_plan = run_software(wide, workload);
  const std::vector<PlanResult> brute_plan = run_software(brute, workload);
  expect_same_plans(wide_plan, brute_plan);
  bool differs = false;
  for (std::size_t i = 0; i < plan.size(); ++i)
    differs |= plan[i].tree_parent != brute_plan[i].tree_parent;
  EXPECT_TRUE(differs) << "a 4-node window planned what brute force plans";
  std::int64_t narrow_evals = 0, brute_evals = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    narrow_evals += plan[i].stats.distance_evals;
    brute_evals += brute_plan[i].stats.distance_evals;
  }
  std::printf("[ example ] recent window 4: %lld cycles, %lld distance evals (brute plan: %lld)\n",
              static_cast<long long>(run.total_cycles), static_cast<long long>(narrow_evals),
              static_cast<long long>(brute_evals));
}

}  // namespace
}  // namespace scalempa::simtest
