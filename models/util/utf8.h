#pragma once
// UTF-8 checks shared by the error text (one_line) and the input readers: a value or file that is
// not UTF-8 is bad input, not something to decode some other way.
#include <cstddef>
#include <string>

namespace scalempa {

// Length in bytes (1 to 4) of the well-formed UTF-8 character starting at `text[i]`, or 0 if the
// bytes there are not one (a stray continuation byte, an overlong form, a surrogate, a code point
// past U+10FFFF, or a character cut short by the end of the text).
int utf8_char_length(const std::string& text, std::size_t i);

// The offset of the first byte that does not start a well-formed UTF-8 character, or npos.
std::size_t invalid_utf8_at(const std::string& text);

}  // namespace scalempa
