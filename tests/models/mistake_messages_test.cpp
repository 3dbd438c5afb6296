// Common mistakes get a message that says how to fix them, in the promised form (one line naming
// the source, exit 2, nothing written): a typed key suggests the closest known keys, an unknown
// robot lists the robots, a task file for another robot says so, an out-of-range
// --trace-window names its range, `plan` says which planner it picked, and a renamed key says
// where it went.
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/config/key_suggestions.h"
#include "tests/models/cli_harness.h"

namespace scalempa::cli_harness {
namespace {

const std::vector<std::string> kSmall = {"--set", "workload.tasks=1", "--set",
                                         "planner.max_iterations=300"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// "a, b, c": the shipped robots, as the folder holds them.
std::string shipped_robots() {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(configs()) / "robots"))
    if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

class MistakeMessages : public ::testing::Test {
 protected:
  // `args` fails with exit 2 and exactly the line `expected`, in the promised form, and leaves
  // the folder empty.
  void expect_line(const std::vector<std::string>& args, const std::string& expected) {
    const ProcResult r = scalempa(args, 60);
    EXPECT_EQ(r.exit_code, 2) << command_line(args) << ": " << r.describe();
    EXPECT_EQ(r.err, "scalempa: error: " + expected + "\n") << command_line(args);
    EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.err;
    EXPECT_EQ(join(entries(dir_.path())), "(none)") << command_line(args);
  }
  TempDir dir_{"scalempa-mistakes"};
  TempDir inputs_{"scalempa-mistakes-in"};
};

TEST(KeySuggestions, ClosestKeysByPathAndLastPart) {
  const std::vector<std::string> known = {"architecture.parallelism",
                                          "architecture.clock_mhz",
                                          "planner.stride",
                                          "planner.seed",
                                          "workload.seed",
                                          "workload.tasks",
                                          "planner.max_iterations",
                                          "workload.max_iterations"};
  EXPECT_EQ(closest_keys("architecture.paralelism", known),
            std::vector<std::string>{"architecture.parallelism"});
  // The right name in the wrong section.
  EXPECT_EQ(closest_keys("planner.parallelism", known),
            std::vector<std::string>{"architecture.parallelism"});
  EXPECT_EQ(closest_keys("planner.sed", known), std::vector<std::string>{"planner.seed"});
  // Closest first: one edit in the section, then the same name one section away.
  EXPECT_EQ(closest_keys("planner.max_iteratons", known),
            (std::vector<std::string>{"planner.max_iterations", "workload.max_iterations"}));
  EXPECT_TRUE(closest_keys("colour.depth", known).empty());
  EXPECT_EQ(did_you_mean({"a", "b", "c"}), "did you mean a, b or c?");
  EXPECT_EQ(did_you_mean({}), "");
}

TEST_F(MistakeMessages, SetTypoSuggestsTheClosestKeys) {
  expect_line({"check-config", config("drone"), "--set", "architecture.paralelism=2"},
              "--set architecture.paralelism=2: architecture.paralelism: unknown key (did you "
              "mean architecture.parallelism?)");
  expect_line(
      {"run", config("drone"), "--set", "planner.parallelism=2", "--report", dir_.str("r.json")},
      "--set planner.parallelism=2: planner.parallelism: unknown key (did you mean "
      "architecture.parallelism?)");
  // Nothing close: no guess.
  expect_line({"check-config", config("drone"), "--set", "colour.depth=2"},
              "--set colour.depth=2: colour.depth: unknown key");
}

TEST_F(MistakeMessages, FileTypoPutsTheGuessBeforeTheSectionsKeys) {
  const std::string file =
      inputs_.write("typo.yaml", "robot: drone\narchitecture:\n  paralelism: 2\n");
  const ProcResult r = scalempa({"check-config", file});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("scalempa: error: " + file +
                            ":3: architecture.paralelism: unknown key (did you mean "
                            "parallelism? known here: name, ",
                        0),
            0u)
      << r.err;
}

TEST_F(MistakeMessages, UnknownRobotListsTheRobots) {
  const std::string robots = shipped_robots();
  ASSERT_NE(robots.find("viperx300"), std::string::npos) << robots;
  const ProcResult r = scalempa({"gen-tasks", "--robot", "ur5", "--obstacles", "3", "--tasks", "2",
                                 "--out", dir_.str("t.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("scalempa: error: --robot ur5: no such robot (known robots: " + robots +
                            "; looked for ",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_.str("t.json")));
  // A config's robot key: the same list.
  const ProcResult set = scalempa({"check-config", config("drone"), "--set", "robot=ur5"});
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_NE(set.err.find("robot: cannot find 'ur5' (known robots: " + robots + "; looked for "),
            std::string::npos)
      << set.err;
}

TEST_F(MistakeMessages, TaskFileForAnotherRobotSaysSo) {
  const std::string tasks = inputs_.str("vx.json");
  const ProcResult gen = scalempa(
      {"gen-tasks", "--robot", "viperx300", "--obstacles", "3", "--tasks", "1", "--out", tasks});
  ASSERT_EQ(gen.exit_code, 0) << gen.describe();
  // Was "setting.workspace: the drone's workspace side must be > 0".
  const std::string line = tasks +
                           ": robot: the tasks are for 'viperx300', the config's robot is "
                           "'drone' (named at " +
                           config("drone") + ":2)";
  for (const char* command : {"plan", "run"})
    expect_line({command, config("drone"), "--tasks", tasks, "--report", dir_.str("r.json")}, line);
  // The other way round as well (an arm's config, a drone's file).
  const std::string drone_tasks = inputs_.str("drone.json");
  ASSERT_EQ(scalempa({"gen-tasks", "--robot", "drone", "--obstacles", "3", "--tasks", "1", "--out",
                      drone_tasks})
                .exit_code,
            0);
  expect_line({"plan", config("viperx300"), "--tasks", drone_tasks, "--report", dir_.str("r.json")},
              drone_tasks +
                  ": robot: the tasks are for 'drone', the config's robot is "
                  "'viperx300' (named at " +
                  config("viperx300") + ":2)");
}

TEST_F(MistakeMessages, TraceWindowOutOfRangeIsAnError) {
  const std::vector<std::string> run = {
      "run",      config("drone"),    "--set",   "workload.tasks=5",
      "--report", dir_.str("r.json"), "--trace", dir_.str("t.json")};
  // Checked before the run: the task is not among the 5.
  expect_line(with(run, {"--trace-window", "9"}),
              "--trace-window 9: no task 9 (the 5 tasks have ids 0 to 4)");
  expect_line(with(run, {"--trace-window", "5:0-10"}),
              "--trace-window 5:0-10: no task 5 (the 5 tasks have ids 0 to 4)");
  expect_line(with(run, {"--trace-window", "0:20-10"}),
              "--trace-window 0:20-10: expected TASK[:FIRST-LAST] with FIRST <= LAST");
  // A window without a trace selects nothing.
  expect_line(with(with({"run", config("drone")}, kSmall),
                   {"--report", dir_.str("r.json"), "--trace-window", "0"}),
              "--trace-window: only with --trace (it picks what the trace keeps)");
}

// Apart from the checks above because its error is thrown after the simulation, on a stack
// SystemC has switched (not run under the sanitizers, like the full-disk tests:
// tests/CMakeLists.txt).
TEST_F(MistakeMessages, TraceWindowPastTheLastBatchWritesNothing) {
  // Past the task's last batch: known after the run, which then writes nothing.
  const std::vector<std::string> one =
      with(with({"run", config("drone")}, kSmall),
           {"--report", dir_.str("r.json"), "--trace", dir_.str("t.json")});
  const std::vector<std::string> past = with(one, {"--trace-window", "0:1000000-1000010"});
  const ProcResult r = scalempa(past, 120);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(r.err.rfind("scalempa: error: --trace-window 0:1000000-1000010: task 0 ran batches 0 "
                        "to ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find(", so the window holds nothing (FIRST must be at most "), std::string::npos)
      << r.err;
  EXPECT_EQ(error_line_problem(r.err, command_sources(past)), "") << r.err;
  EXPECT_EQ(join(entries(dir_.path())), "(none)");
  // A range that only ends past it is cut, with a note, and the trace is written.
  const ProcResult cut = scalempa(with(one, {"--trace-window", "0:0-1000000"}), 120);
  EXPECT_EQ(cut.exit_code, 0) << cut.describe();
  EXPECT_NE(cut.err.find("scalempa: run: --trace-window 0:0-1000000: task 0 ran batches 0 to "),
            std::string::npos)
      << cut.err;
  EXPECT_TRUE(fs::exists(dir_.str("t.json")));
}

TEST_F(MistakeMessages, PlanWithoutPlannerSaysTheDefault) {
  const std::vector<std::string> plan =
      with(with({"plan", config("drone")}, kSmall), {"--no-wall-time"});
  const ProcResult implicit = scalempa(with(plan, {"--report", dir_.str("a.json")}), 60);
  ASSERT_EQ(implicit.exit_code, 0) << implicit.describe();
  EXPECT_NE(implicit.err.find("scalempa: plan: planner: grid (default; pick with --planner "
                              "grid|grid-serial|ompl|tree|tree-brute)\n"),
            std::string::npos)
      << implicit.err;
  const ProcResult chosen =
      scalempa(with(plan, {"--planner", "grid", "--report", dir_.str("b.json")}), 60);
  ASSERT_EQ(chosen.exit_code, 0) << chosen.describe();
  EXPECT_EQ(chosen.err.find("planner: grid (default"), std::string::npos) << chosen.err;
  // The note is on stderr only: the report is that of --planner grid.
  EXPECT_EQ(slurp(dir_.str("a.json")), slurp(dir_.str("b.json")));
}

TEST_F(MistakeMessages, RenamedBoxTestersKeySaysWhereItMoved) {
  expect_line(
      {"check-config", config("drone"), "--set", "architecture.collision_check.mbr_box_testers=2"},
      "--set architecture.collision_check.mbr_box_testers=2: "
      "architecture.collision_check.mbr_box_testers: unknown key; it moved to "
      "architecture.collision_check.box_testers");
  const std::string file = inputs_.write(
      "old.yaml", "robot: drone\narchitecture:\n  collision_check:\n    mbr_box_testers: 4\n");
  const ProcResult r = scalempa({"check-config", file});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":4: architecture.collision_check.mbr_box_testers: unknown key (known "
                       "here: "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("; it moved to architecture.collision_check.box_testers\n"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace scalempa::cli_harness
