// The port timing every memory subsystem shares (plumbing/ported_memory.h), pinned down as the
// current PortedMemory::b_transport computes it, so that a later change of the arbitration shows
// up here as a deliberate change of expectations:
//   - each access takes the port that frees up first (the lowest-numbered on a tie) and starts at
//     max(its issue time, that port's free cycle); a port's free cycle is a high-water mark, so a
//     later request never fills the idle cycles an earlier run left behind;
//   - within one run, independent accesses issue one cycle apart and dependent ones when the
//     previous one's data is back, so a single run never uses a second port;
//   - b_transport books a whole run at once: a request that reaches the memory first (in delta
//     order within a cycle) takes the ports for all of its accesses before the next is looked at.
// The memory driven is the Obstacle Hash-grid Memory (two banks, grid and linked), built through
// make_memory from a run config whose section sets its ports and latency.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include "memories/memory_factory.h"
#include "memories/obstacle_hash_grid_memory.h"
#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

constexpr const char* kMemory = ObstacleHashGridMemory::kName;
constexpr int kRun = 4;  // accesses per run in the timing tests

// A run config's build context, the way the top level builds one (the robot and trace recorder
// must outlive it).
struct Rig {
  explicit Rig(const Overrides& overrides)
      : config(load_config("drone", overrides, 1)),
        workload(make_workload(config)),
        trace(false, TraceWindow{}),
        ctx(config.architecture, config.planner, workload.robot, trace) {}
  RunConfig config;
  Workload workload;
  TraceRecorder trace;
  BuildContext ctx;
};

Overrides ports_and_latency(const std::string& memory_section, int ports, int latency) {
  const std::string key = "architecture.memories." + memory_section;
  return {{key + ".ports", std::to_string(ports)}, {key + ".latency", std::to_string(latency)}};
}

// One MemoryLink::access call: at cycle `at`, after `deltas` delta cycles (to order requests of
// the same cycle deterministically: SystemC leaves the order of same-delta processes open).
struct Request {
  int at = 0;
  int deltas = 0;
  int bank = kGridBank;
  int count = kRun;
  bool dependent = false;
  bool write = false;
};

// An initiator issuing its runs one after the other from an SC_THREAD, as a module's stage does.
class Initiator : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Initiator);
  Initiator(sc_core::sc_module_name name, const Clock& clock, std::vector<Request> runs)
      : sc_core::sc_module(name), link("link", kMemory), clock_(clock), runs_(std::move(runs)) {
    SC_THREAD(run);
  }
  MemoryLink link;
  std::vector<std::int64_t> done;  // the cycle each run's last data was back
  std::vector<std::int64_t> took;  // what access() returned for it

 private:
  void run() {
    for (const Request& r : runs_) {
      clock_.wait(r.at - clock_.now());
      for (int d = 0; d < r.deltas; ++d) sc_core::wait(sc_core::SC_ZERO_TIME);
      took.push_back(link.access(clock_, r.bank, r.count, r.dependent, r.write));
      done.push_back(clock_.now());
    }
  }

  const Clock& clock_;
  std::vector<Request> runs_;
};

class MemoryPortsTest : public SimTest {};

// The expected cycles of one (ports, latency) point, runs of kRun accesses issued at cycle 0.
struct PortCase {
  int ports;
  int latency;
  std::int64_t burst;  // one independent burst: kRun - 1 + latency, whatever the ports
  std::int64_t chain;  // one dependent chain: kRun x latency
  // Two bursts of the same cycle: the first as alone; the second starts when the port it picks
  // frees up after the whole first burst (one port: at kRun; two: at kRun - 1) and then issues
  // one per cycle; its first access waited that long, the rest did not.
  std::int64_t second_burst, second_burst_queue;
  // A burst behind a chain of the same cycle: the chain as alone; the burst waits for the
  // high-water mark the chain left (one port: its last issue + 1; two ports, which the chain
  // alternates: the lower mark, its second-to-last issue + 1) although the ports sat idle
  // between the chain's accesses.
  std::int64_t burst_behind_chain, burst_behind_chain_queue;
};

std::string case_name(const testing::TestParamInfo<PortCase>& info) {
  return "ports" + std::to_string(info.param.ports) + "_latency" +
         std::to_string(info.param.latency);
}

class MemoryPortTimingTest : public SimTest, public testing::WithParamInterface<PortCase> {
 protected:
  // The memory with this case's ports and latency, and initiators issuing `runs` each.
  void build(const std::vector<std::vector<Request>>& runs) {
    rig_ = std::make_unique<Rig>(
        ports_and_latency("obstacle_hash_grid", GetParam().ports, GetParam().latency));
    memory_ = make_memory(kMemory, rig_->ctx);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      initiators_.push_back(std::make_unique<Initiator>(("initiator" + std::to_string(i)).c_str(),
                                                        rig_->ctx.clock, runs[i]));
      initiators_.back()->link.bind(*memory_);
    }
  }
  Initiator& initiator(std::size_t i) { return *initiators_[i]; }
  const PortedMemory& memory() const { return *memory_; }

 private:
  std::unique_ptr<Rig> rig_;
  std::unique_ptr<PortedMemory> memory_;
  std::vector<std::unique_ptr<Initiator>> initiators_;
};

TEST_P(MemoryPortTimingTest, BurstIssuesOnePerCycleWhateverThePorts) {
  // Independent accesses issue at cycles 0..kRun-1 even with two ports: a run's next access is
  // never issued before the cycle after the previous one.
  build({{Request{}}});
  sc_core::sc_start();
  ASSERT_EQ(initiator(0).done.size(), 1u);
  EXPECT_EQ(initiator(0).done[0], GetParam().burst);
  EXPECT_EQ(initiator(0).took[0], GetParam().burst);
  EXPECT_EQ(memory().queue_cycles(), 0);
}

TEST_P(MemoryPortTimingTest, DependentChainIssuesEachAccessWhenThePreviousReturns) {
  Request chain;
  chain.dependent = true;
  build({{chain}});
  sc_core::sc_start();
  ASSERT_EQ(initiator(0).done.size(), 1u);
  EXPECT_EQ(initiator(0).done[0], GetParam().chain);
  EXPECT_EQ(initiator(0).took[0], GetParam().chain);
  // The chain's own waits for its data are not port waits.
  EXPECT_EQ(memory().queue_cycles(), 0);
}

TEST_P(MemoryPortTimingTest, SecondBurstOfTheSameCycleQueuesBehindTheWholeFirstBurst) {
  // Both arrive at cycle 0; the second one delta later, so that it is the one that queues.
  Request second;
  second.deltas = 1;
  build({{Request{}}, {second}});
  sc_core::sc_start();
  ASSERT_EQ(initiator(0).done.size(), 1u);
  ASSERT_EQ(initiator(1).done.size(), 1u);
  EXPECT_EQ(initiator(0).done[0], GetParam().burst);
  EXPECT_EQ(initiator(1).done[0], GetParam().second_burst);
  EXPECT_EQ(memory().queue_cycles(), GetParam().second_burst_queue);
  EXPECT_EQ(memory().accesses(), 2 * kRun);
}

TEST_P(MemoryPortTimingTest, BurstBehindAChainWaitsForTheChainsHighWaterMark) {
  Request chain;
  chain.dependent = true;
  Request burst;
  burst.deltas = 1;
  build({{chain}, {burst}});
  sc_core::sc_start();
  ASSERT_EQ(initiator(0).done.size(), 1u);
  ASSERT_EQ(initiator(1).done.size(), 1u);
  EXPECT_EQ(initiator(0).done[0], GetParam().chain);
  EXPECT_EQ(initiator(1).done[0], GetParam().burst_behind_chain);
  EXPECT_EQ(memory().queue_cycles(), GetParam().burst_behind_chain_queue);
}

TEST_P(MemoryPortTimingTest, RequestAfterThePortsFreeUpDoesNotWait) {
  // The second initiator's burst arrives at cycle 20, long after the first burst's last issue:
  // it starts on arrival.
  Request late;
  late.at = 20;
  build({{Request{}}, {late}});
  sc_core::sc_start();
  ASSERT_EQ(initiator(1).done.size(), 1u);
  EXPECT_EQ(initiator(1).done[0], 20 + GetParam().burst);
  EXPECT_EQ(initiator(1).took[0], GetParam().burst);
  EXPECT_EQ(memory().queue_cycles(), 0);
}

// kRun = 4. Worked out from b_transport in the comments of PortCase.
INSTANTIATE_TEST_SUITE_P(LatencyAndPorts, MemoryPortTimingTest,
                         testing::Values(PortCase{1, 1, 4, 4, 8, 4, 8, 4},
                                         PortCase{1, 3, 6, 12, 10, 4, 16, 10},
                                         PortCase{2, 1, 4, 4, 7, 3, 7, 3},
                                         PortCase{2, 3, 6, 12, 9, 3, 13, 7}),
                         case_name);

TEST_F(MemoryPortsTest, EachMemoryTakesItsPortsAndLatencyFromItsSection) {
  const std::vector<std::tuple<std::string, std::string, int, int>> sections = {
      {"exploration_tree_memory", "exploration_tree", 3, 2},
      {"multires_hash_grid_memory", "multires_hash_grid", 4, 5},
      {"obstacle_hash_grid_memory", "obstacle_hash_grid", 5, 6},
      {"obstacle_obb_memory", "obstacle_obb", 6, 7}};
  Overrides overrides;
  for (const auto& [memory, section, ports, latency] : sections)
    overrides.merge(ports_and_latency(section, ports, latency));
  Rig rig(overrides);
  for (const auto& [memory, section, ports, latency] : sections) {
    SCOPED_TRACE(memory);
    const auto m = make_memory(memory, rig.ctx);
    EXPECT_EQ(m->ports(), ports);
    EXPECT_EQ(m->latency(), latency);
  }
}

TEST_F(MemoryPortsTest, ReadsAndWritesAreCountedPerBank) {
  Rig rig({});
  const auto memory = make_memory(kMemory, rig.ctx);
  ASSERT_EQ(memory->banks().size(), 2u);
  Request grid_reads;
  grid_reads.count = 3;
  Request linked_writes;
  linked_writes.bank = kLinkedBank;
  linked_writes.count = 2;
  linked_writes.write = true;
  Request chain_reads;
  chain_reads.count = 4;
  chain_reads.dependent = true;
  Request grid_write;
  grid_write.count = 1;
  grid_write.write = true;
  Initiator a("a", rig.ctx.clock, {grid_reads, linked_writes});
  Initiator b("b", rig.ctx.clock, {chain_reads, grid_write});
  a.link.bind(*memory);
  b.link.bind(*memory);
  sc_core::sc_start();
  const std::vector<BankStats>& banks = memory->banks();
  EXPECT_EQ(banks[kGridBank].name, "grid");
  EXPECT_EQ(banks[kGridBank].reads, 3 + 4);
  EXPECT_EQ(banks[kGridBank].writes, 1);
  EXPECT_EQ(banks[kLinkedBank].name, "linked");
  EXPECT_EQ(banks[kLinkedBank].reads, 0);
  EXPECT_EQ(banks[kLinkedBank].writes, 2);
  EXPECT_EQ(memory->accesses(), 10);
  // One issue cycle per access, whichever bank and whether it waited.
  EXPECT_EQ(memory->busy_port_cycles(), 10);
}

// Sends hand-made transactions on a raw TLM socket, for what MemoryLink never sends.
class RawInitiator : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(RawInitiator);
  struct Sent {
    std::optional<AccessExtension> ext;  // none: a plain transaction without the extension
    bool write = false;
  };
  struct Answer {
    tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
    sc_core::sc_time delay;
  };
  RawInitiator(sc_core::sc_module_name name, std::vector<Sent> sent)
      : sc_core::sc_module(name), socket("socket"), sent_(std::move(sent)) {
    SC_THREAD(run);
  }
  tlm_utils::simple_initiator_socket<RawInitiator> socket;
  std::vector<Answer> answers;

 private:
  void run() {
    for (Sent& s : sent_) {
      tlm::tlm_generic_payload trans;
      trans.set_command(s.write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
      trans.set_address(0);
      trans.set_data_ptr(nullptr);
      trans.set_data_length(0);
      if (s.ext) trans.set_extension(&*s.ext);
      sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
      socket->b_transport(trans, delay);
      if (s.ext) trans.clear_extension(&*s.ext);
      answers.push_back({trans.get_response_status(), delay});
    }
  }

  std::vector<Sent> sent_;
};

AccessExtension access_to(int bank, int count) {
  AccessExtension e;
  e.bank = bank;
  e.count = count;
  return e;
}

TEST_F(MemoryPortsTest, OutOfRangeBankOrNegativeCountIsAnAddressError) {
  Rig rig({});
  const auto memory = make_memory(kMemory, rig.ctx);
  RawInitiator raw("raw", {{access_to(2, 1), false},
                           {access_to(-1, 1), true},
                           {access_to(kGridBank, -1), false},
                           {access_to(kLinkedBank, 1), false}});
  raw.socket.bind(memory->socket);
  sc_core::sc_start();
  ASSERT_EQ(raw.answers.size(), 4u);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(raw.answers[static_cast<std::size_t>(i)].status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    // Refused before any port is taken: no time passes.
    EXPECT_EQ(raw.answers[static_cast<std::size_t>(i)].delay, sc_core::SC_ZERO_TIME);
  }
  // The last bank is in range; only it is counted, and it did not wait behind the refused ones.
  EXPECT_EQ(raw.answers[3].status, tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(raw.answers[3].delay,
            rig.ctx.clock.cycles(rig.config.architecture.memories.obstacle_hash_grid.latency));
  EXPECT_EQ(memory->banks()[kGridBank].reads + memory->banks()[kGridBank].writes, 0);
  EXPECT_EQ(memory->banks()[kLinkedBank].reads, 1);
  EXPECT_EQ(memory->queue_cycles(), 0);
}

TEST_F(MemoryPortsTest, TransactionWithoutExtensionIsOneAccessToBankZero) {
  Rig rig(ports_and_latency("obstacle_hash_grid", 1, 3));
  const auto memory = make_memory(kMemory, rig.ctx);
  RawInitiator raw("raw", {{std::nullopt, true}});
  raw.socket.bind(memory->socket);
  sc_core::sc_start();
  ASSERT_EQ(raw.answers.size(), 1u);
  EXPECT_EQ(raw.answers[0].status, tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(raw.answers[0].delay, rig.ctx.clock.cycles(3));
  EXPECT_EQ(memory->banks()[kGridBank].writes, 1);
  EXPECT_EQ(memory->accesses(), 1);
}

}  // namespace
}  // namespace scalempa::simtest
