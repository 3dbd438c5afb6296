#pragma once
// Scaffolding of the module tests: ONE module of a family, built as the top level builds it,
// between FIFOs the test owns and stub peers. What a module may touch is exactly what
// top/sim/accelerator.cpp hands it: the BuildContext, its ports, its memory links and the task's
// TaskContext; the harness provides those and nothing else, so a test that passes here passes
// because of the module, not because of its neighbours.
//
// Usage (see sampling_module_test.cpp for the smallest case):
//   ModuleHarness h(load_config("drone"));           // inside a SimTest: a fresh SystemC context
//   auto m = builtin_variants().sampling.find("lfsr").make("sampling", h.ctx);
//   auto& go = h.fifo<BatchStart>("go");            // bind every port to a test-owned channel
//   m->go(go); ...
//   h.bind_memories(*m);                            // real memories for the links the module has
//   h.start_task({m.get()});
//   EXPECT_TRUE(h.run([&] { go.write({0}); ... }));  // the body is the stub peer's SC_THREAD
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <systemc>

#include "memories/memory_factory.h"
#include "models/planning/index/brute_force_index.h"
#include "models/util/integer_math.h"
#include "modules/grid_engine/grid_search_if.h"
#include "plumbing/build_context.h"
#include "plumbing/task_context.h"
#include "tests/sim/sim_fixture.h"
#include "top/sim/variants.h"

namespace scalempa::simtest {

// Runs `body` in an SC_THREAD and stops the simulation when it returns. A module's threads loop
// for ever waiting on their inputs, so the simulation never ends by itself while a test's
// peer still has work; once the peer is done, sc_stop() ends it.
class Driver : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Driver);
  Driver(sc_core::sc_module_name name, std::function<void()> body)
      : sc_core::sc_module(name), body_(std::move(body)) {
    SC_THREAD(run);
  }
  bool finished = false;

 private:
  void run() {
    body_();
    finished = true;
    sc_core::sc_stop();
  }
  std::function<void()> body_;
};

class ModuleHarness {
 public:
  explicit ModuleHarness(const RunConfig& c, int task_index = 0)
      : config(c),
        workload(make_workload(c)),
        trace(false, TraceWindow{}),
        ctx(c.architecture, c.planner, workload.robot, trace),
        task(c.planner, workload.robot,
             workload.tasks.tasks.at(static_cast<std::size_t>(task_index)),
             c.planner.batch_size()) {}

  const RunConfig config;
  const Workload workload;
  TraceRecorder trace;
  BuildContext ctx;
  TaskContext task;

  // A channel between the module and the test. Deep by default, so the module never waits on a
  // test channel and its timing is its own; backpressure follows the config (off by default).
  template <class T>
  BoundedFifo<T>& fifo(const std::string& name, int depth = 256) {
    return *ctx.fifo<T>(name, depth);
  }

  // Builds the memory subsystem each link of `part` names (one per name, as the top level does)
  // and binds the link to it. Bind every part before start_task.
  void bind_memories(HardwarePart& part) {
    for (MemoryLink* link : part.memory_links()) {
      std::unique_ptr<PortedMemory>& m = memories_[link->memory()];
      if (!m) m = make_memory(link->memory(), ctx);
      link->bind(*m);
    }
  }
  PortedMemory& memory(const std::string& name) { return *memories_.at(name); }
  bool has_memory(const std::string& name) const { return memories_.count(name) > 0; }

  // The memories first, then `parts`: a module's start_task may read what its memory built.
  void start_task(std::initializer_list<HardwarePart*> parts) {
    for (auto& [name, m] : memories_) m->start_task(task);
    for (HardwarePart* p : parts) p->start_task(task);
  }

  // Elaborates a Driver running `body` and simulates until it returns. False if the simulation
  // ran out of events first (the body waits on a FIFO the module never writes: a lost payload).
  bool run(std::function<void()> body) {
    // sc_stop() is how every run ends: its notice is noise (simulate() silences it too).
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    Driver driver("driver", std::move(body));
    sc_core::sc_start();
    return driver.finished;
  }

  std::int64_t now() const { return ctx.clock.now(); }

 private:
  std::map<std::string, std::unique_ptr<PortedMemory>> memories_;
};

// Grows the task's tree by `batches` batches without collision checks (parent: the nearest
// node), so searches have something to search. Deterministic: the same config and task grow the
// same tree, in any kernel.
inline void grow_tree(RrtKernel& kernel, int batches) {
  PlanStats unused;
  for (int b = 0; b < batches; ++b) {
    kernel.begin_batch();
    int drawn = 0;
    std::vector<Candidate> batch = kernel.draw_batch(&drawn);
    for (Candidate& c : batch)
      kernel.steer(c, BruteForceIndex(kernel.tree()).nearest(c.x_rand, unused));
    kernel.deduplicate(batch);
    for (Candidate& c : batch) {
      if (!c.alive) continue;
      c.parent = c.nearest;
      c.cost = kernel.tree().cost(c.nearest) + (c.x_new - kernel.tree().q(c.nearest)).norm();
      kernel.add_node(c);
    }
  }
}

// A Grid Search Engine stand-in, for modules that call one (Neighbor Search, Tree Refinement).
// It answers lookups with canned results after `lookup_cycles`, records every call, and fails the
// test if a lookup reaches it while `lookups_allowed` is false (a brute-force module must not
// search through the engine).
class StubEngine : public sc_core::sc_module, public GridSearchIf {
 public:
  StubEngine(sc_core::sc_module_name name, const Clock& clock)
      : sc_core::sc_module(name), clock_(clock) {}

  bool lookups_allowed = true;
  int lookup_cycles = 0;
  int nearest_id = 0;
  std::vector<int> neighbors;
  int candidates = 0;

  int begin_batches = 0, nearest_calls = 0, neighborhood_calls = 0;
  std::vector<int> inserted;
  std::vector<std::int64_t> replayed;

  void begin_batch() override { ++begin_batches; }
  void replay_batch(std::int64_t batch) override { replayed.push_back(batch); }
  int nearest(const Config&, std::int64_t, int* found, BallLookup* ball_out) override {
    ++nearest_calls;
    if (!lookups_allowed) ADD_FAILURE() << "a nearest lookup reached the engine";
    clock_.wait(lookup_cycles);
    *found = candidates;
    *ball_out = ball;
    return nearest_id;
  }
  // A canned ball phase for every nearest lookup (none by default), and when each was timed.
  BallLookup ball;
  int ball_cycles = 0;
  std::vector<std::int64_t> ball_starts;
  void ball_lookup(const BallLookup&) override {
    ball_starts.push_back(clock_.now());
    clock_.wait(ball_cycles);
  }
  std::vector<int> neighborhood(const Config&, double, std::int64_t, int* found) override {
    ++neighborhood_calls;
    if (!lookups_allowed) ADD_FAILURE() << "a neighbourhood lookup reached the engine";
    clock_.wait(lookup_cycles);
    *found = candidates;
    return neighbors;
  }
  bool insert(int id) override {
    inserted.push_back(id);
    return true;
  }

 private:
  const Clock& clock_;
};

// A Neighbor Search variant wired to the harness: the test writes its jobs and reads what it
// hands on (extensions to Collision Check, drops and neighbour lists to Tree Refinement), with
// the real memories and a stub Grid Search Engine; the task is started.
struct SearchBench {
  SearchBench(ModuleHarness& h, const std::string& variant)
      : engine("engine", h.ctx.clock),
        module(builtin_variants().neighbor_search.find(variant).make("neighbor_search", h.ctx)),
        jobs(h.fifo<SearchJob>("jobs")),
        extensions(h.fifo<Extension>("extensions")),
        refinement(h.fifo<RefineMessage>("refinement")) {
    module->search_jobs(jobs);
    module->extensions(extensions);
    module->refinement(refinement);
    module->engine(engine);
    h.bind_memories(*module);
    h.start_task({module.get()});
  }
  StubEngine engine;
  std::unique_ptr<NeighborSearchIf> module;
  BoundedFifo<SearchJob>& jobs;
  BoundedFifo<Extension>& extensions;
  BoundedFifo<RefineMessage>& refinement;
};

}  // namespace scalempa::simtest
