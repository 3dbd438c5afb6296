// What bench-resources' marks promise, on the default drone (its runs are child processes:
// SystemC elaborates once per process): halving a resource the baseline calls neither binding
// nor latency-critical changes cycles by under 5%, and doubling the resource of the critical
// path's top entry cuts cycles by at least half that entry's share of the stack. On the
// ViperX 300 the one resource that breaks the first rule is one more than half used, whose
// halving the throughput bounds (not the path) predict.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

nlohmann::json bench(const std::string& robot, int tasks) {
  const TempDir dir("scalempa-latency-rule");
  const ProcResult r = scalempa({"bench-resources", config(robot), "--tasks", std::to_string(tasks),
                                 "--no-certify", "-j", "2", "--json", dir.str("b.json")},
                                600);
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  if (r.exit_code != 0) return nullptr;
  return nlohmann::json::parse(slurp(dir.path() / "b.json"));
}

TEST(LatencyCriticalRule, HalvingAnUnmarkedResourceHardlyMovesTheDrone) {
  const nlohmann::json b = bench("drone", 3);
  ASSERT_FALSE(b.is_null());
  EXPECT_TRUE(b["rule_broken_by"].empty()) << b["rule_broken_by"].dump();
  int unmarked = 0, marked = 0;
  for (const auto& r : b["resources"]) {
    const bool free = r["binding_mark"] == "no" && !r["latency_critical"].get<bool>();
    (free ? unmarked : marked) += 1;
    if (!free || r["half"]["value"] == r["value"]) continue;
    const auto& geomean = r["half"]["paired"]["ratios"]["cycles"]["geomean"];
    ASSERT_TRUE(geomean.is_number()) << r["resource"];
    const double ratio = geomean.get<double>();
    EXPECT_LT(std::abs(ratio - 1), 0.05) << r["resource"];
  }
  // The marks discriminate: some resources are marked, most are not.
  EXPECT_GT(marked, 0);
  EXPECT_GT(unmarked, marked);
  // The stack's prediction for its top entry holds.
  ASSERT_FALSE(b["top_entry"].is_null());
  EXPECT_TRUE(b["top_entry"]["holds"].get<bool>()) << b["top_entry"].dump();
  EXPECT_GE(b["top_entry"]["cut"].get<double>(), b["top_entry"]["share"].get<double>() / 2);
}

TEST(LatencyCriticalRule, ViperXBreaksItOnlyWhereHalvingExceedsThroughput) {
  const nlohmann::json b = bench("viperx300", 2);
  ASSERT_FALSE(b.is_null());
  for (const auto& r : b["resources"]) {
    const bool free = r["binding_mark"] == "no" && !r["latency_critical"].get<bool>();
    if (!free || r["half"]["value"] == r["value"]) continue;
    const auto& geomean = r["half"]["paired"]["ratios"]["cycles"]["geomean"];
    ASSERT_TRUE(geomean.is_number()) << r["resource"];
    const double ratio = geomean.get<double>();
    if (std::abs(ratio - 1) >= 0.05)
      EXPECT_GT(r["used_share"].get<double>(), 0.5) << r["resource"] << " " << ratio;
  }
}

}  // namespace
}  // namespace scalempa
