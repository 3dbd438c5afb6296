// Bad input, a memory's cache and backing store (architecture.memories.<memory>.cache and
// .backing): each wrong value is one error line naming its key, exit 2, no report.
#include <string>

#include <gtest/gtest.h>

#include "bad_input_harness.h"
#include "cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using namespace bad_input;

const std::string kTree = "architecture.memories.exploration_tree.";
const Args kBacked = {"--set", kTree + "backing.latency=100", "--set",
                      kTree + "backing.bytes_per_cycle=8"};
const Args kCached = {"--set", kTree + "cache.kb=8"};

class BadCacheInput : public BadInput {
 protected:
  // `run` on the drone with `extra`: rejected, its one line naming `key`.
  void expect_key_rejected(const Args& extra, const std::string& key) const {
    const Args args =
        cat(cat(cat({"run", config("drone")}, kSmall), extra), {"--report", path("r.json")});
    const ProcResult r = expect_rejected(args, {key});
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
};

TEST_F(BadCacheInput, CacheWithoutBackingStoreNamesTheBackingKey) {
  expect_key_rejected(kCached, kTree + "backing");
}

TEST_F(BadCacheInput, BackingStoreWithoutCacheNamesTheCacheKey) {
  expect_key_rejected(kBacked, kTree + "cache");
}

TEST_F(BadCacheInput, CacheLineNotAPowerOfTwo) {
  expect_key_rejected(cat(cat(kCached, kBacked), {"--set", kTree + "cache.line_bytes=48"}),
                      kTree + "cache.line_bytes");
}

TEST_F(BadCacheInput, CacheNotAWholeNumberOfSets) {
  expect_key_rejected(cat(cat(kCached, kBacked), {"--set", kTree + "cache.ways=3"}),
                      kTree + "cache.ways");
}

TEST_F(BadCacheInput, CacheKeysOutOfRange) {
  expect_key_rejected(cat(kBacked, {"--set", kTree + "cache.kb=-1"}), kTree + "cache.kb");
  expect_key_rejected(cat(cat(kCached, kBacked), {"--set", kTree + "cache.ways=0"}),
                      kTree + "cache.ways");
  expect_key_rejected(cat(kCached, {"--set", kTree + "backing.latency=100", "--set",
                                    kTree + "backing.bytes_per_cycle=-2"}),
                      kTree + "backing.bytes_per_cycle");
}

TEST_F(BadCacheInput, BackingLatencyWithoutBandwidth) {
  expect_key_rejected(cat(kCached, {"--set", kTree + "backing.latency=100"}), kTree + "backing");
}

TEST_F(BadCacheInput, UnknownCacheKey) {
  expect_key_rejected(cat(cat(kCached, kBacked), {"--set", kTree + "cache.sets=4"}),
                      kTree + "cache.sets");
}

}  // namespace
}  // namespace scalempa
