// scalempa run CONFIG [--tasks FILE] --report FILE [--vcd FILE] [--trace FILE]
//                     [--trace-window TASK:FIRST-LAST] [--ompl-db FILE] [--csv-dir DIR]
//                     [--no-wall-time] [--set key.path=value ...]
// --csv-dir: DIR/plan_stats.csv, fifos.csv, memories.csv, units.csv (top/report/stats_csv.h).
#include <algorithm>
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

// The window's task must be one of the workload's (its id, as the trace's `task`): checked
// before the run, so a slip costs no simulation.
void check_window_task(const std::string& text, const TraceWindow& w, const TaskSet& set) {
  if (w.task < 0) return;
  std::vector<int> ids;
  for (const Task& t : set.tasks) ids.push_back(t.id);
  if (std::find(ids.begin(), ids.end(), w.task) != ids.end()) return;
  std::sort(ids.begin(), ids.end());
  const std::size_t n = ids.size();
  std::string valid;
  if (n > 0 && ids.back() - ids.front() + 1 == static_cast<int>(n)) {
    valid = std::to_string(ids.front()) + " to " + std::to_string(ids.back());
  } else {
    for (std::size_t i = 0; i < n && i < 8; ++i) valid += (i ? ", " : "") + std::to_string(ids[i]);
    if (n > 8) valid += ", ... " + std::to_string(ids.back());
  }
  throw InputError("--trace-window " + cut_value(text) + ": no task " + std::to_string(w.task) +
                   " (the " + std::to_string(n) + " task" + (n == 1 ? " has id " : "s have ids ") +
                   valid + ")");
}

// After the run: a batch range that starts past the task's last batch held nothing, an error
// (nothing is written); one that only ends past it is cut to the last batch: the note returned.
std::string check_window_batches(const std::string& text, const TraceWindow& w,
                                 const SimRunResult& sim, const TraceRecorder& trace) {
  if (w.task < 0 || text.find(':') == std::string::npos) return "";  // no batch range given
  for (const SimTaskResult& t : sim.tasks) {
    if (t.plan.task_id != w.task) continue;
    const std::int64_t batches = t.plan.stats.batches;
    const std::string range =
        batches > 0 ? "batches 0 to " + std::to_string(batches - 1) : "no batch";
    if (w.first_batch > 0 && w.first_batch >= batches && trace.events() == 0) {
      throw InputError("--trace-window " + cut_value(text) + ": task " + std::to_string(w.task) +
                       " ran " + range + ", so the window holds nothing (FIRST must be at most " +
                       std::to_string(std::max<std::int64_t>(batches - 1, 0)) + ")");
    }
    if (w.last_batch >= batches && batches > 0) {
      return "scalempa: run: --trace-window " + cut_value(text) + ": task " +
             std::to_string(w.task) + " ran " + range + "; the trace holds batches " +
             std::to_string(w.first_batch) + " to " + std::to_string(batches - 1) + "\n";
    }
  }
  return "";
}

}  // namespace

int cmd_run(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("run"));
  if (args.positional().size() != 1) throw InputError("run: expects one config file");
  Overrides overrides;
  for (const auto& s : args.sets()) add_override(overrides, s);
  const RunConfig config = load_checked_config(args.positional()[0], overrides);
  const std::string report_path = args.required("--report");
  const TraceWindow window = parse_window(args.get("--trace-window"));
  const Workload workload = load_checked_workload(config, args.get("--tasks"));
  if (args.has("--trace-window") && !args.has("--trace"))
    throw InputError("--trace-window: only with --trace (it picks what the trace keeps)");
  check_window_task(args.get("--trace-window"), window, workload.tasks);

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
  SimRunResult sim = simulate(config, workload, trace, options);
  // The lookups' own cycles only when asked: the report of a run without the flag stays as it
  // was before the engine timed them.
  if (!args.has("--lookup-cycles"))
    for (SimTaskResult& t : sim.tasks) t.plan.stats.nn_lookup_cycles = IntDistribution();
  if (sim.deadlock) {
    throw InputError(args.positional()[0] +
                     ": the simulated design deadlocked: " + sim.deadlock_report);
  }
  const std::string window_note =
      args.has("--trace") ? check_window_batches(args.get("--trace-window"), window, sim, trace)
                          : "";
  ReportOptions report_options;
  report_options.include_wall_time = !args.has("--no-wall-time");
  report_options.batch_paths = args.has("--trace-window");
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
  std::cerr << window_note;  // once all went well: an error stays one line
  std::cout << run_summary_text(report) << "  report: " << report_path << "\n";
  if (args.has("--ompl-db")) std::cout << "  OMPL benchmark database: " << ompl_db << "\n";
  if (!csvs.empty())
    std::cout << "  statistics: " << args.get("--csv-dir")
              << "/{plan_stats,fifos,memories,units}.csv\n";
  return 0;
}

}  // namespace scalempa
