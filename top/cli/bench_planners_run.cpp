// bench-planners' runs: the standard settings (five drone workspaces, five obstacle counts per
// arm), the planner list, and one setting's run: its config with the workload and stride
// replaced, its generated tasks, and every planner on every task (one planner object per
// setting), with progress lines on stderr; for each grid planner a second pass with the
// nearest-neighbour check (scalempa plan --nn-check) for the lookup-quality table. A --set
// applies to every setting's config as `plan` applies it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "models/config/resolve_config.h"
#include "models/config/run_config.h"
#include "models/planning/planner.h"
#include "models/util/input_error.h"
#include "models/workload/workload.h"
#include "top/cli/bench_planners.h"
#include "top/cli/checked_run.h"

namespace scalempa::bench_planners {

std::vector<Setting> standard_settings(const std::string& which) {
  std::vector<Setting> out;
  const bool all = which == "all";
  if (all || which == "drone") {
    for (int k = 0; k < 5; ++k) out.push_back({"drone", 40.0 * (1 << k), 10 * (1 << k), 2.0});
  }
  for (const char* arm : {"viperx300", "rozum", "baxter"}) {
    if (all || which == "arms" || which == arm) {
      for (int m = 5; m <= 25; m += 5) out.push_back({arm, 0, m, 0.1});
    }
  }
  if (out.empty()) {
    throw InputError("--settings " + which +
                     ": expected all, drone, arms, viperx300, rozum or baxter");
  }
  return out;
}

std::vector<std::string> parse_planners(const std::string& list) {
  const std::vector<std::string> known = planner_names();
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string k;
      for (const auto& n : known) k += (k.empty() ? "" : ", ") + n;
      throw InputError("--planners " + cut_value(list) + ": unknown planner " + quote_value(name) +
                       " (known: " + k + ")");
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty())
    throw InputError("--planners " + list + ": expected a comma-separated list of planners");
  return out;
}

namespace {

// What a plan came to, to tell whether two runs of a task planned the same.
struct Outcome {
  bool success = false;
  std::string termination;
  std::int64_t iterations = 0;
  double path_cost = 0;
  std::int64_t sat_tests = 0;
  std::int64_t distance_evals = 0;
  static Outcome of(const PlanResult& r) {
    return {r.success,   r.termination,     r.iterations,
            r.path_cost, r.stats.sat_tests, r.stats.distance_evals};
  }
  bool operator==(const Outcome& o) const {
    return success == o.success && termination == o.termination && iterations == o.iterations &&
           path_cost == o.path_cost && sat_tests == o.sat_tests &&
           distance_evals == o.distance_evals;
  }
};

// A grid planner's lookup-quality pass: the same tasks again, on a fresh planner object as
// the timed pass had, with PlanOptions::nn_check (scalempa plan --nn-check's code path), which
// computes the exact nearest neighbour beside every grid answer and never changes the plan.
// Only the nn_* counts are kept; a task planned differently from the timed pass is counted in
// nn_check_plan_differs and named on stderr.
void nn_check_pass(Totals& t, const std::vector<Outcome>& timed, const RunConfig& config,
                   const Workload& workload, const std::string& tag, const std::string& name) {
  PlanOptions options;
  options.nn_check = true;
  auto planner = make_planner(name, config.planner, workload.robot);
  const auto p0 = Clock::now();
  for (std::size_t i = 0; i < workload.tasks.tasks.size(); ++i) {
    const PlanResult r = planner->plan(workload.tasks.tasks[i], options);
    t.nn_check_stats.merge(r.stats);
    if (!(Outcome::of(r) == timed[i])) {
      ++t.nn_check_plan_differs;
      std::cerr << tag << ": " << name << ": task " << r.task_id
                << " planned differently with the nearest-neighbour check\n";
    }
  }
  t.nn_check_ran = true;
  const double elapsed = std::chrono::duration<double>(Clock::now() - p0).count();
  std::cerr << tag << ": " << name << ": nearest-neighbour check of " << t.nn_check_stats.nn_checked
            << " queries (" << fixed(elapsed, 1) << " s)\n";
}

}  // namespace

RunConfig setting_config(const Setting& setting, const Overrides& sets, int tasks,
                         std::int64_t seed) {
  for (const auto& [key, value] : sets) {
    // What the setting replaces: a --set of it would be silently overwritten.
    const bool replaced = key == "robot" || key.rfind("robot.", 0) == 0 || key == "workload" ||
                          key.rfind("workload.", 0) == 0 || key == "planner.stride";
    if (replaced) {
      throw InputError("--set " + cut_value(key) + "=" + cut_value(value) + ": " + cut_value(key) +
                       ": bench-planners sets the robot, workload and stride per setting "
                       "(--settings, --tasks, --seed)");
    }
  }
  RunConfig config =
      load_checked_config(default_config_dir() + "/" + setting.robot + ".yaml", sets);
  config.workload.tasks_file.clear();
  if (setting.robot == "drone") config.workload.workspace = setting.workspace;
  config.workload.obstacles = setting.obstacles;
  config.workload.tasks = tasks;
  config.workload.seed = seed;
  config.planner.stride = setting.stride;
  return config;
}

SettingResult run_setting(const Setting& setting, const RunConfig& config,
                          const std::vector<std::string>& planners, int number, int count) {
  SettingResult out;
  out.setting = setting;
  const std::string tag =
      "[" + std::to_string(number) + "/" + std::to_string(count) + "] " + setting.name();

  const auto g0 = Clock::now();
  Workload workload;
  try {
    workload = load_workload(config, "");
  } catch (const InputError& e) {
    out.error = e.what();
    std::cerr << tag << ": tasks could not be generated: " << e.what() << "\n";
    return out;
  }
  out.generate_ms = std::chrono::duration<double, std::milli>(Clock::now() - g0).count();
  out.dof = workload.robot.dof();
  out.tasks = static_cast<int>(workload.tasks.tasks.size());
  std::cerr << tag << ": " << out.tasks << " tasks generated in " << fmt_ms(out.generate_ms)
            << " ms\n";

  const PlanOptions options;
  for (const std::string& name : planners) {
    auto planner = make_planner(name, config.planner, workload.robot);
    Totals t;
    std::vector<Outcome> timed;  // a grid planner's, for its nn-check pass to match
    const auto p0 = Clock::now();
    for (const Task& task : workload.tasks.tasks) {
      const PlanResult r = planner->plan(task, options);
      t.add(r);
      if (is_grid_planner(name)) timed.push_back(Outcome::of(r));
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - p0).count();
    std::cerr << tag << ": " << name << ": " << t.successes << "/" << t.tasks << " solved, mean "
              << fmt_ms(t.mean_ms()) << " ms/task, " << t.sat_tests << " SAT tests, "
              << t.distance_evals << " distance evals, " << t.stops("memory_full")
              << " memory-full stops (" << fixed(elapsed, 1) << " s)\n";
    if (is_grid_planner(name)) nn_check_pass(t, timed, config, workload, tag, name);
    out.planners.push_back(std::move(t));
  }
  return out;
}

void Totals::add(const PlanResult& r) {
  ++tasks;
  wall_ms += r.wall_ms;
  iterations += r.iterations;
  sat_tests += r.stats.sat_tests;
  distance_evals += r.stats.distance_evals;
  stats.merge(r.stats);
  task_id.push_back(r.task_id);
  task_solved.push_back(r.success);
  task_iterations.push_back(static_cast<double>(r.iterations));
  task_cost.push_back(r.success ? r.path_cost : std::nan(""));
  task_termination.push_back(r.termination);
  if (r.success) {
    ++successes;
    path_cost += r.path_cost;
  }
  per_task.push_back({{"id", r.task_id},
                      {"success", r.success},
                      {"termination", r.termination},
                      {"path_cost", r.success ? Json(r.path_cost) : Json(nullptr)},
                      {"iterations", r.iterations},
                      {"wall_ms", r.wall_ms},
                      {"sat_tests", r.stats.sat_tests},
                      {"distance_evals", r.stats.distance_evals}});
}

int Totals::stops(const std::string& termination) const {
  return static_cast<int>(
      std::count(task_termination.begin(), task_termination.end(), termination));
}

}  // namespace scalempa::bench_planners
