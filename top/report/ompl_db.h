#pragma once
// `plan` and `run` reports as an SQLite database in OMPL's benchmark schema, the one
// ompl_benchmark_statistics.py (ompl/scripts, readBenchmarkLog) builds from benchmark logs and
// Planner Arena (plannerarena.org) loads:
//   experiments    (id, name, totaltime, timelimit, memorylimit, runcount, version, hostname,
//                   cpuinfo, date, seed, setup): one per report
//   plannerConfigs (id, name, settings): one per distinct planner name and settings
//   runs           (id, experimentid, plannerid, one column per run property): one per task
//   progress       (runid, time): created, left empty
//   enums          (name, value, description): `status` (OMPL's PlannerStatus) and
//                  `termination` (ours)
// Run properties are columns as OMPL's script makes them: spaces become underscores
// ("solution length REAL" -> solution_length REAL), types REAL, INTEGER, BOOLEAN, ENUM. OMPL's:
// time, solved, status, solution_length, solution_segments, graph_states, graph_motions,
// iterations; ours: termination, task_id, first_solution_iteration, and with `run` wall_time,
// cycles, energy. A property a task does not have (the solution length of a failed task, the
// wall time of a report made with --no-wall-time) is NULL, as in OMPL's databases.
//
// Everything but `date` and `hostname` (OmplExperimentInfo) comes from the report, so the same
// report gives the same rows.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

struct sqlite3;

namespace scalempa {

// What a report does not hold: when and where the experiment ran.
struct OmplExperimentInfo {
  std::string date;      // as OMPL writes it: ISO 8601, "2026-12-15T11:46:37" (UTC)
  std::string hostname;  // empty: NULL
};

// The current UTC time; this machine's host name when the report holds host wall times (they
// depend on the host), else empty.
OmplExperimentInfo current_experiment_info(const nlohmann::ordered_json& report);

class OmplDb {
 public:
  // Makes `file` a new, empty OMPL database (whatever it held is replaced) and starts one
  // transaction. `shown_as` names the file in error messages (the output's target when `file`
  // is its temporary). Throws InputError if the file cannot be written.
  explicit OmplDb(const std::string& file, const std::string& shown_as = "");
  OmplDb(const OmplDb&) = delete;
  OmplDb& operator=(const OmplDb&) = delete;
  // Without finish(): rolled back and closed (the file is left for its owner to remove).
  ~OmplDb();

  // A `plan` or `run` report (format scalempa-report) as one experiment, its planner config and
  // one run per task; columns the report needs are added to `runs`. Returns the experiment id.
  std::int64_t add_report(const nlohmann::ordered_json& report, const OmplExperimentInfo& info);
  // Commits and closes: the file is complete.
  void finish();

 private:
  void exec(const std::string& sql);
  void ensure_run_column(const std::string& name, const std::string& type);
  [[noreturn]] void fail(int code, const std::string& what) const;

  sqlite3* db_ = nullptr;
  std::string shown_as_;
  std::vector<std::string> run_columns_;
};

// The whole database of `reports` (one experiment each) in `file`, replacing it.
void write_ompl_db(const std::string& file, const std::vector<nlohmann::ordered_json>& reports,
                   const OmplExperimentInfo& info, const std::string& shown_as = "");

}  // namespace scalempa
