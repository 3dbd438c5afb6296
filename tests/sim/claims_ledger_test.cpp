// The claims ledger's verdicts follow from evaluate.json's numbers and intervals: the same claim
// reads "reproduced", "holds when ..." or "not reproduced: ..." as the measured numbers change,
// and the causes it names are the measured ones (the Amdahl bound of a module's share of the
// baseline's critical path). Pooled ratios pool tasks over several settings.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "top/evaluate/claims_ledger.h"
#include "top/evaluate/report_fields.h"
#include "top/sweep/sweep_points.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

const Claim& find_claim(const std::vector<Claim>& claims, const std::string& start) {
  for (const Claim& c : claims)
    if (c.claim.rfind(start, 0) == 0) return c;
  throw std::runtime_error("no claim " + start);
}

Json t3_evaluation(double lo, double hi, double best_lo) {
  Json e;
  e["t3_conditions"] = Json::array({{{"robot", "drone"},
                                     {"setting", "160/40"},
                                     {"config", "baseline"},
                                     {"obstacles_study", false},
                                     {"sat_tests_per_motion", 400.0},
                                     {"collision_check_path_share", 0.8}},
                                    {{"robot", "drone"},
                                     {"setting", "160/40"},
                                     {"config", "T3"},
                                     {"obstacles_study", false},
                                     {"sat_tests_per_motion", 2.0},
                                     {"collision_check_path_share", 0.1}}});
  e["t3_conditions_pooled"] = Json::array({{{"group", "all settings"},
                                            {"speedup", (lo + hi) / 2},
                                            {"speedup_ci95", {lo, hi}},
                                            {"n", 20}},
                                           {{"group", "obstacles 30 x2"},
                                            {"speedup", best_lo + 1},
                                            {"speedup_ci95", {best_lo, best_lo + 2}},
                                            {"n", 6}}});
  return e;
}

TEST(ClaimsLedger, T3VerdictFollowsTheIntervals) {
  const auto verdict = [](double lo, double hi, double best_lo) {
    return find_claim(evaluation_claims(t3_evaluation(lo, hi, best_lo)), "T3,").verdict;
  };
  EXPECT_EQ(verdict(6.5, 8.0, 1.0).rfind("reproduced", 0), 0u);
  const std::string holds = verdict(2.0, 3.0, 6.5);
  EXPECT_EQ(holds.rfind("holds when", 0), 0u) << holds;
  EXPECT_NE(holds.find("obstacles 30 x2"), std::string::npos) << holds;
  const std::string missed = verdict(2.0, 3.0, 2.5);
  EXPECT_EQ(missed.rfind("not reproduced", 0), 0u) << missed;
  // The cause is measured: collision check's 80% of the baseline's path allows at most 5x.
  EXPECT_NE(missed.find("at most 5x"), std::string::npos) << missed;
  EXPECT_NE(missed.find("400 to 2"), std::string::npos) << missed;
}

TEST(ClaimsLedger, AblationShortfallNamesWhatCapsIt) {
  Json e;
  e["pooled"]["ablation_T2"] = {{"geomean", 1.02}, {"ci95", {1.0, 1.03}}, {"n", 40}};
  e["ablation"] = Json::array(
      {{{"robot", "drone"}, {"config", "baseline"}, {"path_shares", {{"neighbor_search", 0.25}}}},
       {{"robot", "drone"},
        {"config", "T2"},
        {"speedup", 1.05},
        {"speedup_ci95", {1.01, 1.09}},
        {"speedup_per_iteration", 1.1},
        {"iterations_ratio", 0.95}}});
  const Claim c = find_claim(evaluation_claims(e), "T2,");
  EXPECT_EQ(c.verdict.rfind("not reproduced", 0), 0u) << c.verdict;
  EXPECT_NE(c.verdict.find("25% of the baseline's critical path"), std::string::npos) << c.verdict;
  EXPECT_NE(c.verdict.find("at most 1.33x"), std::string::npos) << c.verdict;
  e["pooled"]["ablation_T2"]["ci95"] = {1.2, 1.4};
  EXPECT_EQ(find_claim(evaluation_claims(e), "T2,").verdict.rfind("reproduced", 0), 0u);
}

TEST(ClaimsLedger, ADesignChoiceHoldsOnlyWhenEveryOtherValueIsWorseByItsInterval) {
  Json e;
  auto row = [](int n, double lo, double hi) {
    return Json{{"robot", "drone"},
                {"setting", "160/40"},
                {"parallelism", n},
                {"reference", 2},
                {"energy_ratio_to_reference", (lo + hi) / 2},
                {"energy_ratio_to_reference_ci95", {lo, hi}}};
  };
  e["dse_parallelism"] = Json::array({row(1, 1.1, 1.3), row(2, 1, 1), row(4, 1.05, 1.2)});
  EXPECT_EQ(find_claim(evaluation_claims(e), "N = 2").verdict.rfind("reproduced", 0), 0u);
  e["dse_parallelism"][2] = row(4, 0.8, 0.9);
  const std::string v = find_claim(evaluation_claims(e), "N = 2").verdict;
  EXPECT_EQ(v.rfind("not reproduced", 0), 0u) << v;
  EXPECT_NE(v.find("parallelism 4"), std::string::npos) << v;
  // Overlapping 1 is not "worse".
  e["dse_parallelism"][2] = row(4, 0.95, 1.1);
  EXPECT_EQ(find_claim(evaluation_claims(e), "N = 2").verdict.rfind("not reproduced", 0), 0u);
}

TEST(ClaimsLedger, NotRunWithoutItsSweep) {
  const std::vector<Claim> claims = evaluation_claims(Json::object());
  ASSERT_FALSE(claims.empty());
  for (const Claim& c : claims) EXPECT_EQ(c.verdict, "not run") << c.claim;
  const std::string md = claims_markdown(claims, 20);
  EXPECT_NE(md.find("| claim | paper | ours | verdict | evidence |"), std::string::npos);
}

Json report(const std::vector<double>& latencies, const std::vector<bool>& success) {
  Json r;
  r["format"] = "scalempa-report";
  r["workload"] = {{"robot", "drone"}};
  r["tasks"] = Json::array();
  for (std::size_t i = 0; i < latencies.size(); ++i)
    r["tasks"].push_back({{"id", i},
                          {"success", bool(success[i])},
                          {"latency_ms", latencies[i]},
                          {"iterations", 10}});
  return r;
}

TEST(PooledRatio, PoolsTheTasksBothSolvedOverEveryPair) {
  // Pair 1: ratios 2 and (a failure); pair 2: ratio 8. Pooled geometric mean: sqrt(2 * 8) = 4.
  const std::vector<ReportPair> pairs = {
      {report({1, 1}, {true, true}), report({2, 5}, {true, false})},
      {report({1}, {true}), report({8}, {true})}};
  const PairedRatio r = pooled_ratio(pairs, "latency_ms");
  ASSERT_TRUE(r.geomean);
  EXPECT_EQ(r.n, 2);
  EXPECT_NEAR(*r.geomean, 4.0, 1e-12);
  // Per iteration, both sides divide by 10: the same ratio.
  EXPECT_NEAR(*pooled_ratio(pairs, "latency_ms", "", true).geomean, 4.0, 1e-12);
  // Reports of different tasks are left out.
  Json other = report({1}, {true});
  other["workload"]["robot"] = "baxter";
  EXPECT_EQ(pooled_ratio({{other, report({8}, {true})}}, "latency_ms").n, 0);
}

TEST(SweepFlags, ReachTheChildAndItsKey) {
  SweepSpec spec;
  spec.base = std::string(SCALEMPA_CONFIGS) + "/drone.yaml";
  spec.command = "plan";
  spec.planner = "grid";
  spec.axes.push_back({"workload.tasks", {"1"}});
  const SweepPoint plain = expand(spec).at(0);
  spec.flags = {"--nn-check"};
  const SweepPoint flagged = expand(spec).at(0);
  EXPECT_NE(std::find(flagged.argv.begin(), flagged.argv.end(), "--nn-check"), flagged.argv.end());
  EXPECT_EQ(std::find(plain.argv.begin(), plain.argv.end(), "--nn-check"), plain.argv.end());
  EXPECT_NE(plain.key, flagged.key);
}

}  // namespace
}  // namespace scalempa

namespace scalempa {
namespace {

TEST(ClaimsLedger, AFactorIsReproducedOnlyByAnIntervalNarrowEnoughToSaySo) {
  EXPECT_EQ(factor_shortfall(1.5, 1.4, 1.7, 40, 1.6), "");
  EXPECT_NE(factor_shortfall(1.4, 0.7, 3.3, 6, 1.6).find("too wide"), std::string::npos);
  EXPECT_NE(factor_shortfall(1.0, 0.9, 1.1, 40, 1.6).find("ours is 1x"), std::string::npos);
  EXPECT_EQ(factor_shortfall(1.0, NAN, NAN, 0, 1.6), "ours has no interval");
}

}  // namespace
}  // namespace scalempa
