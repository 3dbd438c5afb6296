#pragma once
// Which planning tasks a run uses: a task-set file, or a setting to generate them from.
#include <cstdint>
#include <string>

#include "models/config/visitor.h"

namespace scalempa {

struct WorkloadConfig {
  std::string tasks_file;  // empty: generate from the setting below
  double workspace = 40;   // drone cube side; ignored for the arms
  int obstacles = 10;
  int tasks = 50;
  std::int64_t seed = 1;
  bool axis_aligned = false;
  int max_tries = 10000;

  template <class V>
  void visit(V& v) {
    v.text("tasks_file", tasks_file, {}, "task-set JSON to read (empty: generate)");
    v.number("workspace", workspace, {0, 1e5, false}, "drone workspace cube side");
    v.integer("obstacles", obstacles, between(0, 100000), "obstacles per task");
    v.integer("tasks", tasks, between(1, 100000), "tasks to generate");
    v.integer("seed", seed, between(0, 9.0e15), "generator seed");
    v.flag("axis_aligned", axis_aligned, "obstacles without rotation");
    v.integer("max_tries", max_tries, between(1, 1e7), "draws before giving up on a start/goal");
  }
};

}  // namespace scalempa
