#include "plumbing/timed_stats.h"

#include <algorithm>

namespace scalempa {
namespace {

// Over the run's cycles (at least one, as an empty run has none).
double over_run(double busy, std::int64_t run_cycles) {
  return busy / static_cast<double>(std::max<std::int64_t>(1, run_cycles));
}

}  // namespace

const StatTable<FifoStats>& FifoStats::table() {
  using D = StatDecl<FifoStats>;
  using S = FifoStats;
  static const StatTable<FifoStats> t({
      D("name", "", StatMerge::kAttribute, &S::name, "the channel's SystemC name"),
      D("depth", "entries", StatMerge::kAttribute, &S::depth, "its depth, as configured"),
      D("mean_occupancy", "entries", StatMerge::kMax, &S::mean_occupancy,
        "time-weighted mean occupancy over the run (merged: the larger)"),
      D("max_occupancy", "entries", StatMerge::kMax, &S::max_occupancy, "largest occupancy"),
      D("writes", "writes", StatMerge::kSum, &S::writes, "entries pushed"),
      D("reads", "reads", StatMerge::kSum, &S::reads, "entries popped"),
      D("full_stall_cycles", "cycles", StatMerge::kSum, &S::full_stall_cycles,
        "cycles writers waited on a full FIFO"),
      D("empty_stall_cycles", "cycles", StatMerge::kSum, &S::empty_stall_cycles,
        "cycles readers waited on an empty FIFO"),
      D("backpressure_cycles", "cycles", StatMerge::kSum, &S::backpressure_cycles,
        "cycles writes were refused by random backpressure"),
  });
  return t;
}

const StatTable<BankStats>& BankStats::table() {
  using D = StatDecl<BankStats>;
  using S = BankStats;
  static const StatTable<BankStats> t({
      D("reads", "reads", StatMerge::kSum, &S::reads, "reads issued"),
      D("writes", "writes", StatMerge::kSum, &S::writes, "writes issued"),
      D("port_queue_cycles", "cycles", StatMerge::kSum, &S::queue_cycles,
        "cycles accesses waited for a port beyond their earliest issue")
          .shown(StatShown::kCsvOnly),
  });
  return t;
}

MemoryStats MemoryStats::port_group(std::size_t group) const {
  MemoryStats m = *this;
  m.banks = {banks.at(group)};
  m.queue_cycles = banks[group].queue_cycles;
  return m;
}

const StatTable<MemoryStats>& MemoryStats::table() {
  using D = StatDecl<MemoryStats>;
  using S = MemoryStats;
  using Json = nlohmann::ordered_json;
  static const StatTable<MemoryStats> t({
      D("name", "", StatMerge::kAttribute, &S::name, "the memory subsystem")
          .shown(StatShown::kJsonOnly),
      D("ports", "ports", StatMerge::kAttribute, &S::ports, "ports per port group"),
      D("latency", "cycles", StatMerge::kAttribute, &S::latency, "cycles until data returns"),
      D(
          "banks", "", StatMerge::kDerived,
          +[](const S& m) {
            Json banks = Json::object();
            for (const BankStats& b : m.banks) banks[b.name] = BankStats::table().to_json(b);
            return banks;
          },
          "reads and writes per port group")
          .shown(StatShown::kJsonOnly),
      D(
          "reads", "reads", StatMerge::kDerived,
          +[](const S& m) {
            std::int64_t n = 0;
            for (const BankStats& b : m.banks) n += b.reads;
            return n;
          },
          "reads over its port groups")
          .shown(StatShown::kCsvOnly),
      D(
          "writes", "writes", StatMerge::kDerived,
          +[](const S& m) {
            std::int64_t n = 0;
            for (const BankStats& b : m.banks) n += b.writes;
            return n;
          },
          "writes over its port groups")
          .shown(StatShown::kCsvOnly),
      D("port_queue_cycles", "cycles", StatMerge::kSum, &S::queue_cycles,
        "cycles accesses waited for a port beyond their earliest issue"),
      // A memory cannot be faster than its busiest group's accesses spread over its ports.
      D(
          "utilisation", "ratio", StatMerge::kDerived,
          +[](const S& m) {
            std::int64_t busiest = 0;
            for (const BankStats& b : m.banks) busiest = std::max(busiest, b.reads + b.writes);
            return over_run(static_cast<double>(busiest) / m.ports, m.run_cycles);
          },
          "the busiest port group's accesses per port, of the run's cycles"),
  });
  return t;
}

const StatTable<UnitStats>& UnitStats::table() {
  using D = StatDecl<UnitStats>;
  using S = UnitStats;
  static const StatTable<UnitStats> t({
      D("name", "", StatMerge::kAttribute, &S::name, "the unit").shown(StatShown::kJsonOnly),
      D("kind", "", StatMerge::kAttribute, &S::kind, "its unit class (the bound analysis')"),
      D("busy_cycles", "cycles", StatMerge::kSum, &S::busy_cycles, "cycles it worked"),
      D(
          "utilisation", "ratio", StatMerge::kDerived,
          +[](const S& u) {
            return over_run(static_cast<double>(u.busy_cycles) / u.units, u.run_cycles);
          },
          "busy cycles per unit, of the run's cycles"),
      D("units", "units", StatMerge::kSum, &S::units, "units of the kind")
          .shown(StatShown::kCsvOnly),
  });
  return t;
}

}  // namespace scalempa
