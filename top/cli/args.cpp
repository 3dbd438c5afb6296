#include "top/cli/args.h"

#include <cmath>
#include <cstdlib>

#include "models/util/input_error.h"

namespace scalempa {

Args::Args(int argc, char** argv, int first, const CommandSpec& spec) {
  const auto with_value = [&spec](const std::string& a) {
    const OptionSpec* o = spec.find(a);
    return o != nullptr && !o->value.empty() && a != "--set";
  };
  const auto is_switch = [&spec](const std::string& a) {
    const OptionSpec* o = spec.find(a);
    return o != nullptr && o->value.empty();
  };
  // The command (and a subcommand such as "sweep collect"), to name in an empty argument's error.
  std::string command;
  for (int i = 1; i < first && i < argc; ++i) command += (i > 1 ? " " : "") + std::string(argv[i]);
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    // Options are --long, or a short one a command names itself (-j); anything else is
    // positional (a config path may well start with one dash).
    if (a.rfind("--", 0) != 0 && !with_value(a) && !is_switch(a) && a != "-h") {
      // An empty name would reach a file or folder check that can only say ": not a ...".
      if (a.empty()) throw InputError(command + ": an empty argument (expected a name or path)");
      positional_.push_back(a);
      continue;
    }
    if (a == "--help" || a == "-h") {
      help_ = true;
    } else if (a == "--set" && (spec.takes_set() || !spec.set_refusal.empty())) {
      if (i + 1 >= argc) throw InputError("--set: expects KEY.PATH=VALUE");
      sets_.emplace_back(argv[++i]);
    } else if (with_value(a)) {
      if (i + 1 >= argc) throw InputError(a + ": expects a value");
      values_[a] = argv[++i];
      if (values_[a].empty()) throw InputError(a + ": empty value (expected a value)");
    } else if (is_switch(a)) {
      values_[a] = "1";
    } else {
      throw InputError(cut_value(a) + ": unknown option");
    }
  }
  // A command without --set names why (a sweep file holds its own fixed values).
  if (!sets_.empty() && !spec.takes_set()) throw InputError(spec.set_refusal);
}

const CommandSpec* command_spec_of(int argc, char** argv, int* first) {
  if (argc < 2) return nullptr;
  const std::string command = argv[1];
  if (argc >= 3) {
    if (const CommandSpec* sub = find_command_spec(command + " " + argv[2])) {
      *first = 3;
      return sub;
    }
  }
  *first = 2;
  return find_command_spec(command);
}

std::string Args::get(const std::string& option, const std::string& fallback) const {
  auto it = values_.find(option);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::required(const std::string& option) const {
  auto it = values_.find(option);
  if (it == values_.end()) throw InputError(option + ": required");
  return it->second;
}

double Args::number(const std::string& option, double fallback) const {
  auto it = values_.find(option);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v)) {
    throw InputError(option + " " + cut_value(it->second) + ": expected a number");
  }
  return v;
}

long long Args::integer(const std::string& option, long long fallback) const {
  const double v = number(option, static_cast<double>(fallback));
  if (v != std::floor(v) || std::abs(v) > 9.0e15)
    throw InputError(option + " " + cut_value(get(option)) +
                     ": expected a whole number (at most 9e15)");
  return static_cast<long long>(v);
}

}  // namespace scalempa
