// The nn-exactness study's ledger row: its verdict follows the pooled exactness and the misses'
// distance increase (the paper's Table II figure) of the first-ring and the ball search, read
// from evaluate.json rows built here, not from runs.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "top/evaluate/evaluate_study.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

const EvalStudy& nn_study() {
  for (const EvalStudy& s : evaluation_studies())
    if (s.name == "nn-exactness") return s;
  throw std::logic_error("no nn-exactness study");
}

Json row(const char* search, const char* robot, long long checked, double rate, double misses) {
  return {{"search", search},
          {"robot", robot},
          {"setting", "x"},
          {"queries_checked", checked},
          {"queries_exact", static_cast<long long>(checked * rate + 0.5)},
          {"nn_exact_match_rate", rate},
          {"nn_distance_increase", (1 - rate) * misses},
          {"nn_mismatch_increase", misses}};
}

std::string verdict(const Json& rows) {
  Json e;
  e["nn_exactness"] = rows;
  std::vector<Claim> out;
  nn_study().claims(e, out);
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? "" : out.front().verdict;
}

TEST(NnExactnessStudy, ItsPartsAreTheRingAndTheBallSearch) {
  const std::vector<EvalPart> parts =
      nn_study().parts({{"drone", 160, 40, "160/40", "tasks/drone-160/40.json", true}}, "configs");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "nn-exactness");
  EXPECT_EQ(parts[1].name, "nn-exactness-ball");
}

TEST(NnExactnessStudy, VerdictFollowsExactnessAndTheMissesIncrease) {
  // The first ring far from the paper, the ball search at it: holds when the search is ball.
  const std::string ball_holds = verdict(Json::array(
      {row("ring", "drone", 10000, 0.73, 0.14), row("ball", "drone", 10000, 0.93, 0.011)}));
  EXPECT_EQ(ball_holds.rfind("holds when node_grid.nn_search is ball", 0), 0u) << ball_holds;
  // The ball search exact enough but its misses far: not reproduced, and it says why.
  const std::string far = verdict(Json::array(
      {row("ring", "drone", 10000, 0.73, 0.14), row("ball", "drone", 10000, 0.96, 0.09)}));
  EXPECT_EQ(far.rfind("not reproduced", 0), 0u) << far;
  EXPECT_NE(far.find("the far ones"), std::string::npos) << far;
  // The first ring at the paper: reproduced.
  const std::string ring = verdict(Json::array({row("ring", "drone", 10000, 0.925, 0.012)}));
  EXPECT_EQ(ring.rfind("reproduced", 0), 0u) << ring;
}

}  // namespace
}  // namespace scalempa
