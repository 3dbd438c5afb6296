#pragma once
// The `power` study (study_power.cpp): the paper's design point (configs/arch/scalempa-paper.yaml)
// on each robot's middle setting: area, mean power and SRAM against the paper's 0.88 mm^2,
// 89.09 mW and 202 KB (Sec. V-B), the per-module area and power shares beside the paper's, and
// for every share more than 5 points off the measured reason, computed from the reports'
// activity counts and inventories. Declared here for the tests.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "top/evaluate/evaluate_plan.h"

namespace scalempa {

// The paper's figures at its design point (Sec. V-B).
struct PaperModuleShare {
  const char* module;  // the run report's module name
  double area, power;  // fractions of the total
};
const std::vector<PaperModuleShare>& paper_module_shares();
inline constexpr double kPaperAreaMm2 = 0.88, kPaperPowerMw = 89.09, kPaperSramKb = 202;
inline constexpr double kPaperMultipliers = 486, kPaperAdders = 562, kPaperComputeShare = 0.3309;
inline constexpr double kShareTolerance = 0.05;  // 5 points
inline constexpr double kTotalTolerance = 0.10;  // 10%

// evaluate.json's `power` section from the point reports (one per robot, null where a point did
// not run) and their rows.
nlohmann::ordered_json summarize_power_point(const std::vector<EvalRow>& rows,
                                             const std::vector<nlohmann::ordered_json>& reports);

}  // namespace scalempa
