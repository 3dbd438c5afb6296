#include "models/workload/workload.h"

#include "models/planning/planning_bounds.h"
#include "models/util/input_error.h"
#include "models/workload/task_generator.h"

namespace scalempa {

Workload load_workload(const RunConfig& config, const std::string& tasks_file) {
  const std::string file = tasks_file.empty() ? config.workload.tasks_file : tasks_file;
  if (!file.empty()) {
    TaskSet set = load_task_set(file);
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
    return {std::move(robot), std::move(set), file};
  }
  const WorkloadConfig& w = config.workload;
  Robot robot = Robot::from_spec(config.robot, w.workspace);
  check_planning_bounds(config.planner, robot);
  GeneratorOptions options;
  options.obstacles = w.obstacles;
  options.tasks = w.tasks;
  options.seed = static_cast<std::uint64_t>(w.seed);
  options.axis_aligned = w.axis_aligned;
  options.max_tries = w.max_tries;
  TaskSet set = generate_tasks(robot, options);
  return {std::move(robot), std::move(set), "generated"};
}

}  // namespace scalempa
