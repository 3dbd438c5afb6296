#pragma once
// A study of `scalempa evaluate` beyond the paper's own parts (evaluate_plan.h): an experiment
// that says under which conditions one of the paper's claims holds. A study is its own file
// (top/evaluate/study_NAME.cpp) and one line in study_list.cpp, and brings
//   parts      the sweeps it runs (folders DIR/PART, each part named NAME or NAME-...), picked
//              together by `--parts NAME`;
//   summarize  its section of evaluate.json, read from those parts' point reports;
//   claims     the claims ledger's rows it backs (claims_ledger.h), read from evaluate.json;
//   markdown   its tables for DIR/report.md (optional), read from evaluate.json.
// A study's parts run after the paper's parts, in the order of study_list.cpp.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "top/evaluate/evaluate_plan.h"

namespace scalempa {

// One row of the claims ledger (docs/results/evaluation/claims.md): a central claim of the
// paper, its number, ours at the default design (paired, with its interval and n), the verdict
// and the sweep behind it.
struct Claim {
  std::string claim;     // "speed-up over MOPED (4.7-44.4x)"
  std::string paper;     // "4.7 – 44.4x"
  std::string ours;      // "1.82x [1.52, 2.13], n 20 (drone 160/40)"
  std::string verdict;   // one of the three forms below, then the measured condition or cause
  std::string evidence;  // the part(s) and evaluate.json section behind it
};

// The verdict's three forms: the paper's number is met by ours (its interval, where it has one);
// it is met under the measured condition; it is not met, for the measured cause.
std::string reproduced(const std::string& detail = "");
std::string holds_when(const std::string& condition);
std::string not_reproduced(const std::string& cause);

struct EvalStudy {
  std::string name;
  std::function<std::vector<EvalPart>(const std::vector<EvalSetting>& settings,
                                      const std::string& configs)>
      parts;
  // `parts`: this study's parts that ran in this evaluation (a subset by --robots); adds its
  // section(s) to `evaluation`.
  std::function<void(const std::string& dir, const std::vector<EvalPart>& parts,
                     nlohmann::ordered_json& evaluation)>
      summarize;
  std::function<void(const nlohmann::ordered_json& evaluation, std::vector<Claim>& out)> claims;
  std::function<std::string(const nlohmann::ordered_json& evaluation)> markdown;
};

// Every study, in the order they run (study_list.cpp).
const std::vector<EvalStudy>& evaluation_studies();

}  // namespace scalempa
