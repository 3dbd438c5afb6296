#pragma once
// A JSON document as the text of an output file. Every number in it must be finite: JSON has no
// NaN or infinity (nlohmann writes them as null), so a report holding one is a bug in whatever
// computed it, and this says which field rather than writing a null.
#include <string>

#include <nlohmann/json.hpp>

namespace scalempa {

// `indent` < 0: compact. Ends with a newline. Throws std::logic_error naming the first
// non-finite number's path.
std::string json_text(const nlohmann::ordered_json& document, int indent = -1);

}  // namespace scalempa
