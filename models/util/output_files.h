#pragma once
// The outputs of one command, written whole or not at all. Each output is reserved first (its
// path checked, its temporary file created beside it), so a bad output path fails before any
// work; contents go to the temporaries; commit() renames them all into place. Whatever is not
// committed — after an error, an exception or SIGINT/SIGTERM/SIGHUP — is removed.
//
// Outputs replace only regular files: an existing folder, device, pipe or socket at an output
// path is an error, and is left as it was.
#include <string>
#include <vector>

namespace scalempa {

class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // Reserves `path` and returns its temporary file's name, which ends in `suffix` (SystemC
  // appends ".vcd" to a VCD's name itself). Throws InputError naming the path if it cannot be an
  // output.
  std::string reserve(const std::string& path, const std::string& suffix = "");
  // Writes the whole content of a reserved output to its temporary file.
  void write(const std::string& path, const std::string& content);
  // Renames every temporary over its target.
  void commit();

 private:
  struct Output {
    std::string target, temporary;
  };
  const Output& find(const std::string& path) const;
  std::vector<Output> outputs_;
  bool committed_ = false;
};

// Makes SIGINT, SIGTERM and SIGHUP remove every reserved temporary file and end the process at
// once with status 128 + the signal's number. Call once, early in main().
void remove_outputs_on_signals();

}  // namespace scalempa
