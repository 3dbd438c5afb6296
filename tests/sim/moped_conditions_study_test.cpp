// The study moped-conditions (top/evaluate/study_moped_conditions.cpp): its parts cover the
// settings where the tree grows large, each condition with ScaleMPA's reference on the same
// tasks; its ledger verdict follows from the rows' intervals, and a row whose solved tasks ended
// with a memory full is no evidence.
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "top/evaluate/evaluate_study.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

const EvalStudy& study() {
  for (const EvalStudy& s : evaluation_studies())
    if (s.name == "moped-conditions") return s;
  throw std::logic_error("no study moped-conditions");
}

Json row(const std::string& condition, double speedup, double lo, double hi, int full = 0) {
  return Json{{"robot", "drone"},  {"setting", "160/40"},      {"condition", condition},
              {"budget", nullptr}, {"speedup", speedup},       {"speedup_ci95", {lo, hi}},
              {"both_solved", 3},  {"memory_full_tasks", full}};
}

std::vector<Claim> claims_of(const Json& rows) {
  Json e = Json::object();
  e["moped_conditions"] = rows;
  std::vector<Claim> out;
  study().claims(e, out);
  return out;
}

TEST(MopedConditionsStudy, PartsPairEachConditionWithScaleMpaOnTheLargeTreeSettings) {
  const std::vector<EvalSetting> settings = evaluation_settings({"drone", "viperx300"}, "/tmp/x");
  const std::vector<EvalPart> parts = study().parts(settings, "/configs");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "moped-conditions");
  EXPECT_EQ(parts[1].name, "moped-conditions-tree");
  std::set<std::string> settings_run, conditions;
  for (const EvalRow& r : parts[0].rows) {
    settings_run.insert(r.robot + " " + r.setting);
    conditions.insert(r.value);
  }
  EXPECT_EQ(settings_run, (std::set<std::string>{"drone 160/40", "drone 640/160", "viperx300 15"}));
  EXPECT_TRUE(conditions.count("scalempa"));
  EXPECT_TRUE(conditions.count("exact/on-chip"));
  EXPECT_TRUE(conditions.count("approx/on-chip"));
  EXPECT_EQ(parts[0].rows.size(), settings_run.size() * conditions.size());
  // The tree part: each budget has its reference.
  int references = 0;
  for (const EvalRow& r : parts[1].rows) references += r.value.rfind("scalempa@", 0) == 0;
  EXPECT_EQ(references, 3);
}

TEST(MopedConditionsStudy, VerdictHoldsOnlyWhenAnIntervalReachesThePapersLowEnd) {
  const std::vector<Claim> below =
      claims_of(Json::array({row("approx/on-chip", 2.0, 1.6, 2.2), row("x", 5.0, 4.5, 5.5)}));
  ASSERT_EQ(below.size(), 1u);
  EXPECT_EQ(below[0].verdict.rfind("not reproduced: ", 0), 0u) << below[0].verdict;
  EXPECT_NE(below[0].verdict.find("MOPED-like x"), std::string::npos) << below[0].verdict;
  EXPECT_NE(below[0].ours.find("approx/on-chip"), std::string::npos) << below[0].ours;

  const std::vector<Claim> above =
      claims_of(Json::array({row("approx/on-chip", 2.0, 1.6, 2.2), row("y", 8.0, 4.8, 9.0)}));
  EXPECT_EQ(above[0].verdict.rfind("holds when MOPED-like y", 0), 0u) << above[0].verdict;
}

TEST(MopedConditionsStudy, ARowWithAMemoryFullTaskIsNoEvidence) {
  const std::vector<Claim> c =
      claims_of(Json::array({row("approx/on-chip", 2.0, 1.6, 2.2), row("z", 9.0, 8.0, 10.0, 1)}));
  EXPECT_EQ(c[0].verdict.rfind("not reproduced: ", 0), 0u) << c[0].verdict;
  EXPECT_EQ(c[0].verdict.find("MOPED-like z"), std::string::npos) << c[0].verdict;
}

TEST(MopedConditionsStudy, NotRunWithoutRows) {
  const std::vector<Claim> c = claims_of(Json::array());
  EXPECT_EQ(c[0].verdict, "not run");
}

}  // namespace
}  // namespace scalempa
