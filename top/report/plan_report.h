#pragma once
// The report of `scalempa plan` (and the part of `scalempa run`'s report that is the same):
//   { "format": "scalempa-report", "version": 1, "command", "planner",
//     "config": <resolved config>, "config_sources": [{role, path, named_by, found}] (the files
//     loaded, in order: config_sources_json), "workload": {source, robot, setting},
//     "tasks": [ {id, success, termination, path, path_cost, iterations, nodes,
//                 first_solution_iteration, wall_ms} ],
//     "stats": <PlanStats merged over the tasks>,
//     "summary": {tasks, success_rate, path_cost, iterations_mean, wall_ms: {mean, p99}},
//                with planner.termination: budget also termination ("budget"),
//                budget_iterations and wall_us_per_iteration }
// Host wall-clock times are the only fields that differ between two runs of the same config and
// seed; with `include_wall_time` false they are left out and the report is bit-identical.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/config/run_config.h"
#include "models/planning/planner.h"
#include "models/workload/workload.h"

namespace scalempa {

struct ReportOptions {
  bool include_wall_time = true;
  // The run report's critical_path.batches: each windowed batch's share of the path (run
  // --trace-window asks for them; a whole-run trace would make them as long as the run).
  bool batch_paths = false;
};

nlohmann::ordered_json task_json(const PlanResult& r, const ReportOptions& options);

nlohmann::ordered_json plan_report(const std::string& command, const std::string& planner,
                                   const RunConfig& config, const Workload& workload,
                                   const std::vector<PlanResult>& results,
                                   const ReportOptions& options);

// The few lines printed after a run.
std::string plan_summary_text(const nlohmann::ordered_json& report);

// The per-batch CSV (the paper's Fig. 12): task,batch,samples,sat_tests,distance_evals.
std::string batch_csv(const std::vector<PlanResult>& results);

}  // namespace scalempa
