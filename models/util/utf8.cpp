#include "models/util/utf8.h"

namespace scalempa {

int utf8_char_length(const std::string& text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c < 0x80) return 1;
  const int extra = c >= 0xF0 && c < 0xF8 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  if (c < 0xC2 || c >= 0xF5 || extra == 0 || i + static_cast<std::size_t>(extra) >= text.size())
    return 0;
  for (int k = 1; k <= extra; ++k) {
    if ((static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xC0) != 0x80)
      return 0;
  }
  const auto d = static_cast<unsigned char>(text[i + 1]);
  if ((c == 0xE0 && d < 0xA0) || (c == 0xED && d >= 0xA0) || (c == 0xF0 && d < 0x90) ||
      (c == 0xF4 && d >= 0x90))
    return 0;
  return extra + 1;
}

std::size_t invalid_utf8_at(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const int n = utf8_char_length(text, i);
    if (n == 0) return i;
    i += static_cast<std::size_t>(n);
  }
  return std::string::npos;
}

}  // namespace scalempa
