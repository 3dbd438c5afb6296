#include "top/evaluate/markdown_table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace scalempa {
using Json = nlohmann::ordered_json;

std::string num(double x, int digits) {
  if (std::isnan(x)) return "—";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

std::string cell(const Json& j, int digits) {
  if (j.is_number()) return num(j.get<double>(), digits);
  if (j.is_boolean()) return j.get<bool>() ? "on" : "off";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number())
    return "[" + num(j[0].get<double>(), digits) + ", " + num(j[1].get<double>(), digits) + "]";
  return "—";
}

std::string markdown_table(const Json& rows, const std::vector<std::string>& fields) {
  std::ostringstream md;
  if (!rows.is_array() || rows.empty()) return "(not run)\n\n";
  md << "|";
  for (const std::string& f : fields) md << " " << f << " |";
  md << "\n|";
  for (std::size_t i = 0; i < fields.size(); ++i) md << (i < 2 ? " --- |" : " ---: |");
  md << "\n";
  for (const Json& r : rows) {
    md << "|";
    for (const std::string& f : fields) md << " " << cell(r.value(f, Json())) << " |";
    md << "\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace scalempa
