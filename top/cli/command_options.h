#pragma once
// Every command's options, declared once: the parser (Args) accepts exactly the options of the
// command's table and the help prints exactly that table, so the two cannot disagree.
#include <string>
#include <vector>

namespace scalempa {

struct OptionSpec {
  std::string name;      // "--tasks", "-j"
  std::string value;     // the argument's placeholder ("FILE"); empty: a switch
  std::string fallback;  // what applies without the option ("20", "required"); empty: nothing
  std::string meaning;   // one line
};

struct CommandSpec {
  std::string name;        // "run", "sweep collect"
  std::string positional;  // "CONFIG", "A.json B.json"; empty: none
  std::string summary;     // one line, for the global usage
  std::vector<OptionSpec> options;
  // A --set on a command that takes none: this error, or "--set: unknown option" if empty.
  std::string set_refusal;

  const OptionSpec* find(const std::string& option) const;
  bool takes_set() const { return find("--set") != nullptr; }
};

// Every command, in the order the global usage lists them.
const std::vector<CommandSpec>& command_specs();
// The table of `name` ("run", "sweep collect"); null if there is none.
const CommandSpec* find_command_spec(const std::string& name);
// The same for a command that has one (a command's own table); throws std::logic_error if not.
const CommandSpec& command_spec(const std::string& name);

// `scalempa CMD --help`: the synopsis, the summary and one line per option.
std::string command_help(const CommandSpec& spec);
// `scalempa --help`: one line per command, the planners, and where each command's options are.
std::string global_usage();
// `scalempa --version`.
std::string version_text();

}  // namespace scalempa
