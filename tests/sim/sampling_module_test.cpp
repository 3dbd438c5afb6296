// The Sampling Module alone: the test plays Tree Refinement (it writes BatchStart and reads the
// batch header) and Neighbor Search (it reads the nearest-neighbour jobs). The samples must be
// the shared kernel's draw_batch, bit for bit, and the time from BatchStart to the header must be
// what sampling_module.cpp documents: ceil(drawn / lfsr_lanes) cycles on the LFSR lanes, then
// ceil(pairs x D / filter_comparators) on the sample filter (pairs = drawn (drawn - 1) / 2).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "models/util/input_error.h"
#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

struct Batch {
  RefineMessage header;
  std::vector<SearchJob> jobs;
  std::int64_t header_cycles = 0;  // BatchStart written -> header read
};

// Runs `batches` batches through a real Sampling Module of the config's variant.
std::vector<Batch> run_sampling(ModuleHarness& h, int batches) {
  auto sampling = builtin_variants()
                      .sampling.find(h.config.architecture.sampling.variant)
                      .make("sampling", h.ctx);
  auto& go = h.fifo<BatchStart>("go", 1);
  auto& header = h.fifo<RefineMessage>("header");
  auto& jobs = h.fifo<SearchJob>("jobs");
  sampling->go(go);
  sampling->batch_header(header);
  sampling->search_jobs(jobs);
  h.bind_memories(*sampling);
  h.start_task({sampling.get()});
  std::vector<Batch> out;
  EXPECT_TRUE(h.run([&] {
    for (int b = 0; b < batches; ++b) {
      Batch r;
      const std::int64_t t0 = h.now();
      go.write({b, {}});
      r.header = header.read();
      r.header_cycles = h.now() - t0;
      for (int i = 0; i < r.header.count; ++i) r.jobs.push_back(jobs.read());
      out.push_back(std::move(r));
    }
  }));
  // Nothing beyond the header's count: a job too many would be read as the next batch's.
  EXPECT_EQ(jobs.size(), 0);
  return out;
}

std::int64_t documented_cycles(const ArchitectureConfig& a, int dof, int drawn) {
  const std::int64_t pairs = static_cast<std::int64_t>(drawn) * (drawn - 1) / 2;
  return ceil_div(drawn, a.sampling.lfsr_lanes) +
         ceil_div(pairs * dof, a.sampling.filter_comparators);
}

void expect_kernel_batches(const ModuleHarness& h, const std::vector<Batch>& got) {
  // A second kernel for the same task draws from the same sample stream.
  PlanStats stats;
  RrtKernel reference(h.config.planner, h.workload.robot, h.task.task,
                      h.config.planner.batch_size(), stats);
  for (std::size_t b = 0; b < got.size(); ++b) {
    SCOPED_TRACE("batch " + std::to_string(b));
    int drawn = 0;
    const std::vector<Candidate> want = reference.draw_batch(&drawn);
    EXPECT_EQ(got[b].header.kind, RefineMessage::kBatch);
    EXPECT_EQ(got[b].header.drawn, drawn);
    ASSERT_EQ(got[b].header.count, static_cast<int>(want.size()));
    ASSERT_EQ(got[b].jobs.size(), want.size());
    std::vector<Config> got_x, want_x;
    for (std::size_t i = 0; i < want.size(); ++i) {
      const SearchJob& j = got[b].jobs[i];
      EXPECT_EQ(j.kind, SearchJob::kNearest);
      EXPECT_EQ(j.batch_size, static_cast<int>(want.size()));  // what deduplication waits for
      EXPECT_EQ(j.candidate.index, want[i].index);
      got_x.push_back(j.candidate.x_rand);
      want_x.push_back(want[i].x_rand);
    }
    EXPECT_TRUE(same_configs(got_x, want_x));
    EXPECT_EQ(got[b].header_cycles,
              documented_cycles(h.config.architecture, h.workload.robot.dof(), drawn));
  }
}

TEST_F(SimTest, SamplingModuleDrawsTheKernelsBatchInTheDocumentedTime) {
  for (const int n : {2, 4}) {
    SCOPED_TRACE("parallelism " + std::to_string(n));
    fresh_context();  // one elaboration per context
    ModuleHarness h(load_config("drone", {{"architecture.parallelism", std::to_string(n)}}, 1));
    ASSERT_EQ(h.config.planner.samples_per_batch, n);
    ASSERT_EQ(h.config.architecture.sampling.lfsr_lanes, n);
    const std::vector<Batch> got = run_sampling(h, 3);
    ASSERT_EQ(got.size(), 3u);
    expect_kernel_batches(h, got);
    // The kernel counts the draws it was asked for: Sampling drew each batch once.
    std::int64_t drawn = 0;
    for (const Batch& b : got) drawn += b.header.drawn;
    EXPECT_EQ(h.task.stats.iterations, drawn);
  }
}

// The filter's rejections: the header tells Tree Refinement how many samples it accepted, and
// the time still counts every sample drawn. A filter distance longer than the workspace's
// diagonal (160 x sqrt 3) rejects every sample after the first, so the counts are known.
TEST_F(SimTest, SamplingModuleHeaderCountsAcceptedAndDrawnSamples) {
  ModuleHarness h(load_config(
      "drone", {{"architecture.parallelism", "4"}, {"planner.min_sample_distance", "1000"}}, 1));
  const std::vector<Batch> got = run_sampling(h, 2);
  ASSERT_EQ(got.size(), 2u);
  for (const Batch& b : got) {
    EXPECT_EQ(b.header.drawn, 4);
    EXPECT_EQ(b.header.count, 1);
  }
  expect_kernel_batches(h, got);
  EXPECT_EQ(h.task.stats.filtered_samples, 6);
}

// The LFSR lanes are a timing knob only: one lane draws 4 samples in 4 cycles, four lanes in 1,
// and the samples are the same.
TEST_F(SimTest, SamplingModuleLfsrLanesChangeOnlyTheCycles) {
  std::vector<Batch> by_lanes[2];
  const int lanes[2] = {1, 4};
  for (int k = 0; k < 2; ++k) {
    fresh_context();
    ModuleHarness h(load_config("drone",
                                {{"architecture.parallelism", "4"},
                                 {"architecture.sampling.lfsr_lanes", std::to_string(lanes[k])}},
                                1));
    by_lanes[k] = run_sampling(h, 2);
    ASSERT_EQ(by_lanes[k].size(), 2u);
    expect_kernel_batches(h, by_lanes[k]);
  }
  for (std::size_t b = 0; b < 2; ++b) {
    const int drawn = by_lanes[0][b].header.drawn;
    EXPECT_EQ(by_lanes[1][b].header.drawn, drawn);
    EXPECT_EQ(by_lanes[0][b].header_cycles - by_lanes[1][b].header_cycles,
              ceil_div(drawn, 1) - ceil_div(drawn, 4));
    EXPECT_GT(by_lanes[0][b].header_cycles, by_lanes[1][b].header_cycles);
  }
}

// The default is the paper's hardware: LFSR lanes, and the planner draws their stream.
TEST_F(SimTest, SamplingDefaultsToLfsrLanesInTheModuleAndThePlanner) {
  const RunConfig c = load_config("drone", {}, 1);
  EXPECT_EQ(c.architecture.sampling.variant, "lfsr");
  EXPECT_EQ(c.planner.sampler, "lfsr");
}

// One concept, two keys: either alone sets the other, so `plan` and `run` draw alike.
TEST_F(SimTest, SamplerAndSamplingVariantFollowEachOther) {
  const RunConfig by_sampler = load_config("drone", {{"planner.sampler", "rng"}}, 1);
  EXPECT_EQ(by_sampler.architecture.sampling.variant, "rng");
  const RunConfig by_variant = load_config("drone", {{"architecture.sampling.variant", "rng"}}, 1);
  EXPECT_EQ(by_variant.planner.sampler, "rng");
  const RunConfig both = load_config(
      "drone", {{"architecture.sampling.variant", "lfsr"}, {"planner.sampler", "lfsr"}}, 1);
  EXPECT_EQ(both.planner.sampler, "lfsr");
}

TEST_F(SimTest, SamplerContradictingTheSamplingVariantIsAnErrorNamingBoth) {
  for (const auto& [variant, sampler] :
       {std::pair<std::string, std::string>{"lfsr", "rng"}, {"rng", "lfsr"}}) {
    try {
      load_config("drone",
                  {{"architecture.sampling.variant", variant}, {"planner.sampler", sampler}}, 1);
      ADD_FAILURE() << variant << " / " << sampler << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("planner.sampler"), std::string::npos) << what;
      EXPECT_NE(what.find("architecture.sampling.variant"), std::string::npos) << what;
      EXPECT_NE(what.find("contradicts"), std::string::npos) << what;
    }
  }
}

// The rng variant: the same lanes and filter time, the software RNG's samples, which are the
// kernel's for planner.sampler rng and differ from the LFSR stream.
TEST_F(SimTest, SamplingModuleRngVariantDrawsTheRngStreamInTheSameTime) {
  std::vector<Batch> got[2];
  const char* samplers[2] = {"lfsr", "rng"};
  for (int k = 0; k < 2; ++k) {
    fresh_context();
    ModuleHarness h(load_config(
        "drone", {{"architecture.parallelism", "4"}, {"planner.sampler", samplers[k]}}, 1));
    ASSERT_EQ(h.config.architecture.sampling.variant, samplers[k]);
    got[k] = run_sampling(h, 3);
    ASSERT_EQ(got[k].size(), 3u);
    expect_kernel_batches(h, got[k]);
  }
  EXPECT_NE(got[0][0].jobs.front().candidate.x_rand, got[1][0].jobs.front().candidate.x_rand);
}

// A module built against a planner drawing the other stream would silently desynchronise
// `run` from `plan`; it refuses to be built.
TEST_F(SimTest, SamplingModuleRefusesAPlannerDrawingTheOtherStream) {
  ModuleHarness h(load_config("drone", {{"planner.sampler", "rng"}}, 1));
  EXPECT_THROW(builtin_variants().sampling.find("lfsr").make("sampling", h.ctx), std::logic_error);
}

// `run` plans what `plan` plans with either sampler (the equivalence tests cover the default,
// lfsr, on every robot), and the sampler does change the plan.
TEST_F(SimTest, SimulatedPlanEqualsSoftwarePlanWithEitherSampler) {
  std::vector<PlanResult> by_sampler[2];
  const char* samplers[2] = {"lfsr", "rng"};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(samplers[k]);
    const RunConfig config = load_config("drone", {{"planner.sampler", samplers[k]}}, 2);
    const Workload workload = make_workload(config);
    const SimRunResult sim = run_sim(config, workload);
    ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
    by_sampler[k] = run_software(config, workload);
    expect_same_plans(plans_of(sim), by_sampler[k]);
    for (const PlanResult& p : by_sampler[k]) EXPECT_GT(p.nodes, 10);
  }
  ASSERT_EQ(by_sampler[0].size(), by_sampler[1].size());
  EXPECT_NE(by_sampler[0].front().tree_q, by_sampler[1].front().tree_q);
}

}  // namespace
}  // namespace scalempa::simtest
