#pragma once
// The shared part of the task-set tests (task_generation_test.cpp, task_file_test.cpp): loading
// a shipped robot, generator options, and a check that a message holds a given text.
//
// A named namespace with inline definitions, so the files share one copy.
#include <cstdint>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/workload/task_generator.h"

namespace scalempa::task_set_test {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

inline Robot load_robot(const std::string& name, double side = 40) {
  return Robot::from_spec(load_robot_spec(name, SCALEMPA_CONFIGS), side);
}

inline GeneratorOptions options(int obstacles, int tasks, std::uint64_t seed,
                                bool axis_aligned = false) {
  GeneratorOptions o;
  o.obstacles = obstacles;
  o.tasks = tasks;
  o.seed = seed;
  o.axis_aligned = axis_aligned;
  return o;
}

inline ::testing::AssertionResult Contains(const std::string& haystack, const std::string& needle) {
  if (haystack.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << needle << "' not in: " << haystack;
}
#define EXPECT_HAS(haystack, needle) \
  EXPECT_TRUE(::scalempa::task_set_test::Contains(haystack, needle))

}  // namespace scalempa::task_set_test
