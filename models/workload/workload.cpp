#include "models/workload/workload.h"

#include "models/planning/planning_bounds.h"
#include "models/util/input_error.h"
#include "models/util/number_text.h"
#include "models/workload/task_generator.h"

namespace scalempa {

Workload load_workload(const RunConfig& config, const std::string& tasks_file,
                       const WorkloadOptions& options) {
  const auto done = [&options](std::size_t n, std::size_t total) {
    if (options.on_task) options.on_task(static_cast<int>(n), static_cast<int>(total));
  };
  const std::string file = tasks_file.empty() ? config.workload.tasks_file : tasks_file;
  if (!file.empty()) {
    TaskSet set = load_task_set(file);
    // First: another robot's file fails every later check (an arm's file holds no drone
    // workspace) with a message that does not say the robot is wrong.
    if (set.robot != config.robot.name) {
      std::string named_at = config.origins.source("robot");
      for (const ConfigSource& s : config.sources)
        if (s.role == "robot") named_at = s.named_by;
      throw InputError(file + ": robot: the tasks are for " + quote_value(set.robot) +
                       ", the config's robot is " + quote_value(config.robot.name) + " (named at " +
                       named_at + ")");
    }
    Robot robot = [&] {
      try {
        return Robot::from_spec(config.robot, set.setting.workspace);
      } catch (const KeyError& e) {
        // The drone's workspace comes from the task file, not from the config.
        if (e.key() != "workload.workspace") throw;
        throw InputError(file + ": setting.workspace: " + e.problem());
      }
    }();
    check_planning_bounds(config.planner, robot);
    validate_tasks(set, robot, file);
    for (std::size_t i = 0; i < set.tasks.size(); ++i) {
      check_obstacle_grid_bounds(config.planner, robot, set.tasks[i]);
      done(i + 1, set.tasks.size());
    }
    return {std::move(robot), std::move(set), file};
  }
  const WorkloadConfig& w = config.workload;
  Robot robot = Robot::from_spec(config.robot, w.workspace);
  check_planning_bounds(config.planner, robot);
  const double boxes = static_cast<double>(w.tasks) * w.obstacles;
  if (boxes > kMaxWorkloadObstacles) {
    throw KeyError("workload.tasks",
                   std::to_string(w.tasks) + " tasks of " + std::to_string(w.obstacles) +
                       " obstacles (workload.obstacles) are " + number_text(boxes) +
                       " obstacle boxes, more than " +
                       std::to_string(static_cast<long long>(kMaxWorkloadObstacles)) +
                       " a workload may hold; generate fewer tasks or " +
                       "obstacles, or run them in parts (sweep)");
  }
  GeneratorOptions g;
  g.obstacles = w.obstacles;
  g.tasks = w.tasks;
  g.seed = static_cast<std::uint64_t>(w.seed);
  g.axis_aligned = w.axis_aligned;
  g.max_tries = w.max_tries;
  TaskSet set = generate_tasks(
      robot, g,
      [&](const Task& task, int made) {
        check_obstacle_grid_bounds(config.planner, robot, task);
        done(static_cast<std::size_t>(made), static_cast<std::size_t>(g.tasks));
      },
      options.keep_tasks);
  return {std::move(robot), std::move(set), "generated"};
}

}  // namespace scalempa
