#pragma once
// The promise of issue 8 for bad input, checked on the scalempa program as a child process, one
// fresh folder per test: every failure is exactly one line
//   scalempa: error: SOURCE[:LINE]: key.path: what is wrong
// with exit status 2 (never 3, never a signal); outputs appear only when the whole command
// succeeds and no temporary is left; outputs replace only regular files; reports hold only
// finite numbers; check-config rejects what run, plan and gen-tasks reject, with the same line;
// duplicate YAML keys are an error; planner.time_limit_s exists; SIGINT/SIGTERM stop a run
// within a second. Every case of the issue's repro corpus is in bad_input_value_test.cpp,
// bad_input_config_test.cpp and bad_input_output_test.cpp; this header holds their fixture.
//
// A named namespace, not an anonymous one: the three files share one BadInput fixture class
// (GoogleTest requires one class per suite).
#include <algorithm>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/workload/task_generator.h"
#include "models/workload/task_set.h"

namespace scalempa::bad_input {
namespace fs = std::filesystem;
using namespace cli_harness;
using Args = std::vector<std::string>;

// Small workloads so each command runs fast.
inline const Args kSmall = {"--set", "workload.tasks=1", "--set", "planner.max_iterations=300"};
// "Bounded" for the slow repro cases: done (exit 0 or 2) in a few seconds, where they took
// minutes or exhausted memory before (AddressSanitizer slows the program about fivefold).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kFewSeconds = 30;
constexpr double kKillAfter = 120;
#else
constexpr double kFewSeconds = 5;
constexpr double kKillAfter = 20;
#endif

inline Args cat(Args a, const Args& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = std::make_unique<TempDir>(); }
  void TearDown() override { dir_.reset(); }

  std::string path(const std::string& name) const { return dir_->str(name); }
  const fs::path& dir() const { return dir_->path(); }

  ProcResult run(const Args& args, double kill_after = kKillAfter) const {
    return scalempa(args, kill_after);
  }

  // Never exit 3, never a signal, never killed for running too long.
  static void expect_sane(const Args& args, const ProcResult& r) {
    EXPECT_FALSE(r.timed_out) << command_line(args) << ": " << r.describe();
    EXPECT_EQ(r.term_signal, 0) << command_line(args) << ": " << r.describe();
    EXPECT_NE(r.exit_code, 3) << command_line(args) << ": " << r.describe();
  }

  // Exit 2 with the promised one error line (containing each of `parts`), and the folder holds
  // only `inputs` afterwards. Returns the result.
  ProcResult expect_rejected(const Args& args, const std::vector<std::string>& parts = {},
                             const std::set<std::string>& inputs = {},
                             double kill_after = kKillAfter) const {
    SCOPED_TRACE(command_line(args));
    const ProcResult r = run(args, kill_after);
    expect_sane(args, r);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    const std::string problem = error_line_problem(r.err, command_sources(args));
    EXPECT_EQ(problem, "") << r.describe();
    for (const auto& p : parts) {
      EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' not in stderr: " << r.err;
    }
    EXPECT_EQ(join(entries(dir())), join(inputs)) << "leftovers after " << r.describe();
    return r;
  }

  // A bounded correct result: exit 0 with every requested output written and every number of
  // the report finite, or exit 2 with the promised line and nothing written. Done within
  // `max_seconds`. `outputs`: the files the command writes on success (names in the folder).
  ProcResult expect_clean(const Args& args, const std::set<std::string>& outputs,
                          const std::set<std::string>& inputs = {}, double max_seconds = kKillAfter,
                          const std::string& report = "") const {
    SCOPED_TRACE(command_line(args));
    const ProcResult r = run(args, std::max(max_seconds * 2, 10.0));
    expect_sane(args, r);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << r.describe();
    EXPECT_LE(r.seconds, max_seconds) << "not bounded: " << r.describe();
    EXPECT_EQ(temporaries(dir()), std::vector<std::string>{}) << r.describe();
    if (r.exit_code == 2) {
      EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.describe();
      EXPECT_EQ(join(entries(dir())), join(inputs)) << "leftovers after " << r.describe();
    } else if (r.exit_code == 0) {
      std::set<std::string> want = inputs;
      want.insert(outputs.begin(), outputs.end());
      EXPECT_EQ(join(entries(dir())), join(want)) << r.describe();
      if (!report.empty()) {
        EXPECT_EQ(report_problem(dir() / report), "") << r.describe();
      }
    }
    return r;
  }

  // check-config with the same config and --set arguments as `args` (a run or plan command)
  // must reject it with the same line as `rejected` did.
  void expect_check_config_agrees(const Args& args, const ProcResult& rejected) const {
    if (rejected.exit_code != 2) return;
    Args check = {"check-config", args[1]};
    for (std::size_t i = 2; i + 1 < args.size(); ++i) {
      if (args[i] == "--set") check.insert(check.end(), {"--set", args[i + 1]});
    }
    SCOPED_TRACE(command_line(check));
    const ProcResult r = run(check);
    expect_sane(check, r);
    EXPECT_EQ(r.exit_code, 2) << "check-config accepts what " << args[0]
                              << " rejects: " << rejected.err << "check-config: " << r.describe();
    EXPECT_EQ(r.err, rejected.err) << "check-config and " << args[0] << " disagree";
  }

  // A drone task file (workspace 160, matching configs/drone.yaml) as JSON, with the value at
  // `where` (a JSON pointer) replaced by the raw text `raw`.
  std::string drone_task_file(const std::string& name, const std::string& where,
                              const std::string& raw) const {
    const Robot drone = Robot::from_spec(load_robot_spec("drone", configs()), 160);
    GeneratorOptions o;
    o.obstacles = 3;
    o.tasks = 1;
    o.seed = 5;
    nlohmann::ordered_json j = to_json(generate_tasks(drone, o));
    std::string text;
    if (where.empty()) {
      text = j.dump(1);
    } else {
      j[nlohmann::ordered_json::json_pointer(where)] = "@@RAW@@";
      text = j.dump(1);
      const auto at = text.find("\"@@RAW@@\"");
      text.replace(at, 9, raw);
    }
    return dir_->write(name, text + "\n");
  }

  std::unique_ptr<TempDir> dir_;
};

}  // namespace scalempa::bad_input
