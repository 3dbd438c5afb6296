// scalempa bench-planners [--tasks N] [--seed S] [--planners tree,tree-brute,grid-serial,grid,ompl]
//                         [--settings all|drone|arms|ROBOT] [--set KEY.PATH=VALUE ...]
//                         [--out FILE.md] [--json FILE]
//
// A benchmark, not a test: the paper's CPU comparison (Sec. V-C) of the software planners on the
// standard settings. For each setting it loads configs/<robot>.yaml, replaces the workload
// (workspace, obstacles, tasks, seed) and the stride, generates the tasks, runs every planner on
// every task (one planner object per setting) and tabulates success, host wall time, path cost
// and work per iteration, with the grid planner's work reduction, speed-up and path-cost change
// against each other planner; a second table gives the grid planner's lookup quality (hit rate,
// visited cells, SAT candidates, probe depths, and the nearest-neighbour exact-match rate from a
// second pass with --nn-check's exact search on the side, for every grid planner that ran). Work =
// SAT tests x (multiplies of one full SAT test) + distance evaluations x D. Per robot, pooled
// over its settings and paired task by task, every grid planner against every other planner:
// success with Wilson intervals, the success difference, the iteration and path-cost ratios with
// bootstrap intervals, the memory-full stops and the verdicts those intervals allow; and the
// exactness beside the paper's Table II. --set applies to every setting's config (memories large
// enough that capacity never decides, a budget, a design key). The tables go to stdout (and, with
// --out, to a file); progress lines go to stderr.
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "models/config/resolve_config.h"
#include "models/util/input_error.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/bench_planners.h"
#include "top/cli/checked_run.h"
#include "top/cli/commands.h"

namespace scalempa {

int cmd_bench_planners(int argc, char** argv) {
  using namespace bench_planners;  // the settings, runs and report it ties together
  const Args args(argc, argv, 2, command_spec("bench-planners"));
  if (!args.positional().empty()) throw InputError("bench-planners: takes no positional arguments");
  const long long tasks = args.integer("--tasks", 10);
  if (tasks < 1 || tasks > 1000000)
    throw InputError("--tasks " + args.get("--tasks") + ": expected 1 to 1000000");
  const long long seed = args.integer("--seed", 1);
  if (seed < 0 || seed > 9.0e15)
    throw InputError("--seed " + args.get("--seed") + ": expected 0 to 9e15");
  const std::vector<std::string> planners =
      parse_planners(args.get("--planners", "tree,grid-serial,grid,ompl"));
  const std::vector<Setting> settings = standard_settings(args.get("--settings", "all"));
  Overrides sets;
  for (const auto& s : args.sets()) add_override(sets, s);
  // Every setting's config before any run: a bad --set fails at once, with nothing written.
  std::vector<RunConfig> configs;
  for (const Setting& s : settings)
    configs.push_back(setting_config(s, sets, static_cast<int>(tasks), seed));
  // Reserved before the runs: a bad path (or --out and --json the same file) fails at once.
  OutputFiles outputs;
  outputs.input_folder("the config folder", default_config_dir());  // the robots' files
  // and any file a --set names (an architecture or technology table elsewhere).
  for (const RunConfig& c : configs) name_config_inputs(outputs, c, "");
  if (args.has("--out")) outputs.reserve("--out", args.get("--out"));
  if (args.has("--json")) outputs.reserve("--json", args.get("--json"));

  const std::string host = host_cpu() + ", nproc " + std::to_string(host_threads());
  const std::string build = build_flavour();
  const auto t0 = Clock::now();
  std::vector<SettingResult> results;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    results.push_back(run_setting(settings[i], configs[i], planners, static_cast<int>(i + 1),
                                  static_cast<int>(settings.size())));
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cerr << "bench-planners: " << settings.size() << " settings in " << fixed(total_s, 1)
            << " s\n";

  const std::vector<std::string> set_list = args.sets();
  const std::string table =
      markdown(results, planners, static_cast<int>(tasks), seed, set_list, host, build);
  std::cout << table;
  if (args.has("--out")) outputs.write(args.get("--out"), table);
  if (args.has("--json")) {
    outputs.write(args.get("--json"), results_json(results, planners, static_cast<int>(tasks), seed,
                                                   set_list, host, build, total_s)
                                              .dump(1) +
                                          "\n");
  }
  outputs.commit();
  return 0;
}

}  // namespace scalempa
