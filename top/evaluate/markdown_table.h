#pragma once
// Numbers and tables of evaluate.json rows in the evaluation's markdown (report.md, claims.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace scalempa {

// x to `digits` significant digits; "—" for NaN.
std::string num(double x, int digits = 3);

// A number, "on"/"off", a string, a 95% interval "[lo, hi]", or "—".
std::string cell(const nlohmann::ordered_json& j, int digits = 3);

// The rows' `fields` as a markdown table (the first two columns left-aligned), or "(not run)".
std::string markdown_table(const nlohmann::ordered_json& rows,
                           const std::vector<std::string>& fields);

}  // namespace scalempa
