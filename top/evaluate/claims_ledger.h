#pragma once
// The claims ledger: every central claim of the paper with its number, ours at the default
// design and the verdict ("reproduced", "holds when ...", "not reproduced: ..."), written by
// `evaluate` to DIR/claims.md from evaluate.json (never by hand; docs/results/evaluation/claims.md
// is a copy made by scripts/update_docs.sh). The claims on the paper's own parts come from
// claims_paper.cpp, the rest from the studies (evaluate_study.h). A claim whose sweep did not run
// reads "not run".
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "top/evaluate/evaluate_study.h"

namespace scalempa {

// The claims on the paper's own parts (accelerator, prior designs, CPU planners, ablation,
// design-space sweeps).
void paper_part_claims(const nlohmann::ordered_json& evaluation, std::vector<Claim>& out);

// A factor (a speed-up) is met within 20%, the report's tolerance for factors.
inline constexpr double kFactorTolerance = 0.2;

// A factor `paper` (a speed-up) against ours, `g` with interval [lo, hi] over n tasks: empty when
// ours reproduces it (the interval meets it within 20%, the report's tolerance for factors, and
// is narrow enough to say so: within a factor of 2 of it), else why not, in words.
std::string factor_shortfall(double g, double lo, double hi, int n, double paper);

// Every claim: the paper parts' and each study's, in the studies' order.
std::vector<Claim> evaluation_claims(const nlohmann::ordered_json& evaluation);

// evaluate.json's `claims`: [{claim, paper, ours, verdict, evidence}].
nlohmann::ordered_json claims_json(const std::vector<Claim>& claims);

// DIR/claims.md.
std::string claims_markdown(const std::vector<Claim>& claims, int tasks_per_setting);

}  // namespace scalempa
