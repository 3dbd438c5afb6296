// Deadlock detection. A tiny design deadlocks for sure: two modules in a loop over two depth-1
// FIFOs, each writing twice before it reads. SystemC then runs out of events and sc_start()
// returns; the blocked channels are found from the FIFOs' probes (a full FIFO with a waiting
// writer), which is what Accelerator::blocked_channels reports for the real design. The real
// design, in turn, must finish every task without a deadlock.
#include <string>
#include <vector>

#include <systemc>

#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

// Writes `writes` values to `out`, then reads as many from `in`.
class Pinger : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Pinger);
  Pinger(sc_core::sc_module_name name, BoundedFifo<int>& out, BoundedFifo<int>& in,
         const Clock& clock, int writes)
      : sc_core::sc_module(name), out_(out), in_(in), clock_(clock), writes_(writes) {
    SC_THREAD(run);
  }
  int written = 0;
  int read = 0;
  bool done = false;

 private:
  void run() {
    for (int i = 0; i < writes_; ++i) {
      clock_.wait(1);
      out_.write(i);
      ++written;
    }
    for (int i = 0; i < writes_; ++i) {
      EXPECT_EQ(in_.read(), i);
      ++read;
    }
    done = true;
  }

  BoundedFifo<int>& out_;
  BoundedFifo<int>& in_;
  const Clock& clock_;
  int writes_;
};

// The channels that block, as Accelerator::blocked_channels finds them: full FIFOs with waiting
// writers, empty ones with waiting readers.
std::vector<std::string> blocked(const std::vector<FifoProbe*>& fifos) {
  std::vector<std::string> out;
  for (const FifoProbe* f : fifos) {
    const FifoStats s = f->stats();
    if (f->waiting_writers() > 0 && f->size() >= s.depth) out.push_back(s.name + ": full");
    if (f->waiting_readers() > 0 && f->size() == 0) out.push_back(s.name + ": empty");
  }
  return out;
}

struct Loop {
  Loop(int depth, int writes)
      : clock(500),
        ab("ab", depth, clock, BackpressureSettings{}),
        ba("ba", depth, clock, BackpressureSettings{}),
        a("a", ab, ba, clock, writes),
        b("b", ba, ab, clock, writes) {}
  Clock clock;
  BoundedFifo<int> ab, ba;
  Pinger a, b;
};

TEST_F(SimTest, LoopOfDepthOneFifosDeadlocksAndIsReported) {
  Loop loop(1, 2);
  sc_core::sc_start();
  // sc_start() returned because nothing is left to happen, not because of sc_stop().
  EXPECT_FALSE(sc_core::sc_pending_activity());
  EXPECT_FALSE(loop.a.done);
  EXPECT_FALSE(loop.b.done);
  EXPECT_EQ(loop.a.written, 1);
  EXPECT_EQ(loop.b.written, 1);
  EXPECT_EQ(loop.ab.size(), 1);
  EXPECT_EQ(loop.ab.waiting_writers(), 1);
  EXPECT_EQ(loop.ba.waiting_writers(), 1);
  EXPECT_EQ(loop.ab.waiting_readers(), 0);
  const std::vector<std::string> expected = {"ab: full", "ba: full"};
  EXPECT_EQ(blocked({&loop.ab, &loop.ba}), expected);
  // The stall counter only counts finished waits; a writer blocked for good adds nothing.
  EXPECT_EQ(loop.ab.stats().full_stall_cycles, 0);
}

TEST_F(SimTest, SameLoopWithDepthTwoFinishes) {
  Loop loop(2, 2);
  sc_core::sc_start();
  EXPECT_TRUE(loop.a.done);
  EXPECT_TRUE(loop.b.done);
  EXPECT_EQ(loop.a.read, 2);
  EXPECT_EQ(loop.b.read, 2);
  EXPECT_TRUE(blocked({&loop.ab, &loop.ba}).empty());
}

TEST_F(SimTest, RealDesignFinishesWithoutDeadlock) {
  const RunConfig config = load_config("rozum", {}, 2);
  const Workload workload = make_workload(config);
  {
    const SimRunResult r = run_sim(config, workload);
    EXPECT_FALSE(r.deadlock);
    EXPECT_TRUE(r.deadlock_report.empty());
    EXPECT_EQ(r.tasks.size(), workload.tasks.tasks.size());
  }
  // The same design elaborated by hand: it ends by sc_stop() with every task done, and no FIFO
  // has a blocked writer (idle stages wait on empty FIFOs, which is no deadlock).
  fresh_context();
  TraceRecorder trace(false, TraceWindow{});
  Accelerator top("scalempa", config, workload, trace, builtin_variants());
  sc_core::sc_start();
  EXPECT_TRUE(top.finished());
  const SimRunResult r = top.collect();
  EXPECT_EQ(r.tasks.size(), workload.tasks.tasks.size());
  for (const FifoProbe* f : top.context().fifos())
    EXPECT_EQ(f->waiting_writers(), 0) << f->stats().name;
  EXPECT_EQ(top.blocked_channels().find("full"), std::string::npos) << top.blocked_channels();

  // The deadlock-prone corner of the real design: every FIFO at depth 1, one lane, one unit,
  // large batches and heavy backpressure. It must still finish (no configuration that
  // deadlocks was found in a sweep of such corners).
  const RunConfig tight =
      load_config("drone",
                  with_stage_depth({{"planner.samples_per_batch", "8"},
                                    {"architecture.neighbor_search.lanes", "1"},
                                    {"architecture.collision_check.units", "1"},
                                    {"architecture.fifos.search_jobs", "1"},
                                    {"architecture.fifos.extensions", "1"},
                                    {"architecture.fifos.cc_check_points", "1"},
                                    {"architecture.fifos.refinement", "1"},
                                    {"architecture.fifos.cc_requests", "1"},
                                    {"architecture.fifos.cc_responses", "1"},
                                    {"architecture.backpressure.probability", "0.5"}},
                                   1),
                  2);
  const Workload tight_workload = make_workload(tight);
  const SimRunResult t = run_sim(tight, tight_workload);
  EXPECT_FALSE(t.deadlock) << t.deadlock_report;
  EXPECT_EQ(t.tasks.size(), tight_workload.tasks.tasks.size());
  expect_same_plans(plans_of(t), run_software(tight, tight_workload));
}

}  // namespace
}  // namespace scalempa::simtest
