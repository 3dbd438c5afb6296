// The program's help: `scalempa --help` (-h, help) lists every command, `--version` prints the
// CMake project version, and `scalempa CMD --help` describes every option CMD accepts. Each
// command's help and parser come from one table; the test holds them to it from outside: every
// option a command's help lists is accepted by that command, and every option any command's help
// lists is refused by the commands whose help leaves it out.
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa::cli_harness {
namespace {

struct HelpOption {
  std::string name;
  bool takes_value = false;
  std::string meaning;
};

// The commands of the global usage ("run", "sweep collect"): its lines "  scalempa NAME ...".
std::vector<std::string> usage_commands(const std::string& usage) {
  std::vector<std::string> names;
  bool in_commands = false;
  for (const std::string& line : lines(usage)) {
    if (line == "commands:") {
      in_commands = true;
      continue;
    }
    if (!in_commands || line.rfind("  scalempa ", 0) != 0) continue;
    std::istringstream words(line.substr(11));
    std::string name, next;
    words >> name >> next;
    // A subcommand is a lower-case word after the command ("sweep collect").
    if (!next.empty() && std::islower(static_cast<unsigned char>(next[0])) &&
        next.find_first_of("./") == std::string::npos)
      name += " " + next;
    names.push_back(name);
  }
  return names;
}

// The options a command's help lists: "  NAME [PLACEHOLDER]  meaning" under "options:".
std::vector<HelpOption> help_options(const std::string& help) {
  std::vector<HelpOption> out;
  bool in_options = false;
  for (const std::string& line : lines(help)) {
    if (line == "options:") {
      in_options = true;
      continue;
    }
    if (!in_options || line.rfind("  -", 0) != 0) continue;
    const std::size_t gap = line.find("  ", 2);
    const std::string left = line.substr(2, gap == std::string::npos ? gap : gap - 2);
    HelpOption o;
    if (gap != std::string::npos) {
      const std::size_t text = line.find_first_not_of(' ', gap);
      if (text != std::string::npos) o.meaning = line.substr(text);
    }
    if (left == "-h, --help") continue;  // every command's
    const std::size_t space = left.find(' ');
    o.name = left.substr(0, space);
    o.takes_value = space != std::string::npos;
    out.push_back(o);
  }
  return out;
}

// "run" -> {"run"}, "sweep collect" -> {"sweep", "collect"}.
std::vector<std::string> words_of(const std::string& command) {
  std::vector<std::string> w;
  std::istringstream in(command);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(CliHelp, HelpOnAnUnknownCommandIsAnError) {
  const ProcResult r = scalempa({"help", "simulate"});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "scalempa: error: help: unknown command 'simulate' (`scalempa help` lists the "
            "commands)\n");
}

TEST(CliHelp, GlobalHelpListsEveryCommandAndPlanner) {
  const ProcResult help = scalempa({"--help"});
  ASSERT_EQ(help.exit_code, 0) << help.describe();
  EXPECT_EQ(help.err, "");
  for (const char* spelling : {"-h", "help"}) {
    const ProcResult r = scalempa({spelling});
    EXPECT_EQ(r.exit_code, 0) << spelling << ": " << r.describe();
    EXPECT_EQ(r.out, help.out) << spelling;
  }
  const std::vector<std::string> commands = usage_commands(help.out);
  for (const char* c :
       {"gen-tasks", "check-config", "netlist", "run", "plan", "bench-sim", "bench-resources",
        "evaluate", "bench-planners", "compare", "sweep", "sweep collect"}) {
    EXPECT_NE(std::find(commands.begin(), commands.end(), c), commands.end())
        << c << " is not in the usage:\n"
        << help.out;
  }
  // One line each, with what it does.
  for (const std::string& line : lines(help.out)) {
    if (line.rfind("  scalempa ", 0) == 0) {
      EXPECT_NE(line.find("  ", 11), std::string::npos) << "no description: " << line;
    }
  }
  for (const char* planner : {"grid", "grid-serial", "tree", "tree-brute", "ompl"})
    EXPECT_NE(help.out.find(std::string(" ") + planner), std::string::npos) << planner;
  EXPECT_NE(help.out.find("grid-serial"), std::string::npos) << help.out;
}

TEST(CliHelp, VersionIsTheProjectVersion) {
  // The version the top CMakeLists.txt declares (the configs folder is the source tree's).
  std::ifstream cmake(fs::path(configs()).parent_path() / "CMakeLists.txt");
  std::stringstream text;
  text << cmake.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  ASSERT_TRUE(std::regex_search(s, m, std::regex(R"(project\([^)]*VERSION ([0-9.]+))")));
  const ProcResult r = scalempa({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(r.out, "scalempa " + m[1].str() + "\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(scalempa({"--version"}).out, r.out);  // no time or host in it
}

TEST(CliHelp, EveryCommandDescribesEveryOption) {
  const std::vector<std::string> commands = usage_commands(scalempa({"--help"}).out);
  ASSERT_GE(commands.size(), 12u);
  for (const std::string& c : commands) {
    const ProcResult r = scalempa(with(words_of(c), {"--help"}));
    ASSERT_EQ(r.exit_code, 0) << c << ": " << r.describe();
    EXPECT_EQ(r.err, "") << c;
    EXPECT_EQ(r.out.rfind("usage: scalempa " + c, 0), 0u) << r.out;
    const ProcResult short_form = scalempa(with(words_of(c), {"-h"}));
    EXPECT_EQ(short_form.exit_code, 0) << c;
    EXPECT_EQ(short_form.out, r.out) << c;
    // `help CMD` is the same text.
    EXPECT_EQ(scalempa(with({"help"}, words_of(c))).out, r.out) << c;
    for (const HelpOption& o : help_options(r.out))
      EXPECT_FALSE(o.meaning.empty()) << c << " " << o.name << " has no description";
  }
  // The options the issue found undescribed, with their defaults.
  const std::string run = scalempa({"run", "--help"}).out;
  EXPECT_NE(run.find("--trace-window TASK[:FIRST-LAST]"), std::string::npos) << run;
  EXPECT_NE(run.find("--report FILE"), std::string::npos) << run;
  const std::string plan = scalempa({"plan", "--help"}).out;
  EXPECT_NE(plan.find("(default: grid)"), std::string::npos) << plan;
  EXPECT_NE(plan.find("grid-serial"), std::string::npos) << plan;
  const std::string bench = scalempa({"bench-sim", "--help"}).out;
  EXPECT_NE(bench.find("(default: 20)"), std::string::npos) << bench;
}

// Every option a help lists is accepted by its command (given with a value if its help shows one,
// then --help: nothing runs), and refused by every command whose help does not list it.
TEST(CliHelp, HelpAndParserAcceptTheSameOptions) {
  const std::vector<std::string> commands = usage_commands(scalempa({"--help"}).out);
  std::map<std::string, std::vector<HelpOption>> options;
  std::map<std::string, HelpOption> every;
  for (const std::string& c : commands) {
    options[c] = help_options(scalempa(with(words_of(c), {"--help"})).out);
    for (const HelpOption& o : options[c]) every[o.name] = o;
  }
  ASSERT_GT(every.size(), 20u);
  EXPECT_EQ(every.count("--set"), 1u);
  every["--no-such-option"] = {"--no-such-option", false, ""};
  for (const std::string& c : commands) {
    const std::string help = scalempa(with(words_of(c), {"--help"})).out;
    for (const auto& [name, o] : every) {
      bool listed = false;
      for (const HelpOption& mine : options[c]) listed |= mine.name == name;
      std::vector<std::string> args = with(words_of(c), {name});
      if (o.takes_value) args.push_back(name == "--set" ? "a.b=1" : "1");
      // A one-dash word a command does not declare is an argument ("-j 1": two of them), which
      // every command refuses; --help would print the help past them, so leave it out there.
      if (listed || name.rfind("--", 0) == 0) args.push_back("--help");
      const ProcResult r = scalempa(args);
      if (listed) {
        EXPECT_EQ(r.exit_code, 0) << command_line(args) << ": its help lists " << name
                                  << " but it is refused: " << r.describe();
        EXPECT_EQ(r.out, help) << command_line(args);
      } else {
        EXPECT_EQ(r.exit_code, 2) << command_line(args) << ": its help does not list " << name
                                  << " but it is accepted: " << r.describe();
        EXPECT_EQ(r.out, "") << command_line(args);
        if (name.rfind("--", 0) == 0 && name != "--set") {
          EXPECT_EQ(r.err, "scalempa: error: " + name + ": unknown option\n") << command_line(args);
        }
      }
    }
  }
}

}  // namespace
}  // namespace scalempa::cli_harness
