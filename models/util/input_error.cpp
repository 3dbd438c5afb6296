#include "models/util/input_error.h"

#include <cstdio>

#include "models/util/utf8.h"

namespace scalempa {

std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += (i + 1 < text.size()) ? "; " : "";
    } else if (c < 0x20 || c == 0x7F || c >= 0x80) {
      // Keep well-formed multi-byte UTF-8 as it is.
      const int n = c >= 0x80 ? utf8_char_length(text, i) : 0;
      if (n > 1) {
        out.append(text, i, static_cast<std::size_t>(n));
        i += static_cast<std::size_t>(n - 1);
      } else {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02X", c);
        out += buf;
      }
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string cut_value(const std::string& value) {
  if (value.size() <= kQuotedValueMax) return value;
  std::size_t end = kQuotedValueMax;
  // Back up to the start of a character, so the cut leaves no half of a UTF-8 sequence.
  while (end > 0 && (static_cast<unsigned char>(value[end]) & 0xC0) == 0x80) --end;
  return value.substr(0, end) + "... (" + std::to_string(value.size()) + " bytes)";
}

std::string cut_long_words(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t space = text.find(' ', i);
    const std::size_t end = space == std::string::npos ? text.size() : space;
    std::string word = text.substr(i, end - i);
    if (word.size() > kLongWordMax) {
      // Keep the ':' that ends a SOURCE, so the line keeps its "SOURCE: key: what" form.
      const bool colon = word.back() == ':';
      if (colon) word.pop_back();
      word = cut_value(word) + (colon ? ":" : "");
    }
    out += word;
    if (end < text.size()) out += ' ';
    i = end + 1;
  }
  return out;
}

std::string quote_value(const std::string& value) {
  return "'" + cut_value(value) + "'";
}

}  // namespace scalempa
