// Plugging in a module variant needs no edit in the tree: this file defines a Sampling variant,
// registers it on a copy of the built-in registry at run time, selects it by name in a loaded
// config and simulates the whole design with it. It must plan exactly what the software planner
// plans (variants change hardware, never the algorithm), take the time its own timing implies,
// and appear in the design that area and power are computed from.
#include <cstdio>
#include <string>
#include <vector>

#include "models/util/input_error.h"
#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

// A minimal sampler: one LFSR lane (a sample per cycle) and a filter with one subtractor and one
// comparator (one dimension of one pair per cycle). A batch of n samples takes
// n + n (n - 1) / 2 x D cycles, against the stock module's ceil(n / lfsr_lanes) +
// ceil(n (n - 1) / 2 x D / filter_comparators): never fewer, more whenever n > 1.
class ScalarSampling : public SamplingIf {
 public:
  SC_HAS_PROCESS(ScalarSampling);
  ScalarSampling(sc_core::sc_module_name name, BuildContext& ctx)
      : SamplingIf(name, ctx), unit_(ctx.unit("sampling", "sampling")) {
    SC_THREAD(run);
  }

  static constexpr const char* kNote = "one LFSR lane, one filter comparator (test variant)";

  ModuleDesign inventory() const override {
    return {"sampling",
            kNote,
            {{"LFSRs (1 x D)", Primitive::kLfsr, ctx_.arch.max_dof},
             {"filter subtractor", Primitive::kAdder, 1},
             {"filter comparator", Primitive::kComparator, 1}},
            {},
            {}};
  }

  static std::int64_t cycles(std::int64_t drawn, int dof) {
    return drawn + drawn * (drawn - 1) / 2 * dof;
  }

 private:
  // The family's contract (sampling_if.h): on each BatchStart, the batch from the shared
  // stream, the header to Tree Refinement, then one nearest job per accepted sample.
  void run() {
    for (;;) {
      go->read();
      int drawn = 0;
      std::vector<Candidate> batch = task().kernel.draw_batch(&drawn);
      unit_->work(ctx_.clock, cycles(drawn, ctx_.robot.dof()));
      RefineMessage header;
      header.kind = RefineMessage::kBatch;
      header.count = static_cast<int>(batch.size());
      header.drawn = drawn;
      batch_header->write(header);
      for (Candidate& c : batch)
        search_jobs->write({SearchJob::kNearest, std::move(c), static_cast<int>(batch.size())});
    }
  }

  UnitActivity* unit_;
};

std::unique_ptr<SamplingIf> make_scalar_sampling(const char* name, BuildContext& ctx) {
  return std::make_unique<ScalarSampling>(name, ctx);
}

VariantRegistry with_scalar_sampling() {
  VariantRegistry r = builtin_variants();
  r.sampling.add("scalar", &make_scalar_sampling, technique(true));
  return r;
}

const ModuleDesign* module_named(const Design& d, const std::string& name) {
  for (const ModuleDesign& m : d.modules)
    if (m.name == name) return &m;
  return nullptr;
}

std::int64_t busy(const SimRunResult& r, const std::string& unit) {
  for (const UnitStats& u : r.units)
    if (u.name == unit) return u.busy_cycles;
  ADD_FAILURE() << "no unit " << unit;
  return 0;
}

TEST_F(SimTest, VariantDefinedInATestPlansLikeTheSoftwareAndCostsItsOwnTime) {
  const RunConfig stock = load_config("drone", {{"architecture.parallelism", "2"}}, 2);
  // The checked loader knows only the built-in names, so the variant is selected after loading.
  RunConfig config = stock;
  config.architecture.sampling.variant = "scalar";
  const Workload workload = make_workload(config);
  const VariantRegistry variants = with_scalar_sampling();
  SimOptions options;
  options.variants = &variants;

  const SimRunResult base = run_sim(stock, workload);
  const SimRunResult mine = run_sim(config, workload, nullptr, options);
  ASSERT_FALSE(mine.deadlock) << mine.deadlock_report;
  ASSERT_EQ(mine.tasks.size(), workload.tasks.tasks.size());
  expect_same_plans(plans_of(mine), run_software(config, workload));
  expect_same_plans(plans_of(mine), plans_of(base));

  // Every batch draws 2 samples here (no task stops mid-batch at the iteration cap), so the
  // sampling unit is busy exactly 2 + 1 x D cycles per batch, against the stock formula.
  std::int64_t batches = 0, iterations = 0;
  for (const SimTaskResult& t : mine.tasks) {
    batches += t.plan.stats.batches;
    iterations += t.plan.iterations;
  }
  ASSERT_EQ(iterations, 2 * batches);
  const int dof = workload.robot.dof();
  EXPECT_EQ(busy(mine, "sampling"), batches * ScalarSampling::cycles(2, dof));
  const SamplingConfig& s = stock.architecture.sampling;
  EXPECT_EQ(busy(base, "sampling"),
            batches * ((2 + s.lfsr_lanes - 1) / s.lfsr_lanes +
                       (dof + s.filter_comparators - 1) / s.filter_comparators));
  // Sampling is on every batch's critical path (Tree Refinement waits for the header, Neighbor
  // Search for the jobs), so the slower sampler makes the whole run slower.
  EXPECT_GT(mine.total_cycles, base.total_cycles);
  std::printf("[ variant ] drone 2 tasks: %lld cycles (stock lfsr) / %lld (scalar), %lld batches\n",
              static_cast<long long>(base.total_cycles), static_cast<long long>(mine.total_cycles),
              static_cast<long long>(batches));

  // Its inventory is what area is computed from.
  const ModuleDesign* m = module_named(mine.design, "sampling");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->note, ScalarSampling::kNote);
  std::int64_t comparators = 0;
  for (const Part& p : m->parts)
    if (p.primitive == Primitive::kComparator) comparators += p.count;
  EXPECT_EQ(comparators, 1);
  const ModuleDesign* stock_m = module_named(base.design, "sampling");
  ASSERT_NE(stock_m, nullptr);
  EXPECT_NE(stock_m->note, ScalarSampling::kNote);
}

// The name exists only in the registry the test built: the built-in one rejects it, blaming the
// config key, and a second registration under the same name is refused.
TEST_F(SimTest, VariantDefinedInATestIsUnknownToTheBuiltinRegistry) {
  RunConfig config = load_config("drone", {}, 1);
  config.architecture.sampling.variant = "scalar";
  const Workload workload = make_workload(config);
  try {
    run_sim(config, workload);
    ADD_FAILURE() << "simulate() accepted an unregistered variant";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("architecture.sampling.variant"), std::string::npos)
        << e.what();
  }
  VariantRegistry variants = with_scalar_sampling();
  EXPECT_THROW(variants.sampling.add("scalar", &make_scalar_sampling, technique(true)),
               std::logic_error);
  // Adding to the copy left the built-in registry as it was.
  for (const std::string& n : builtin_variants().names("sampling")) EXPECT_NE(n, "scalar");
}

}  // namespace
}  // namespace scalempa::simtest
