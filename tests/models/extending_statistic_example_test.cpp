// docs/extending/statistic.md, built and run: a statistic declared once (name, unit, merge rule,
// description) is counted, and appears in the JSON, merges by its rule, and shows in the CSV and
// the text. The in-tree tables (PlanStats::table(), plumbing/timed_stats.cpp) are static lists;
// this test declares its statistics the same way on a stats set of its own, and checks that the
// in-tree PlanStats table works through the same mechanism.
#include <gtest/gtest.h>

#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "models/planning/plan_stats.h"
#include "models/util/stat_table.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

// A test-local stats set, as a part would count it: hash lookups of a cache, its peak load, the
// chain length per lookup, and a rare event reported only when it happened.
struct CacheStats {
  std::int64_t lookups = 0;
  std::int64_t hits = 0;
  double peak_load = 0;
  IntDistribution chain_length;
  std::int64_t evictions = 0;

  static const StatTable<CacheStats>& table();
};

bool evicted(const CacheStats& s) {
  return s.evictions > 0;
}

// The declarations: one row per statistic.
const StatTable<CacheStats>& CacheStats::table() {
  using D = StatDecl<CacheStats>;
  using S = CacheStats;
  static const StatTable<CacheStats> t({
      D("lookups", "lookups", StatMerge::kSum, &S::lookups, "hash lookups"),
      D("hits", "lookups", StatMerge::kSum, &S::hits, "lookups that found their key")
          .shown(StatShown::kCsvOnly),
      D(
          "hit_rate", "ratio", StatMerge::kDerived,
          +[](const S& s) { return s.lookups ? double(s.hits) / double(s.lookups) : 0.0; },
          "hits of all lookups"),
      D("peak_load", "ratio", StatMerge::kMax, &S::peak_load, "occupied / entries at the peak"),
      D("chain_length", "entries", StatMerge::kDistribution, &S::chain_length,
        "entries read per lookup"),
      D("evictions", "entries", StatMerge::kSum, &S::evictions, "entries evicted").when(evicted),
  });
  return t;
}

// The code that counts: one task's lookups.
CacheStats count_task(int lookups, int hits, double load, int chain) {
  CacheStats s;
  for (int i = 0; i < lookups; ++i) {
    ++s.lookups;
    if (i < hits) ++s.hits;
    s.chain_length.add(chain);
  }
  s.peak_load = load;
  return s;
}

TEST(ExtendingStatistic, DeclaredStatisticAppearsInJsonInTableOrder) {
  const CacheStats s = count_task(4, 3, 0.5, 2);
  const Json j = CacheStats::table().to_json(s);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  // hits is CSV-only, evictions did not happen: both left out.
  EXPECT_EQ(keys, (std::vector<std::string>{"lookups", "hit_rate", "peak_load", "chain_length"}));
  EXPECT_EQ(j["lookups"], 4);
  EXPECT_DOUBLE_EQ(j["hit_rate"].get<double>(), 0.75);
  EXPECT_EQ(j["chain_length"]["count"], 4);
  EXPECT_EQ(j["chain_length"]["max"], 2);

  CacheStats e = s;
  e.evictions = 2;
  EXPECT_EQ(CacheStats::table().to_json(e)["evictions"], 2);
}

TEST(ExtendingStatistic, MergesByEachStatisticsRule) {
  CacheStats a = count_task(4, 3, 0.5, 2);
  const CacheStats b = count_task(6, 1, 0.25, 5);
  CacheStats::table().merge(a, b);
  EXPECT_EQ(a.lookups, 10);               // sum
  EXPECT_EQ(a.hits, 4);                   // sum
  EXPECT_DOUBLE_EQ(a.peak_load, 0.5);     // max
  EXPECT_EQ(a.chain_length.count(), 10);  // distribution: samples pooled
  EXPECT_EQ(a.chain_length.max(), 5);
  EXPECT_DOUBLE_EQ(a.chain_length.mean(), (4 * 2 + 6 * 5) / 10.0);
  // The derived rate is of the merged counts, not a mean of the rates.
  EXPECT_DOUBLE_EQ(CacheStats::table().to_json(a)["hit_rate"].get<double>(), 0.4);
}

TEST(ExtendingStatistic, CsvHasAColumnPerStatisticWithItsUnit) {
  const StatTable<CacheStats>& t = CacheStats::table();
  EXPECT_EQ(t.csv_header({"task"}),
            "task,lookups (lookups),hits (lookups),hit_rate (ratio),peak_load (ratio),"
            "chain_length_mean (entries),chain_length_p99 (entries),evictions (entries)\n");
  // A statistic that did not run leaves its cell empty.
  EXPECT_EQ(t.csv_row(count_task(4, 3, 0.5, 2), {"7"}), "7,4,3,0.75,0.5,2.0,2.0,\n");
  CacheStats e = count_task(2, 2, 1.0, 1);
  e.evictions = 3;
  EXPECT_EQ(t.csv_row(e, {"8"}), "8,2,2,1.0,1.0,1.0,1.0,3\n");
}

TEST(ExtendingStatistic, TextLineNamesStatisticsAndIsLeftOutWhenOneDidNotRun) {
  const StatTable<CacheStats>& t = CacheStats::table();
  const std::string line =
      "  cache: {lookups} lookups, hit rate {hit_rate}, chain p99 "
      "{chain_length:p99}";
  std::ostringstream o;
  o << std::fixed << std::setprecision(3);
  EXPECT_TRUE(t.write_text(o, line, t.to_json(count_task(4, 3, 0.5, 2))));
  EXPECT_EQ(o.str(), "  cache: 4 lookups, hit rate 0.750, chain p99 2\n");

  std::ostringstream none;
  EXPECT_FALSE(t.write_text(none, "  evicted: {evictions}", t.to_json(count_task(1, 1, 0, 1))));
  EXPECT_EQ(none.str(), "");
  // A line naming an undeclared statistic is a bug, found by the first run that prints it.
  EXPECT_THROW(t.write_text(none, "{evictons}", Json::object()), std::logic_error);
}

TEST(ExtendingStatistic, ReaderFindsADeclarationByItsMember) {
  EXPECT_EQ(CacheStats::table().of(&CacheStats::peak_load).name, "peak_load");
  EXPECT_EQ(CacheStats::table().at("hit_rate").unit, "ratio");
  EXPECT_THROW(CacheStats::table().at("hitrate"), std::logic_error);
}

struct Bad {
  IntDistribution d;
  std::int64_t n = 0;
};

TEST(ExtendingStatistic, AMergeRuleThatDoesNotFitItsValueIsRejected) {
  using D = StatDecl<Bad>;
  EXPECT_THROW(StatTable<Bad>({D("d", "x", StatMerge::kSum, &Bad::d, "")}), std::logic_error);
  EXPECT_THROW(StatTable<Bad>({D("n", "x", StatMerge::kDistribution, &Bad::n, "")}),
               std::logic_error);
  EXPECT_THROW(StatTable<Bad>({D("n", "x", StatMerge::kSum, &Bad::n, ""),
                               D("n", "x", StatMerge::kMax, &Bad::n, "")}),
               std::logic_error);
}

// The in-tree planning statistics go through the same table: merge, JSON and text.
TEST(ExtendingStatistic, PlanStatsComeFromTheirDeclarations) {
  PlanStats a, b;
  a.sat_tests = 3;
  b.sat_tests = 4;
  a.load_factor = 0.5;
  b.load_factor = 0.25;
  a.nn_queries = 4;
  a.nn_hits = 1;
  b.nn_queries = 4;
  b.nn_hits = 3;
  a.merge(b);
  EXPECT_EQ(a.sat_tests, 7);
  EXPECT_DOUBLE_EQ(a.load_factor, 0.5);
  const Json j = a.to_json();
  EXPECT_DOUBLE_EQ(j.at("grid_hit_rate").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("memory_kb").at("hashed").get<double>(), 0);
  // Reported only when it ran.
  EXPECT_FALSE(j.contains("reexecution"));
  EXPECT_FALSE(j.contains("nn_exact_match_rate"));
  a.stale_checks = 1;
  EXPECT_TRUE(a.to_json().at("reexecution").contains("replay_rate"));
  // Every text line names declared statistics of the JSON.
  std::ostringstream o;
  for (const std::string& line : PlanStats::text_lines()) PlanStats::table().write_text(o, line, j);
  EXPECT_NE(o.str().find(" 7 SAT tests"), std::string::npos) << o.str();
  EXPECT_EQ(o.str().find("nearest neighbour"), std::string::npos) << o.str();
  EXPECT_EQ(PlanStats::table().of(&PlanStats::sat_tests).unit, "tests");
}

}  // namespace
}  // namespace scalempa
