#pragma once
// Reading numbers out of point reports (a `run` or `plan` report's JSON) for evaluate.json: every
// part and study gathers its rows with these, so a missing or failed point reads as null.
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/planning/plan_stats.h"
#include "top/report/report_compare.h"

namespace scalempa {

// The number (or boolean) at `path` in `j`, or null.
nlohmann::ordered_json at(const nlohmann::ordered_json& j, std::initializer_list<const char*> path);

// The planning statistic `d` in the report's `stats` (`field`: of a distribution's summary), as
// its declaration places it, or null.
nlohmann::ordered_json stat_at(const nlohmann::ordered_json& r, const StatDecl<PlanStats>& d,
                               const char* field = nullptr);
const StatTable<PlanStats>& plan_stats();

// j as a number, or `otherwise` when it is not one (null: not run).
double number_or(const nlohmann::ordered_json& j, double otherwise);

// The robot's DOF from the report's resolved config: a drone translates (3), an arm has a joint
// each; 0 without a report.
int dof_of(const nlohmann::ordered_json& report);

// The report's work as bench-planners counts it: a full SAT test's multiplies per SAT test and
// D per distance evaluation, over all its tasks; null without the counts.
nlohmann::ordered_json work_count(const nlohmann::ordered_json& report);

// The mean of tasks[i][field] over the tasks that have it as a number, or null.
nlohmann::ordered_json task_mean(const nlohmann::ordered_json& report, const char* field);

// a / b, or null when either is not a number or b is 0.
nlohmann::ordered_json ratio(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b);

// B against A, paired task by task (report_compare.h), or nothing when either did not run or they
// are not reports of the same tasks.
std::optional<ReportComparison> paired(const nlohmann::ordered_json& a,
                                       const nlohmann::ordered_json& b);

// The geometric-mean ratio of `measure` times `scale` (null without one), its 95% interval, and
// the tasks both solved.
nlohmann::ordered_json geomean(const std::optional<ReportComparison>& c, const char* measure,
                               double scale = 1);
nlohmann::ordered_json ci95(const std::optional<ReportComparison>& c, const char* measure,
                            double scale = 1);
nlohmann::ordered_json both_solved(const std::optional<ReportComparison>& c);

// B against A over several pairs of reports of the same tasks (one per setting or robot), pooled
// task by task: the geometric mean of the per-task ratio of B's `measure_b` over A's `measure`
// (task fields, e.g. latency_ms; `measure_b` empty: the same), divided by the task's iterations
// with `per_iteration`, over every task both solved, with its 95% bootstrap interval. A pair
// that did not run, or is not of the same tasks, is left out.
using ReportPair = std::pair<nlohmann::ordered_json, nlohmann::ordered_json>;
PairedRatio pooled_ratio(const std::vector<ReportPair>& pairs, const std::string& measure,
                         const std::string& measure_b = "", bool per_iteration = false);

// A ratio as the ledger prints it: "1.23x [1.10, 1.38], n 17", or "not run".
std::string ratio_claim_text(const PairedRatio& r, const std::string& unit = "x");

}  // namespace scalempa
