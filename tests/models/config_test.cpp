// Run configs: loading the shipped configs, defaults, --set overrides, the error messages (file,
// line, key path) and the resolved config's round trip through YAML.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "models/config/json_writer.h"
#include "models/config/run_config.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

const std::string kConfigs = SCALEMPA_CONFIGS;

// A fresh directory per test, removed afterwards.
class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("scalempa-config-" + std::to_string(::getpid()) + "-" +
                                        info->test_suite_name() + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

  // The InputError message of loading `path`; fails the test if it loads.
  static std::string load_error(const std::string& path, const Overrides& overrides = {}) {
    try {
      load_run_config(path, overrides);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError loading " << path;
    return "";
  }

  static Overrides sets(std::initializer_list<const char*> assignments) {
    Overrides o;
    for (const char* a : assignments) add_override(o, a);
    return o;
  }

  fs::path dir_;
};

std::string shipped(const std::string& name) {
  return kConfigs + "/" + name + ".yaml";
}

::testing::AssertionResult Contains(const std::string& haystack, const std::string& needle) {
  if (haystack.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << needle << "' not in: " << haystack;
}
#define EXPECT_HAS(haystack, needle) EXPECT_TRUE(Contains(haystack, needle))

TEST_F(ConfigTest, EveryShippedConfigLoads) {
  struct Expect {
    const char* name;
    const char* kind;
    int joints;
    int obstacles;
    double stride;
  };
  for (const Expect& e :
       {Expect{"drone", "drone", 0, 40, 2.0}, Expect{"viperx300", "serial", 5, 15, 0.1},
        Expect{"rozum", "serial", 6, 15, 0.1}, Expect{"baxter", "serial", 7, 15, 0.1}}) {
    SCOPED_TRACE(e.name);
    const RunConfig c = load_run_config(shipped(e.name));
    EXPECT_EQ(c.format_version, kConfigFormatVersion);
    EXPECT_EQ(c.robot.name, e.name);
    EXPECT_EQ(c.robot.kind, e.kind);
    EXPECT_EQ(static_cast<int>(c.robot.joints.size()), e.joints);
    EXPECT_EQ(c.workload.obstacles, e.obstacles);
    EXPECT_EQ(c.workload.tasks, 50);
    EXPECT_DOUBLE_EQ(c.planner.stride, e.stride);
    EXPECT_EQ(c.architecture.name, "scalempa");
    EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 500);
    // The robot came by name from configs/robots: the same as loading that file directly.
    RobotSpec direct = load_robot_spec(e.name, kConfigs);
    RobotSpec loaded = c.robot;
    EXPECT_EQ(JsonWriter::write(loaded), JsonWriter::write(direct));
    const Robot robot = Robot::from_spec(c.robot, c.workload.workspace);
    EXPECT_EQ(robot.dof(), e.joints == 0 ? 3 : e.joints);
  }
  const RunConfig drone = load_run_config(shipped("drone"));
  EXPECT_DOUBLE_EQ(drone.workload.workspace, 160);
  EXPECT_EQ(drone.robot.environment.blocks.size(), 10u);
  const RunConfig baxter = load_run_config(shipped("baxter"));
  EXPECT_DOUBLE_EQ(baxter.robot.joints[3].limits[0], -0.05);
  EXPECT_DOUBLE_EQ(baxter.robot.base.rpy[2], -0.7854);
}

TEST_F(ConfigTest, DefaultsApplyForAbsentKeys) {
  const RunConfig c = load_run_config(write("min.yaml", "robot: drone\n"));
  const WorkloadConfig w;
  const PlannerConfig p;
  EXPECT_EQ(c.workload.tasks_file, "");
  EXPECT_DOUBLE_EQ(c.workload.workspace, w.workspace);
  EXPECT_EQ(c.workload.obstacles, 10);
  EXPECT_EQ(c.workload.tasks, 50);
  EXPECT_EQ(c.workload.seed, 1);
  EXPECT_FALSE(c.workload.axis_aligned);
  EXPECT_EQ(c.workload.max_tries, 10000);
  EXPECT_DOUBLE_EQ(c.planner.stride, p.stride);
  EXPECT_DOUBLE_EQ(c.planner.goal_bias, 0.05);
  EXPECT_EQ(c.planner.max_iterations, 20000);
  EXPECT_DOUBLE_EQ(c.planner.resolution(), c.planner.stride / 8);
  EXPECT_DOUBLE_EQ(c.planner.tolerance(), c.planner.stride);
  EXPECT_EQ(c.architecture.name, "scalempa");
  EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 500);

  // Keys a file leaves out keep their defaults next to the ones it sets.
  const RunConfig d = load_run_config(shipped("drone"));
  EXPECT_DOUBLE_EQ(d.planner.goal_bias, 0.05);
  EXPECT_DOUBLE_EQ(d.planner.collision_resolution, 0);
  EXPECT_FALSE(d.workload.axis_aligned);
  // ... also in a robot file: rozum's joints give no limits, viperx300 no base.
  const RunConfig r = load_run_config(shipped("rozum"));
  for (const JointSpec& j : r.robot.joints) {
    EXPECT_DOUBLE_EQ(j.limits[0], -3.141592653589793);
    EXPECT_DOUBLE_EQ(j.limits[1], 3.141592653589793);
    EXPECT_DOUBLE_EQ(j.dh.theta_offset, 0);
  }
  const RunConfig v = load_run_config(shipped("viperx300"));
  EXPECT_EQ(v.robot.base.xyz, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(v.robot.environment.reach, 0);
}

TEST_F(ConfigTest, OverridesChangeNestedKeys) {
  const RunConfig c = load_run_config(
      shipped("drone"),
      sets({"planner.stride=0.5", "workload.obstacles=3", "workload.axis_aligned=true"}));
  EXPECT_DOUBLE_EQ(c.planner.stride, 0.5);
  EXPECT_EQ(c.workload.obstacles, 3);
  EXPECT_TRUE(c.workload.axis_aligned);
  EXPECT_DOUBLE_EQ(c.workload.workspace, 160);  // untouched

  // A key inside the referenced robot file.
  const RunConfig b =
      load_run_config(shipped("drone"), sets({"robot.body_half_extents=[2, 2, 1]"}));
  EXPECT_EQ(b.robot.body_half_extents, (std::vector<double>{2, 2, 1}));
  EXPECT_EQ(b.robot.environment.blocks.size(), 10u);

  // A list item of the robot file.
  const RunConfig v = load_run_config(
      shipped("viperx300"), sets({"robot.joints.0.limits=[-1, 1]", "robot.environment.blocks=[]"}));
  EXPECT_EQ(v.robot.joints[0].limits, (std::vector<double>{-1, 1}));
  EXPECT_DOUBLE_EQ(v.robot.joints[1].limits[0], -1.85004900);  // the others stay
  EXPECT_EQ(v.robot.joints.size(), 5u);

  // Into a section the file does not have.
  const RunConfig a =
      load_run_config(write("min.yaml", "robot: drone\n"), sets({"architecture.clock_mhz=250"}));
  EXPECT_DOUBLE_EQ(a.architecture.clock_mhz, 250);

  // The robot reference itself.
  const RunConfig r = load_run_config(shipped("drone"), sets({"robot=rozum"}));
  EXPECT_EQ(r.robot.name, "rozum");
  EXPECT_EQ(r.robot.joints.size(), 6u);
}

TEST_F(ConfigTest, UnknownOverrideThrows) {
  std::string m = load_error(shipped("drone"), sets({"planner.bogus=1"}));
  EXPECT_HAS(m, "--set planner.bogus=1");
  EXPECT_HAS(m, "planner.bogus: unknown key");
  m = load_error(shipped("viperx300"), sets({"robot.joints.7.limits=[0, 1]"}));  // 5 joints
  EXPECT_HAS(m, "robot.joints.7.limits: unknown key");
  m = load_error(shipped("drone"), sets({"nosection.key=1"}));
  EXPECT_HAS(m, "nosection.key: unknown key");
  Overrides o;
  EXPECT_THROW(add_override(o, "no-equals-sign"), InputError);
  EXPECT_THROW(add_override(o, "=1"), InputError);
}

TEST_F(ConfigTest, UnknownKeyNamesFileLineAndPath) {
  const std::string f = write("unknown.yaml",
                              "# comment\n"
                              "robot: drone\n"
                              "planner:\n"
                              "  stride: 1.0\n"
                              "  strid: 2.0\n");
  const std::string m = load_error(f);
  EXPECT_HAS(m, f + ":5: planner.strid: unknown key");
  EXPECT_HAS(m, "stride");  // lists the known keys

  const std::string top = write("top.yaml", "robot: drone\n\nworkloads:\n  tasks: 3\n");
  EXPECT_HAS(load_error(top), top + ":3: workloads: unknown key");
}

TEST_F(ConfigTest, UnknownKeyInReferencedRobotFileAndListItem) {
  std::ifstream in(kConfigs + "/robots/viperx300.yaml");
  std::string robot((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string good = write("arms/vx.yaml", robot);
  const std::string cfg = write("run.yaml", "robot: arms/vx.yaml\n");
  EXPECT_EQ(load_run_config(cfg).robot.name, "viperx300");  // relative to the file naming it

  // A key appended to the robot file is on the line after its last.
  const auto lines = std::count(robot.begin(), robot.end(), '\n');
  ASSERT_GT(lines, 20);
  write("arms/vx.yaml", robot + "colour: red\n");
  EXPECT_HAS(load_error(cfg), fs::path(good).lexically_normal().string() + ":" +
                                  std::to_string(lines + 1) + ": robot.colour: unknown key");

  // A key inside joint 1's (shoulder's) flow map, on that joint's line.
  std::string bad = robot;
  const std::string joint = "- {name: shoulder, ";
  ASSERT_NE(bad.find(joint), std::string::npos);
  const auto joint_line =
      1 + std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(bad.find(joint)), '\n');
  bad.replace(bad.find(joint), joint.size(), "- {name: shoulder, gear: 3, ");
  write("arms/vx.yaml", bad);
  EXPECT_HAS(load_error(cfg),
             "vx.yaml:" + std::to_string(joint_line) + ": robot.joints.1.gear: unknown key");
}

TEST_F(ConfigTest, WrongTypeNamesKey) {
  std::string f = write("t1.yaml", "robot: drone\nplanner:\n  stride: fast\n");
  std::string m = load_error(f);
  EXPECT_HAS(m, f + ":3: planner.stride: expected a number, got 'fast'");

  f = write("t2.yaml", "robot: drone\nworkload:\n  obstacles: [1, 2]\n");
  EXPECT_HAS(load_error(f), f + ":3: workload.obstacles: expected a whole number, got a list");

  f = write("t3.yaml", "robot: drone\nworkload:\n  tasks: 2.5\n");
  EXPECT_HAS(load_error(f), "workload.tasks: expected a whole number");

  f = write("t4.yaml", "robot: drone\nworkload:\n  axis_aligned: maybe\n");
  EXPECT_HAS(load_error(f), f + ":3: workload.axis_aligned: expected true or false");

  f = write("t5.yaml", "robot: drone\nplanner: 3\n");
  EXPECT_HAS(load_error(f), f + ":2: planner: expected a section");

  f = write("t6.yaml", "robot: drone\narchitecture:\n  name: [a, b]\n");
  EXPECT_HAS(load_error(f), "architecture.name: expected a name, got a list");

  // Through --set too (no line: the value is not in a file).
  m = load_error(shipped("drone"), sets({"planner.stride=[1, 2]"}));
  EXPECT_HAS(m, "--set planner.stride=[1, 2]: planner.stride: expected a number, got a list");
  m = load_error(shipped("drone"), sets({"robot.body_half_extents=big"}));
  EXPECT_HAS(m, "robot.body_half_extents: expected a list of numbers");
  m = load_error(shipped("drone"), sets({"robot.body_half_extents=[1, 2]"}));
  EXPECT_HAS(m, "robot.body_half_extents: expected 3 numbers, got 2");
}

TEST_F(ConfigTest, OutOfRangeNamesKey) {
  std::string f = write("r1.yaml", "robot: drone\nplanner:\n  stride: -2\n");
  EXPECT_HAS(load_error(f), f + ":3: planner.stride: value -2 is out of range ([1e-06, 1e+06])");
  f = write("r2.yaml", "robot: drone\nplanner:\n  goal_bias: 1.5\n");
  EXPECT_HAS(load_error(f), f + ":3: planner.goal_bias: value 1.5 is out of range ([0, 1])");
  f = write("r3.yaml", "robot: drone\nworkload:\n  tasks: 0\n");
  EXPECT_HAS(load_error(f), "workload.tasks: value 0 is out of range");
  EXPECT_HAS(load_error(shipped("drone"), sets({"planner.stride=-1"})),
             "--set planner.stride=-1: planner.stride: value -1 is out of range");
  EXPECT_HAS(load_error(shipped("drone"), sets({"robot.body_half_extents=[1, -1, 1]"})),
             "robot.body_half_extents.1: value -1 is out of range");
  EXPECT_HAS(load_error(shipped("drone"), sets({"format_version=2"})), "format_version: value 2");
}

TEST_F(ConfigTest, CrossFieldCheckNamesTheSource) {
  // A check that fails on a value from the file names the file and line ...
  std::ifstream in(kConfigs + "/robots/viperx300.yaml");
  std::string robot((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string limits = "limits: [-3.14159265, 3.14159265]}";
  ASSERT_NE(robot.find(limits), std::string::npos);  // waist, line 12
  robot.replace(robot.find(limits), limits.size(), "limits: [1, 0]}");
  write("vx.yaml", robot);
  const std::string cfg = write("run.yaml", "robot: vx.yaml\n");
  EXPECT_HAS(load_error(cfg), "vx.yaml:12: robot.joints.0.limits: lower limit must be below upper");
  // ... and one on a --set value names the --set.
  EXPECT_HAS(
      load_error(shipped("viperx300"), sets({"robot.joints.2.limits=[2, 1]"})),
      "--set robot.joints.2.limits=[2, 1]: robot.joints.2.limits: lower limit must be below");
  EXPECT_HAS(load_error(shipped("drone"), sets({"robot.environment.size_range=[3, 1]"})),
             "robot.environment.size_range: minimum size must not exceed maximum");
}

TEST_F(ConfigTest, MalformedYamlNamesFileAndLine) {
  std::string f = write("m1.yaml", "robot: drone\nplanner:\n  stride: 1\n   goal_bias: 2\n");
  std::string m = load_error(f);
  EXPECT_HAS(m, f + ":4: malformed YAML");
  f = write("m2.yaml", "robot: drone\nworkload: {tasks: 3\nplanner: {}\n");
  m = load_error(f);
  EXPECT_EQ(m.rfind(f + ":", 0), 0u) << m;
  EXPECT_HAS(m, "malformed YAML");
  // In a referenced robot file: that file is named.
  const std::string r = write("broken.yaml", "name: x\nkind: [serial\n");
  m = load_error(write("run.yaml", "robot: broken.yaml\n"));
  EXPECT_EQ(m.rfind(r + ":", 0), 0u) << m;
  EXPECT_HAS(m, "malformed YAML");
  // Not a mapping at the top.
  f = write("list.yaml", "- robot\n- drone\n");
  EXPECT_HAS(load_error(f), f + ":1: expected a mapping");
}

TEST_F(ConfigTest, MissingFilesThrow) {
  const std::string f = write("nr.yaml", "workload:\n  tasks: 3\nrobot: no_such_robot\n");
  const std::string m = load_error(f);
  EXPECT_HAS(m, f + ":3: robot: cannot find 'no_such_robot'");
  EXPECT_HAS(m, "robots/no_such_robot.yaml");
  EXPECT_HAS(load_error(write("nr2.yaml", "robot: ./gone.yaml\n")),
             "robot: cannot find './gone.yaml'");
  EXPECT_HAS(load_error((dir_ / "absent.yaml").string()),
             (dir_ / "absent.yaml").string() + ": cannot read");
  EXPECT_HAS(load_error(write("noname.yaml", "workload:\n  tasks: 3\n")),
             "robot: a run config must name a robot");
}

TEST_F(ConfigTest, ResolvedConfigRoundTrips) {
  int n = 0;
  for (const char* name : {"drone", "viperx300", "rozum", "baxter"}) {
    SCOPED_TRACE(name);
    const RunConfig c = load_run_config(
        shipped(name),
        sets({"planner.goal_bias=0.125", "workload.seed=77", "workload.tasks_file=t.json"}));
    const nlohmann::ordered_json j = resolved_config_json(c);
    EXPECT_EQ(j["robot"]["name"], name);
    EXPECT_EQ(j["workload"]["tasks_file"], "t.json");
    const std::string f = write("resolved" + std::to_string(n++) + ".yaml", to_yaml(j));
    const RunConfig back = load_run_config(f);
    EXPECT_EQ(resolved_config_json(back), j);
    EXPECT_EQ(resolved_config_json(back).dump(), j.dump());
  }
  // Defaults, empty strings and empty lists survive as well.
  const RunConfig d = load_run_config(write("min.yaml", "robot: drone\n"));
  const std::string f = write("min-resolved.yaml", to_yaml(resolved_config_json(d)));
  EXPECT_EQ(resolved_config_json(load_run_config(f)), resolved_config_json(d));
}

TEST_F(ConfigTest, ParallelismSetsEveryFactorUnlessItIsGiven) {
  const RunConfig c = load_run_config(shipped("drone"), sets({"architecture.parallelism=4"}));
  EXPECT_EQ(c.planner.samples_per_batch, 4);
  EXPECT_EQ(c.architecture.sampling.lfsr_lanes, 4);
  EXPECT_EQ(c.architecture.neighbor_search.lanes, 4);
  EXPECT_EQ(c.architecture.collision_check.units, 4);
  // A factor given on its own keeps its value; the others follow the knob.
  const RunConfig d =
      load_run_config(shipped("drone"),
                      sets({"architecture.parallelism=8", "architecture.collision_check.units=1"}));
  EXPECT_EQ(d.architecture.collision_check.units, 1);
  EXPECT_EQ(d.architecture.neighbor_search.lanes, 8);
  EXPECT_EQ(d.planner.samples_per_batch, 8);
  // The presets are the knob.
  for (int n : {1, 2, 4, 8}) {
    const std::string preset = "architecture=scalempa-p" + std::to_string(n);
    const RunConfig p = load_run_config(shipped("viperx300"), sets({preset.c_str()}));
    EXPECT_EQ(p.planner.samples_per_batch, n) << preset;
    EXPECT_EQ(p.architecture.collision_check.units, n) << preset;
  }
}

TEST_F(ConfigTest, KeyOriginsBlameTheLineThatSetAValue) {
  const std::string f = write("o.yaml", "robot: drone\nplanner:\n  stride: 3\n");
  const RunConfig c = load_run_config(f, sets({"workload.obstacles=3"}));
  EXPECT_EQ(c.origins.source("planner.stride"), f + ":3");
  EXPECT_EQ(c.origins.source("workload.obstacles"), "--set workload.obstacles=3");
  // A key left at its default is blamed on its section (where the section's keys start), or on
  // the config that left the section out.
  EXPECT_EQ(c.origins.source("planner.max_iterations"), f + ":3");
  EXPECT_EQ(c.origins.source("architecture.clock_mhz"), f);
}

}  // namespace
}  // namespace scalempa
