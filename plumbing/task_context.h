#pragma once
// The functional state of the task being simulated: the shared RRT* kernel (tree, sample stream,
// r_near) and the statistics it records. The top level makes one per task and hands it to every
// module and memory through their start_task hook; what flows between modules (samples,
// candidates, motions) travels in FIFO payloads, not through here.
#include <cstdint>

#include "models/planning/rrt_kernel.h"

namespace scalempa {

struct TaskContext {
  TaskContext(const PlannerConfig& config, const Robot& robot, const Task& t, int batch_size)
      : task(t), kernel(config, robot, task, batch_size, stats) {}

  Task task;
  PlanStats stats;  // declared before the kernel, which records into it
  RrtKernel kernel;
  std::int64_t batch_index = 0;  // the next batch to start
  IntDistribution batch_cycles;  // latency of every batch, start to commit
};

}  // namespace scalempa
