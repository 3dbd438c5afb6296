#pragma once
// What the top level needs from every module and memory of the design, whatever its family or
// variant: its hardware inventory (for area), its counted actions (for energy), the memories it
// talks to, and the per-task hooks.
#include <cstdint>
#include <string>
#include <vector>

#include "models/planning/plan_stats.h"
#include "models/power/action_counter.h"
#include "models/power/power_model.h"
#include "plumbing/task_context.h"
#include "plumbing/timed_stats.h"
#include "plumbing/tunable_resource.h"

namespace scalempa {

class MemoryLink;

class HardwarePart {
 public:
  virtual ~HardwarePart() = default;

  // What it is built of: functional units, multipliers, adders, comparators, register and FIFO
  // bits, SRAM banks. `name` is the module it is reported under.
  virtual ModuleDesign inventory() const = 0;
  // Its resources that bench-resources halves and doubles (its lanes, units, ports), each with
  // the unit kinds its report bound goes by; none by default.
  virtual std::vector<TunableResource> tunables() const { return {}; }
  // A new task: per-task contents (a grid over the obstacles, a fresh index) are built here.
  virtual void start_task(TaskContext& task) { task_ = &task; }
  // The task is done: memory figures go into its statistics.
  virtual void finish_task(PlanStats& stats) const { (void)stats; }

  const ActionCounter& actions() const { return actions_; }
  // Reads of the read-only banks of its own inventory (tables in a module, not a memory
  // subsystem: no ports, no contention), by bank name, for their energy.
  virtual std::vector<BankStats> rom_reads() const { return {}; }
  // The memory sockets it initiates on, each naming the memory subsystem it must be bound to.
  const std::vector<MemoryLink*>& memory_links() const { return links_; }

 protected:
  void uses(MemoryLink& link) { links_.push_back(&link); }
  TaskContext& task() const { return *task_; }

  ActionCounter actions_;

 private:
  std::vector<MemoryLink*> links_;
  TaskContext* task_ = nullptr;
};

}  // namespace scalempa
