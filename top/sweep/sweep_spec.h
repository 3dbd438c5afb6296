#pragma once
// A sweep: one run config (the base), fixed overrides, and axes whose values are combined into
// points, each point one `scalempa run` (or `plan`) of the base with that point's --set values.
// A spec is built in code (a later `scalempa evaluate`) or read from a sweep file:
//
//   base: ../drone.yaml            # a run config, relative to the sweep file's folder;
//                                  # required unless an axis `base` gives it
//   command: run                   # run (default) | plan
//   planner: grid                  # only with command: plan: tree|tree-brute|grid|ompl
//   tasks: tasks.json              # optional task file (--tasks), relative to the folder
//   set: {workload.tasks: 5}       # optional fixed --set key=value
//   mode: cross                    # cross (cartesian product, default) | zip (equal lengths)
//   axes:                          # ordered: the first axis varies slowest in cross mode
//     architecture.parallelism: [1, 2, 4]
//     architecture.memories.exploration_tree.ports: {from: 1, to: 4, step: 1}
//
// Two axis keys are files, not config keys: `base` (the run config of each point, e.g. one per
// robot) and `tasks` (the task file of each point, e.g. one per setting); they replace the
// sweep's own base or tasks for that point (and the sweep's base may then be left out). Their
// values are paths, taken from the sweep file's folder, and must be readable files. Zipped, they
// run each robot on its own tasks.
//
// Other axis keys and values are not checked here: the child run is the one judge of a config,
// and a point it rejects is a failed point, not a bad sweep.
#include <string>
#include <utility>
#include <vector>

namespace scalempa {

// The axis keys that name a point's run config and its task file.
inline constexpr const char* kBaseAxis = "base";
inline constexpr const char* kTasksAxis = "tasks";

struct SweepAxis {
  std::string key;                  // a config key path, passed as --set key=value
  std::vector<std::string> values;  // YAML text of each value, in order
};

struct SweepSpec {
  std::string base;  // the run config (a path the process can open)
  std::string command = "run";
  std::string planner;  // with command plan; empty means grid
  std::string tasks;    // optional task file
  // Flags of the command every point passes (e.g. plan's --nn-check, run's --lookup-cycles); set by evaluate's parts,
  // not by sweep files. Part of each point's key.
  std::vector<std::string> flags;
  std::vector<std::pair<std::string, std::string>> sets;
  std::string mode = "cross";
  std::vector<SweepAxis> axes;
  // Where the spec came from, for error messages ("sweep.yaml", or a name for one built in code).
  std::string source = "sweep";
};

// Reads a sweep file; relative paths in it are taken from the file's folder and made absolute.
// Anything malformed throws InputError "FILE:LINE: key.path: what is wrong".
SweepSpec parse_sweep_file(const std::string& path);

// The checks a parsed file also gets (base and tasks readable, command, planner, mode, axes
// present and non-empty, file axes readable, zip lengths, no axis also under set), for a spec
// built in code. Throws InputError naming spec.source and the key.
void check_sweep_spec(const SweepSpec& spec);

// The most points a sweep may expand to (a typo in a range should not fill a disk).
constexpr long long kMaxSweepPoints = 100000;

}  // namespace scalempa
