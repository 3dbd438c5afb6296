#pragma once
// Runs a sweep on this machine: lays out the folder (sweep_dir.h), then runs every incomplete
// point, up to `jobs` at a time, each as its own process `SELF sweep point DIR/points/KEY`
// (SystemC elaborates once per process), rewriting results.csv and results.md after every point
// and at the end. SIGINT, SIGTERM or SIGHUP stop it from starting points; the running ones are
// interrupted (a signal sent to this process alone is passed on to them), what is complete stays,
// and the results of what is complete are written.
#include <string>

#include "top/sweep/sweep_results.h"
#include "top/sweep/sweep_spec.h"

namespace scalempa {

struct SweepOptions {
  int jobs = 1;
  bool resume = false;   // continue a folder holding a different sweep.json
  bool progress = true;  // progress on stderr
};

struct SweepOutcome {
  std::string dir;  // absolute
  SweepTotals totals;
  int ran = 0;  // points run in this session
  // The signal that interrupted it (at any moment, even after the last point), 0 if none.
  int signal = 0;
  double seconds = 0;
};

// Throws InputError for a bad spec or an unusable folder (before anything runs).
SweepOutcome run_sweep(const SweepSpec& spec, const std::string& dir, const SweepOptions& options);

}  // namespace scalempa
