// The Tree Refinement Module alone. Its peers are stubs: one stands for Sampling, Neighbor Search
// and the extension checks of Collision Check (on each BatchStart it runs the kernel's steps 1-4
// in software and sends the header and the candidates), one for Collision Check's motion
// requests (CollisionChecker verdicts after a fixed delay), and a stub Grid Search Engine that
// records inserts. Tree Refinement does the rest (parents, rewires, commits, the goal, the
// pacing of batches), so the tree it leaves must be the software planner's, and how many motion
// checks it keeps in flight is the variant's: one (serial) or up to the response FIFO's depth
// (speculative).
#include <algorithm>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "models/planning/checker/grid_checker.h"
#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

constexpr int kCheckDelay = 10;  // cycles the stub Collision Check takes per motion

class StubUpstream : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(StubUpstream);
  StubUpstream(sc_core::sc_module_name name, TaskContext& task, CollisionChecker& checker)
      : sc_core::sc_module(name), go("go"), out("out"), task_(task), checker_(checker) {
    SC_THREAD(run);
  }
  InPort<BatchStart> go;
  OutPort<RefineMessage> out;

 private:
  // The software planner's steps for a batch up to X_near (models/planning/rrt_star.cpp), with
  // the brute-force index the config's brute Neighbor Search implies.
  void run() {
    for (;;) {
      go->read();
      RrtKernel& k = task_.kernel;
      PlanStats& st = task_.stats;
      int drawn = 0;
      std::vector<Candidate> batch = k.draw_batch(&drawn);
      RefineMessage header;
      header.kind = RefineMessage::kBatch;
      header.count = static_cast<int>(batch.size());
      header.drawn = drawn;
      out->write(header);
      for (Candidate& c : batch) k.steer(c, BruteForceIndex(k.tree()).nearest(c.x_rand, st));
      k.deduplicate(batch);
      std::vector<int> near;
      for (Candidate& c : batch) {
        if (c.alive && !checker_.motion_free(k.tree().q(c.nearest), c.x_new, st)) c.alive = false;
        if (!c.alive) continue;
        BruteForceIndex(k.tree()).near(c.x_new, k.near_radius(), near, st);
        k.set_near(c, near);
      }
      // Last sample first: the batch buffer must restore sample order for the commits.
      for (auto c = batch.rbegin(); c != batch.rend(); ++c)
        out->write({c->alive ? RefineMessage::kReady : RefineMessage::kDropped, *c});
    }
  }
  TaskContext& task_;
  CollisionChecker& checker_;
};

// Answers each request kCheckDelay cycles after it arrived, in arrival order, and counts the
// requests it holds unanswered.
class StubCollisionCheck : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(StubCollisionCheck);
  StubCollisionCheck(sc_core::sc_module_name name, const Clock& clock, CollisionChecker& checker)
      : sc_core::sc_module(name),
        requests("requests"),
        responses("responses"),
        clock_(clock),
        checker_(checker) {
    SC_THREAD(receive);
    SC_THREAD(answer);
  }
  InPort<MotionRequest> requests;
  OutPort<MotionResponse> responses;
  int received = 0, answered = 0, max_outstanding = 0;

 private:
  struct Pending {
    std::int64_t due;
    MotionResponse response;
  };
  void receive() {
    for (;;) {
      const MotionRequest r = requests->read();
      ++received;
      max_outstanding = std::max(max_outstanding, received - answered);
      pending_.push_back(
          {clock_.now() + kCheckDelay, {r.tag, checker_.motion_free(r.from, r.to, stats_)}});
      arrived_.notify(sc_core::SC_ZERO_TIME);
    }
  }
  void answer() {
    for (;;) {
      while (pending_.empty()) sc_core::wait(arrived_);
      const Pending p = pending_.front();
      pending_.pop_front();
      clock_.wait(p.due - clock_.now());
      responses->write(p.response);
      ++answered;
    }
  }
  const Clock& clock_;
  CollisionChecker& checker_;
  PlanStats stats_;
  std::deque<Pending> pending_;
  sc_core::sc_event arrived_;
};

struct RefineRun {
  PlanResult plan;
  std::vector<int> inserted;
  int begin_batches = 0;
  int requests = 0, max_outstanding = 0;
  std::int64_t cycles = 0;
};

RefineRun run_refinement(const RunConfig& config, const std::string& variant) {
  fresh_context();
  ModuleHarness h(config);
  const FifoDepthsConfig& f = config.architecture.fifos;
  auto tr = builtin_variants().tree_refinement.find(variant).make("tree_refinement", h.ctx);
  GridChecker checker(h.workload.robot, h.task.task.obstacles, h.config.planner);
  StubEngine engine("engine", h.ctx.clock);
  engine.lookups_allowed = false;  // Tree Refinement only inserts
  StubUpstream upstream("upstream", h.task, checker);
  StubCollisionCheck cc("cc", h.ctx.clock, checker);
  // The depths the top level builds; cc_responses is also the speculative variant's credit limit.
  auto& go = h.fifo<BatchStart>("batch_go", 1);
  auto& refinement = h.fifo<RefineMessage>("refinement", f.refinement);
  auto& requests = h.fifo<MotionRequest>("cc_requests", f.cc_requests);
  auto& responses = h.fifo<MotionResponse>("cc_responses", f.cc_responses);
  tr->go(go);
  tr->refinement(refinement);
  tr->cc_requests(requests);
  tr->cc_responses(responses);
  tr->engine(engine);
  upstream.go(go);
  upstream.out(refinement);
  cc.requests(requests);
  cc.responses(responses);
  h.bind_memories(*tr);
  RefineRun r;
  EXPECT_TRUE(h.run([&] {
    // Tree Refinement's start_task starts the task (it wakes its control thread), so it is
    // called from a thread, as the top level's controller does.
    h.start_task({tr.get()});
    sc_core::wait(tr->task_done());
    r.cycles = h.now();
  })) << "the task never finished";
  r.plan = h.task.kernel.result(0);
  r.inserted = engine.inserted;
  r.begin_batches = engine.begin_batches;
  r.requests = cc.received;
  r.max_outstanding = cc.max_outstanding;
  EXPECT_EQ(cc.answered, cc.received);
  return r;
}

// Brute-force search in the software planner matches the stub's index. A small workspace and
// 1000 samples (the search goes on after its first solution) grow a tree dense enough that new
// nodes have several x_near to rewire: in the default 160^3 drone workspace, 200 samples in
// batches of 4 rewire nothing, and the variants would not differ.
RunConfig refine_config(const std::string& variant) {
  return load_config("drone",
                     {{"architecture.parallelism", "4"},
                      {"architecture.neighbor_search.variant", "brute"},
                      {"architecture.tree_refinement.variant", variant},
                      {"planner.max_iterations", "1000"},
                      {"planner.refine_iterations", "1000000"},
                      {"workload.workspace", "30"},
                      {"workload.obstacles", "10"}},
                     1);
}

void expect_software_tree(const RunConfig& config, const RefineRun& r) {
  const std::vector<PlanResult> sw = run_software(config, make_workload(config));
  ASSERT_EQ(sw.size(), 1u);
  expect_same_plans({r.plan}, sw);
  EXPECT_GT(r.plan.nodes, 10);
  EXPECT_GT(r.plan.stats.rewires, 0);  // the rewire path was taken
  // Every committed node went into the node grid once, in commit order, the root first.
  std::vector<int> ids(static_cast<std::size_t>(r.plan.nodes));
  for (int i = 0; i < r.plan.nodes; ++i) ids[static_cast<std::size_t>(i)] = i;
  EXPECT_EQ(r.inserted, ids);
  EXPECT_EQ(r.begin_batches, r.plan.stats.batches);
}

TEST_F(SimTest, TreeRefinementModuleSpeculativeCommitsTheSoftwarePlannersTree) {
  const RunConfig config = refine_config("speculative");
  ASSERT_EQ(config.planner.batch_size(), 4);
  const RefineRun r = run_refinement(config, "speculative");
  expect_software_tree(config, r);
  // The rewires of a candidate are checked all at once, up to the credit limit.
  EXPECT_GT(r.max_outstanding, 1);
  EXPECT_LE(r.max_outstanding, config.architecture.fifos.cc_responses);
}

// The ablation's T1-off: one sample per batch (the planner follows the variant) and one check in
// flight.
TEST_F(SimTest, TreeRefinementModuleSerialCommitsTheSoftwarePlannersTree) {
  const RunConfig config = refine_config("serial");
  ASSERT_EQ(config.planner.batch_size(), 1);
  const RefineRun r = run_refinement(config, "serial");
  expect_software_tree(config, r);
  EXPECT_GT(r.requests, 1);
  EXPECT_EQ(r.max_outstanding, 1);
}

// The same batches of 4 through both variants: the same tree committed, but one check at a time
// waits kCheckDelay per motion where the speculative variant overlaps them, so it takes longer.
// The speculative variant also issues a candidate's parent checks together, so it makes the
// serial variant's checks plus the ones past the parent it found, which it counts apart.
TEST_F(SimTest, TreeRefinementModuleSerialKeepsOneCheckInFlightAndTakesLonger) {
  const RunConfig config = refine_config("speculative");
  const RefineRun speculative = run_refinement(config, "speculative");
  const RefineRun serial = run_refinement(config, "serial");
  expect_same_plans({serial.plan}, {speculative.plan});
  EXPECT_EQ(serial.plan.stats.speculative_motions, 0);
  EXPECT_GT(speculative.plan.stats.speculative_motions, 0);
  EXPECT_EQ(serial.requests + speculative.plan.stats.speculative_motions, speculative.requests);
  EXPECT_EQ(serial.max_outstanding, 1);
  EXPECT_GT(speculative.max_outstanding, 1);
  EXPECT_GT(serial.cycles, speculative.cycles);
  std::printf("[ refine  ] drone 30^3: %d motion checks, %lld cycles speculative / %lld serial\n",
              speculative.requests, static_cast<long long>(speculative.cycles),
              static_cast<long long>(serial.cycles));
}

}  // namespace
}  // namespace scalempa::simtest
