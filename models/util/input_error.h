#pragma once
// The one exception type for bad input: a config, a task file, a robot description or a
// command-line value that cannot be used. Its message already names the file and the key, so
// the program prints it as it is and exits with status 2.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace scalempa {

// `text` on one line: newlines become "; ", other control characters and bytes that are not
// UTF-8 become \xNN escapes, so an error message quoting bad input stays one printable line.
std::string one_line(const std::string& text);

// Error lines quote at most this many bytes of a value or path that came from the input.
constexpr std::size_t kQuotedValueMax = 200;

// `value` cut to kQuotedValueMax bytes (on a character boundary) plus "... (N bytes)" when
// longer: every error that echoes a value, a --set or a path passes it through here, so a
// 100,000-character value does not make a 100,000-character error line.
std::string cut_value(const std::string& value);
// cut_value(value) in single quotes.
std::string quote_value(const std::string& value);
// A word longer than this in an error line is cut by cut_value (a real path is shorter).
constexpr std::size_t kLongWordMax = 1024;
// Every run of more than kLongWordMax bytes without a space in `text` cut by cut_value: the
// last bound on an error line, for a path or value a message builds in without cutting it.
std::string cut_long_words(const std::string& text);

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message)
      : std::runtime_error(cut_long_words(one_line(message))) {}
};

}  // namespace scalempa

namespace scalempa {

// Bad input found by code that knows the key but not where it was set (the power model, the
// grids, the task generator): `key` is the config path
// ("architecture.memories.multires_hash_grid.entries"). Whoever holds the config's KeyOrigins turns
// it into a full InputError (`KeyOrigins::error`).
class KeyError : public InputError {
 public:
  KeyError(std::string key, const std::string& what)
      : InputError(key + ": " + what), key_(one_line(key)), what_(one_line(what)) {}
  const std::string& key() const { return key_; }
  const std::string& problem() const { return what_; }

 private:
  std::string key_;
  std::string what_;
};

}  // namespace scalempa
