#pragma once
// A small command-line reader: positional arguments and the options of the command's declared
// table (top/cli/command_options.h). Unknown options are an error, so a typo never silently does
// nothing; -h and --help are every command's.
#include <map>
#include <string>
#include <vector>

#include "top/cli/command_options.h"

namespace scalempa {

class Args {
 public:
  // `first`: the index of the first argument after the command (and its subcommand).
  Args(int argc, char** argv, int first, const CommandSpec& spec);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& option) const { return values_.count(option) > 0; }
  bool help() const { return help_; }
  std::string get(const std::string& option, const std::string& fallback = "") const;
  // The value as a number; throws InputError naming the option if it is not one.
  double number(const std::string& option, double fallback) const;
  long long integer(const std::string& option, long long fallback) const;
  std::string required(const std::string& option) const;
  const std::vector<std::string>& sets() const { return sets_; }

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> sets_;
  bool help_ = false;
};

// The table of the command `argv[1]` (with its subcommand, "sweep collect"), and the index of its
// first argument; null if there is no such command.
const CommandSpec* command_spec_of(int argc, char** argv, int* first);

}  // namespace scalempa
