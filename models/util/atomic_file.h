#pragma once
// Outputs are written whole or not at all: the content goes to a temporary file beside the
// target, which is renamed over the target only once it is complete.
#include <string>

namespace scalempa {

// Writes `content` to `path` atomically (an OutputFiles of one output: a symbolic link at `path`
// is followed). Throws InputError naming `flag` (the option that gave the path; empty for a file
// the program names itself) and the path if it cannot.
void write_file_atomically(const std::string& path, const std::string& content,
                           const std::string& flag = "");

// Reads a whole file. Throws InputError naming the path if it cannot be read.
std::string read_file(const std::string& path);

// Whether `path` is a regular file; false (not an exception) for a name the OS refuses, such as
// one too long.
bool is_regular_file_quiet(const std::string& path);

}  // namespace scalempa
