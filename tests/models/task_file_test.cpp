// The task-set file: a good file loads, its errors name the file and the key, whole numbers are
// range-checked, and validate_tasks rejects tasks that do not fit the robot (task_set_test_util.h
// has the shared helpers).
#include <unistd.h>
#include <cctype>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "models/robot/robot.h"
#include "models/util/input_error.h"
#include "models/workload/task_generator.h"
#include "models/workload/task_set.h"
#include "task_set_test_util.h"

namespace scalempa {
namespace {
using namespace task_set_test;

// ---------------------------------------------------------------------------------------------
// The task-set file's errors.

class TaskFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("scalempa-taskfile-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    good_ = to_json(generate_tasks(load_robot("viperx300"), options(2, 2, 9)));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }

  // The InputError message of loading `text`, prefixed by its file name check.
  std::string error_of(const std::string& text) {
    const std::string path = write("t" + std::to_string(n_++) + ".json", text);
    try {
      load_task_set(path);
    } catch (const InputError& e) {
      // "FILE: key: what", or "FILE:LINE: malformed JSON: ..." where the parser knows the line.
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ":", 0), 0u) << m;
      std::size_t rest = path.size() + 1;
      while (rest < m.size() && std::isdigit(static_cast<unsigned char>(m[rest]))) ++rest;
      if (rest < m.size() && m[rest] == ':') ++rest;
      EXPECT_EQ(m.compare(rest, 1, " "), 0) << m;
      return m.substr(rest + 1);
    }
    ADD_FAILURE() << "expected an InputError for " << text.substr(0, 200);
    return "";
  }

  fs::path dir_;
  Json good_;
  int n_ = 0;
};

TEST_F(TaskFileTest, GoodFileLoads) {
  const TaskSet set = load_task_set(write("good.json", good_.dump()));
  EXPECT_EQ(set.robot, "viperx300");
  EXPECT_EQ(set.tasks.size(), 2u);
  EXPECT_EQ(to_json(set), good_);
  // A flat row-major rotation of 9 numbers is accepted as well.
  Json flat = good_;
  flat["tasks"][0]["obstacles"][0]["rotation"] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_EQ(load_task_set(write("flat.json", flat.dump())).tasks[0].obstacles[0].rotation,
            Mat3::Identity());
}

TEST_F(TaskFileTest, ErrorsNameFileAndKey) {
  EXPECT_HAS(error_of("{\"format\": \"scalempa-tasks\", "), "malformed JSON");
  EXPECT_HAS(error_of("[1, 2]"), "expected a JSON object");

  Json j = good_;
  j.erase("tasks");
  EXPECT_EQ(error_of(j.dump()), "tasks: missing");

  j = good_;
  j["tasks"] = Json::array();
  EXPECT_HAS(error_of(j.dump()), "tasks: expected a non-empty list");

  j = good_;
  j["tasks"][0].erase("start");
  EXPECT_EQ(error_of(j.dump()), "tasks.0.start: missing");

  j = good_;
  j["tasks"][1]["goal"] = {0.1, "x", 0.3};
  EXPECT_EQ(error_of(j.dump()), "tasks.1.goal.1: expected a number");

  j = good_;
  j["tasks"][0]["obstacles"][0]["rotation"] = {{2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_HAS(error_of(j.dump()), "tasks.0.obstacles.0.rotation: is not a rotation");

  j = good_;  // a reflection: orthonormal but determinant -1
  j["tasks"][0]["obstacles"][1]["rotation"] = {{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_HAS(error_of(j.dump()), "tasks.0.obstacles.1.rotation: is not a rotation");

  j = good_;
  j["tasks"][0]["obstacles"][0]["rotation"] = {{1, 0}, {0, 1}, {0, 0}};
  EXPECT_HAS(error_of(j.dump()), "tasks.0.obstacles.0.rotation.0: expected 3 numbers");

  j = good_;
  j["tasks"][1]["obstacles"][0]["half_extents"] = {0.1, -0.2, 0.1};
  EXPECT_EQ(error_of(j.dump()),
            "tasks.1.obstacles.0.half_extents: must all be > 0 and at most 1e5");

  j = good_;
  j["tasks"][0]["obstacles"][0]["center"] = {0.1, 0.2};
  EXPECT_HAS(error_of(j.dump()), "tasks.0.obstacles.0.center: expected 3 numbers, got 2");

  j = good_;
  j["tasks"][0]["obstacles"][0].erase("half_extents");
  EXPECT_EQ(error_of(j.dump()), "tasks.0.obstacles.0.half_extents: missing");

  j = good_;
  j["setting"].erase("seed");
  EXPECT_EQ(error_of(j.dump()), "setting.seed: missing");

  j = good_;
  j["format"] = "other";
  EXPECT_HAS(error_of(j.dump()), "format: expected");
  j["format"] = 3;  // not a string at all: still an InputError
  EXPECT_HAS(error_of(j.dump()), "format: expected");

  j = good_;
  j["version"] = 2;
  EXPECT_HAS(error_of(j.dump()), "version: only version 1");

  j = good_;
  j["robot"] = 5;
  EXPECT_HAS(error_of(j.dump()), "robot: expected a robot name");

  const std::string missing = (dir_ / "absent.json").string();
  try {
    load_task_set(missing);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_HAS(e.what(), missing + ": cannot read");
  }
}

TEST(ValidateTasks, RejectsBadTasks) {
  const Robot arm = load_robot("viperx300");
  const TaskSet good = generate_tasks(arm, options(3, 2, 4));
  ASSERT_NO_THROW(validate_tasks(good, arm, "f.json"));
  auto error_of = [&](const TaskSet& set, const Robot& robot) -> std::string {
    try {
      validate_tasks(set, robot, "f.json");
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  };

  TaskSet s = good;  // an obstacle around the start's first link
  Obb box;
  box.center = arm.link_obbs(s.tasks[1].start)[0].center;
  box.half_extents = Vec3::Constant(0.05);
  s.tasks[1].obstacles.push_back(box);
  EXPECT_HAS(error_of(s, arm), "f.json: tasks.1.start: is in collision");

  s = good;
  s.tasks[0].goal[2] = arm.upper()[2] + 0.5;
  EXPECT_HAS(error_of(s, arm), "f.json: tasks.0.goal: is outside the joint limits");

  s = good;
  s.tasks[1].start = Config::Zero(4);
  EXPECT_HAS(error_of(s, arm), "f.json: tasks.1.start: has 4 values, robot viperx300 has 5");

  s = good;
  s.robot = "rozum";
  EXPECT_HAS(error_of(s, arm), "f.json: robot: the tasks are for 'rozum'");
  EXPECT_HAS(error_of(good, load_robot("rozum")), "the config's robot is 'rozum'");

  // The drone's limits follow the workspace the tasks were made for.
  const TaskSet d = generate_tasks(load_robot("drone", 160), options(3, 2, 4));
  EXPECT_NO_THROW(validate_tasks(d, load_robot("drone", 160), "d.json"));
  bool outside = false;
  for (const Task& t : d.tasks) outside |= !load_robot("drone", 40).within_limits(t.start);
  if (outside) {
    EXPECT_HAS(error_of(d, load_robot("drone", 40)), "is outside the joint limits");
  }
}

TEST_F(TaskFileTest, CountsSeedAndIdMustBeWholeAndInRange) {
  Json j = good_;
  j["setting"]["seed"] = 9007199254740991.0;  // 2^53 - 1: the largest seed accepted
  j["tasks"][1]["id"] = 7.0;
  const TaskSet set = load_task_set(write("edge.json", j.dump()));
  EXPECT_EQ(set.setting.seed, 9007199254740991u);
  EXPECT_EQ(set.tasks[1].id, 7);

  const std::string range = "expected a whole number from 0 to ";
  for (const char* key : {"obstacles", "tasks", "seed"}) {
    for (const Json& bad : {Json(-1), Json(2.5), Json(1e300)}) {
      j = good_;
      j["setting"][key] = bad;
      EXPECT_HAS(error_of(j.dump()), std::string("setting.") + key + ": " + range);
    }
  }
  j = good_;
  j["setting"]["seed"] = 9007199254740992ull;  // 2^53
  EXPECT_HAS(error_of(j.dump()), "setting.seed: " + range + "9007199254740991");
  j = good_;
  j["setting"]["obstacles"] = 2147483648ll;  // INT_MAX + 1
  EXPECT_HAS(error_of(j.dump()), "setting.obstacles: " + range);
  j = good_;
  j["tasks"][1]["id"] = -3;
  EXPECT_HAS(error_of(j.dump()), "tasks.1.id: " + range);
  j = good_;
  j["tasks"][0]["id"] = 0.5;
  EXPECT_HAS(error_of(j.dump()), "tasks.0.id: " + range);
}

}  // namespace
}  // namespace scalempa
