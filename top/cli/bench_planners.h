#pragma once
// The parts of scalempa bench-planners (cmd_bench_planners.cpp): the standard settings and the
// runs on them (bench_planners_run.cpp), and the Markdown table and JSON file that report them
// with the host and build they ran on (bench_planners_report.cpp).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/geometry/sat.h"
#include "models/planning/plan_stats.h"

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
  PlanStats stats;                // merged over the tasks, as scalempa plan's report merges them
  std::vector<double> task_cost;  // per task in task order; NaN where it was not solved
  Json per_task = Json::array();
  // The grid planner only: a second pass over the same tasks with PlanOptions::nn_check (what
  // scalempa plan --nn-check runs: the exact nearest neighbour computed on the side), whose
  // nn_checked, nn_exact and nn_distance_increase feed the lookup-quality table. Its wall time
  // is not used (the check is not the planner's work), and it must plan exactly as the timed
  // pass did (nn_check_plan_differs counts the tasks where it did not).
  bool nn_check_ran = false;
  PlanStats nn_check_stats;
  int nn_check_plan_differs = 0;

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

// Every planner's totals on one setting.
struct SettingResult {
  Setting setting;
  int dof = 0;
  int tasks = 0;
  double generate_ms = 0;
  std::string error;             // the tasks could not be generated
  std::vector<Totals> planners;  // in the order of the planner list
};

// ---- the runs (bench_planners_run.cpp) -----------------------------------------------------

// The settings named by --settings (all, drone, arms or one arm); InputError for another name.
std::vector<Setting> standard_settings(const std::string& which);

// The --planners list, checked against planner_names(), without repeats.
std::vector<std::string> parse_planners(const std::string& list);

// Generates `tasks` tasks for `setting` and runs every planner on them; `number` of `count`
// tags its progress lines on stderr.
SettingResult run_setting(const Setting& setting, const std::vector<std::string>& planners,
                          int tasks, std::int64_t seed, int number, int count);

// ---- the report (bench_planners_report.cpp) ------------------------------------------------

// The host's CPU model, from /proc/cpuinfo.
std::string host_cpu();
// The threads this process may run on (what nproc prints).
int host_threads();
// How this program was built (optimization, assertions, sanitizer, compiler).
std::string build_flavour();

std::string fixed(double v, int digits);
std::string fmt_ms(double ms);

// The Markdown table: a header naming the host, build and work definition, one row per setting.
std::string markdown(const std::vector<SettingResult>& results,
                     const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                     const std::string& host, const std::string& build);

// The --json file: the same results with per-task detail.
Json results_json(const std::vector<SettingResult>& results,
                  const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                  const std::string& host, const std::string& build, double total_s);

}  // namespace scalempa::bench_planners
