// The scalempa program itself, run as a child process in a fresh directory per test: gen-tasks
// output, check-config output, and the contract for bad input (exit status 2, one error line,
// no output file and no temporary left behind).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/config/json_writer.h"
#include "models/config/run_config.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/workload/task_generator.h"
#include "models/workload/task_set.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

const std::string kBinary = SCALEMPA_BINARY;
const std::string kConfigs = SCALEMPA_CONFIGS;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Result {
  int status = -1;
  std::string out, err;
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("scalempa-cli-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(root_);
    work_ = root_ / "work";  // the program's working directory; captures live beside it
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Runs `scalempa ARGS` in work_.
  Result run(const std::string& args) const {
    const std::string cmd = "cd " + quote(work_.string()) + " && " + quote(kBinary) + " " + args +
                            " >" + quote((root_ / "stdout").string()) + " 2>" +
                            quote((root_ / "stderr").string());
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = slurp(root_ / "stdout");
    r.err = slurp(root_ / "stderr");
    return r;
  }

  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(work_ / name) << text;
    return (work_ / name).string();
  }

  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(work_)) {
      names.insert(e.path().lexically_relative(work_).string());
    }
    return names;
  }

  // Bad input: status 2, exactly one line on stderr, an "error:" line, nothing on stdout, and
  // the directory holds only `inputs` (no output, no *.tmp.*).
  void expect_rejected(const std::string& args, const std::string& message_part,
                       const std::set<std::string>& inputs = {}) const {
    SCOPED_TRACE("scalempa " + args);
    const Result r = run(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("scalempa: error: ", 0), 0u) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(message_part), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(files(), inputs);
  }

  fs::path root_, work_;
};

TEST_F(CliTest, GenTasksWritesALoadableFile) {
  const Result r = run(
      "gen-tasks --robot drone --workspace 60 --obstacles 4 --tasks 3 --seed 9 --out tasks.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(
      r.out.rfind("wrote 3 tasks for drone (4 obstacles, workspace 60, seed 9) to tasks.json", 0),
      0u)
      << r.out;
  EXPECT_EQ(files(), (std::set<std::string>{"tasks.json"}));
  const TaskSet set = load_task_set((work_ / "tasks.json").string());
  EXPECT_EQ(set.robot, "drone");
  EXPECT_EQ(set.tasks.size(), 3u);
  for (const Task& t : set.tasks) EXPECT_EQ(t.obstacles.size(), 4u);
  EXPECT_DOUBLE_EQ(set.setting.workspace, 60);
  EXPECT_EQ(set.setting.obstacles, 4);
  EXPECT_EQ(set.setting.tasks, 3);
  EXPECT_EQ(set.setting.seed, 9u);
  EXPECT_FALSE(set.setting.axis_aligned);
  const Robot drone = Robot::from_spec(load_robot_spec("drone", kConfigs), 60);
  EXPECT_NO_THROW(validate_tasks(set, drone, "tasks.json"));
  // The program writes what the library generates.
  GeneratorOptions o;
  o.obstacles = 4;
  o.tasks = 3;
  o.seed = 9;
  EXPECT_EQ(to_json(set).dump(), to_json(generate_tasks(drone, o)).dump());
}

TEST_F(CliTest, GenTasksForAnArm) {
  const Result r =
      run("gen-tasks --robot rozum --obstacles 6 --tasks 2 --seed 3 --axis-aligned "
          "--out sub.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const TaskSet set = load_task_set((work_ / "sub.json").string());
  EXPECT_EQ(set.robot, "rozum");
  EXPECT_EQ(set.tasks.size(), 2u);
  EXPECT_EQ(set.setting.obstacles, 6);
  EXPECT_TRUE(set.setting.axis_aligned);
  EXPECT_DOUBLE_EQ(set.setting.workspace, 0);
  for (const Task& t : set.tasks) {
    EXPECT_EQ(t.start.size(), 6);
    for (const Obb& b : t.obstacles) EXPECT_EQ(b.rotation, Mat3::Identity());
  }
  EXPECT_NO_THROW(
      validate_tasks(set, Robot::from_spec(load_robot_spec("rozum", kConfigs)), "sub.json"));
}

TEST_F(CliTest, CheckConfigPrintsTheResolvedConfig) {
  const std::string cfg = kConfigs + "/viperx300.yaml";
  const Result r = run("check-config " + quote(cfg) + " --set planner.goal_bias=0.2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.rfind("# " + cfg + ": valid. Resolved config:\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("  goal_bias: 0.2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("name: viperx300"), std::string::npos);
  EXPECT_EQ(files(), std::set<std::string>{});
  // The output is itself a config that loads back to the same thing: resolved again, it is
  // the same text (the variants' own sections included, which only the program's checked
  // loading, with the variant registry, knows).
  write("resolved.yaml", r.out);
  const Result again = run("check-config resolved.yaml");
  ASSERT_EQ(again.status, 0) << again.err;
  // The comment lines name the sources, which differ; the config does not.
  const auto body = [](const std::string& out) {
    std::istringstream in(out);
    std::string kept, line;
    while (std::getline(in, line)) {
      if (line.rfind('#', 0) != 0) kept += line + "\n";
    }
    return kept;
  };
  EXPECT_EQ(body(again.out), body(r.out));
  EXPECT_NE(r.out.find("    grid:\n      cell_latency: 1\n"), std::string::npos) << r.out;
}

TEST_F(CliTest, MissingConfigFile) {
  expect_rejected("check-config nothere.yaml", "nothere.yaml: cannot read");
}

TEST_F(CliTest, MalformedYamlConfig) {
  write("bad.yaml", "robot: drone\nplanner:\n  stride: 1\n   goal_bias: 2\n");
  expect_rejected("check-config bad.yaml", "bad.yaml:4: malformed YAML", {"bad.yaml"});
}

TEST_F(CliTest, UnknownKeyInConfig) {
  write("unk.yaml", "robot: drone\nworkload:\n  tasks: 3\n  obstacle: 2\n");
  expect_rejected("check-config unk.yaml", "unk.yaml:4: workload.obstacle: unknown key",
                  {"unk.yaml"});
  expect_rejected("check-config " + quote(kConfigs + "/drone.yaml") + " --set planner.strde=1",
                  "planner.strde: unknown key", {"unk.yaml"});
}

TEST_F(CliTest, SetOutOfRange) {
  expect_rejected("check-config " + quote(kConfigs + "/drone.yaml") + " --set planner.stride=-0.5",
                  "--set planner.stride=-0.5: planner.stride: value -0.5 is out of range");
  expect_rejected(
      "check-config " + quote(kConfigs + "/rozum.yaml") + " --set planner.goal_bias=1.5",
      "planner.goal_bias: value 1.5 is out of range");
}

TEST_F(CliTest, CheckConfigRobotThatCannotBeBuilt) {
  // The body does not fit the workspace: only building the robot finds it; the config is named.
  expect_rejected(
      "check-config " + quote(kConfigs + "/drone.yaml") + " --set workload.workspace=1.5",
      "--set workload.workspace=1.5: workload.workspace: robot drone: its body does not fit");
}

TEST_F(CliTest, GenTasksUnknownRobot) {
  expect_rejected("gen-tasks --robot nobot --obstacles 2 --tasks 2 --out t.json",
                  "--robot nobot: no such robot");
}

TEST_F(CliTest, GenTasksWorkspaceForAnArm) {
  expect_rejected("gen-tasks --robot baxter --workspace 10 --obstacles 2 --tasks 2 --out t.json",
                  "--workspace: only the drone takes a workspace");
}

TEST_F(CliTest, GenTasksTooClutteredForAStart) {
  expect_rejected(
      "gen-tasks --robot drone --workspace 4 --obstacles 30 --tasks 2 --seed 1 --max-tries 5 "
      "--out t.json",
      "no collision-free start found in 5 tries");
  // A file already at the output path is left as it was.
  write("t.json", "old\n");
  expect_rejected(
      "gen-tasks --robot drone --workspace 4 --obstacles 30 --tasks 2 --max-tries 5 --out t.json",
      "no collision-free start", {"t.json"});
  EXPECT_EQ(slurp(work_ / "t.json"), "old\n");
}

TEST_F(CliTest, GenTasksOutputInAMissingDirectory) {
  expect_rejected("gen-tasks --robot drone --obstacles 2 --tasks 2 --out nodir/t.json",
                  "nodir/t.json: cannot write: the folder nodir does not exist");
}

TEST_F(CliTest, GenTasksBadArguments) {
  expect_rejected("gen-tasks --robot drone --tasks 2 --out t.json", "--obstacles: required");
  expect_rejected("gen-tasks --robot drone --obstacles 2 --tasks 2", "--out: required");
  expect_rejected("gen-tasks --robot drone --obstacles two --out t.json",
                  "--obstacles two: expected a number");
  expect_rejected("gen-tasks --robot drone --obstacles 2 --tasks 0 --out t.json",
                  "--tasks 0: must be from 1 to 100000");
  expect_rejected("gen-tasks --robot drone --obstacles 2 --colour red --out t.json",
                  "--colour: unknown option");
}

TEST_F(CliTest, UnknownCommand) {
  const Result r = run("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("scalempa: error: unknown command 'frobnicate'\n", 0), 0u) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(CliTest, PlannerFeatureContradictingTheVariantNamesBothKeys) {
  expect_rejected("check-config " + quote(kConfigs + "/drone.yaml") +
                      " --set architecture.neighbor_search.variant=brute"
                      " --set planner.features.grid_neighbor_search=true",
                  "planner.features.grid_neighbor_search: true contradicts "
                  "architecture.neighbor_search.variant 'brute'");
}

}  // namespace
}  // namespace scalempa
