#pragma once
// The OMPL benchmark database of one or more sweep folders (`scalempa sweep --ompl-db`, `sweep
// collect DIR --ompl-db`, and a later `scalempa evaluate` over several sweeps): every complete
// point's report.json as one experiment (top/report/ompl_db.h), in the order of the points in
// each DIR/sweep.json, folder after folder. Points not complete (no report.json: failed, not run
// or interrupted) are left out; points sharing a key (one run) give one experiment.
#include <string>
#include <vector>

namespace scalempa {

// Writes the database of the sweep folder `dir` to `file`, replacing it (`file` is usually an
// OutputFiles temporary; `shown_as` names the output in error messages). Returns the number of
// experiments written. Throws InputError if `dir` is not a sweep folder, a complete point's
// report cannot be read, or the file cannot be written.
int write_sweep_ompl_db(const std::string& dir, const std::string& file,
                        const std::string& shown_as = "");

// The same over several sweep folders, into one database.
int write_sweeps_ompl_db(const std::vector<std::string>& dirs, const std::string& file,
                         const std::string& shown_as = "");

}  // namespace scalempa
