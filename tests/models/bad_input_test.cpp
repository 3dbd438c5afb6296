// The promise of issue 8 for bad input, checked on the scalempa program as a child process, one
// fresh folder per test: every failure is exactly one line
//   scalempa: error: SOURCE[:LINE]: key.path: what is wrong
// with exit status 2 (never 3, never a signal); outputs appear only when the whole command
// succeeds and no temporary is left; outputs replace only regular files; reports hold only
// finite numbers; check-config rejects what run, plan and gen-tasks reject, with the same line;
// duplicate YAML keys are an error; planner.time_limit_s exists; SIGINT/SIGTERM stop a run
// within a second. Every case of the issue's repro corpus is here.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/workload/task_generator.h"
#include "models/workload/task_set.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using Args = std::vector<std::string>;

// Small workloads so each command runs fast.
const Args kSmall = {"--set", "workload.tasks=1", "--set", "planner.max_iterations=300"};
// "Bounded" for the slow repro cases: done (exit 0 or 2) in a few seconds, where they took
// minutes or exhausted memory before (AddressSanitizer slows the program about fivefold).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kFewSeconds = 30;
constexpr double kKillAfter = 120;
#else
constexpr double kFewSeconds = 5;
constexpr double kKillAfter = 20;
#endif

Args cat(Args a, const Args& b) {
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

// --- the SRAM macro table -------------------------------------------------------------------

TEST_F(BadInput, SramMacroWidthBelowOneBitIsRejectedByRunAndCheckConfig) {
  // Was SIGFPE in run, and check-config called it valid.
  const std::string set = "architecture.tech.sram_macro.max_width_bits=0.5";
  const Args args =
      cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")});
  const ProcResult r = expect_rejected(args, {"architecture.tech.sram_macro.max_width_bits"});
  EXPECT_TRUE(starts_with(r.err, "scalempa: error: --set " + set + ": ")) << r.err;
  expect_check_config_agrees(args, r);
  // check-config on its own.
  expect_rejected({"check-config", config("drone"), "--set", set},
                  {"--set " + set, "architecture.tech.sram_macro.max_width_bits"});
}

TEST_F(BadInput, SramMacroOfAnExabyte) {
  // Was SIGFPE.
  const Args args =
      cat(cat({"run", config("drone")}, kSmall),
          {"--set", "architecture.tech.sram_macro.max_macro_kb=1e18", "--report", path("r.json")});
  const ProcResult r = expect_clean(args, {"r.json"}, {}, kKillAfter, "r.json");
  if (r.exit_code == 2) {
    EXPECT_NE(r.err.find("architecture.tech.sram_macro.max_macro_kb"), std::string::npos) << r.err;
  }
  expect_check_config_agrees(args, r);
}

TEST_F(BadInput, SramTableMissNamesTheKey) {
  // "multires_hash_grid_memory (grid: ...): technology table '28nm': no SRAM row" named no key.
  const std::string set = "planner.node_grid.entries=1";
  const Args args =
      cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")});
  const ProcResult r = expect_rejected(args, {"planner.node_grid.entries"});
  EXPECT_TRUE(starts_with(r.err, "scalempa: error: --set " + set + ": planner.node_grid.entries: "))
      << r.err;
  expect_check_config_agrees(args, r);
}

// --- values that used to crash or poison the report -----------------------------------------

TEST_F(BadInput, NonUtf8ArchitectureName) {
  // Was json type_error 316, exit 3, after the whole simulation.
  const Args args = cat(cat({"run", config("drone")}, kSmall),
                        {"--set", "architecture.name=\xff", "--report", path("r.json")});
  const ProcResult r = expect_clean(args, {"r.json"}, {}, kKillAfter, "r.json");
  if (r.exit_code == 2) {
    EXPECT_NE(r.err.find("architecture.name"), std::string::npos) << r.err;
  }
  expect_check_config_agrees(args, r);
  const Args plan =
      cat(cat({"plan", config("drone")}, kSmall),
          {"--set", "robot.name=\xfe\xff", "--planner", "grid", "--report", path("p.json")});
  expect_check_config_agrees(plan, expect_clean(plan, {"p.json"}, {}, kKillAfter, "p.json"));
}

TEST_F(BadInput, TinyStride) {
  for (const char* cmd : {"run", "plan"}) {
    Args args = cat(cat({cmd, config("drone")}, kSmall),
                    {"--set", "planner.stride=1e-300", "--report", path("r.json")});
    if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
    expect_check_config_agrees(args, expect_clean(args, {"r.json"}, {}, kFewSeconds, "r.json"));
    fs::remove(path("r.json"));
  }
}

TEST_F(BadInput, TinyFinestCell) {
  // The report had null.
  for (const char* cmd : {"run", "plan"}) {
    Args args = cat(cat({cmd, config("drone")}, kSmall),
                    {"--set", "planner.node_grid.finest_cell=1e-300", "--report", path("r.json")});
    if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
    expect_check_config_agrees(args, expect_clean(args, {"r.json"}, {}, kFewSeconds, "r.json"));
    fs::remove(path("r.json"));
  }
}

TEST_F(BadInput, HugeMultiplierEnergy) {
  // The power came out inf.
  const Args args =
      cat(cat({"run", config("drone")}, kSmall),
          {"--set", "architecture.tech.multiplier16.energy_pj=1e308", "--report", path("r.json")});
  expect_check_config_agrees(args, expect_clean(args, {"r.json"}, {}, kKillAfter, "r.json"));
}

TEST_F(BadInput, RozumWithAKilometreLink) {
  // Was std::bad_alloc, exit 3 (and today it runs for minutes).
  for (const char* cmd : {"run", "plan"}) {
    Args args = {cmd,        config("rozum"),
                 "--set",    "workload.tasks=1",
                 "--set",    "robot.joints.1.dh.a=1000",
                 "--report", path("r.json")};
    if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
    expect_check_config_agrees(args, expect_clean(args, {"r.json"}, {}, kFewSeconds, "r.json"));
    fs::remove(path("r.json"));
  }
}

// --- slow settings: rejected up front or fast ----------------------------------------------

TEST_F(BadInput, ViperxStrideOfAThousandIsBounded) {
  // 23 s per task.
  for (const char* cmd : {"run", "plan"}) {
    Args args = {cmd,     config("viperx300"),   "--set",    "workload.tasks=1",
                 "--set", "planner.stride=1000", "--report", path("r.json")};
    if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
    expect_check_config_agrees(args, expect_clean(args, {"r.json"}, {}, kFewSeconds, "r.json"));
    fs::remove(path("r.json"));
  }
}

TEST_F(BadInput, RozumWithHundredRadianLimitsIsBounded) {
  // 9.8 s per task.
  for (const char* cmd : {"run", "plan"}) {
    Args args = {cmd, config("rozum"), "--set", "workload.tasks=1"};
    for (int n = 0; n < 6; ++n) {
      args = cat(args, {"--set", "robot.joints." + std::to_string(n) + ".limits=[-100,100]"});
    }
    args = cat(args, {"--report", path("r.json")});
    if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
    expect_check_config_agrees(args, expect_clean(args, {"r.json"}, {}, kFewSeconds, "r.json"));
    fs::remove(path("r.json"));
  }
}

// --- task files ------------------------------------------------------------------------------

TEST_F(BadInput, TaskFileNumberOverflow) {
  // Was "number overflow parsing", exit 3.
  struct Case {
    const char* where;
    const char* raw;
    const char* key;
  };
  const Case cases[] = {{"/tasks/0/start/0", "1e999", "tasks.0.start"},
                        {"/tasks/0/obstacles/1/center/2", "-1e999", "tasks.0.obstacles.1.center"},
                        {"/setting/workspace", "1e999", "setting.workspace"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.where);
    const std::string tasks = drone_task_file("tasks.json", c.where, c.raw);
    for (const char* cmd : {"run", "plan"}) {
      Args args =
          cat(cat({cmd, config("drone")}, kSmall), {"--tasks", tasks, "--report", path("r.json")});
      if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
      const ProcResult r = expect_rejected(args, {}, {"tasks.json"});
      EXPECT_TRUE(starts_with(r.err, "scalempa: error: " + tasks + ":")) << r.err;
      // Where: the key path (tasks.0.start...) or, as for malformed YAML, the line.
      EXPECT_TRUE(
          r.err.find(c.key) != std::string::npos ||
          std::regex_search(r.err, std::regex("^scalempa: error: [^\\n]*tasks\\.json:[0-9]+: ")))
          << "neither the key " << c.key << " nor a line named: " << r.err;
    }
  }
  // The unmodified file runs (the test's own sanity check).
  const std::string good = drone_task_file("tasks.json", "", "");
  const Args ok = cat(cat({"plan", config("drone")}, kSmall),
                      {"--tasks", good, "--planner", "grid", "--report", path("r.json")});
  const ProcResult r = run(ok);
  EXPECT_EQ(r.exit_code, 0) << command_line(ok) << ": " << r.describe();
}

// --- --set arguments --------------------------------------------------------------------------

TEST_F(BadInput, SetWithANewlineIsOneLine) {
  const std::vector<std::string> sets = {
      "planner.str\nide=1", "planner.stride=1\n2", "planner.stride=[1,\n2]",
      "workload.tasks_file=\"no\\nsuch.json\"", "architecture.sampling.variant=\"no\\nsuch\""};
  for (const auto& set : sets) {
    expect_rejected({"check-config", config("drone"), "--set", set});
    const Args args =
        cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")});
    expect_check_config_agrees(args, expect_rejected(args));
  }
}

TEST_F(BadInput, SetOfAWholeSectionIsBlamedOnTheSet) {
  for (const std::string set : {"robot={}", "robot=[]", "planner=[]"}) {
    for (const Args& args :
         {Args{"check-config", config("drone"), "--set", set},
          cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")})}) {
      const ProcResult r = expect_rejected(args);
      EXPECT_TRUE(starts_with(r.err, "scalempa: error: --set " + set + ": ")) << r.err;
      EXPECT_EQ(r.err.find("drone.yaml:1"), std::string::npos) << r.err;
    }
  }
}

TEST_F(BadInput, CheckConfigRejectsAnUnknownCollisionVariant) {
  const std::string set = "architecture.collision_check.variant=nosuch";
  const ProcResult r = expect_rejected({"check-config", config("drone"), "--set", set},
                                       {"architecture.collision_check.variant"});
  EXPECT_TRUE(starts_with(r.err, "scalempa: error: --set " + set + ": ")) << r.err;
  const Args args =
      cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")});
  const ProcResult by_run = expect_rejected(args);
  EXPECT_EQ(by_run.err, r.err) << "run and check-config disagree";
}

TEST_F(BadInput, AReferenceNameTooLongForAFileName) {
  // Found by the fuzz test: "internal error: filesystem error: status: File name too long", exit 3.
  const std::string name(300, 'x');
  for (const char* key : {"robot", "architecture", "architecture.tech"}) {
    const std::string set = std::string(key) + "=" + name;
    const ProcResult r = expect_rejected({"check-config", config("drone"), "--set", set}, {key});
    const Args args =
        cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")});
    expect_check_config_agrees(args, expect_rejected(args));
  }
}

// --- workload generation ----------------------------------------------------------------------

TEST_F(BadInput, WorkloadGenerationFailureNamesAKey) {
  const Args sets = {"--set", "workload.tasks=1",     "--set", "workload.obstacles=5000",
                     "--set", "workload.workspace=40"};
  const std::regex form("scalempa: error: [^\n]*?(:[0-9]+)?: workload\\.[a-z_]+: [^\n]+\n");
  for (const char* cmd : {"run", "plan"}) {
    Args args = cat(cat({cmd, config("drone")}, sets), {"--report", path("r.json")});
    if (std::string(cmd) == "plan") args = cat(args, {"--planner", "grid"});
    const ProcResult r = expect_rejected(args);
    EXPECT_TRUE(std::regex_match(r.err, form)) << "no workload key named: " << r.err;
    expect_check_config_agrees(args, r);
  }
}

// --- outputs ---------------------------------------------------------------------------------

TEST_F(BadInput, VcdIntoAMissingFolder) {
  // Was SystemC's E701, two lines.
  const std::string vcd = path("nodir/v.vcd");
  const Args args = cat(cat({"run", config("drone")}, kSmall),
                        {"--report", path("r.json"), "--vcd", vcd, "--trace", path("t.json")});
  expect_rejected(args, {vcd});
}

TEST_F(BadInput, NoOutputLeftWhenTheReportCannotBeWritten) {
  const Args run_args =
      cat(cat({"run", config("drone")}, kSmall),
          {"--trace", path("t.json"), "--vcd", path("v.vcd"), "--report", path("nodir/r.json")});
  expect_rejected(run_args, {path("nodir/r.json")});
  const Args plan_args =
      cat(cat({"plan", config("drone")}, kSmall),
          {"--planner", "grid", "--csv", path("c.csv"), "--report", path("nodir/p.json")});
  expect_rejected(plan_args, {path("nodir/p.json")});
}

TEST_F(BadInput, AFolderAsAnOutput) {
  fs::create_directories(path("out"));
  const std::set<std::string> inputs = {"out"};
  expect_rejected(cat(cat({"run", config("drone")}, kSmall),
                      {"--report", path("out"), "--trace", path("t.json")}),
                  {path("out")}, inputs);
  expect_rejected(cat(cat({"run", config("drone")}, kSmall),
                      {"--report", path("r.json"), "--vcd", path("out")}),
                  {path("out")}, inputs);
  expect_rejected(
      cat(cat({"plan", config("drone")}, kSmall), {"--planner", "grid", "--report", path("out")}),
      {path("out")}, inputs);
  expect_rejected(cat(cat({"plan", config("drone")}, kSmall),
                      {"--planner", "grid", "--report", path("p.json"), "--csv", path("out")}),
                  {path("out")}, inputs);
  expect_rejected(
      {"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1", "--out", path("out")},
      {path("out")}, inputs);
  EXPECT_TRUE(fs::is_directory(path("out")));
}

TEST_F(BadInput, ACharacterDeviceAsAnOutput) {
  const std::string dev = path("fakedev");
  if (mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
    GTEST_SKIP() << "mknod failed (not root?)";
  }
  const std::set<std::string> inputs = {"fakedev"};
  const std::vector<Args> commands = {
      cat(cat({"run", config("drone")}, kSmall), {"--report", dev}),
      cat(cat({"run", config("drone")}, kSmall), {"--report", path("r.json"), "--vcd", dev}),
      cat(cat({"run", config("drone")}, kSmall), {"--report", path("r.json"), "--trace", dev}),
      cat(cat({"plan", config("drone")}, kSmall), {"--planner", "grid", "--report", dev}),
      cat(cat({"plan", config("drone")}, kSmall),
          {"--planner", "grid", "--report", path("p.json"), "--csv", dev}),
      {"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1", "--out", dev}};
  for (const Args& args : commands) {
    expect_rejected(args, {dev}, inputs);
    struct stat st {};
    ASSERT_EQ(lstat(dev.c_str(), &st), 0) << "the device node is gone after " << command_line(args);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced by " << command_line(args);
    EXPECT_EQ(st.st_rdev, makedev(1, 7));
    if (!S_ISCHR(st.st_mode)) {  // put it back for the next command
      fs::remove(dev);
      ASSERT_EQ(mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
    }
  }
}

TEST_F(BadInput, AFifoAsAnOutput) {
  const std::string fifo = path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0666), 0);
  const std::set<std::string> inputs = {"fifo"};
  for (const Args& args :
       {cat(cat({"run", config("drone")}, kSmall), {"--report", fifo}),
        cat(cat({"plan", config("drone")}, kSmall), {"--planner", "grid", "--report", fifo})}) {
    expect_rejected(args, {fifo}, inputs, 10);
    struct stat st {};
    ASSERT_EQ(lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by " << command_line(args);
    if (!S_ISFIFO(st.st_mode)) {
      fs::remove(fifo);
      ASSERT_EQ(mkfifo(fifo.c_str(), 0666), 0);
    }
  }
}

// --- config files --------------------------------------------------------------------------------

TEST_F(BadInput, DuplicateKeysNameBothLines) {
  const std::string nested = dir_->write("nested.yaml",
                                         "robot: drone\n"              // 1
                                         "workload:\n"                 // 2
                                         "  tasks: 1\n"                // 3
                                         "planner:\n"                  // 4
                                         "  stride: 2.0\n"             // 5
                                         "  max_iterations: 300\n"     // 6
                                         "  goal_bias: 0.05\n"         // 7
                                         "  stride: 3.0\n"             // 8
                                         "architecture: scalempa\n");  // 9
  const std::string top = dir_->write("top.yaml",
                                      "robot: drone\n"            // 1
                                      "workload: {tasks: 1}\n"    // 2
                                      "architecture: scalempa\n"  // 3
                                      "robot: rozum\n");          // 4
  const std::set<std::string> inputs = {"nested.yaml", "top.yaml"};
  struct Case {
    std::string file, key, first, second;
  };
  for (const Case& c : {Case{nested, "planner.stride", "5", "8"}, Case{top, "robot", "1", "4"}}) {
    for (const Args& args :
         {Args{"check-config", c.file},
          Args{"run", c.file, "--set", "planner.max_iterations=300", "--report", path("r.json")}}) {
      const ProcResult r = expect_rejected(args, {c.key}, inputs);
      ASSERT_TRUE(starts_with(r.err, "scalempa: error: " + c.file + ":")) << r.err;
      const std::string rest =
          r.err.substr(std::string("scalempa: error: ").size() + c.file.size());
      EXPECT_TRUE(std::regex_search(rest, std::regex("(^|[^0-9])" + c.first + "([^0-9]|$)")) &&
                  std::regex_search(rest, std::regex("(^|[^0-9])" + c.second + "([^0-9]|$)")))
          << "both lines (" << c.first << " and " << c.second << ") not named: " << r.err;
    }
  }
}

// --- the per-task wall-clock limit ------------------------------------------------------------

TEST_F(BadInput, PlannerTimeLimit) {
  const ProcResult shown =
      run({"check-config", config("drone"), "--set", "planner.time_limit_s=0.5"});
  EXPECT_EQ(shown.exit_code, 0) << shown.describe();
  EXPECT_NE(shown.out.find("time_limit_s: 0.5"), std::string::npos) << shown.out;
  expect_rejected({"check-config", config("drone"), "--set", "planner.time_limit_s=-1"},
                  {"planner.time_limit_s"});
  expect_rejected({"check-config", config("drone"), "--set", "planner.time_limit_s=abc"},
                  {"planner.time_limit_s"});
  // A task that never reaches the goal stops at the limit.
  const Args args = {"plan",      config("drone"),
                     "--set",     "workload.tasks=1",
                     "--set",     "planner.max_iterations=10000000",
                     "--set",     "planner.goal_bias=0",
                     "--set",     "planner.goal_tolerance=1e-9",
                     "--set",     "planner.time_limit_s=0.5",
                     "--planner", "tree",
                     "--report",  path("r.json")};
  const ProcResult r = expect_clean(args, {"r.json"}, {}, kFewSeconds, "r.json");
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto report = nlohmann::json::parse(slurp(path("r.json")));
  ASSERT_EQ(report["tasks"].size(), 1u);
  EXPECT_EQ(report["tasks"][0].value("termination", ""), "time_limit");
  EXPECT_FALSE(report["tasks"][0].value("success", true));
}

// --- signals ---------------------------------------------------------------------------------

TEST_F(BadInput, InterruptStopsARunAndRemovesTemporaries) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(strsignal(sig));
    const Args args = {"run",      config("drone"), "--set", "workload.tasks=400",
                       "--report", path("r.json"),  "--vcd", path("v.vcd"),
                       "--trace",  path("t.json")};
    ProcOptions o;
    o.timeout_s = 10;
    o.signal_after_s = 0.5;
    o.signal = sig;
    std::vector<std::string> argv{binary()};
    argv.insert(argv.end(), args.begin(), args.end());
    const ProcResult r = run_process(argv, o);
    ASSERT_GT(r.seconds, 0.5) << "finished before the signal: " << r.describe();
    EXPECT_FALSE(r.timed_out) << r.describe();
    EXPECT_LE(r.after_signal_s, 1.0) << command_line(args) << ": " << r.describe();
    EXPECT_NE(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.exit_code, 3) << r.describe();
    EXPECT_EQ(join(entries(dir())), join({})) << "left after the signal: " << r.describe();
    for (const auto& e : entries(dir())) fs::remove_all(dir() / e);
  }
}

}  // namespace
}  // namespace scalempa
