#include "models/util/json_text.h"

#include <cmath>
#include <stdexcept>

namespace scalempa {
namespace {

void check_finite(const nlohmann::ordered_json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw std::logic_error("a report field is not a finite number: " +
                           (path.empty() ? std::string("(top)") : path));
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      check_finite(it.value(), path.empty() ? it.key() : path + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], path + "." + std::to_string(i));
  }
}

}  // namespace

std::string json_text(const nlohmann::ordered_json& document, int indent) {
  check_finite(document, "");
  // Strings were checked for UTF-8 where they were read; `replace` keeps a stray byte from
  // turning into an exception after a whole simulation.
  return document.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace scalempa
