#pragma once
// The points of a sweep, in order, each with the child command it runs and its key.
//
// A point's key is a 16-hex-digit FNV-1a 64 hash of what decides its result: the config it
// resolves to (loaded here exactly as the child loads it, with the same --set values), the
// command, the planner and the task file's content. So two points that resolve to the same
// config share one key (and one run), and an edit to the base config or a file it refers to
// changes the keys of the points it changes. A point whose config does not load (the child
// will reject it) is keyed by its raw command line instead, and fails when it runs.
#include <cstdint>
#include <string>
#include <vector>

#include "top/sweep/sweep_spec.h"

namespace scalempa {

struct SweepPoint {
  int index = 0;
  std::vector<std::string> values;  // one per axis, in spec.axes order
  // The child's arguments after the program name, without --report (the point's folder gives
  // that): e.g. {"run", "/abs/drone.yaml", "--set", "workload.tasks=2", ...}.
  std::vector<std::string> argv;
  std::string key;
};

// Every point of the spec (checked first: InputError if it is malformed). Cross mode: the
// cartesian product, the first axis varying slowest. Zip mode: value i of every axis.
std::vector<SweepPoint> expand(const SweepSpec& spec);

// FNV-1a 64 of `bytes`, as 16 lowercase hex digits.
std::string fnv1a64_hex(const std::string& bytes);

// The command line that runs `point` with its report at `report`, for people and scripts:
// "scalempa run /abs/drone.yaml --set ... --report REPORT", words shell-quoted.
std::string point_command_text(const SweepPoint& point, const std::string& program,
                               const std::string& report);

// `word` quoted for a POSIX shell when it needs to be.
std::string shell_word(const std::string& word);

}  // namespace scalempa
