// A --set value that is empty, null or not UTF-8 is an error naming the --set, never the
// default; errors blame the --set that caused them; an error line quotes at most about 200
// characters of a value; every error line names its flag or file (an empty output path, an
// empty sweep folder); a bare `scalempa` prints one usage line.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using Args = std::vector<std::string>;

class SetValueErrors : public ::testing::Test {
 protected:
  // Runs `args`, expects exit 2 and one line "scalempa: error: " + `line` exactly.
  void expect_line(const Args& args, const std::string& line) {
    const ProcResult r = scalempa(args, 20);
    SCOPED_TRACE(command_line(args));
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(r.err.substr(0, 2000), "scalempa: error: " + line + "\n");
  }
  Args check(const std::string& set) const {
    return {"check-config", config("drone"), "--set", set};
  }
  TempDir dir_{"scalempa-set-values"};
};

TEST_F(SetValueErrors, EmptyValueIsAnErrorNotTheDefault) {
  // Was exit 0 with stride 2.0 (the default).
  expect_line(check("planner.stride="),
              "--set planner.stride=: planner.stride: empty value (leave the --set out to keep "
              "the default)");
  expect_line(check("planner.stride=  "),
              "--set planner.stride=  : planner.stride: empty value (leave the --set out to keep "
              "the default)");
  expect_line(check("workload="),
              "--set workload=: workload: empty value (leave the --set out to keep the default)");
}

TEST_F(SetValueErrors, NullValueIsAnErrorNotTheDefault) {
  for (const std::string v : {"~", "null", "Null"}) {
    expect_line(check("planner.stride=" + v), "--set planner.stride=" + v +
                                                  ": planner.stride: the value is null (leave "
                                                  "the --set out to keep the default)");
  }
}

TEST_F(SetValueErrors, NonUtf8ValueIsAnErrorNotTheDefault) {
  // Was exit 0 with stride 2.0: FF FE made yaml-cpp read the value as (empty) UTF-16.
  expect_line(check("planner.stride=\xff\xfe"),
              "--set planner.stride=\\xFF\\xFE: planner.stride: the value is not UTF-8 text");
  expect_line(check("planner.stride=2\xc3"),
              "--set planner.stride=2\\xC3: planner.stride: the value is not UTF-8 text");
}

TEST_F(SetValueErrors, ErrorBlamesTheSetNotTheRobotFile) {
  // Was blamed on configs/robots/drone.yaml:4: robot.joints.
  expect_line(check("robot.kind=\xff\xfe"),
              "--set robot.kind=\\xFF\\xFE: robot.kind: the value is not UTF-8 text");
  const ProcResult r = scalempa(check("robot.kind=lemon"), 20);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("scalempa: error: --set robot.kind=lemon: robot.kind: ", 0), 0u) << r.err;
}

TEST_F(SetValueErrors, CrossKeyCheckBlamesTheSetThatBrokeIt) {
  // A valid kind that the drone file's joints do not fit: the file alone is fine, so the --set
  // is to blame (the file line is named too).
  const ProcResult r = scalempa(
      {"check-config", config("drone"), "--set", "planner.stride=3", "--set", "robot.kind=serial"},
      20);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("scalempa: error: --set robot.kind=serial: robot.joints: a serial robot "
                        "needs 1 to 8 joints (with robot.joints as given at ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("robots/drone.yaml:"), std::string::npos) << r.err;
  // A file that is broken by itself is still blamed on its own line, --set or not.
  const std::string f = dir_.write("bad.yaml", "robot: drone\nplanner:\n  stride: -1\n");
  const ProcResult b = scalempa({"check-config", f, "--set", "workload.tasks=2"}, 20);
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_EQ(b.err.rfind("scalempa: error: " + f + ":3: planner.stride: ", 0), 0u) << b.err;
}

TEST_F(SetValueErrors, LongValuesAreCutInTheErrorLine) {
  // A 100,000-character value was echoed in a 200 KB line.
  const std::string big(100000, 'q');
  for (const std::string key : {"robot.kind", "planner.stride", "workload.robot", "nope.key"}) {
    const ProcResult r = scalempa(check(key + "=" + big), 20);
    SCOPED_TRACE(key);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_LT(r.err.size(), 1200u) << r.err.substr(0, 1200);
    EXPECT_EQ(r.err.rfind("scalempa: error: --set " + key + "=" + std::string(200, 'q') +
                              "... (100000 bytes): ",
                          0),
              0u)
        << r.err.substr(0, 400);
  }
  // A long value in a config file is cut the same way.
  const std::string f = dir_.write("long.yaml", "planner:\n  stride: " + big + "\n");
  const ProcResult r = scalempa({"check-config", f}, 20);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.err.size(), 800u) << r.err.substr(0, 800);
  EXPECT_NE(r.err.find("'" + std::string(200, 'q') + "... (100000 bytes)'"), std::string::npos)
      << r.err.substr(0, 400);
}

TEST_F(SetValueErrors, EmptySweepValueIsRefusedAtItsLine) {
  // An empty sweep value became an empty --set in every point, read as the default.
  const std::string f = dir_.write("s.yaml", "base: " + config("drone") +
                                                 "\nset:\n  planner.stride: \"\"\naxes:\n"
                                                 "  architecture.parallelism: [1, 2]\n");
  expect_line({"sweep", f, "--out", dir_.str("out"), "--emit", "parallel"},
              f + ":3: set.planner.stride: a value is empty");
  const std::string g = dir_.write(
      "t.yaml", "base: " + config("drone") + "\naxes:\n  architecture.parallelism: [1, '']\n");
  expect_line({"sweep", g, "--out", dir_.str("out"), "--emit", "parallel"},
              g + ":3: axes.architecture.parallelism: a value is empty");
  EXPECT_FALSE(fs::exists(dir_.str("out")));
}

TEST_F(SetValueErrors, LongKeysPathsAndOptionValuesAreCut) {
  const std::string big(100000, 'k');
  const std::vector<Args> cases = {
      {"check-config", config("drone"), "--set", big + "=1"},
      {"check-config", config("drone"), "--set", "planner." + big + "=1"},
      {"check-config", "/tmp/" + big},
      {"plan", config("drone"), "--planner", big, "--report", dir_.str("r.json")},
      {"plan", config("drone"), "--planner", "grid", "--report", dir_.str(big)},
  };
  for (const Args& args : cases) {
    const ProcResult r = scalempa(args, 20);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_LT(r.err.size(), 1500u) << r.err.substr(0, 1500);
    EXPECT_NE(r.err.find(std::string(150, 'k') + "... (1000"), std::string::npos)
        << r.err.substr(0, 600);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  }
  EXPECT_FALSE(fs::exists(dir_.str("r.json")));
}

TEST(CutValue, CutsOnACharacterBoundary) {
  EXPECT_EQ(cut_value("short"), "short");
  EXPECT_EQ(cut_value(std::string(200, 'a')), std::string(200, 'a'));
  std::string s(199, 'a');
  s += "\xc3\xa9";  // é straddles byte 200
  s += std::string(50, 'b');
  EXPECT_EQ(cut_value(s), std::string(199, 'a') + "... (251 bytes)");
  EXPECT_EQ(quote_value("x"), "'x'");
  // The last bound: a word of more than 1024 bytes is cut, a trailing ':' kept; short ones stay.
  const std::string path = "/" + std::string(1100, 'p');
  EXPECT_EQ(cut_long_words(path + ": key: what"),
            "/" + std::string(199, 'p') + "... (1101 bytes): key: what");
  const std::string fine = "/" + std::string(900, 'p') + ": key: what";
  EXPECT_EQ(cut_long_words(fine), fine);
  EXPECT_EQ(std::string(InputError(path + ": x").what()).size(), 200u + 16u + 3u);
}

TEST_F(SetValueErrors, EveryErrorLineNamesItsFlagOrFolder) {
  // Was "an output path is empty" (no flag named).
  expect_line({"plan", config("drone"), "--planner", "grid", "--report", ""},
              "--report: empty value (expected a value)");
  expect_line({"run", config("drone"), "--report", dir_.str("r.json"), "--vcd", ""},
              "--vcd: empty value (expected a value)");
  // Was "scalempa: error: : not a sweep folder".
  expect_line({"sweep", "collect", ""},
              "sweep collect: an empty argument (expected a name or path)");
  expect_line({"check-config", ""}, "check-config: an empty argument (expected a name or path)");
  EXPECT_FALSE(fs::exists(dir_.str("r.json")));
}

TEST(BareCommand, PrintsOneUsageLine) {
  // Was the whole 11-line command table.
  const ProcResult r = scalempa({}, 20);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "usage: scalempa COMMAND ... (`scalempa help` lists the commands and options)\n");
  const ProcResult help = scalempa({"help"}, 20);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("scalempa check-config CONFIG"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace scalempa
