#pragma once
// Scale-out: instead of running the points, write what runs them elsewhere. Both lay out the
// folder first (sweep.json, every point.json) and list only the incomplete points; each line
// runs `ABS_SELF sweep point DIR/points/KEY`, the same command the local driver runs, so
// `scalempa sweep collect DIR` merges the reports wherever they ran (as long as DIR is shared).
// Every path in what is written is shell-quoted.
//   slurm:    emission N (the first number no earlier emission in DIR used) writes
//             DIR/manifest-N.tsv (index TAB key TAB command, indices 0..n-1) and one bash script
//             for `sbatch` per array of at most `max_array_size` tasks (Slurm's MaxArraySize,
//             default 1001: indices 0..1000): DIR/sweep-N.slurm, or DIR/sweep-N-C.slurm for
//             C = 1, 2, ... when split. Script C maps $SLURM_ARRAY_TASK_ID + its offset to a key
//             through its own manifest-N.tsv. No manifest or script is ever rewritten, so the
//             tasks of an earlier emission still queued (after `--resume` emitted the rest
//             again) read the manifest their script names and run the point it listed (which
//             ends at once if that point is complete by then);
//   parallel: DIR/jobs.txt, one command per line (`parallel < DIR/jobs.txt`).
#include <string>
#include <vector>

#include "top/sweep/sweep_spec.h"

namespace scalempa {

// Slurm's default MaxArraySize (slurm.conf): array indices 0..1000.
constexpr int kSlurmMaxArraySize = 1001;
// The largest MaxArraySize Slurm accepts.
constexpr int kSlurmMaxArraySizeLimit = 4000001;

struct EmitOptions {
  std::string kind;                         // "slurm" or "parallel" (else InputError)
  bool resume = false;                      // as for run_sweep
  int max_array_size = kSlurmMaxArraySize;  // slurm: tasks per array (1..kSlurmMaxArraySizeLimit)
};

struct EmitOutcome {
  std::string dir;                   // absolute
  std::vector<std::string> scripts;  // the files to submit or run (sweep-N*.slurm or jobs.txt)
  std::string manifest;              // slurm: DIR/manifest-N.tsv
  int emission = 0;                  // slurm: N
  int points = 0;                    // points listed (the incomplete ones)
  int complete = 0;                  // points already complete, not listed
};

// Throws InputError (before anything is written) for a bad kind or size, or a folder or program
// path a job list cannot name (a newline or another control character; for slurm also a
// backslash, which makes sbatch ignore the %A_%a of the log names).
EmitOutcome emit_sweep(const SweepSpec& spec, const std::string& dir, const EmitOptions& options);

// The sbatch command lines that submit every script of `outcome`, for a person to run: one
// `sbatch SCRIPT`, or a loop over the emission's scripts.
std::string submit_command(const EmitOutcome& outcome);

}  // namespace scalempa
