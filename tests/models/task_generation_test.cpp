// Task generation for every robot: determinism, obstacle placement, valid starts and goals, the
// task-set file's round trip, and settings that cannot be generated (task_set_test_util.h has
// the shared helpers).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/geometry/sat.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"
#include "models/workload/task_generator.h"
#include "models/workload/task_set.h"
#include "task_set_test_util.h"

namespace scalempa {
namespace {
using namespace task_set_test;

bool is_rotation(const Mat3& r) {
  return (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
         std::abs(r.determinant() - 1) < 1e-9;
}

// ---------------------------------------------------------------------------------------------
// Generation, for every robot.

class GenerateTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GenerateTest, DeterministicPerSeedAndPerTask) {
  const Robot robot = load_robot(GetParam());
  const TaskSet a = generate_tasks(robot, options(6, 5, 42));
  const TaskSet b = generate_tasks(robot, options(6, 5, 42));
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());
  const TaskSet c = generate_tasks(robot, options(6, 5, 43));
  EXPECT_NE(to_json(a)["tasks"].dump(), to_json(c)["tasks"].dump());
  for (std::size_t t = 0; t < a.tasks.size(); ++t) {
    EXPECT_NE(to_json(a)["tasks"][t]["start"], to_json(c)["tasks"][t]["start"]);
  }
  // Task t does not depend on how many tasks are generated.
  const Json three = to_json(generate_tasks(robot, options(6, 3, 42)))["tasks"];
  const Json five = to_json(a)["tasks"];
  ASSERT_EQ(three.size(), 3u);
  for (std::size_t t = 0; t < 3; ++t) EXPECT_EQ(three[t].dump(), five[t].dump()) << "task " << t;
  // Tasks of one set differ from each other.
  EXPECT_NE(five[0]["start"], five[1]["start"]);
}

TEST_P(GenerateTest, CountsLimitsAndCollisionFree) {
  const Robot robot = load_robot(GetParam());
  const TaskSet set = generate_tasks(robot, options(12, 5, 7));
  EXPECT_EQ(set.robot, GetParam());
  EXPECT_EQ(set.setting.obstacles, 12);
  EXPECT_EQ(set.setting.tasks, 5);
  EXPECT_EQ(set.setting.seed, 7u);
  EXPECT_FALSE(set.setting.axis_aligned);
  EXPECT_DOUBLE_EQ(set.setting.workspace, robot.is_drone() ? 40.0 : 0.0);
  ASSERT_EQ(set.tasks.size(), 5u);
  for (std::size_t t = 0; t < set.tasks.size(); ++t) {
    const Task& task = set.tasks[t];
    SCOPED_TRACE("task " + std::to_string(t));
    EXPECT_EQ(task.id, static_cast<int>(t));
    EXPECT_EQ(task.obstacles.size(), 12u);
    for (const Config* q : {&task.start, &task.goal}) {
      EXPECT_EQ(q->size(), robot.dof());
      EXPECT_TRUE(robot.within_limits(*q, 0));
      EXPECT_FALSE(config_in_collision(robot, *q, task.obstacles));
    }
    EXPECT_NE(task.start, task.goal);
    for (const Obb& o : task.obstacles) {
      EXPECT_TRUE(is_rotation(o.rotation));
      EXPECT_TRUE((o.half_extents.array() > 0).all());
    }
  }
  EXPECT_NO_THROW(validate_tasks(set, robot, "generated"));
  // Zero obstacles is a valid setting too.
  const TaskSet empty = generate_tasks(robot, options(0, 2, 7));
  for (const Task& t : empty.tasks) EXPECT_TRUE(t.obstacles.empty());
}

TEST_P(GenerateTest, AxisAlignedGivesIdentityRotations) {
  const Robot robot = load_robot(GetParam());
  for (const Task& t : generate_tasks(robot, options(8, 3, 5, true)).tasks) {
    for (const Obb& o : t.obstacles) EXPECT_EQ(o.rotation, Mat3::Identity());
  }
  int rotated = 0;
  for (const Task& t : generate_tasks(robot, options(8, 3, 5, false)).tasks) {
    for (const Obb& o : t.obstacles) rotated += !o.rotation.isApprox(Mat3::Identity(), 1e-6);
  }
  EXPECT_EQ(rotated, 24);
  EXPECT_TRUE(generate_tasks(robot, options(1, 1, 5, true)).setting.axis_aligned);
}

TEST_P(GenerateTest, SaveLoadRoundTripsExactly) {
  const Robot robot = load_robot(GetParam(), 160);
  const fs::path dir = fs::temp_directory_path() /
                       ("scalempa-tasks-" + std::to_string(::getpid()) + "-" + GetParam());
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (bool aligned : {false, true}) {
    const TaskSet set = generate_tasks(robot, options(9, 4, 1234567, aligned));
    const std::string path = (dir / "tasks.json").string();
    save_task_set(set, path);
    const TaskSet back = load_task_set(path);
    EXPECT_EQ(to_json(back).dump(), to_json(set).dump());
    EXPECT_EQ(back.robot, set.robot);
    ASSERT_EQ(back.tasks.size(), set.tasks.size());
    EXPECT_EQ(back.tasks[3].start, set.tasks[3].start);  // bit for bit
    EXPECT_EQ(back.tasks[3].obstacles[8].rotation, set.tasks[3].obstacles[8].rotation);
    EXPECT_NO_THROW(validate_tasks(back, robot, path));
  }
  // Only the output is left: no temporary file beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.path().filename() == "tasks.json" ? 1 : 100;
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Robots, GenerateTest,
                         ::testing::Values("drone", "viperx300", "rozum", "baxter"),
                         [](const auto& info) { return std::string(info.param); });

// ---------------------------------------------------------------------------------------------
// Placement rules.

TEST(GenerateArm, ObstaclesClearOfKeepOutAndWithinReach) {
  for (const char* name : {"viperx300", "rozum", "baxter"}) {
    SCOPED_TRACE(name);
    const Robot robot = load_robot(name);
    const EnvironmentSpec& env = robot.spec().environment;
    Obb keep_out;
    keep_out.center = Vec3(env.keep_out.center[0], env.keep_out.center[1], env.keep_out.center[2]);
    keep_out.half_extents = Vec3(env.keep_out.half_extents[0], env.keep_out.half_extents[1],
                                 env.keep_out.half_extents[2]);
    ASSERT_TRUE((keep_out.half_extents.array() > 0).all());
    const double reach = robot.reach();
    EXPECT_GT(reach, 0.3);
    for (const Task& t : generate_tasks(robot, options(25, 5, 3)).tasks) {
      for (const Obb& o : t.obstacles) {
        EXPECT_FALSE(obb_overlap(o, keep_out));
        EXPECT_LE((o.center - robot.reach_center()).norm(), reach);
        EXPECT_GE(o.center.z(), env.min_z);
        for (int k = 0; k < 3; ++k) {  // full sizes from size_range
          EXPECT_GE(2 * o.half_extents[k], env.size_range[0] - 1e-12);
          EXPECT_LE(2 * o.half_extents[k], env.size_range[1] + 1e-12);
        }
      }
    }
  }
}

TEST(GenerateDrone, BlocksInOrderWithinTheWorkspace) {
  const double side = 100;
  const Robot robot = load_robot("drone", side);
  const auto& blocks = robot.spec().environment.blocks;
  ASSERT_EQ(blocks.size(), 10u);
  EXPECT_EQ(blocks[0].size, (std::vector<double>{5, 5, 10}));
  for (const Task& t : generate_tasks(robot, options(23, 3, 11)).tasks) {  // cycles through twice
    ASSERT_EQ(t.obstacles.size(), 23u);
    for (std::size_t j = 0; j < t.obstacles.size(); ++j) {
      const auto& size = blocks[j % blocks.size()].size;
      EXPECT_EQ(t.obstacles[j].half_extents, Vec3(size[0], size[1], size[2]) * 0.5)
          << "obstacle " << j;
      EXPECT_LE(t.obstacles[j].center.cwiseAbs().maxCoeff(), side / 2);
    }
  }
  // The start and goal keep the whole body inside the cube.
  const TaskSet set = generate_tasks(robot, options(5, 5, 11));
  for (const Task& t : set.tasks) {
    for (const Config* q : {&t.start, &t.goal}) {
      const Obb body = robot.link_obbs(*q)[0];
      EXPECT_LE((body.center.cwiseAbs() + body.half_extents).maxCoeff(), side / 2);
    }
  }
}

TEST(GenerateImpossible, ClutteredSettingThrows) {
  // Every block is larger than this whole workspace: no start can be free.
  const Robot drone = load_robot("drone", 4);
  GeneratorOptions o = options(50, 3, 1);
  o.max_tries = 5;
  try {
    generate_tasks(drone, o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_HAS(e.what(), "no collision-free start found in 5 tries");
    EXPECT_HAS(e.what(), "task 0");
  }
}

TEST(GenerateImpossible, KeepOutCoveringTheReachThrows) {
  RobotSpec spec = load_robot_spec("viperx300", SCALEMPA_CONFIGS);
  spec.environment.keep_out.half_extents = {5, 5, 5};
  GeneratorOptions o = options(3, 2, 1);
  o.max_tries = 50;
  try {
    generate_tasks(Robot::from_spec(spec), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_HAS(e.what(), "no place for obstacle 0 clear of the keep-out box in 50 tries");
  }
}

TEST(GenerateImpossible, MinZAboveTheReachThrowsInsteadOfHanging) {
  RobotSpec spec = load_robot_spec("viperx300", SCALEMPA_CONFIGS);
  spec.environment.min_z = 10;  // the reach ball ends far below
  GeneratorOptions o = options(3, 2, 1);
  o.max_tries = 100;
  try {
    generate_tasks(Robot::from_spec(spec), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_HAS(e.what(), "no centre for obstacle 0");
  }
}

}  // namespace
}  // namespace scalempa
