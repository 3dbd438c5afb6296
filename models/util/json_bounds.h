#pragma once
// JSON read within a nesting bound. nlohmann::json parses a 300,000-deep array and then
// overflows the stack when it destroys or walks it; no input of ours is more than a few levels
// deep, so a deep one is refused before it is parsed.
#include <string>

namespace scalempa {

// Arrays and objects nested deeper than this are an error (reports and task files use under 10).
constexpr int kMaxJsonDepth = 64;

// Throws InputError("SOURCE:LINE: JSON nested more than 64 levels deep") if `text` nests
// deeper than kMaxJsonDepth (brackets inside strings do not count). Malformed JSON is left to
// the parser.
void check_json_depth(const std::string& text, const std::string& source);

// read_file(path), checked by check_json_depth: what every JSON input is parsed from.
std::string read_json_file(const std::string& path);

}  // namespace scalempa
