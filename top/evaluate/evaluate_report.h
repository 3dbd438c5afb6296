#pragma once
// The evaluation against the paper: every number the paper states (Sec. V: latency per robot, p99
// iteration latency, area, power and their breakdown, the speed-ups over the CPU, the grid
// planner's work reduction, the ablation factors, the multi-resolution reduction, the hash-grid
// statistics, the design-space optima) beside ours, each marked within tolerance or not.
//
// Tolerances, stated once in the report: a latency, a speed-up over the CPU, a memory size or a
// probe depth within a factor of 2; area, power, multipliers, adders, SRAM and the ablation's
// factors within 20%; a share or rate within 5 percentage points or a quarter of the paper's
// value, whichever is more; a range is met when ours lies inside the paper's range widened by the
// same rule at both ends; an optimum is met when ours is the paper's choice. A number we could not
// measure (its part did not run) is marked "not run".
#include <string>

#include <nlohmann/json.hpp>

namespace scalempa {

// Adds "paper_comparison" (section, quantity, paper, ours, within: true/false/null, note) to an
// evaluate.json (evaluate_summary.h).
void compare_with_paper(nlohmann::ordered_json& evaluation);

// DIR/report.md: the comparison, then the tables behind it, per part.
std::string evaluation_report_markdown(const nlohmann::ordered_json& evaluation);

}  // namespace scalempa
