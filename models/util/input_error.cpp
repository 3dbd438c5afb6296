#include "models/util/input_error.h"

#include <cstdio>

namespace scalempa {

std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += (i + 1 < text.size()) ? "; " : "";
    } else if (c < 0x20 || c == 0x7F || c >= 0x80) {
      // Keep well-formed multi-byte UTF-8 as it is.
      int extra = c >= 0xF0 && c < 0xF8 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
      bool ok = c >= 0xC2 && c < 0xF5 && extra > 0 && i + extra < text.size();
      for (int k = 1; ok && k <= extra; ++k)
        ok = (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xC0) == 0x80;
      if (ok) {  // no overlong forms, surrogates or code points past U+10FFFF
        const auto d = static_cast<unsigned char>(text[i + 1]);
        ok = !(c == 0xE0 && d < 0xA0) && !(c == 0xED && d >= 0xA0) && !(c == 0xF0 && d < 0x90) &&
             !(c == 0xF4 && d >= 0x90);
      }
      if (ok) {
        out.append(text, i, static_cast<std::size_t>(extra) + 1);
        i += static_cast<std::size_t>(extra);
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

}  // namespace scalempa
