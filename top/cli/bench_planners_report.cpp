// bench-planners' report: the Markdown tables (stdout and --out: work and time per planner with
// the grid planner's comparisons, the grid planners' lookup quality, and the per-robot paired
// comparison of bench_planners_per_robot.cpp) and the JSON file (--json), with the host and
// build they were measured on.
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "models/geometry/sat.h"
#include "top/cli/bench_planners.h"
#include "top/report/paper_nn_exactness.h"

namespace scalempa::bench_planners {
namespace {

// What a cell without a value shows (a planner that solved nothing, made no queries, ...).
const char* const kNone = "\u2013";

std::string fmt_pct(double fraction) {
  return std::isfinite(fraction) ? fixed(100 * fraction, 1) + "%" : kNone;
}

// A signed percentage change (+3.1%, -0.4%).
std::string fmt_change(double fraction) {
  if (!std::isfinite(fraction)) return kNone;
  return (fraction >= 0 ? "+" : "") + fixed(100 * fraction, 1) + "%";
}

std::string fmt_ratio(double v) {
  return std::isfinite(v) ? fixed(v, v < 0.1 ? 3 : v < 10 ? 2 : 1) + "x" : kNone;
}

// A count or mean: more digits for small values.
std::string fmt_amount(double v) {
  if (!std::isfinite(v)) return kNone;
  return fixed(v, v < 10 ? 2 : v < 100 ? 1 : 0);
}

std::string fmt_or_none(double v, int digits) {
  return std::isfinite(v) ? fixed(v, digits) : kNone;
}

Json number_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

int index_of(const std::vector<std::string>& planners, const std::string& name) {
  const auto it = std::find(planners.begin(), planners.end(), name);
  return it == planners.end() ? -1 : static_cast<int>(it - planners.begin());
}

// The grid planner's lookup quality, from the merged PlanStats through their declarations (as
// the stats block of scalempa plan's report), so the two reports define every number the same
// way; NaN where the planner made no lookup of that kind.
struct GridLookup {
  std::int64_t nn_queries = 0;
  double hit_rate = std::nan("");
  double visited_cells_mean = std::nan("");
  double sat_candidates_per_obb_mean = std::nan("");
  double probe_depth_mean = std::nan("");
  double probe_depth_p99 = std::nan("");
  double obstacle_probe_depth_mean = std::nan("");
  std::int64_t nn_checked = 0;
  double nn_exact_match_rate = std::nan("");
  double nn_distance_increase = std::nan("");
  double nn_mismatch_increase = std::nan("");  // over the queries that missed (the paper's)
};

GridLookup grid_lookup(const Totals& t) {
  GridLookup g;
  const PlanStats& s = t.stats;
  const StatTable<PlanStats>& table = PlanStats::table();
  const auto when_sampled = [](const IntDistribution& d, double value) {
    return d.count() > 0 ? value : std::nan("");
  };
  g.nn_queries = s.nn_queries;
  if (g.nn_queries > 0) g.hit_rate = table.at("grid_hit_rate").number(s);
  g.visited_cells_mean = when_sampled(s.visited_cells, s.visited_cells.mean());
  g.sat_candidates_per_obb_mean =
      when_sampled(s.sat_candidates_per_obb, s.sat_candidates_per_obb.mean());
  g.probe_depth_mean = when_sampled(s.probe_depth, s.probe_depth.mean());
  g.probe_depth_p99 =
      when_sampled(s.probe_depth, static_cast<double>(s.probe_depth.quantile(0.99)));
  g.obstacle_probe_depth_mean = when_sampled(s.obstacle_probe_depth, s.obstacle_probe_depth.mean());
  if (t.nn_check_ran) {
    const PlanStats& c = t.nn_check_stats;
    g.nn_checked = c.nn_checked;
    const auto& rate = table.at("nn_exact_match_rate");
    if (rate.ran(c)) {
      g.nn_exact_match_rate = rate.number(c);
      g.nn_distance_increase = table.at("nn_distance_increase").number(c);
      if (c.nn_mismatch_increase.count() > 0)
        g.nn_mismatch_increase = table.at("nn_mismatch_increase").number(c);
    }
  }
  return g;
}

// How the tasks ended, by PlanResult::termination, in a fixed order (every kind, 0 if none).
Json stops_json(const Totals& t) {
  Json j = Json::object();
  for (const char* k : {"solved", "iteration_cap", "memory_full", "time_limit", "budget"})
    j[k] = t.stops(k);
  return j;
}

Json totals_json(const Totals& t, int dof) {
  Json j = {{"tasks", t.tasks},
            {"successes", t.successes},
            {"success_rate", t.success_rate()},
            {"mean_wall_ms", t.mean_ms()},
            {"total_wall_ms", t.wall_ms},
            {"mean_path_cost", t.successes ? Json(t.mean_cost()) : Json(nullptr)},
            {"iterations", t.iterations},
            {"sat_tests", t.sat_tests},
            {"distance_evals", t.distance_evals},
            {"work", t.work(dof)},
            {"work_per_iteration", number_or_null(t.per_iteration(t.work(dof)))},
            {"distance_evals_per_iteration",
             number_or_null(t.per_iteration(static_cast<double>(t.distance_evals)))},
            {"sat_tests_per_iteration",
             number_or_null(t.per_iteration(static_cast<double>(t.sat_tests)))},
            {"stops", stops_json(t)},
            {"stats", t.stats.to_json()}};
  if (t.nn_check_ran) {
    const GridLookup g = grid_lookup(t);
    j["grid_lookup"] = {
        {"nn_queries", g.nn_queries},
        {"nn_hit_rate", number_or_null(g.hit_rate)},
        {"visited_cells_per_query_mean", number_or_null(g.visited_cells_mean)},
        {"sat_candidates_per_obb_mean", number_or_null(g.sat_candidates_per_obb_mean)},
        {"probe_depth_mean", number_or_null(g.probe_depth_mean)},
        {"probe_depth_p99", number_or_null(g.probe_depth_p99)},
        {"obstacle_probe_depth_mean", number_or_null(g.obstacle_probe_depth_mean)},
        {"nn_checked", g.nn_checked},
        {"nn_exact_match_rate", number_or_null(g.nn_exact_match_rate)},
        {"nn_distance_increase_mean", number_or_null(g.nn_distance_increase)},
        {"nn_mismatch_increase_mean", number_or_null(g.nn_mismatch_increase)},
        {"nn_check_same_plan", t.nn_check_plan_differs == 0}};
  }
  j["per_task"] = t.per_task;
  return j;
}

Json comparison_json(const GridComparison& c) {
  return {{"work_per_iteration_reduction", number_or_null(c.work_per_iteration_reduction)},
          {"work_reduction", number_or_null(c.work_reduction)},
          {"speedup", number_or_null(c.speedup)},
          {"path_cost_change", number_or_null(c.path_cost_change)},
          {"path_cost_tasks", c.path_cost_tasks}};
}

}  // namespace

std::string grid_subject(const std::vector<std::string>& planners) {
  return index_of(planners, "grid-serial") >= 0 ? "grid-serial" : "grid";
}

GridComparison compare_grid(const Totals& grid, const Totals& base, int dof) {
  GridComparison c;
  const double wi_grid = grid.per_iteration(grid.work(dof));
  const double wi_base = base.per_iteration(base.work(dof));
  if (std::isfinite(wi_grid) && wi_base > 0) c.work_per_iteration_reduction = 1 - wi_grid / wi_base;
  if (base.work(dof) > 0) c.work_reduction = 1 - grid.work(dof) / base.work(dof);
  if (grid.tasks > 0 && base.tasks > 0 && grid.mean_ms() > 0)
    c.speedup = base.mean_ms() / grid.mean_ms();
  double sum = 0;
  const std::size_t n = std::min(grid.task_cost.size(), base.task_cost.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double g = grid.task_cost[i], b = base.task_cost[i];
    if (std::isnan(g) || std::isnan(b) || !(b > 0)) continue;
    sum += g / b - 1;
    ++c.path_cost_tasks;
  }
  if (c.path_cost_tasks > 0) c.path_cost_change = sum / c.path_cost_tasks;
  return c;
}

std::string host_cpu() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) break;
      std::string m = line.substr(colon + 1);
      m.erase(0, m.find_first_not_of(" \t"));
      return m;
    }
  }
  return "unknown CPU";
}

int host_threads() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return CPU_COUNT(&set);  // what nproc prints
  return static_cast<int>(std::thread::hardware_concurrency());
}

std::string build_flavour() {
  std::string b;
#ifdef __OPTIMIZE__
  b = "optimized";
#else
  b = "unoptimized";
#endif
#ifdef NDEBUG
  b += ", NDEBUG";
#else
  b += ", assertions on";
#endif
#if defined(__SANITIZE_ADDRESS__)
  b += ", AddressSanitizer";
#endif
#ifdef __VERSION__
  b += std::string(", compiler ") + __VERSION__;
#endif
  return b;
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

std::string fmt_ms(double ms) {
  return fixed(ms, ms < 10 ? 2 : ms < 100 ? 1 : 0);
}

std::string markdown(const std::vector<SettingResult>& results,
                     const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                     const std::vector<std::string>& sets, const std::string& host,
                     const std::string& build) {
  const std::string subject = grid_subject(planners);
  const int grid = index_of(planners, subject);
  const int multiplies = sat_full_op_count().multiplies;
  std::ostringstream o;
  o << "## CPU planner comparison (scalempa bench-planners)\n\n";
  o << "Host: " << host << "; build: " << build
    << ". Each planner runs single-threaded, one task after another.\n\n";
  o << tasks << " tasks per setting, generator seed " << seed
    << "; planner parameters from configs/<robot>.yaml (stride 2 for the drone, 0.1 for the "
       "arms). Planners: tree = sequential RRT* with a KD-tree nearest-neighbour search and an "
       "R-tree collision broad phase; tree-brute = the same with linear scans; grid = the "
       "ScaleMPA algorithm (multi-resolution hash grids, obstacle hash grid, batches and "
       "speculation as the accelerator plans); grid-serial = the same grids one sample at a time "
       "on the whole tree (batch 1, depth 1: the algorithm as a single-threaded CPU runs it); "
       "ompl = OMPL's RRTstar.";
  if (!sets.empty()) {
    o << " Every setting's config with";
    for (std::size_t i = 0; i < sets.size(); ++i) o << (i ? ", " : " ") << "--set " << sets[i];
    o << ".";
  }
  o << "\n\n";
  o << "Work = SAT tests x " << multiplies
    << " + distance evaluations x D, in multiplications: " << multiplies
    << " per full 15-axis OBB SAT test (sat_full_op_count().multiplies), D per distance in the "
       "robot's D-dimensional C-space (";
  std::vector<std::string> seen;
  for (const SettingResult& r : results) {
    if (r.dof == 0 || std::find(seen.begin(), seen.end(), r.setting.robot) != seen.end()) continue;
    o << (seen.empty() ? "" : ", ") << r.setting.robot << " D = " << r.dof;
    seen.push_back(r.setting.robot);
  }
  o << "). Per-iteration values are totals over all tasks divided by the iterations (samples "
       "drawn) of all tasks. Mean ms: host wall time per task (PlanResult.wall_ms), over all "
       "tasks including failed ones. Mean path cost: over the tasks the planner solved. "
       "Memory-full stops: tasks that ended because a memory was full (termination "
       "memory_full: the Exploration Tree Memory, architecture.memories.exploration_tree.nodes, "
       "or a hash-grid memory). "
    << kNone << ": no value (nothing solved, no iterations, no lookups).\n\n";

  o << "### Work and time\n\n";
  if (grid >= 0) {
    o << "The last three columns compare " << subject
      << " with the row's planner: work per iteration reduction = 1 - (work / iteration)_"
      << subject << " / (work / iteration)_row; speed-up = mean ms of the row's planner / mean ms "
      << "of " << subject << "; path cost = mean over the tasks both solved of cost_" << subject
      << " / cost_row - 1 (the number of those tasks in brackets).\n\n";
  }
  std::vector<std::string> head = {"setting",
                                   "planner",
                                   "tasks",
                                   "success",
                                   "memory-full stops",
                                   "iterations",
                                   "work / iteration",
                                   "distance evals / iteration",
                                   "SAT tests / iteration",
                                   "mean ms",
                                   "mean path cost"};
  if (grid >= 0) {
    head.push_back(subject + ": work / iteration reduction");
    head.push_back(subject + ": speed-up");
    head.push_back(subject + ": path cost");
  }
  const auto header = [&o](const std::vector<std::string>& h, std::size_t text_columns) {
    o << "|";
    for (const auto& c : h) o << " " << c << " |";
    o << "\n|";
    for (std::size_t i = 0; i < h.size(); ++i) o << (i < text_columns ? " --- |" : " ---: |");
    o << "\n";
  };
  header(head, 2);
  for (const SettingResult& r : results) {
    if (!r.error.empty()) {
      o << "| " << r.setting.name() << " | all | 0 | tasks could not be generated: " << r.error
        << " |\n";
      continue;
    }
    for (std::size_t i = 0; i < planners.size(); ++i) {
      const Totals& t = r.planners[i];
      o << "| " << r.setting.name() << " | " << planners[i] << " | " << t.tasks << " | "
        << fmt_pct(t.success_rate()) << " | " << t.stops("memory_full") << " | " << t.iterations
        << " | " << fmt_amount(t.per_iteration(t.work(r.dof))) << " | "
        << fmt_amount(t.per_iteration(static_cast<double>(t.distance_evals))) << " | "
        << fmt_amount(t.per_iteration(static_cast<double>(t.sat_tests))) << " | "
        << fmt_ms(t.mean_ms()) << " | " << fmt_or_none(t.mean_cost(), 2) << " |";
      if (grid >= 0) {
        if (static_cast<int>(i) == grid) {
          o << " | | |";
        } else {
          const GridComparison c =
              compare_grid(r.planners[static_cast<std::size_t>(grid)], t, r.dof);
          o << " " << fmt_pct(c.work_per_iteration_reduction) << " | " << fmt_ratio(c.speedup)
            << " | " << fmt_change(c.path_cost_change);
          if (c.path_cost_tasks > 0) o << " (" << c.path_cost_tasks << ")";
          o << " |";
        }
      }
      o << "\n";
    }
  }

  if (grid >= 0) {
    o << "\n### Grid lookup quality\n\n";
    o << "The lookups of each grid planner that ran, merged over the tasks as in scalempa plan's "
         "report (its stats block). NN hit rate: nearest queries whose (clamped) cell held nodes "
         "(grid_hit_rate). Visited cells: node-grid cells looked up per nearest query. SAT "
         "candidates: obstacles tested per robot OBB per check point (sat_candidates_per_obb). "
         "Probe depth: Grid Memory entries read per hash access, node grid and obstacle grid. NN "
         "exact match, distance increase and mismatch increase: from a second pass over the same "
         "tasks with the exact nearest neighbour computed on the side (scalempa plan --nn-check; "
         "the plans are the same): the queries whose grid answer is as near as the exact nearest "
         "neighbour, the mean over all queries of (d_grid - d_exact) / d_exact, and the same mean "
         "over the queries that missed (nn_mismatch_increase, the paper's definition). Paper: "
         "the robot's row of the paper's Table II (exact match, and the distance increase of the "
         "mismatches).\n\n";
    header({"setting", "planner", "NN queries", "NN hit rate", "visited cells / NN query",
            "SAT candidates / OBB", "node-grid probe depth mean", "node-grid probe depth p99",
            "obstacle-grid probe depth mean", "NN exact match", "NN distance increase",
            "NN mismatch increase", "paper: exact match", "paper: mismatch increase"},
           2);
    for (const SettingResult& r : results) {
      if (!r.error.empty()) {
        o << "| " << r.setting.name() << " | all | tasks could not be generated |\n";
        continue;
      }
      const PaperNnExactness* paper = paper_nn_exactness(r.setting.robot);
      for (std::size_t i = 0; i < planners.size(); ++i) {
        const Totals& t = r.planners[i];
        if (!t.nn_check_ran) continue;
        const GridLookup g = grid_lookup(t);
        std::string exact = fmt_pct(g.nn_exact_match_rate);
        if (t.nn_check_plan_differs > 0)  // never expected: the check does not change the plan
          exact += " (" + std::to_string(t.nn_check_plan_differs) + " tasks planned differently)";
        o << "| " << r.setting.name() << " | " << planners[i] << " | " << g.nn_queries << " | "
          << fmt_pct(g.hit_rate) << " | " << fmt_amount(g.visited_cells_mean) << " | "
          << fmt_amount(g.sat_candidates_per_obb_mean) << " | " << fmt_amount(g.probe_depth_mean)
          << " | " << fmt_or_none(g.probe_depth_p99, 0) << " | "
          << fmt_amount(g.obstacle_probe_depth_mean) << " | " << exact << " | "
          << fmt_pct(g.nn_distance_increase) << " | " << fmt_pct(g.nn_mismatch_increase) << " | "
          << (paper ? fmt_pct(paper->exact_match_rate) : kNone) << " | "
          << (paper ? fmt_pct(paper->mismatch_increase) : kNone) << " |\n";
      }
    }
  }
  o << per_robot_markdown(per_robot(results, planners));
  return o.str();
}

Json results_json(const std::vector<SettingResult>& results,
                  const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                  const std::vector<std::string>& sets, const std::string& host,
                  const std::string& build, double total_s) {
  Json root;
  root["format"] = "scalempa-bench-planners";
  root["version"] = 1;  // keys are only ever added, so readers of version 1 still work
  root["host"] = host;
  root["build"] = build;
  root["tasks_per_setting"] = tasks;
  root["seed"] = seed;
  root["planners"] = planners;
  root["sets"] = sets;  // the --set overrides, as given, applied to every setting
  root["work_definition"] = "sat_tests * sat_multiplies + distance_evals * dof";
  root["per_iteration_definition"] = "total over the tasks / iterations over the tasks";
  root["grid_vs_definition"] =
      "work_per_iteration_reduction = 1 - (work/iteration)_grid / (work/iteration)_other; "
      "work_reduction = 1 - work_grid / work_other; speedup = mean_wall_ms_other / "
      "mean_wall_ms_grid; path_cost_change = mean over the path_cost_tasks both solved of "
      "path_cost_grid / path_cost_other - 1";
  root["sat_multiplies"] = sat_full_op_count().multiplies;
  root["total_wall_s"] = total_s;
  const int tree = index_of(planners, "tree");
  const int grid = index_of(planners, grid_subject(planners));
  root["grid_subject"] = grid_subject(planners);
  Json settings = Json::array();
  for (const SettingResult& r : results) {
    Json s = {{"name", r.setting.name()},
              {"robot", r.setting.robot},
              {"workspace", r.setting.robot == "drone" ? Json(r.setting.workspace) : Json(nullptr)},
              {"obstacles", r.setting.obstacles},
              {"stride", r.setting.stride},
              {"dof", r.dof},
              {"tasks", r.tasks},
              {"generate_ms", r.generate_ms}};
    if (!r.error.empty()) {
      s["error"] = r.error;
      settings.push_back(s);
      continue;
    }
    Json per = Json::object();
    for (std::size_t i = 0; i < planners.size(); ++i)
      per[planners[i]] = totals_json(r.planners[i], r.dof);
    s["planners"] = per;
    if (tree >= 0 && grid >= 0) {
      const Totals& a = r.planners[static_cast<std::size_t>(tree)];
      const Totals& b = r.planners[static_cast<std::size_t>(grid)];
      s["speedup_tree_over_grid"] =
          b.mean_ms() > 0 ? Json(a.mean_ms() / b.mean_ms()) : Json(nullptr);
      s["work_reduction_grid_vs_tree"] =
          a.work(r.dof) > 0 ? Json(1 - b.work(r.dof) / a.work(r.dof)) : Json(nullptr);
    }
    if (grid >= 0) {
      // The grid planner against every other planner, keyed by its name.
      Json vs = Json::object();
      for (std::size_t i = 0; i < planners.size(); ++i) {
        if (static_cast<int>(i) == grid) continue;
        vs[planners[i]] = comparison_json(
            compare_grid(r.planners[static_cast<std::size_t>(grid)], r.planners[i], r.dof));
      }
      s["grid_vs"] = vs;
    }
    settings.push_back(s);
  }
  root["settings"] = settings;
  // Per robot, the settings' tasks pooled and paired task by task (bench_planners_per_robot.cpp).
  root["per_robot_definition"] =
      "comparisons: each grid planner against each other planner over the same tasks of all of "
      "the robot's settings; success with Wilson 95% intervals; success_difference = mean of "
      "solved_planner - solved_against (0/1) with a 95% percentile bootstrap interval; "
      "iteration_ratio and path_cost_ratio = geometric mean over the tasks both solved of "
      "planner / against with a 95% percentile bootstrap interval; iterations_no_worse = "
      "iteration_ratio.ci95[0] <= 1; success_same = success_difference.ci95 contains 0; "
      "memory_full_stops = tasks that ended memory_full. nn_exactness: each grid planner's "
      "nn-check pass merged over the robot's settings, with the paper's Table II row";
  const std::vector<RobotResult> robots = per_robot(results, planners);
  root["per_robot"] = per_robot_json(robots);
  root["nn_exactness_mean_of_robots"] = per_robot_exactness_mean_json(robots);
  return root;
}

}  // namespace scalempa::bench_planners
