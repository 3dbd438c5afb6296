// A transaction trace without a window used to grow with tasks x batches (three drone tasks:
// 229,196 events, 36 MB of JSON, 425 MB of memory); it now keeps the first 2^19 events and says
// in its metadata that it dropped the rest.
#include <cstdint>

#include <gtest/gtest.h>

#include "plumbing/trace_recorder.h"

namespace scalempa {
namespace {

constexpr std::size_t kCap = 1 << 19;

TEST(TraceBound, ATraceKeepsItsFirstEventsAndSaysItDroppedTheRest) {
  TraceRecorder full(true, TraceWindow{});
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(kCap) + 1000; ++i)
    full.record(0, "sampling", "lane0", "draw", i, i + 1);
  EXPECT_EQ(full.events(), kCap);
  const nlohmann::ordered_json j = full.to_json(1000);
  ASSERT_TRUE(j.contains("otherData"));
  EXPECT_NE(j["otherData"]["truncated"].get<std::string>().find("--trace-window"),
            std::string::npos);
  // The kept events are the first ones: the last kept starts at cycle kCap - 1.
  EXPECT_EQ(j["traceEvents"].back()["args"]["start_cycle"].get<std::int64_t>(),
            static_cast<std::int64_t>(kCap) - 1);

  TraceRecorder small(true, TraceWindow{});
  small.record(0, "sampling", "lane0", "draw", 0, 1);
  EXPECT_FALSE(small.to_json(1000).contains("otherData"));
}

}  // namespace
}  // namespace scalempa
