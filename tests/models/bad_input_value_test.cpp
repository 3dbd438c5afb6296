// Bad input, the values of issue 8's repro corpus: SRAM macro table entries, values that used to
// crash the program or poison its report, slow settings that must be rejected up front or run
// fast, and numbers that overflow in a task file (bad_input_harness.h has the promise).
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "bad_input_harness.h"
#include "cli_harness.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using namespace bad_input;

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
  const std::string set = "architecture.memories.multires_hash_grid.entries=1";
  const Args args =
      cat(cat({"run", config("drone")}, kSmall), {"--set", set, "--report", path("r.json")});
  const ProcResult r = expect_rejected(args, {"architecture.memories.multires_hash_grid.entries"});
  EXPECT_TRUE(starts_with(r.err, "scalempa: error: --set " + set +
                                     ": architecture.memories.multires_hash_grid.entries: "))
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

}  // namespace
}  // namespace scalempa
