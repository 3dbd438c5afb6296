// The run report's critical path from the command line: the text summary names it, the report's
// stack sums to the simulated cycles, and the per-batch shares come only with a trace window,
// one per batch of the window.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

TEST(CriticalPathCli, BatchSharesComeWithATraceWindowOnly) {
  const TempDir dir("scalempa-critical-path");
  const std::vector<std::string> run{"run", config("drone"), "--set", "workload.tasks=1",
                                     "--no-wall-time"};
  auto with = run;
  for (const char* a : {"--report", "w.json", "--trace", "t.json", "--trace-window", "0:3-7"})
    with.push_back(a);
  auto without = run;
  for (const char* a : {"--report", "o.json", "--trace", "u.json"}) without.push_back(a);
  const ProcResult a = scalempa(with, 60, dir.path().string());
  const ProcResult b = scalempa(without, 60, dir.path().string());
  ASSERT_EQ(a.exit_code, 0) << a.describe();
  ASSERT_EQ(b.exit_code, 0) << b.describe();
  EXPECT_NE(a.out.find("critical path:"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("latency-critical"), std::string::npos) << a.out;
  const auto w = nlohmann::json::parse(slurp(dir.path() / "w.json"));
  const auto o = nlohmann::json::parse(slurp(dir.path() / "o.json"));
  std::int64_t sum = 0;
  for (const auto& e : w["critical_path"]["stack"]) sum += e["cycles"].get<std::int64_t>();
  EXPECT_EQ(sum, w["bounds"]["simulated_cycles"].get<std::int64_t>());
  ASSERT_TRUE(w["critical_path"].contains("batches"));
  std::vector<std::int64_t> batches;
  for (const auto& r : w["critical_path"]["batches"]) batches.push_back(r["batch"]);
  EXPECT_EQ(batches, (std::vector<std::int64_t>{3, 4, 5, 6, 7}));
  EXPECT_FALSE(o["critical_path"].contains("batches"));
  // The rest of the report does not depend on the window.
  auto w_rest = w;
  w_rest["critical_path"].erase("batches");
  EXPECT_EQ(w_rest, o);
}

}  // namespace
}  // namespace scalempa
