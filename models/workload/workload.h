#pragma once
// The robot and tasks a run works on: read from a task-set file, or generated from the config.
#include <functional>
#include <string>

#include "models/config/run_config.h"
#include "models/robot/robot.h"
#include "models/workload/task_set.h"

namespace scalempa {

// Most obstacle boxes a generated workload holds (workload.tasks x workload.obstacles): about
// 500 MB of boxes; a run holds every task at once.
inline constexpr double kMaxWorkloadObstacles = 1 << 22;

struct Workload {
  Robot robot;
  TaskSet tasks;
  std::string source;  // the task file, or "generated"
};

struct WorkloadOptions {
  // False: generated tasks are checked one at a time and not kept (check-config), so a large
  // setting is checked in the memory of one task. A task file is always kept.
  bool keep_tasks = true;
  // Called after each task is generated or checked, with how many of how many.
  std::function<void(int done, int total)> on_task;
};

// `tasks_file` (from the command line) wins over workload.tasks_file; with neither, the tasks are
// generated from the workload setting (at most kMaxWorkloadObstacles boxes in all). File tasks
// are validated against the robot. Every task's obstacle grid is checked against its bounds
// (check_obstacle_grid_bounds).
Workload load_workload(const RunConfig& config, const std::string& tasks_file,
                       const WorkloadOptions& options = {});

}  // namespace scalempa
