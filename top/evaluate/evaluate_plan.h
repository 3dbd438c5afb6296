#pragma once
// What `scalempa evaluate` runs: the paper's evaluation (Section V) as sweeps over certified task
// sets, one folder per part under DIR:
//   accelerator       the accelerator on every robot and setting (drone 40/10 ... 640/160,
//                     arms 5 ... 25 obstacles)
//   moped, racod      the prior accelerators' designs (configs/arch/moped.yaml, racod.yaml) on
//                     the same settings and tasks
//   cpu-tree, cpu-tree-brute, cpu-grid, cpu-ompl
//                     the CPU planners on the same tasks
//   ablation          baseline, T1, T2, T3 and all, on each robot's middle setting
//   multires          multi-resolution lookup on and off, middle settings
//   dse-parallelism   parallelism 1, 2, 4, 8, 16, middle settings
//   dse-memory        Multi-resolution Hash-grid Memory entries 256 ... 4096, middle settings
//   dse-levels        grid levels 1 ... 5, middle settings
// Every part is a zipped sweep whose points carry their own run config (`base`) and task file
// (`tasks`), so one sweep covers all robots; a row label names what each point is.
#include <string>
#include <vector>

#include "top/sweep/sweep_spec.h"

namespace scalempa {

// One of the paper's environment settings and its certified task file.
struct EvalSetting {
  std::string robot;
  int workspace = 0;  // drone cube side; 0 for the arms
  int obstacles = 0;
  std::string label;       // "160/40" for the drone, "15" for an arm
  std::string tasks_file;  // DIR/tasks/ROBOT-LABEL.json
  bool middle = false;     // the robot's middle setting (the configs' default), for the studies
};

// The settings of `robots` (in the paper's order), with their task files under `dir`/tasks.
std::vector<EvalSetting> evaluation_settings(const std::vector<std::string>& robots,
                                             const std::string& dir);

// What a point of a part is: its setting and, in a study, the value studied ("T2", "8", ...).
struct EvalRow {
  std::string robot, setting, value;
};

struct EvalPart {
  std::string name;   // the folder under DIR, as listed above
  std::string study;  // the study it belongs to (evaluate_study.h); empty for the paper's parts
  SweepSpec spec;
  std::vector<EvalRow> rows;  // row i labels point i
};

// The parts named in `parts` (every part if it is empty), in the order listed above, then the
// parts of the studies named (evaluate_study.h). Run configs come from `configs` (ROBOT.yaml).
// Throws InputError for an unknown part or study name.
std::vector<EvalPart> evaluation_parts(const std::vector<EvalSetting>& settings,
                                       const std::string& configs,
                                       const std::vector<std::string>& parts);

// The values a study sets per point: `keys`, and per value one string per key and a row label.
struct StudiedValues {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> values;  // per value: one per key
  std::vector<std::string> names;                // per value: its row label
};

// A zipped sweep `name` of `command` (with `planner` for `plan`) over `settings` (only their
// middle ones with `middle_only`), one point per setting and studied value, the point's config
// configs/ROBOT.yaml and its tasks the setting's certified file.
EvalPart zipped_part(const std::string& name, const std::vector<EvalSetting>& settings,
                     const std::string& configs, const StudiedValues& study, bool middle_only,
                     const std::string& command = "run", const std::string& planner = "");

// One key set to each of `values` (the row labels).
StudiedValues single_key(const std::string& key, const std::vector<std::string>& values);

// configs/ROBOT.yaml.
std::string config_of(const std::string& configs, const std::string& robot);

// Every part name, in order, then every study's name.
const std::vector<std::string>& evaluation_part_names();

// The ablation's configurations: name and the three variants (tree refinement, neighbor
// search, collision check) that switch T1, T2 and T3.
struct AblationConfig {
  const char* name;
  const char* tree_refinement;
  const char* neighbor_search;
  const char* collision_check;
};
const std::vector<AblationConfig>& ablation_configs();

}  // namespace scalempa
