#pragma once
// Scale-out: instead of running the points, write what runs them elsewhere. Both lay out the
// folder first (sweep.json, every point.json) and list only the incomplete points; each line
// runs `ABS_SELF sweep point DIR/points/KEY`, the same command the local driver runs, so
// `scalempa sweep collect DIR` merges the reports wherever they ran (as long as DIR is shared).
//   slurm:    DIR/manifest.tsv (index TAB key TAB command) and DIR/sweep.slurm, a bash script
//             for `sbatch` with `#SBATCH --array=0-(n-1)` that maps $SLURM_ARRAY_TASK_ID to a
//             key through the manifest;
//   parallel: DIR/jobs.txt, one command per line (`parallel < DIR/jobs.txt`).
#include <string>

#include "top/sweep/sweep_spec.h"

namespace scalempa {

struct EmitOutcome {
  std::string dir;     // absolute
  std::string script;  // the file written (sweep.slurm or jobs.txt)
  int points = 0;      // points listed (the incomplete ones)
  int complete = 0;    // points already complete, not listed
};

// `kind`: "slurm" or "parallel" (else InputError). `resume` as for run_sweep.
EmitOutcome emit_sweep(const SweepSpec& spec, const std::string& dir, const std::string& kind,
                       bool resume);

}  // namespace scalempa
