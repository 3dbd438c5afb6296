// The study behind the paper's "the grid's x_nearest matches the exact nearest neighbour in
// 92.5% of queries, and the mismatches increase the distance by 1.2% on average" (Sec. III-B):
// the software grid planner (`plan --planner grid`, which plans what `run` plans) with
// --nn-check, which computes every query's exact nearest node on the side, on every setting,
// with the default search (the paper's first ring) and with the ball search after it
// (nn-exactness-ball: node_grid.nn_search ball at its default cells, the condition the ledger
// can name).
#include <cmath>
#include <sstream>

#include "models/stats/paired_stats.h"
#include "top/evaluate/claims_ledger.h"
#include "top/evaluate/evaluate_summary.h"
#include "top/evaluate/markdown_table.h"
#include "top/evaluate/report_fields.h"
#include "top/report/paper_nn_exactness.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

constexpr double kPaperExact = kPaperNnExactnessOverall.exact_match_rate;
constexpr double kPaperIncrease = kPaperNnExactnessOverall.mismatch_increase;
// A rate is met within 5 points or a quarter of the paper's value (the report's share rule).
constexpr double kRatePoints = 0.05;

std::vector<EvalPart> nn_parts(const std::vector<EvalSetting>& settings,
                               const std::string& configs) {
  EvalPart part = zipped_part("nn-exactness", settings, configs, {}, false, "plan", "grid");
  part.spec.flags = {"--nn-check"};
  EvalPart ball =
      zipped_part("nn-exactness-ball", settings, configs,
                  single_key("planner.node_grid.nn_search", {"ball"}), false, "plan", "grid");
  ball.spec.flags = {"--nn-check"};
  return {part, ball};
}

void summarize_nn(const std::string& dir, const std::vector<EvalPart>& parts, Json& e) {
  Json rows = Json::array();
  for (const EvalPart& part : parts) {
    const std::vector<Json> reports = part_reports(dir, part);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      const Json& r = reports[i];
      Json o{{"search", part.name == "nn-exactness" ? "ring" : "ball"},
             {"robot", part.rows[i].robot},
             {"setting", part.rows[i].setting}};
      // --nn-check checks every nearest query; the counts are CSV-only statistics, the rate is
      // in the report.
      const Json queries = stat_at(r, plan_stats().of(&PlanStats::nn_queries));
      const Json rate = stat_at(r, plan_stats().at("nn_exact_match_rate"));
      o["queries_checked"] = queries;
      o["queries_exact"] = queries.is_number() && rate.is_number()
                               ? Json(std::llround(queries.get<double>() * rate.get<double>()))
                               : Json(nullptr);
      o["nn_exact_match_rate"] = rate;
      o["nn_distance_increase"] = stat_at(r, plan_stats().at("nn_distance_increase"));
      // The paper's figure: the mean increase over the queries that missed (none: 0).
      const Json misses = stat_at(r, plan_stats().at("nn_mismatch_increase"));
      o["nn_mismatch_increase"] = misses.is_number()                            ? misses
                                  : rate.is_number() && rate.get<double>() == 1 ? Json(0.0)
                                                                                : Json(nullptr);
      o["grid_hit_rate"] = stat_at(r, plan_stats().at("grid_hit_rate"));
      rows.push_back(o);
    }
  }
  e["nn_exactness"] = rows;
}

// Exact matches over the queries checked, the query-weighted mean distance increase and the
// miss-weighted mean increase of the misses, over the rows `match` picks.
struct Pooled {
  SuccessRate exact;
  double increase = NAN;
  double mismatch = NAN;
};
template <class Match>
Pooled pool(const Json& rows, Match match) {
  long long checked = 0, exact = 0, missed = 0;
  double increase = 0, mismatch = 0;
  for (const Json& r : rows) {
    if (!match(r) || !r["queries_checked"].is_number() || !r["queries_exact"].is_number()) continue;
    const long long c = r["queries_checked"].get<long long>();
    const long long m = c - r["queries_exact"].get<long long>();
    checked += c;
    exact += c - m;
    if (r["nn_distance_increase"].is_number())
      increase += c * r["nn_distance_increase"].get<double>();
    if (m > 0 && r.value("nn_mismatch_increase", Json()).is_number()) {
      missed += m;
      mismatch += m * r["nn_mismatch_increase"].get<double>();
    }
  }
  Pooled p;
  p.exact = wilson95(static_cast<int>(exact), static_cast<int>(checked));
  p.increase = checked > 0 ? increase / static_cast<double>(checked) : NAN;
  p.mismatch = missed > 0 ? mismatch / static_cast<double>(missed) : exact == checked ? 0 : NAN;
  return p;
}

std::string pooled_text(const Pooled& p) {
  std::ostringstream t;
  t << num(100 * p.exact.rate) << "% exact [" << num(100 * p.exact.ci95.lo) << ", "
    << num(100 * p.exact.ci95.hi) << "] of " << p.exact.trials << " queries, misses +"
    << num(100 * p.mismatch, 2) << "% (+" << num(100 * p.increase, 2) << "% over all)";
  return t.str();
}

bool exact_enough(const Pooled& p) {
  const double band = std::max(kRatePoints, kPaperExact / 4);
  return p.exact.trials > 0 && p.exact.ci95.hi >= kPaperExact - band &&
         p.exact.ci95.lo <= kPaperExact + band;
}
// The paper's increase is over the misses (Table II's text).
bool meets(const Pooled& p) {
  return exact_enough(p) && p.mismatch <= kPaperIncrease * 1.25;
}

bool of_search(const Json& r, const char* search) {
  return r.value("search", std::string("ring")) == search;
}

void nn_claims(const Json& e, std::vector<Claim>& out) {
  Claim c;
  c.claim = "the grid's nearest neighbour is the exact one in 92.5% of queries, +1.2% distance";
  c.paper = "92.5% exact, mismatches +1.2% distance";
  c.evidence =
      "nn-exactness, nn-exactness-ball (plan --planner grid --nn-check); evaluate.json "
      "nn_exactness";
  if (!e.contains("nn_exactness") || e["nn_exactness"].empty()) {
    c.ours = c.verdict = "not run";
    out.push_back(c);
    return;
  }
  const Json& rows = e["nn_exactness"];
  const Pooled ring = pool(rows, [](const Json& r) { return of_search(r, "ring"); });
  const Pooled ball = pool(rows, [](const Json& r) { return of_search(r, "ball"); });
  c.ours = pooled_text(ring) + " (every setting, the first ring)";
  const std::string ball_text =
      ball.exact.trials > 0 ? "; the ball search: " + pooled_text(ball) : std::string();
  if (meets(ring)) {
    c.verdict = reproduced("every setting pooled");
  } else if (ball.exact.trials > 0 && meets(ball)) {
    c.verdict = holds_when("node_grid.nn_search is ball (" + pooled_text(ball) + ")");
  } else {
    std::string met, missed;  // "; robot: ..." per robot
    for (const char* robot : {"drone", "viperx300", "rozum", "baxter"}) {
      const Pooled p = pool(
          rows, [robot](const Json& r) { return of_search(r, "ring") && r["robot"] == robot; });
      if (p.exact.trials > 0)
        (meets(p) ? met : missed) += std::string("; ") + robot + ": " + pooled_text(p);
    }
    if (!met.empty())
      c.verdict = holds_when("the robot is " + met.substr(2));
    else
      c.verdict = not_reproduced(
          "a nearest query returns the nearest node of the first non-empty cells, which need "
          "not hold the exact nearest (" +
          missed.substr(2) + ")" + ball_text +
          (ball.exact.trials > 0 && exact_enough(ball)
               ? ": exact enough, but its remaining misses are the far ones"
               : ""));
  }
  out.push_back(c);
}

std::string nn_markdown(const Json& e) {
  return "## Nearest-neighbour exactness of the grid search\n\n" +
         markdown_table(e.value("nn_exactness", Json()),
                        {"search", "robot", "setting", "queries_checked", "nn_exact_match_rate",
                         "nn_distance_increase", "nn_mismatch_increase", "grid_hit_rate"});
}

}  // namespace

EvalStudy nn_exactness_study() {
  return {"nn-exactness", nn_parts, summarize_nn, nn_claims, nn_markdown};
}

}  // namespace scalempa
