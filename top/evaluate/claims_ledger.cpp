#include "top/evaluate/claims_ledger.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace scalempa {

std::string reproduced(const std::string& detail) {
  return detail.empty() ? "reproduced" : "reproduced: " + detail;
}

std::string holds_when(const std::string& condition) {
  return "holds when " + condition;
}

std::string not_reproduced(const std::string& cause) {
  return "not reproduced: " + cause;
}

std::string factor_shortfall(double g, double lo, double hi, int n, double paper) {
  auto text = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", x);
    return std::string(b);
  };
  if (std::isnan(lo) || std::isnan(hi)) return "ours has no interval";
  if (hi >= paper * (1 - kFactorTolerance) && lo <= paper * (1 + kFactorTolerance)) {
    if (lo >= paper / 2 && hi <= paper * 2) return "";
    return "the interval [" + text(lo) + ", " + text(hi) + "] (n " + std::to_string(n) +
           ") is too wide to tell";
  }
  return "ours is " + text(g) + "x [" + text(lo) + ", " + text(hi) + "]";
}

std::vector<Claim> evaluation_claims(const nlohmann::ordered_json& evaluation) {
  std::vector<Claim> out;
  paper_part_claims(evaluation, out);
  for (const EvalStudy& s : evaluation_studies())
    if (s.claims) s.claims(evaluation, out);
  return out;
}

nlohmann::ordered_json claims_json(const std::vector<Claim>& claims) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Claim& c : claims)
    out.push_back({{"claim", c.claim},
                   {"paper", c.paper},
                   {"ours", c.ours},
                   {"verdict", c.verdict},
                   {"evidence", c.evidence}});
  return out;
}

namespace {

// A table cell: pipes would end the cell early.
std::string escaped(std::string text) {
  for (std::size_t i = text.find('|'); i != std::string::npos; i = text.find('|', i + 2))
    text.replace(i, 1, "\\|");
  return text;
}

}  // namespace

std::string claims_markdown(const std::vector<Claim>& claims, int tasks_per_setting) {
  std::ostringstream md;
  md << "# The paper's central claims, each against the experiment behind it\n\n"
     << "Written by `scalempa evaluate` from its evaluate.json (" << tasks_per_setting
     << " certified tasks per setting). \"Ours\" is the default design unless the row says "
        "otherwise; every ratio is paired over the tasks both designs solved, a geometric mean "
        "with its 95% bootstrap interval and n. A verdict is \"reproduced\" when our number (its "
        "interval, where it has one) meets the paper's, \"holds when\" with the measured "
        "condition under which it does, or \"not reproduced\" with the measured cause.\n\n"
     << "| claim | paper | ours | verdict | evidence |\n| --- | --- | --- | --- | --- |\n";
  for (const Claim& c : claims)
    md << "| " << escaped(c.claim) << " | " << escaped(c.paper) << " | " << escaped(c.ours) << " | "
       << escaped(c.verdict) << " | " << escaped(c.evidence) << " |\n";
  return md.str();
}

}  // namespace scalempa
