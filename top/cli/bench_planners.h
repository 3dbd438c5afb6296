#pragma once
// The parts of scalempa bench-planners (cmd_bench_planners.cpp): the standard settings and the
// runs on them (bench_planners_run.cpp), and the Markdown table and JSON file that report them
// with the host and build they ran on (bench_planners_report.cpp).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/config/run_config.h"
#include "models/geometry/sat.h"
#include "models/planning/plan_stats.h"
#include "models/planning/planner.h"
#include "models/stats/paired_stats.h"

namespace scalempa::bench_planners {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// One of the paper's standard settings: the robot, its workload and the planner stride.
struct Setting {
  std::string robot;
  double workspace = 0;  // drone cube side; 0 for the arms (their reach)
  int obstacles = 0;
  double stride = 0;
  std::string name() const {
    std::ostringstream o;
    if (robot == "drone") {
      o << "drone " << workspace << "/" << obstacles;
    } else {
      o << robot << " " << obstacles << " obs";
    }
    return o.str();
  }
};

// What one planner did on one setting.
struct Totals {
  int tasks = 0;
  int successes = 0;
  double wall_ms = 0;    // sum over all tasks
  double path_cost = 0;  // sum over the successful tasks
  std::int64_t iterations = 0;
  std::int64_t sat_tests = 0;
  std::int64_t distance_evals = 0;
  PlanStats stats;  // merged over the tasks, as scalempa plan's report merges them
  // Per task, in task order: the distribution-level comparison (per_robot) pairs them.
  std::vector<int> task_id;
  std::vector<bool> task_solved;
  std::vector<double> task_iterations;  // samples drawn until the task ended
  std::vector<double> task_cost;        // NaN where it was not solved
  // Why the task ended: PlanResult::termination (solved, iteration_cap, memory_full,
  // time_limit, budget).
  std::vector<std::string> task_termination;
  Json per_task = Json::array();
  // A grid planner only (grid-serial, grid): a second pass over the same tasks with
  // PlanOptions::nn_check (what
  // scalempa plan --nn-check runs: the exact nearest neighbour computed on the side), whose
  // nn_checked, nn_exact and nn_distance_increase feed the lookup-quality table. Its wall time
  // is not used (the check is not the planner's work), and it must plan exactly as the timed
  // pass did (nn_check_plan_differs counts the tasks where it did not).
  bool nn_check_ran = false;
  PlanStats nn_check_stats;
  int nn_check_plan_differs = 0;

  // Records one task's result (the counts, sums and per-task vectors above).
  void add(const PlanResult& r);
  // The tasks that ended `termination`: memory_full ones say that capacity decided.
  int stops(const std::string& termination) const;
  double success_rate() const { return tasks ? static_cast<double>(successes) / tasks : 0; }
  double mean_ms() const { return tasks ? wall_ms / tasks : 0; }
  double mean_cost() const { return successes ? path_cost / successes : std::nan(""); }
  double work(int dof) const {
    return static_cast<double>(sat_tests) * sat_full_op_count().multiplies +
           static_cast<double>(distance_evals) * dof;
  }
  // v over the iterations; NaN without iterations.
  double per_iteration(double v) const {
    return iterations > 0 ? v / static_cast<double>(iterations) : std::nan("");
  }
};

// The grid planner against another planner (the baseline) on one setting; NaN where a ratio
// has no denominator.
struct GridComparison {
  double work_per_iteration_reduction = std::nan("");  // 1 - (work/it)_grid / (work/it)_base
  double work_reduction = std::nan("");                // 1 - work_grid / work_base (totals)
  double speedup = std::nan("");                       // mean ms base / mean ms grid
  double path_cost_change = std::nan("");  // mean of cost_grid / cost_base - 1, both solved
  int path_cost_tasks = 0;                 // the tasks both solved
};
GridComparison compare_grid(const Totals& grid, const Totals& base, int dof);
// The grid planner the report compares with the others: grid-serial when it runs (the CPU's
// form of the algorithm), else grid.
std::string grid_subject(const std::vector<std::string>& planners);
// The grid planners (grid-serial, grid): those that get the nearest-neighbour check pass.
bool is_grid_planner(const std::string& name);

// Every planner's totals on one setting.
struct SettingResult {
  Setting setting;
  int dof = 0;
  int tasks = 0;
  double generate_ms = 0;
  std::string error;             // the tasks could not be generated
  std::vector<Totals> planners;  // in the order of the planner list
};

// ---- the comparison per robot (bench_planners_per_robot.cpp) ------------------------------

// One planner's tasks on one robot: the tasks of all of the robot's settings that ran, in
// setting order and task order within a setting, so that two planners' lists pair task by task.
struct PooledTasks {
  std::vector<std::string> setting;  // the task's setting (name)
  std::vector<int> task_id;          // its id within the setting
  std::vector<bool> solved;
  std::vector<double> iterations;
  std::vector<double> cost;  // NaN where not solved
  int memory_full = 0;       // tasks that ended memory_full
  std::size_t size() const { return solved.size(); }
};
// `planner` (an index into the planner list) on `robot`'s settings in `results`.
PooledTasks pool_tasks(const std::vector<SettingResult>& results, const std::string& robot,
                       std::size_t planner);

// A planner against a baseline over the same pooled tasks, paired task by task (the paired
// comparison code of models/stats/paired_stats.h).
struct PlannerPairing {
  std::string planner, baseline;
  int tasks = 0;
  SuccessRate planner_success, baseline_success;  // Wilson 95%
  PairedDifference success_difference;            // planner - baseline, 0/1 per task
  PairedRatio iteration_ratio;                    // planner / baseline, over the tasks both solved
  PairedRatio path_cost_ratio;                    // the same for the path cost
  int planner_memory_full = 0, baseline_memory_full = 0;
  // "iterations: no worse": the ratio's interval reaches 1 or lies below it (lower end <= 1).
  // None without a ratio (no task both solved).
  std::optional<bool> iterations_no_worse() const;
  // "success: same": the difference's interval contains 0. None without tasks.
  std::optional<bool> success_same() const;
};
// Throws std::logic_error if the two lists are not the same tasks (a bug: both ran them).
PlannerPairing pair_planners(const std::string& planner, const PooledTasks& p,
                             const std::string& baseline, const PooledTasks& b);

// A grid planner's nearest-neighbour exactness over a robot's settings (its nn-check passes).
struct RobotExactness {
  std::string planner;
  std::int64_t checked = 0;
  double exact_match_rate = std::nan("");
  double distance_increase = std::nan("");  // mean over all queries
  double mismatch_increase = std::nan("");  // mean over the queries that missed (the paper's)
};

struct RobotResult {
  std::string robot;
  std::vector<std::string> settings;  // those that ran
  std::vector<PlannerPairing> pairings;
  std::vector<RobotExactness> exactness;
};
// Every robot of `results`, in order of appearance: each grid planner that ran against each
// other planner that ran (tree first), and each grid planner's exactness.
std::vector<RobotResult> per_robot(const std::vector<SettingResult>& results,
                                   const std::vector<std::string>& planners);

// The per-robot tables (Markdown, appended to the report) and their JSON (the per_robot key).
std::string per_robot_markdown(const std::vector<RobotResult>& robots);
Json per_robot_json(const std::vector<RobotResult>& robots);
// Each grid planner's exactness averaged over the robots (the paper's overall is the mean of its
// Table II rows), beside the paper's overall values.
Json per_robot_exactness_mean_json(const std::vector<RobotResult>& robots);

// ---- the runs (bench_planners_run.cpp) -----------------------------------------------------

// The settings named by --settings (all, drone, arms or one arm); InputError for another name.
std::vector<Setting> standard_settings(const std::string& which);

// The --planners list, checked against planner_names(), without repeats.
std::vector<std::string> parse_planners(const std::string& list);

// The setting's run config: configs/<robot>.yaml with `sets` (--set) applied as `plan` applies
// them (load_checked_config), then the workload (generated tasks) and the stride replaced. A bad
// key or value throws InputError naming the --set; so does a --set of a key the setting
// replaces (workload.*, planner.stride).
RunConfig setting_config(const Setting& setting, const Overrides& sets, int tasks,
                         std::int64_t seed);

// Generates the config's tasks for `setting` and runs every planner on them; `number` of
// `count` tags its progress lines on stderr.
SettingResult run_setting(const Setting& setting, const RunConfig& config,
                          const std::vector<std::string>& planners, int number, int count);

// ---- the report (bench_planners_report.cpp) ------------------------------------------------

// The host's CPU model, from /proc/cpuinfo.
std::string host_cpu();
// The threads this process may run on (what nproc prints).
int host_threads();
// How this program was built (optimization, assertions, sanitizer, compiler).
std::string build_flavour();

std::string fixed(double v, int digits);
std::string fmt_ms(double ms);

// The Markdown tables: a header naming the host, build, the --set overrides (`sets`, as given)
// and the work definition, one row per setting and planner, the grid planners' lookup quality
// per setting, and the per-robot comparison (per_robot_markdown).
std::string markdown(const std::vector<SettingResult>& results,
                     const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                     const std::vector<std::string>& sets, const std::string& host,
                     const std::string& build);

// The --json file: the same results with per-task detail, and per_robot.
Json results_json(const std::vector<SettingResult>& results,
                  const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                  const std::vector<std::string>& sets, const std::string& host,
                  const std::string& build, double total_s);

}  // namespace scalempa::bench_planners
