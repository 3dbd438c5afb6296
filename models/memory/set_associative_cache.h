#pragma once
// A set-associative cache's tags, as a cached memory's on-chip part keeps them
// (plumbing/ported_memory.h): which byte addresses hit, which line a miss evicts and whether that
// line must be written back first. LRU replacement, write-back with write-allocate (a write miss
// fetches its line, a write marks it dirty, a dirty victim is written back). Plain C++: the
// timing of hits, fills and write-backs is the memory's.
#include <cstdint>
#include <vector>

namespace scalempa {

class SetAssociativeCache {
 public:
  struct Stats {
    std::int64_t hits = 0, misses = 0, writebacks = 0;
    std::int64_t accesses() const { return hits + misses; }
    double hit_rate() const {
      return accesses() > 0 ? static_cast<double>(hits) / static_cast<double>(accesses()) : 0.0;
    }
  };
  struct Outcome {
    bool hit = false;
    bool writeback = false;  // the miss evicted a dirty line
  };

  // `bytes` of lines of `line_bytes` in sets of `ways` (bytes a whole number of sets).
  SetAssociativeCache(std::int64_t bytes, int ways, int line_bytes);

  Outcome access(std::int64_t byte_address, bool write);
  void clear();  // every line invalid (a new task's contents); the stats stay

  const Stats& stats() const { return stats_; }
  std::int64_t sets() const { return sets_; }
  int ways() const { return ways_; }
  int line_bytes() const { return line_bytes_; }

 private:
  struct Line {
    std::int64_t tag = -1;   // -1: invalid
    std::uint64_t used = 0;  // the access counter when last used (LRU: the smallest)
    bool dirty = false;
  };
  std::int64_t sets_;
  int ways_;
  int line_bytes_;
  std::vector<Line> lines_;  // set s holds lines_[s * ways_ .. (s + 1) * ways_)
  std::uint64_t clock_ = 0;
  Stats stats_;
};

}  // namespace scalempa
