// scalempa run CONFIG [--tasks FILE] --report FILE [--vcd FILE] [--trace FILE]
//                     [--trace-window TASK:FIRST-LAST] [--ompl-db FILE] [--csv-dir DIR]
//                     [--no-wall-time] [--set key.path=value ...]
// --csv-dir: DIR/plan_stats.csv, fifos.csv, memories.csv, units.csv (top/report/stats_csv.h).
#include <cstdlib>
#include <iostream>
#include <limits>

#include "models/util/input_error.h"
#include "models/util/json_text.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/checked_run.h"
#include "top/cli/commands.h"
#include "top/cli/progress.h"
#include "top/report/ompl_db.h"
#include "top/report/run_report.h"
#include "top/report/stats_csv.h"
#include "top/sim/accelerator.h"

namespace scalempa {
namespace {

// "TASK" or "TASK:FIRST-LAST" (batches).
TraceWindow parse_window(const std::string& text) {
  TraceWindow w;
  if (text.empty()) return w;
  char* end = nullptr;
  w.task = static_cast<int>(std::strtol(text.c_str(), &end, 10));
  if (end == text.c_str() || w.task < 0)
    throw InputError("--trace-window " + text + ": expected TASK[:FIRST-LAST]");
  if (*end == ':') {
    const char* p = end + 1;
    w.first_batch = std::strtoll(p, &end, 10);
    if (end == p || *end != '-')
      throw InputError("--trace-window " + text + ": expected TASK[:FIRST-LAST]");
    p = end + 1;
    w.last_batch = std::strtoll(p, &end, 10);
    if (end == p || *end != '\0' || w.last_batch < w.first_batch) {
      throw InputError("--trace-window " + text +
                       ": expected TASK[:FIRST-LAST] with FIRST <= LAST");
    }
  } else if (*end != '\0') {
    throw InputError("--trace-window " + text + ": expected TASK[:FIRST-LAST]");
  }
  return w;
}

}  // namespace

int cmd_run(int argc, char** argv) {
  const Args args(
      argc, argv, 2,
      {"--tasks", "--report", "--vcd", "--trace", "--trace-window", "--ompl-db", "--csv-dir"},
      {"--no-wall-time"});
  if (args.positional().size() != 1) throw InputError("run: expects one config file");
  Overrides overrides;
  for (const auto& s : args.sets()) add_override(overrides, s);
  const RunConfig config = load_checked_config(args.positional()[0], overrides);
  const std::string report_path = args.required("--report");
  const TraceWindow window = parse_window(args.get("--trace-window"));
  const Workload workload = load_checked_workload(config, args.get("--tasks"));

  // Every output is reserved before the simulation, so a bad path fails now, not after it.
  // No output may be an input, or another output, as a file (not merely as a spelling).
  OutputFiles outputs;
  name_config_inputs(outputs, config, args.get("--tasks"));
  outputs.reserve("--report", report_path);
  if (args.has("--trace")) outputs.reserve("--trace", args.get("--trace"));
  const std::vector<std::string> csvs =
      args.has("--csv-dir") ? reserve_stats_csvs(outputs, "--csv-dir", args.get("--csv-dir"), true)
                            : std::vector<std::string>{};
  const std::string ompl_db = args.get("--ompl-db");
  const std::string ompl_db_temporary =
      args.has("--ompl-db") ? outputs.reserve("--ompl-db", ompl_db) : "";
  SimOptions options;
  // SystemC's tracer writes the VCD into the reserved temporary (simulate() checks its writes).
  if (args.has("--vcd")) {
    options.vcd_path = outputs.reserve("--vcd", args.get("--vcd"));
    options.vcd_shown_as = outputs.shown_as(args.get("--vcd"));
  }
  Progress progress("run", static_cast<int>(workload.tasks.tasks.size()));
  options.on_task_done = [&progress](int done) { progress.update(done); };
  options.keep_trees = false;  // the report shows no tree: hold one task's, not every task's

  TraceRecorder trace(args.has("--trace"), window);
  const SimRunResult sim = simulate(config, workload, trace, options);
  if (sim.deadlock) {
    throw InputError(args.positional()[0] +
                     ": the simulated design deadlocked: " + sim.deadlock_report);
  }
  ReportOptions report_options;
  report_options.include_wall_time = !args.has("--no-wall-time");
  const auto report = run_report(config, workload, sim, report_options);
  if (args.has("--trace")) {
    const auto trace_json = trace.to_json(config.architecture.clock_mhz);
    if (trace_json.contains("otherData")) {
      std::cerr << "scalempa: run: --trace " << args.get("--trace") << ": "
                << trace_json["otherData"]["truncated"].get<std::string>() << "\n";
    }
    outputs.write(args.get("--trace"), json_text(trace_json));
  }
  outputs.write(report_path, json_text(report, 1));
  if (!csvs.empty()) {
    std::vector<PlanResult> plans;
    for (const SimTaskResult& t : sim.tasks) plans.push_back(t.plan);
    outputs.write(csvs[0], plan_stats_csv(plans));
    outputs.write(csvs[1], fifos_csv(sim.fifos));
    outputs.write(csvs[2], memories_csv(sim.memories));
    outputs.write(csvs[3], units_csv(sim.units));
  }
  if (args.has("--ompl-db"))
    write_ompl_db(ompl_db_temporary, {report}, current_experiment_info(report),
                  outputs.shown_as(ompl_db));
  outputs.commit();
  std::cout << run_summary_text(report) << "  report: " << report_path << "\n";
  if (args.has("--ompl-db")) std::cout << "  OMPL benchmark database: " << ompl_db << "\n";
  if (!csvs.empty())
    std::cout << "  statistics: " << args.get("--csv-dir")
              << "/{plan_stats,fifos,memories,units}.csv\n";
  return 0;
}

}  // namespace scalempa
