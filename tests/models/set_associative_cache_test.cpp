// The cache model of a memory with a backing store (models/memory/set_associative_cache.h): its
// hit rate follows from the access stream, LRU evicts the least recently used line of a set, and
// write-back writes a dirty victim back once.
#include <gtest/gtest.h>

#include "models/memory/set_associative_cache.h"

namespace scalempa {
namespace {

// Loops `passes` times over `bytes` of consecutive `stride`-byte records; returns the hit rate
// of the passes after the first (the warm-up).
double warm_hit_rate(SetAssociativeCache& c, std::int64_t bytes, int stride, int passes) {
  for (std::int64_t a = 0; a < bytes; a += stride) c.access(a, false);
  const SetAssociativeCache::Stats cold = c.stats();
  for (int p = 1; p < passes; ++p)
    for (std::int64_t a = 0; a < bytes; a += stride) c.access(a, false);
  const std::int64_t hits = c.stats().hits - cold.hits;
  const std::int64_t all = c.stats().accesses() - cold.accesses();
  return static_cast<double>(hits) / static_cast<double>(all);
}

TEST(SetAssociativeCache, WorkingSetSmallerThanTheCacheHitsAfterWarmUp) {
  SetAssociativeCache c(8 * 1024, 4, 64);
  EXPECT_EQ(c.sets(), 32);
  EXPECT_DOUBLE_EQ(warm_hit_rate(c, 6 * 1024, 22, 3), 1.0);
  // The warm-up pass missed once per line.
  EXPECT_EQ(c.stats().misses, 6 * 1024 / 64);
}

TEST(SetAssociativeCache, CyclicWorkingSetLargerThanTheCacheAlwaysMissesUnderLru) {
  // 16 KB looped through an 8 KB LRU cache: every line is evicted before it comes round again.
  SetAssociativeCache c(8 * 1024, 4, 64);
  EXPECT_DOUBLE_EQ(warm_hit_rate(c, 16 * 1024, 64, 3), 0.0);
}

TEST(SetAssociativeCache, LineSizeSetsTheSpatialHitRateOfAStream) {
  // One pass over 22-byte records: a line of 64 bytes holds ~2.9 records, of 256 ~11.6; only
  // the first touch of each line misses.
  for (const int line : {64, 256}) {
    SetAssociativeCache c(64 * 1024, 4, line);
    const std::int64_t bytes = 22 * 1000;
    for (std::int64_t a = 0; a < bytes; a += 22) c.access(a, false);
    EXPECT_EQ(c.stats().misses, (bytes + line - 1) / line) << line;
  }
}

TEST(SetAssociativeCache, LruKeepsTheRecentlyUsedLineOfASet) {
  // One set of two ways (128 bytes of 64-byte lines): A, B, A, C evicts B, not A.
  SetAssociativeCache c(128, 2, 64);
  const std::int64_t A = 0, B = 64, C = 128;
  EXPECT_FALSE(c.access(A, false).hit);
  EXPECT_FALSE(c.access(B, false).hit);
  EXPECT_TRUE(c.access(A, false).hit);
  EXPECT_FALSE(c.access(C, false).hit);
  EXPECT_TRUE(c.access(A, false).hit);
  EXPECT_FALSE(c.access(B, false).hit);
}

TEST(SetAssociativeCache, WriteBackWritesADirtyVictimOnce) {
  SetAssociativeCache c(64, 1, 64);              // one line
  EXPECT_FALSE(c.access(0, true).writeback);     // allocates, dirty
  EXPECT_TRUE(c.access(64, false).writeback);    // evicts the dirty line
  EXPECT_FALSE(c.access(128, false).writeback);  // the clean one goes quietly
  EXPECT_EQ(c.stats().writebacks, 1);
  c.clear();
  EXPECT_FALSE(c.access(128, false).hit);  // a new task's contents: nothing valid
}

}  // namespace
}  // namespace scalempa
