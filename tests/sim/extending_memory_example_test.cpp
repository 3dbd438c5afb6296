// The example of docs/extending/memory.md: a memory subsystem defined here, in the test file
// only, built on the same PortedMemory every memory of memories/ derives from, reached by a
// stage through a MemoryLink, simulated, and priced. The doc walks through this file; the
// expectations are worked out by hand from plumbing/ported_memory.h's rules (a port issues one
// access per cycle, its data is back `latency` cycles later, a dependent access waits for the
// previous one's data).
#include <any>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "memories/memory_factory.h"
#include "models/power/datapath_widths.h"
#include "models/power/power_model.h"
#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

// 1. The memory: a Sample Buffer Memory holding one sample (max_dof words) per entry. Its
//    contents are a models/-side value (here a plain vector of samples); its timing is the
//    shared port model; its inventory is one SRAM bank sized by its entries.
class SampleBufferMemory : public PortedMemory {
 public:
  static constexpr const char* kName = "sample_buffer_memory";
  SampleBufferMemory(sc_core::sc_module_name name, const BuildContext& ctx,
                     const MemoryPortsConfig& ports, int entries)
      : PortedMemory(name, ports, ctx.clock, {"samples"}), ctx_(ctx), entries_(entries) {}

  void start_task(TaskContext& task) override {
    HardwarePart::start_task(task);
    samples_.clear();  // per-task contents are built here
  }
  ModuleDesign inventory() const override {
    ModuleDesign m{kName, "one sample (max_dof words) per entry", {}, {}, {}};
    m.banks.push_back({kName, "samples", entries_, ctx_.arch.max_dof * word_bits(ctx_.arch),
                       "architecture.memories.sample_buffer.entries"});
    // Every bank at this memory's ports and word banks, so that ports cost area.
    return ported(std::move(m), "architecture.memories.sample_buffer");
  }
  // What MemoryLink::contents<C>() returns: a pointer to the data structure, C as documented.
  std::any contents() override { return &samples_; }

 private:
  const BuildContext& ctx_;
  const std::int64_t entries_;
  std::vector<std::vector<double>> samples_;
};

// 2. A stage that uses it, as a module's SC_THREAD would: it writes a batch of samples (an
//    independent burst), then follows a chain of three dependent reads (each address comes
//    from the previous read's data). Contents are reached functionally, time by the accesses.
class SampleStage : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(SampleStage);
  SampleStage(sc_core::sc_module_name name, const Clock& clock, int batch)
      : sc_core::sc_module(name),
        link("link", SampleBufferMemory::kName),
        clock_(clock),
        batch_(batch) {
    SC_THREAD(run);
  }
  MemoryLink link;  // names the memory it must be bound to
  std::int64_t burst_cycles = -1, chain_cycles = -1, done_at = -1;
  std::size_t stored = 0;

 private:
  void run() {
    auto& samples = link.contents<std::vector<std::vector<double>>>();
    for (int i = 0; i < batch_; ++i) samples.push_back({1.0 * i, 2.0 * i, 3.0 * i});
    burst_cycles = link.access(clock_, /*bank=*/0, batch_, /*dependent=*/false, /*write=*/true);
    chain_cycles = link.access(clock_, 0, 3, /*dependent=*/true, /*write=*/false);
    stored = samples.size();
    done_at = clock_.now();
  }
  const Clock& clock_;
  const int batch_;
};

// A run config's build context, as the top level builds one (robot and trace outlive it).
struct Rig {
  Rig()
      : config(load_config("drone", {}, 1)),
        workload(make_workload(config)),
        trace(false, TraceWindow{}),
        ctx(config.architecture, config.planner, workload.robot, trace),
        task(config.planner, workload.robot, workload.tasks.tasks.at(0),
             config.planner.batch_size()) {}
  RunConfig config;
  Workload workload;
  TraceRecorder trace;
  BuildContext ctx;
  TaskContext task;
};

struct Measured {
  std::int64_t burst = 0, chain = 0, done = 0, reads = 0, writes = 0, queue = 0;
  std::size_t stored = 0;
};

class ExtendingMemoryExample : public SimTest {
 protected:
  // 3. Build, bind and run: the memory and the stage, the link bound to the memory (what the
  //    top level does for every link a part declares), the task started, the simulation run.
  //    Each run elaborates in a fresh context; its design is kept until the test ends, as the
  //    modules belong to that context.
  Measured run_example(int ports, int latency, int batch) {
    fresh_context();
    rigs_.push_back(std::make_unique<Rig>());
    Rig& rig = *rigs_.back();
    MemoryPortsConfig config;
    config.ports = ports;
    config.latency = latency;
    memories_.push_back(
        std::make_unique<SampleBufferMemory>(SampleBufferMemory::kName, rig.ctx, config, 64));
    stages_.push_back(std::make_unique<SampleStage>("stage", rig.ctx.clock, batch));
    SampleBufferMemory& memory = *memories_.back();
    SampleStage& stage = *stages_.back();
    stage.link.bind(memory);
    memory.start_task(rig.task);
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    sc_core::sc_start();
    const BankStats& samples = memory.port_groups().at(0);
    return {stage.burst_cycles, stage.chain_cycles,    stage.done_at, samples.reads,
            samples.writes,     memory.queue_cycles(), stage.stored};
  }

  // 4. The price: the inventory through the technology table, as the report's area is made.
  ModuleArea area_of(int ports, int entries) {
    fresh_context();
    rigs_.push_back(std::make_unique<Rig>());
    const Rig& rig = *rigs_.back();
    MemoryPortsConfig config;
    config.ports = ports;
    memories_.push_back(
        std::make_unique<SampleBufferMemory>(SampleBufferMemory::kName, rig.ctx, config, entries));
    Design design;
    design.dof = rig.config.architecture.max_dof;
    design.word_bits = word_bits(rig.config.architecture);
    add_to_design(design, memories_.back()->inventory());
    const AreaResult a = evaluate_area(design, rig.config.architecture.tech);
    return a.module(SampleBufferMemory::kName);
  }

 private:
  std::vector<std::unique_ptr<Rig>> rigs_;
  std::vector<std::unique_ptr<SampleBufferMemory>> memories_;
  std::vector<std::unique_ptr<SampleStage>> stages_;
};

TEST_F(ExtendingMemoryExample, TheStageWaitsForItsPortsAndLatency) {
  // One port, latency 2: four writes issue at cycles 0..3, the last data is back at 5; then
  // three dependent reads, each issued when the previous one's data is back: 3 x 2 cycles.
  const Measured one = run_example(/*ports=*/1, /*latency=*/2, /*batch=*/4);
  EXPECT_EQ(one.burst, 5);
  EXPECT_EQ(one.chain, 6);
  EXPECT_EQ(one.done, 11);
  EXPECT_EQ(one.writes, 4);
  EXPECT_EQ(one.reads, 3);
  EXPECT_EQ(one.stored, 4u);  // the contents the stage wrote, functionally
  // A burst's k-th access on one port waits k cycles for it: 0 + 1 + 2 + 3 is by design, not
  // contention, so nothing is counted as queueing.
  EXPECT_EQ(one.queue, 0);

  // Two ports halve the burst (issue 0, 0, 1, 1; back at 3); a dependent chain gains nothing.
  const Measured two = run_example(2, 2, 4);
  EXPECT_EQ(two.burst, 3);
  EXPECT_EQ(two.chain, 6);
  // A longer latency lengthens both.
  const Measured slow = run_example(1, 4, 4);
  EXPECT_EQ(slow.burst, 7);
  EXPECT_EQ(slow.chain, 12);
}

TEST_F(ExtendingMemoryExample, ItsInventoryCostsAreaThatGrowsWithPortsAndEntries) {
  const ModuleArea base = area_of(/*ports=*/1, /*entries=*/64);
  ASSERT_EQ(base.banks.size(), 1u);
  // 64 samples of 7 words (max_dof) of 16 bits.
  EXPECT_DOUBLE_EQ(base.sram_kb, 64.0 * 7 * 16 / 8 / 1024);
  EXPECT_GT(base.area_um2, 0);
  EXPECT_GT(base.leakage_uw, 0);
  EXPECT_GT(area_of(2, 64).area_um2, base.area_um2);  // a second port is not free
  EXPECT_GT(area_of(1, 256).area_um2, base.area_um2);
}

TEST_F(ExtendingMemoryExample, ANameTheFactoryDoesNotKnowIsRefused) {
  // The top level builds memories by the name a link gives (memories/memory_list.cpp); a
  // memory defined outside that table is bound directly, as above, and the factory says so.
  Rig rig;
  EXPECT_THROW(make_memory(SampleBufferMemory::kName, rig.ctx), std::logic_error);
  for (const std::string& name : memory_names()) EXPECT_NE(name, SampleBufferMemory::kName);
}

}  // namespace
}  // namespace scalempa::simtest
