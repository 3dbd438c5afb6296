#pragma once
// MPNet-style task generation: per task its own obstacle field, a start and a goal, both
// collision-free with the robot's environment.clearance to spare (so that a motion checked with
// the swept margin can leave the start and reach the goal). The drone's obstacles are MPNet's
// blocks at random positions in the cube workspace; an arm's are boxes within its reach that do not
// overlap its base.
#include <cstdint>
#include <functional>

#include "models/robot/robot.h"
#include "models/workload/task_set.h"

namespace scalempa {

// Most collision tests (a link against an obstacle) one search for a start or a goal makes: a
// setting too cluttered for any free configuration then ends in seconds, whatever
// workload.max_tries and workload.obstacles multiply to.
inline constexpr double kMaxStartGoalTests = 1 << 25;

struct GeneratorOptions {
  int obstacles = 10;
  int tasks = 50;
  std::uint64_t seed = 1;
  bool axis_aligned = false;
  // Draws allowed for one obstacle (keep-out) and for one start or goal before giving up.
  int max_tries = 10000;
};

// Task t is drawn from its own stream derive_seed(seed, t), so a task does not depend on how many
// come before it. Throws InputError if a collision-free start or goal, or an obstacle clear of the
// keep-out box, cannot be found within max_tries draws (for a start or goal, also within
// kMaxStartGoalTests collision tests).
TaskSet generate_tasks(const Robot& robot, const GeneratorOptions& options);
// The same, with `each(task, made)` called on every task as it is drawn (to check it, or to count
// the `made` so far); the tasks are kept in the set only if `keep`, so a large setting can be
// checked in the memory of one task.
TaskSet generate_tasks(const Robot& robot, const GeneratorOptions& options,
                       const std::function<void(const Task& task, int made)>& each, bool keep);

// Draw t alone (task t of generate_tasks, id t): what `gen-tasks --certify` draws from until
// enough are certified. Throws as generate_tasks.
Task generate_task(const Robot& robot, const GeneratorOptions& options, int t);

// The setting block generate_tasks records.
TaskSetting generator_setting(const Robot& robot, const GeneratorOptions& options);

// A uniformly random rotation (Shoemake's method on the unit quaternion).
Mat3 random_rotation(class Rng& rng);

}  // namespace scalempa
