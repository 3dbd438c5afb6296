// The port timing every memory subsystem shares (plumbing/ported_memory.h), with expectations
// worked out by hand from its rules:
//   - each port group (the hash-grid memories' Grid and Linked Memory) has `ports` ports, each
//     starting one access per cycle; an access's data is back `latency` cycles after its issue;
//   - an access takes the first cycle at or after the one it may issue in that still has a free
//     port (and, with `banks` > 1 and an address, a free bank), whoever booked the others;
//   - an independent access may issue on arrival, a dependent one when the previous one's data
//     is back; chains of a chain set are independent of one another;
//   - requests are booked in the order they reach the memory (within a cycle, delta order).
// The memory driven is the Obstacle Hash-grid Memory (groups grid and linked), built through
// make_memory from a run config whose section sets its ports, latency and banks.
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

// One MemoryLink call: at cycle `at`, after `deltas` delta cycles (to order requests of the
// same cycle deterministically: SystemC leaves the order of same-delta processes open). A run
// of `count` accesses to `group`, or the chain set `chains`; `reserve`: without waiting.
struct Request {
  int at = 0;
  int deltas = 0;
  int group = kGridGroup;
  int count = 4;
  bool dependent = false;
  bool write = false;
  bool use_chains = false;
  AccessChains chains;
  bool reserve = false;
};

// An initiator issuing its requests one after the other from an SC_THREAD, as a module's stage.
class Initiator : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Initiator);
  Initiator(sc_core::sc_module_name name, const Clock& clock, std::vector<Request> runs)
      : sc_core::sc_module(name), link("link", kMemory), clock_(clock), runs_(std::move(runs)) {
    SC_THREAD(run);
  }
  MemoryLink link;
  std::vector<std::int64_t> done;      // the cycle each request returned
  std::vector<std::int64_t> took;      // what access() returned for it
  std::vector<std::int64_t> reserved;  // what reserve() returned for it

 private:
  void run() {
    for (const Request& r : runs_) {
      clock_.wait(r.at - clock_.now());
      for (int d = 0; d < r.deltas; ++d) sc_core::wait(sc_core::SC_ZERO_TIME);
      if (r.reserve) {
        reserved.push_back(r.use_chains
                               ? link.reserve_chains(clock_, r.chains)
                               : link.reserve(clock_, r.group, r.count, r.dependent, r.write));
        took.push_back(0);
      } else {
        took.push_back(r.use_chains ? link.access_chains(clock_, r.chains)
                                    : link.access(clock_, r.group, r.count, r.dependent, r.write));
        reserved.push_back(-1);
      }
      done.push_back(clock_.now());
    }
  }

  const Clock& clock_;
  std::vector<Request> runs_;
};

class MemoryPortsTest : public SimTest {
 protected:
  // The memory with these settings, and one initiator per list of requests.
  void build(int ports, int latency, const std::vector<std::vector<Request>>& runs, int banks = 0) {
    Overrides o = ports_and_latency("obstacle_hash_grid", ports, latency);
    o["architecture.memories.obstacle_hash_grid.banks"] = std::to_string(banks);
    // A test that builds again (after fresh_context) keeps the earlier design alive: its
    // modules belong to the earlier simulation context.
    rigs_.push_back(std::make_unique<Rig>(o));
    memories_.push_back(make_memory(kMemory, rigs_.back()->ctx));
    first_ = initiators_.size();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      initiators_.push_back(std::make_unique<Initiator>(("initiator" + std::to_string(i)).c_str(),
                                                        rigs_.back()->ctx.clock, runs[i]));
      initiators_.back()->link.bind(*memories_.back());
    }
  }
  // The cycle request j of initiator i (of the last build) had its last data back.
  std::int64_t done(std::size_t i, std::size_t j = 0) const {
    const auto& d = initiator(i).done;
    EXPECT_LT(j, d.size());
    return j < d.size() ? d[j] : -1;
  }
  const Initiator& initiator(std::size_t i) const { return *initiators_.at(first_ + i); }
  const PortedMemory& memory() const { return *memories_.back(); }

 private:
  std::vector<std::unique_ptr<Rig>> rigs_;
  std::vector<std::unique_ptr<PortedMemory>> memories_;
  std::vector<std::unique_ptr<Initiator>> initiators_;
  std::size_t first_ = 0;
};

Request burst(int count, int group = kGridGroup) {
  Request r;
  r.count = count;
  r.group = group;
  return r;
}

Request chain(int count, int at = 0) {
  Request r;
  r.count = count;
  r.dependent = true;
  r.at = at;
  return r;
}

// One independent burst of 100 accesses: ceil(100 / ports) cycles of issue, the last one's data
// `latency` later. The cases: (ports, latency, expected).
struct BurstCase {
  int ports, latency;
  std::int64_t done;
};

class BurstTest : public MemoryPortsTest, public testing::WithParamInterface<BurstCase> {};

TEST_P(BurstTest, BurstTakesEveryFreePortOfACycle) {
  build(GetParam().ports, GetParam().latency, {{burst(100)}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), GetParam().done);
  EXPECT_EQ(initiator(0).took[0], GetParam().done);
  EXPECT_EQ(memory().queue_cycles(), 0);  // alone: nothing waited beyond ports and data
  EXPECT_EQ(memory().busy_port_cycles(), 100);
}

std::string burst_name(const testing::TestParamInfo<BurstCase>& info) {
  return "ports" + std::to_string(info.param.ports) + "_latency" +
         std::to_string(info.param.latency);
}

// 1 port: issues 0..99; 2 ports: 0..49; 8 ports: 0..12 (13 cycles, the last with 4 accesses).
// Done = last issue + latency.
INSTANTIATE_TEST_SUITE_P(Ports, BurstTest,
                         testing::Values(BurstCase{1, 1, 99 + 1}, BurstCase{2, 1, 49 + 1},
                                         BurstCase{8, 1, 12 + 1}, BurstCase{1, 3, 99 + 3},
                                         BurstCase{2, 3, 49 + 3}, BurstCase{8, 3, 12 + 3}),
                         burst_name);

TEST_F(MemoryPortsTest, DependentChainIssuesEachAccessWhenThePreviousReturns) {
  // 13 probes: issues at 0, L, 2L, ..., 12L; the last data back at 13L, whatever the ports.
  for (const int latency : {1, 3}) {
    for (const int ports : {1, 8}) {
      SCOPED_TRACE(std::to_string(ports) + " ports, latency " + std::to_string(latency));
      fresh_context();
      build(ports, latency, {{chain(13)}});
      sc_core::sc_start();
      EXPECT_EQ(done(0), 13 * latency);
      EXPECT_EQ(memory().queue_cycles(), 0);  // waiting for its own data is not queueing
    }
  }
}

TEST_F(MemoryPortsTest, ShortAccessDuringALongChainUsesTheFreePort) {
  // 2 ports, latency 1: the 13-probe chain takes one port in cycles 0..12; an access arriving
  // at cycle 1 takes the other port at once: issue 1, data back at 2.
  build(2, 1, {{chain(13)}, {chain(1, 1)}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 13);
  EXPECT_EQ(done(1), 2);
  EXPECT_EQ(memory().queue_cycles(), 0);
}

TEST_F(MemoryPortsTest, ShortAccessFillsTheIdleCyclesOfAChainOnOnePort) {
  // 1 port, latency 3: the chain issues at 0, 3, 6, ..., 36 (data back at 39). An access arriving
  // at 1 issues in the idle cycle 1 (back at 4); one arriving at 3 finds the chain's access there
  // and issues at 4 (back at 7), one cycle of queueing.
  build(1, 3, {{chain(13)}, {chain(1, 1)}, {chain(1, 3)}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 39);
  EXPECT_EQ(done(1), 4);
  EXPECT_EQ(done(2), 7);
  EXPECT_EQ(memory().queue_cycles(), 1);
}

TEST_F(MemoryPortsTest, TwoSimultaneousBurstsShareThePorts) {
  // 2 ports, latency 1, two bursts of 100 at cycle 0, the second one delta later. The first is
  // booked first and takes both ports in cycles 0..49 (back at 50); the second takes both in
  // 50..99 (back at 100): the ports never idle. Its i-th access could have issued at i / 2 and
  // issued at 50 + i / 2: 100 accesses x 50 cycles of queueing.
  Request second = burst(100);
  second.deltas = 1;
  build(2, 1, {{burst(100)}, {second}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 50);
  EXPECT_EQ(done(1), 100);
  EXPECT_EQ(memory().queue_cycles(), 100 * 50);
  EXPECT_EQ(memory().queue_cycles(kGridGroup), 100 * 50);
}

TEST_F(MemoryPortsTest, BurstBehindAChainTakesTheCyclesTheChainLeavesIdle) {
  // 1 port, latency 3: the chain of 4 issues at 0, 3, 6, 9 (back at 12). A burst of 4 a delta
  // later takes the idle cycles 1, 2, 4, 5 (back at 8). Access i could issue at i: 1 - 0, 2 - 1,
  // 4 - 2, 5 - 3 = 6 cycles of queueing.
  Request b = burst(4);
  b.deltas = 1;
  build(1, 3, {{chain(4)}, {b}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 12);
  EXPECT_EQ(done(1), 8);
  EXPECT_EQ(memory().queue_cycles(), 6);
}

TEST_F(MemoryPortsTest, GridAndLinkedMemoryArePortGroupsOfTheirOwn) {
  // 1 port per group, latency 1: 10 accesses to each group at cycle 0 issue side by side in
  // cycles 0..9 (back at 10), neither waiting for the other.
  Request linked = burst(10, kLinkedGroup);
  linked.deltas = 1;
  build(1, 1, {{burst(10)}, {linked}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 10);
  EXPECT_EQ(done(1), 10);
  EXPECT_EQ(memory().queue_cycles(), 0);
}

TEST_F(MemoryPortsTest, RequestAfterThePortsFreeUpDoesNotWait) {
  // The first burst books cycles 0..99 on one port; a burst at cycle 20 queues behind it (its
  // 4 accesses issue at 100..103, back at 104); one at cycle 300, long after, issues on arrival,
  // in a calendar that has forgotten the first burst's cycles.
  Request mid = burst(4);
  mid.at = 20;
  Request late = burst(4);
  late.at = 300;
  build(1, 1, {{burst(100)}, {mid, late}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 100);
  EXPECT_EQ(done(1, 0), 104);
  EXPECT_EQ(done(1, 1), 304);
  EXPECT_EQ(initiator(1).took[1], 4);
  // mid's access i could issue at 20 + i and issued at 100 + i.
  EXPECT_EQ(memory().queue_cycles(), 4 * 80);
}

// A chain set: each chain `probes` Grid Memory probes then `hops` Linked Memory chunks.
AccessChains cell_chains(int cells, int probes, int hops, int address_every = 0) {
  AccessChains c;
  for (int k = 0; k < cells; ++k) {
    c.begin_chain(address_every * (k + 1));
    c.step(kGridGroup, probes);
    c.step(kLinkedGroup, hops);
  }
  return c;
}

Request chains_request(AccessChains c) {
  Request r;
  r.chains = std::move(c);
  r.use_chains = true;
  return r;
}

TEST_F(MemoryPortsTest, IndependentChainsPipelineOnOnePort) {
  // 1 port, latency 3; 4 cells of 3 probes and 2 hops each, booked chain by chain:
  //   cell 0: probes 0, 3, 6 (back 9), hops 9, 12 (back 15)
  //   cell 1: probes 1, 4, 7 (back 10), hops 10, 13 (back 16)
  //   cell 2: probes 2, 5, 8 (back 11), hops 11, 14 (back 17)
  //   cell 3: cycles 0..8 are taken: probes 9, 12, 15 (back 18), hops 18, 21 (back 24)
  // The same accesses one after another would take (4 x 5) x 3 = 60 cycles. Cell 3 could have
  // started at cycle 3 (the fourth chain on one port) and started at 9: 6 cycles of queueing.
  build(1, 3, {{chains_request(cell_chains(4, 3, 2))}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 24);
  EXPECT_EQ(memory().queue_cycles(kGridGroup), 6);
  EXPECT_EQ(memory().queue_cycles(kLinkedGroup), 0);
  EXPECT_EQ(memory().port_groups()[kGridGroup].reads, 12);
  EXPECT_EQ(memory().port_groups()[kLinkedGroup].reads, 8);
}

TEST_F(MemoryPortsTest, IndependentChainsUseEveryPort) {
  // 2 ports, latency 3: cells 0 and 1 probe at 0, 3, 6 (back 9) and hop at 9, 12 (back 15);
  // cells 2 and 3 at 1, 4, 7 and 10, 13 (back 16). No chain waits beyond k / 2.
  build(2, 3, {{chains_request(cell_chains(4, 3, 2))}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 16);
  EXPECT_EQ(memory().queue_cycles(), 0);
}

TEST_F(MemoryPortsTest, ChainsWaitForTheirAddresses) {
  // 1 port, latency 1; a cell address every 2 cycles: cell k's chain of 2 probes may start at
  // 2 (k + 1): 2, 3 (back 4); 4, 5 (back 6); 6, 7 (back 8).
  build(1, 1, {{chains_request(cell_chains(3, 2, 0, 2))}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 8);
  EXPECT_EQ(memory().queue_cycles(), 0);
}

// Four independent reads at word addresses 0, 2, 4, 1, on 2 ports.
AccessChains reads_at(const std::vector<int>& addresses) {
  AccessChains c;
  for (int a : addresses) c.single(kGridGroup, false, a);
  return c;
}

TEST_F(MemoryPortsTest, AccessesToTheSameBankConflict) {
  // Unbanked, 2 ports, latency 1: cycles 0, 0, 1, 1, back at 2.
  build(2, 1, {{chains_request(reads_at({0, 2, 4, 1}))}});
  sc_core::sc_start();
  EXPECT_EQ(done(0), 2);
  EXPECT_EQ(memory().queue_cycles(), 0);
  EXPECT_EQ(memory().interleave_ways(), 1);
  // 2 banks: 0, 2 and 4 are all in bank 0, one per cycle: 0, 1, 2; address 1 (bank 1) shares
  // cycle 0. Back at 3. Read k could issue at k / 2: 0, 0, 1, 1; it issued at 0, 1, 2, 0: 2
  // cycles of queueing.
  fresh_context();
  build(2, 1, {{chains_request(reads_at({0, 2, 4, 1}))}}, 2);
  sc_core::sc_start();
  EXPECT_EQ(done(0), 3);
  EXPECT_EQ(memory().queue_cycles(), 2);
  EXPECT_EQ(memory().interleave_ways(), 2);
}

TEST_F(MemoryPortsTest, ReserveBooksWithoutWaiting) {
  // 1 port, latency 1: a reservation of a 10-burst at cycle 0 returns 10 at once; an access of the
  // same thread right after it finds cycles 0..9 booked and issues at 10 (back at 11).
  Request reserve = burst(10);
  reserve.reserve = true;
  build(1, 1, {{reserve, chain(1)}});
  sc_core::sc_start();
  EXPECT_EQ(initiator(0).reserved[0], 10);
  EXPECT_EQ(done(0, 0), 0);  // no time passed
  EXPECT_EQ(done(0, 1), 11);
}

TEST(SlotCalendar, GrowsToTheFurthestBookingAndForgetsThePast) {
  SlotCalendar c(1, 0);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(c.book(0), i);  // beyond the initial window
  EXPECT_EQ(c.booked(999), 1);
  c.advance(500);
  EXPECT_EQ(c.booked(499), 0);  // forgotten
  EXPECT_EQ(c.booked(500), 1);  // still booked
  EXPECT_EQ(c.book(500), 1000);
  c.advance(5000);  // far past every booking
  EXPECT_EQ(c.booked(5000), 0);
  EXPECT_EQ(c.book(4000), 5000);  // nothing before the present
  SlotCalendar two(2, 4);
  EXPECT_EQ(two.book(0, 1), 0);
  EXPECT_EQ(two.book(0, 5), 1);  // bank 1 again
  EXPECT_EQ(two.book(0, 2), 0);  // bank 2, the second port
  EXPECT_EQ(two.book(0), 1);     // no address: any bank, a free port
  EXPECT_EQ(two.book(0), 2);
}

TEST_F(MemoryPortsTest, EachMemoryTakesItsPortsAndLatencyFromItsSection) {
  const std::vector<std::tuple<std::string, std::string, int, int>> sections = {
      {"exploration_tree_memory", "exploration_tree", 3, 2},
      {"multires_hash_grid_memory", "multires_hash_grid", 4, 5},
      {"obstacle_hash_grid_memory", "obstacle_hash_grid", 5, 6},
      {"obstacle_obb_memory", "obstacle_obb", 6, 7}};
  Overrides overrides;
  for (const auto& [memory, section, ports, latency] : sections) {
    overrides.merge(ports_and_latency(section, ports, latency));
    // Banks: one more than the ports, to tell the keys apart.
    overrides["architecture.memories." + section + ".banks"] = std::to_string(ports + 1);
  }
  Rig rig(overrides);
  for (const auto& [memory, section, ports, latency] : sections) {
    SCOPED_TRACE(memory);
    const auto m = make_memory(memory, rig.ctx);
    EXPECT_EQ(m->ports(), ports);
    EXPECT_EQ(m->latency(), latency);
    EXPECT_EQ(m->interleave_ways(), ports + 1);
  }
}

TEST_F(MemoryPortsTest, ReadsAndWritesAreCountedPerBank) {
  Rig rig({});
  const auto memory = make_memory(kMemory, rig.ctx);
  ASSERT_EQ(memory->port_groups().size(), 2u);
  Request grid_reads;
  grid_reads.count = 3;
  Request linked_writes;
  linked_writes.group = kLinkedGroup;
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
  const std::vector<BankStats>& banks = memory->port_groups();
  EXPECT_EQ(banks[kGridGroup].name, "grid");
  EXPECT_EQ(banks[kGridGroup].reads, 3 + 4);
  EXPECT_EQ(banks[kGridGroup].writes, 1);
  EXPECT_EQ(banks[kLinkedGroup].name, "linked");
  EXPECT_EQ(banks[kLinkedGroup].reads, 0);
  EXPECT_EQ(banks[kLinkedGroup].writes, 2);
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

AccessExtension access_to(int group, int count) {
  AccessExtension e;
  e.group = group;
  e.count = count;
  return e;
}

TEST_F(MemoryPortsTest, OutOfRangeBankOrNegativeCountIsAnAddressError) {
  Rig rig({});
  const auto memory = make_memory(kMemory, rig.ctx);
  RawInitiator raw("raw", {{access_to(2, 1), false},
                           {access_to(-1, 1), true},
                           {access_to(kGridGroup, -1), false},
                           {access_to(kLinkedGroup, 1), false}});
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
  EXPECT_EQ(memory->port_groups()[kGridGroup].reads + memory->port_groups()[kGridGroup].writes, 0);
  EXPECT_EQ(memory->port_groups()[kLinkedGroup].reads, 1);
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
  EXPECT_EQ(memory->port_groups()[kGridGroup].writes, 1);
  EXPECT_EQ(memory->accesses(), 1);
}

}  // namespace
}  // namespace scalempa::simtest
