#pragma once
// The statistics as CSV tables, SCALE-Sim style, one per kind and each from its statistics'
// declarations (one column per statistic, its unit in the header):
//   plan_stats.csv  one row per task (PlanStats), then "all": merged over the tasks by each
//                   statistic's rule
//   fifos.csv       one row per FIFO channel (FifoStats)
//   memories.csv    one row per port group of each memory subsystem (MemoryStats)
//   units.csv       one row per unit kind, its units merged (UnitStats)
// `plan --csv-dir DIR` writes the first, `run --csv-dir DIR` all four.
#include <string>
#include <vector>

#include "models/planning/planner.h"
#include "models/util/output_files.h"
#include "top/sim/accelerator.h"

namespace scalempa {

std::string plan_stats_csv(const std::vector<PlanResult>& results);
std::string fifos_csv(const std::vector<FifoStats>& fifos);
std::string memories_csv(const std::vector<MemoryStats>& memories);
std::string units_csv(const std::vector<UnitStats>& units);

// The tables' files in `folder` (made if missing), reserved in `outputs` as given by `flag`:
// plan_stats.csv, and with `timed` the other three. Returns their paths, in that order.
std::vector<std::string> reserve_stats_csvs(OutputFiles& outputs, const std::string& flag,
                                            const std::string& folder, bool timed);

}  // namespace scalempa
