#pragma once
// Where each key of a loaded config came from ("configs/arch/scalempa.yaml:14", or
// "--set planner.stride=2"), so that a check made after loading — a variant name, an SRAM macro
// the technology table lacks, a grid too fine for its coordinates — can blame the line that set
// the value, in the same one-line form as the loader's own errors.
#include <map>
#include <string>

#include "models/util/input_error.h"

namespace scalempa {

class KeyOrigins {
 public:
  explicit KeyOrigins(std::string top_file = {}) : top_file_(std::move(top_file)) {}

  void record(const std::string& path, const std::string& source) { origins_[path] = source; }
  bool has(const std::string& path) const { return origins_.count(path) > 0; }

  // The source of `path`, or of the nearest enclosing section that was given, or the top file
  // (a key left at its default is blamed on the config that left it out).
  std::string source(const std::string& path) const;

  // "SOURCE[:LINE]: path: what".
  InputError error(const std::string& path, const std::string& what) const {
    return InputError(source(path) + ": " + path + ": " + what);
  }

 private:
  std::string top_file_;
  std::map<std::string, std::string> origins_;
};

}  // namespace scalempa
