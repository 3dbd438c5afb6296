// The Sampling Module alone: the test plays Tree Refinement (it writes BatchStart and reads the
// batch header) and Neighbor Search (it reads the nearest-neighbour jobs). The samples must be
// the shared kernel's draw_batch, bit for bit, and the time from BatchStart to the header must be
// what sampling_module.cpp documents: ceil(drawn / lfsr_lanes) cycles on the LFSR lanes, then
// ceil(pairs x D / filter_comparators) on the sample filter (pairs = drawn (drawn - 1) / 2).
#include <string>
#include <vector>

#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

struct Batch {
  RefineMessage header;
  std::vector<SearchJob> jobs;
  std::int64_t header_cycles = 0;  // BatchStart written -> header read
};

// Runs `batches` batches through a real lfsr Sampling Module.
std::vector<Batch> run_sampling(ModuleHarness& h, int batches) {
  auto sampling = builtin_variants().sampling.find("lfsr").make("sampling", h.ctx);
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
      go.write({b});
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

}  // namespace
}  // namespace scalempa::simtest
