#include "models/util/json_bounds.h"

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"

namespace scalempa {

void check_json_depth(const std::string& text, const std::string& source) {
  int depth = 0;
  long line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, even a quote, does not end the string
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw InputError(cut_value(source) + ":" + std::to_string(line) +
                         ": JSON nested more than " + std::to_string(kMaxJsonDepth) +
                         " levels deep");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

std::string read_json_file(const std::string& path) {
  std::string text = read_file(path);
  check_json_depth(text, path);
  return text;
}

}  // namespace scalempa
