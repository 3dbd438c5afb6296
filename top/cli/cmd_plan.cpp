// scalempa plan CONFIG [--tasks FILE] --planner NAME --report FILE [--nn-check] [--csv FILE]
//                      [--csv-dir DIR] [--ompl-db FILE] [--no-wall-time] [--set key.path=value ...]
// --csv: the per-batch work (Fig. 12); --csv-dir: DIR/plan_stats.csv (top/report/stats_csv.h).
#include <iostream>

#include "models/planning/planner.h"
#include "models/util/input_error.h"
#include "models/util/json_text.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/checked_run.h"
#include "top/cli/commands.h"
#include "top/cli/progress.h"
#include "top/report/ompl_db.h"
#include "top/report/plan_report.h"
#include "top/report/stats_csv.h"

namespace scalempa {

int cmd_plan(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("plan"));
  if (args.positional().size() != 1) throw InputError("plan: expects one config file");
  Overrides overrides;
  for (const auto& s : args.sets()) add_override(overrides, s);
  const RunConfig config = load_checked_config(args.positional()[0], overrides);
  const OptionSpec& planner_option = *command_spec("plan").find("--planner");
  const std::string planner_name = args.get("--planner", planner_option.fallback);
  const std::string report_path = args.required("--report");
  const Workload workload = load_checked_workload(config, args.get("--tasks"));
  auto planner = make_planner(planner_name, config.planner, workload.robot);

  OutputFiles outputs;
  name_config_inputs(outputs, config, args.get("--tasks"));
  outputs.reserve("--report", report_path);
  if (args.has("--csv")) outputs.reserve("--csv", args.get("--csv"));
  const std::vector<std::string> csvs =
      args.has("--csv-dir") ? reserve_stats_csvs(outputs, "--csv-dir", args.get("--csv-dir"), false)
                            : std::vector<std::string>{};
  const std::string ompl_db = args.get("--ompl-db");
  const std::string ompl_db_temporary =
      args.has("--ompl-db") ? outputs.reserve("--ompl-db", ompl_db) : "";
  PlanOptions options;
  options.nn_check = args.has("--nn-check");
  options.record_batches = args.has("--csv");
  std::vector<PlanResult> results;
  Progress progress("plan", static_cast<int>(workload.tasks.tasks.size()));
  for (const Task& task : workload.tasks.tasks) {
    PlanResult r = planner->plan(task, options);
    // The report shows no tree: hold one task's, not every task's.
    r.tree_q = {};
    r.tree_parent = {};
    results.push_back(std::move(r));
    progress.update(static_cast<int>(results.size()));
  }

  ReportOptions report_options;
  report_options.include_wall_time = !args.has("--no-wall-time");
  const auto report = plan_report("plan", planner_name, config, workload, results, report_options);
  if (args.has("--csv")) outputs.write(args.get("--csv"), batch_csv(results));
  if (!csvs.empty()) outputs.write(csvs[0], plan_stats_csv(results));
  outputs.write(report_path, json_text(report, 1));
  if (args.has("--ompl-db"))
    write_ompl_db(ompl_db_temporary, {report}, current_experiment_info(report),
                  outputs.shown_as(ompl_db));
  outputs.commit();
  // The default said, so a planner left out is a choice the user sees: on stderr (the report
  // and stdout stay those of `--planner grid`), once all went well (an error stays one line).
  if (!args.has("--planner")) {
    std::string names;
    for (const std::string& n : planner_names()) names += (names.empty() ? "" : "|") + n;
    std::cerr << "scalempa: plan: planner: " << planner_name << " (default; pick with --planner "
              << names << ")\n";
  }
  std::cout << plan_summary_text(report) << "  report: " << report_path << "\n";
  if (args.has("--ompl-db")) std::cout << "  OMPL benchmark database: " << ompl_db << "\n";
  if (!csvs.empty()) std::cout << "  statistics: " << csvs[0] << "\n";
  return 0;
}

}  // namespace scalempa
