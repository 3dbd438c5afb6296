#pragma once
// What the timed model measures per instance: each FIFO channel, each memory subsystem (and its
// port groups), each functional unit. Each struct's statistics are declared once in its table
// (timed_stats.cpp): the run report's `fifos`, `memories` and `units` entries and the CSV tables
// of `run --csv-dir` come from it. A new statistic is a member here, one row there, and the code
// that counts it.
#include <cstdint>
#include <string>
#include <vector>

#include "models/util/stat_table.h"

namespace scalempa {

struct FifoStats {
  std::string name;
  int depth = 0;
  int max_occupancy = 0;
  double mean_occupancy = 0;
  std::int64_t writes = 0;
  std::int64_t reads = 0;
  std::int64_t full_stall_cycles = 0;
  std::int64_t empty_stall_cycles = 0;
  std::int64_t backpressure_cycles = 0;

  static const StatTable<FifoStats>& table();
};

// Accesses of one port group (named `banks` in the reports, as the paper's Grid and Linked
// Memory are called banks there; not the `banks` key, which interleaves a group's words), or of
// one read-only bank of a module (HardwarePart::rom_reads).
struct BankStats {
  std::string name;
  std::int64_t reads = 0;
  std::int64_t writes = 0;
  std::int64_t queue_cycles = 0;  // see PortedMemory::queue_cycles

  static const StatTable<BankStats>& table();
};

// The cache of one port group of a memory with a backing store (MemoryPortsConfig::cache).
// `unaddressed` accesses came without a word address: the cache cannot place them, so they are
// timed as hits and left out of the hit rate (a requester that should say its words and does
// not shows here).
struct CacheStats {
  std::string group;
  std::int64_t hits = 0, misses = 0, writebacks = 0, unaddressed = 0;
  std::int64_t backing_bytes = 0;  // line fills and write-backs over the backing channel
  std::int64_t fill_words = 0;     // words written into the cache's data array by fills
  double hit_rate() const {
    return hits + misses > 0 ? static_cast<double>(hits) / static_cast<double>(hits + misses) : 0.0;
  }
};

struct MemoryStats {
  std::string name;
  int ports = 0;
  int latency = 0;
  std::vector<BankStats> banks;
  std::int64_t queue_cycles = 0;
  std::int64_t run_cycles = 0;     // the run's simulated cycles, for the utilisation
  std::vector<CacheStats> caches;  // per port group, for a memory with a backing store

  static const StatTable<MemoryStats>& table();
  // One port group's share: `banks` only that group, its queueing, the same ports and latency.
  MemoryStats port_group(std::size_t group) const;
};

struct UnitStats {
  std::string name, kind;
  std::int64_t busy_cycles = 0;
  int units = 1;                // units merged into this (one, or all of a kind)
  std::int64_t run_cycles = 0;  // the run's simulated cycles, for the utilisation

  static const StatTable<UnitStats>& table();
};

}  // namespace scalempa
