// bench-planners' comparison per robot: every planner's tasks pooled over the robot's settings
// (paired task by task), each grid planner against each other planner with the paired statistics
// of models/stats/paired_stats.h (Wilson intervals, the success difference, the geometric-mean
// iteration and path-cost ratios with their bootstrap intervals) and the verdicts those intervals
// allow, and the grid planners' nearest-neighbour exactness beside the paper's Table II.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "top/cli/bench_planners.h"
#include "top/report/paper_nn_exactness.h"

namespace scalempa::bench_planners {
namespace {

const char* const kNone = "\u2013";

std::vector<double> as_numbers(const std::vector<bool>& v) {
  std::vector<double> out;
  out.reserve(v.size());
  for (bool b : v) out.push_back(b ? 1.0 : 0.0);
  return out;
}

// A percentage with one decimal ("93.1%"), or "–".
std::string pct(double fraction) {
  return std::isfinite(fraction) ? fixed(100 * fraction, 1) + "%" : kNone;
}

std::string signed_points(double fraction) {
  const double points = 100 * fraction;
  // -0.0 prints as "-0.0": a difference of exactly zero is "+0.0".
  return (points >= 0 ? "+" : "") + fixed(points == 0 ? 0.0 : points, 1);
}

std::string fmt_success(const SuccessRate& s) {
  if (s.trials == 0) return kNone;
  return fixed(100 * s.rate, 1) + "% [" + fixed(100 * s.ci95.lo, 1) + ", " +
         fixed(100 * s.ci95.hi, 1) + "]";
}

std::string fmt_difference(const PairedDifference& d) {
  if (!d.mean) return kNone;
  return signed_points(*d.mean) + " pts [" + signed_points(d.ci95->lo) + ", " +
         signed_points(d.ci95->hi) + "]";
}

std::string fmt_ratio_ci(const PairedRatio& r) {
  if (!r.geomean) return kNone;
  return fixed(*r.geomean, 3) + "x [" + fixed(r.ci95->lo, 3) + ", " + fixed(r.ci95->hi, 3) + "]";
}

std::string fmt_verdict(const std::optional<bool>& v) {
  return v ? (*v ? "yes" : "no") : kNone;
}

Json number_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json verdict_json(const std::optional<bool>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json success_json(const SuccessRate& s) {
  return {{"successes", s.successes},
          {"tasks", s.trials},
          {"rate", s.rate},
          {"ci95", {s.ci95.lo, s.ci95.hi}}};
}

Json ratio_json(const PairedRatio& r) {
  return {{"tasks", r.n},
          {"geomean", r.geomean ? Json(*r.geomean) : Json(nullptr)},
          {"ci95", r.ci95 ? Json::array({r.ci95->lo, r.ci95->hi}) : Json(nullptr)}};
}

Json difference_json(const PairedDifference& d) {
  return {{"tasks", d.n},
          {"mean", d.mean ? Json(*d.mean) : Json(nullptr)},
          {"ci95", d.ci95 ? Json::array({d.ci95->lo, d.ci95->hi}) : Json(nullptr)}};
}

RobotExactness exactness(const std::vector<SettingResult>& results, const std::string& robot,
                         std::size_t planner, const std::string& name) {
  PlanStats merged;
  for (const SettingResult& r : results) {
    if (r.setting.robot != robot || !r.error.empty()) continue;
    const Totals& t = r.planners[planner];
    if (t.nn_check_ran) merged.merge(t.nn_check_stats);
  }
  RobotExactness e;
  e.planner = name;
  e.checked = merged.nn_checked;
  // Through the statistics' declarations, as the lookup-quality table and scalempa plan's report.
  const StatTable<PlanStats>& table = PlanStats::table();
  const auto& rate = table.at("nn_exact_match_rate");
  if (rate.ran(merged)) {
    e.exact_match_rate = rate.number(merged);
    e.distance_increase = table.at("nn_distance_increase").number(merged);
    if (merged.nn_mismatch_increase.count() > 0)
      e.mismatch_increase = table.at("nn_mismatch_increase").number(merged);
  }
  return e;
}

// The paper's values as JSON, null for a robot its table does not have.
Json paper_json(const PaperNnExactness* p) {
  if (p == nullptr) return nullptr;
  return {{"exact_match_rate", p->exact_match_rate}, {"mismatch_increase", p->mismatch_increase}};
}

// The mean over the robots of each grid planner's exactness (as the paper's overall is the mean
// of its four rows); only robots with a value enter.
struct MeanExactness {
  std::string planner;
  int robots = 0;
  double exact_match_rate = std::nan(""), mismatch_increase = std::nan("");
};
std::vector<MeanExactness> mean_exactness(const std::vector<RobotResult>& robots) {
  std::vector<MeanExactness> out;
  for (const RobotResult& r : robots) {
    for (const RobotExactness& e : r.exactness) {
      auto it = std::find_if(out.begin(), out.end(),
                             [&](const MeanExactness& m) { return m.planner == e.planner; });
      if (it == out.end()) {
        out.push_back({e.planner, 0, 0, 0});
        it = out.end() - 1;
      }
      if (!std::isfinite(e.exact_match_rate) || !std::isfinite(e.mismatch_increase)) continue;
      ++it->robots;
      it->exact_match_rate += e.exact_match_rate;
      it->mismatch_increase += e.mismatch_increase;
    }
  }
  for (MeanExactness& m : out) {
    if (m.robots == 0) {
      m.exact_match_rate = m.mismatch_increase = std::nan("");
    } else {
      m.exact_match_rate /= m.robots;
      m.mismatch_increase /= m.robots;
    }
  }
  return out;
}

}  // namespace

bool is_grid_planner(const std::string& name) {
  return name == "grid" || name == "grid-serial";
}

PooledTasks pool_tasks(const std::vector<SettingResult>& results, const std::string& robot,
                       std::size_t planner) {
  PooledTasks p;
  for (const SettingResult& r : results) {
    if (r.setting.robot != robot || !r.error.empty()) continue;
    const Totals& t = r.planners.at(planner);
    const std::size_t n = t.task_solved.size();
    if (t.task_id.size() != n || t.task_iterations.size() != n || t.task_cost.size() != n ||
        t.task_termination.size() != n)
      throw std::logic_error("bench-planners: per-task lists of unequal length");
    for (std::size_t i = 0; i < n; ++i) {
      p.setting.push_back(r.setting.name());
      p.task_id.push_back(t.task_id[i]);
      p.solved.push_back(t.task_solved[i]);
      p.iterations.push_back(t.task_iterations[i]);
      p.cost.push_back(t.task_cost[i]);
      if (t.task_termination[i] == "memory_full") ++p.memory_full;
    }
  }
  return p;
}

std::optional<bool> PlannerPairing::iterations_no_worse() const {
  if (!iteration_ratio.ci95) return std::nullopt;
  return iteration_ratio.ci95->lo <= 1.0;
}

std::optional<bool> PlannerPairing::success_same() const {
  if (!success_difference.ci95) return std::nullopt;
  return !success_difference.ci95->excludes(0.0);
}

PlannerPairing pair_planners(const std::string& planner, const PooledTasks& p,
                             const std::string& baseline, const PooledTasks& b) {
  if (p.size() != b.size() || p.task_id != b.task_id || p.setting != b.setting)
    throw std::logic_error("bench-planners: " + planner + " and " + baseline +
                           " did not run the same tasks");
  PlannerPairing c;
  c.planner = planner;
  c.baseline = baseline;
  c.tasks = static_cast<int>(p.size());
  const auto count = [](const std::vector<bool>& v) {
    return static_cast<int>(std::count(v.begin(), v.end(), true));
  };
  c.planner_success = wilson95(count(p.solved), c.tasks);
  c.baseline_success = wilson95(count(b.solved), c.tasks);
  c.success_difference = paired_difference(as_numbers(b.solved), as_numbers(p.solved));
  std::vector<double> it_b, it_p, cost_b, cost_p;
  for (std::size_t i : both_solved(p.solved, b.solved)) {
    it_b.push_back(b.iterations[i]);
    it_p.push_back(p.iterations[i]);
    cost_b.push_back(b.cost[i]);
    cost_p.push_back(p.cost[i]);
  }
  c.iteration_ratio = paired_ratio(it_b, it_p);
  c.path_cost_ratio = paired_ratio(cost_b, cost_p);
  c.planner_memory_full = p.memory_full;
  c.baseline_memory_full = b.memory_full;
  return c;
}

std::vector<RobotResult> per_robot(const std::vector<SettingResult>& results,
                                   const std::vector<std::string>& planners) {
  std::vector<RobotResult> out;
  for (const SettingResult& r : results) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const RobotResult& x) { return x.robot == r.setting.robot; });
    if (it == out.end()) {
      out.push_back({r.setting.robot, {}, {}, {}});
      it = out.end() - 1;
    }
    if (r.error.empty()) it->settings.push_back(r.setting.name());
  }
  // The baselines: tree first (the reference), then the other non-grid planners.
  std::vector<std::size_t> baselines, grids;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    if (is_grid_planner(planners[i])) {
      grids.push_back(i);
    } else if (planners[i] == "tree") {
      baselines.insert(baselines.begin(), i);
    } else {
      baselines.push_back(i);
    }
  }
  for (RobotResult& robot : out) {
    std::vector<PooledTasks> pooled;
    for (std::size_t i = 0; i < planners.size(); ++i)
      pooled.push_back(pool_tasks(results, robot.robot, i));
    for (std::size_t b : baselines) {
      for (std::size_t g : grids)
        robot.pairings.push_back(pair_planners(planners[g], pooled[g], planners[b], pooled[b]));
    }
    for (std::size_t g : grids)
      robot.exactness.push_back(exactness(results, robot.robot, g, planners[g]));
  }
  return out;
}

std::string per_robot_markdown(const std::vector<RobotResult>& robots) {
  std::ostringstream o;
  bool any_pairing = false, any_exactness = false;
  for (const RobotResult& r : robots) {
    any_pairing |= !r.pairings.empty();
    any_exactness |= !r.exactness.empty();
  }
  if (any_pairing) {
    o << "\n### Per robot: grid planners against the others, paired per task\n\n";
    o << "The tasks of all of a robot's settings pooled, each planner on the same tasks, paired "
         "task by task. Success: solved tasks with the Wilson 95% interval. Success difference: "
         "the mean over the tasks of solved_planner - solved_against (0 or 1 each), in "
         "percentage points, with a 95% percentile bootstrap interval. Iteration ratio and path-"
         "cost ratio: over the tasks both solved (their number in the column), the geometric "
         "mean of the per-task ratio planner / against with its 95% bootstrap interval "
         "(iterations: samples drawn until the task ended; 2000 resamples, fixed seed). "
         "Memory-full stops: tasks that ended because a memory (the Exploration Tree Memory or "
         "a hash-grid memory) was full, planner / against; 0 / 0 says capacity decided no task. "
         "Iterations no worse: the ratio's interval reaches 1 or lies below it (its lower end "
         "<= 1). Success same: the difference's interval contains 0.\n\n";
    o << "| robot | planner | against | tasks | success | success (against) | success difference "
         "| both solved | iteration ratio | path-cost ratio | memory-full stops | iterations no "
         "worse | success same |\n";
    o << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | --- "
         "|\n";
    for (const RobotResult& r : robots) {
      for (const PlannerPairing& c : r.pairings) {
        o << "| " << r.robot << " | " << c.planner << " | " << c.baseline << " | " << c.tasks
          << " | " << fmt_success(c.planner_success) << " | " << fmt_success(c.baseline_success)
          << " | " << fmt_difference(c.success_difference) << " | " << c.iteration_ratio.n << " | "
          << fmt_ratio_ci(c.iteration_ratio) << " | " << fmt_ratio_ci(c.path_cost_ratio) << " | "
          << c.planner_memory_full << " / " << c.baseline_memory_full << " | "
          << fmt_verdict(c.iterations_no_worse()) << " | " << fmt_verdict(c.success_same())
          << " |\n";
      }
    }
  }
  if (any_exactness) {
    o << "\n### Per robot: nearest-neighbour exactness against the paper's Table II\n\n";
    o << "Each grid planner's nearest queries over the robot's settings, from the untimed "
         "pass with the exact nearest neighbour on the side (scalempa plan --nn-check). Exact "
         "match: the queries whose grid answer is as near as the exact nearest neighbour. "
         "Distance increase: the mean over all queries of (d_grid - d_exact) / d_exact; mismatch "
         "increase: the same mean over the queries that missed, the paper's definition (\"the "
         "remaining mismatches increase the nearest-neighbor distance by 1.2% on average\"), "
         "whose Table II is beside it. The last rows are the mean over the robots, as the "
         "paper's overall 92.5% / 1.2% is the mean of its four rows.\n\n";
    o << "| robot | planner | NN queries checked | exact match | paper: exact match | distance "
         "increase | mismatch increase | paper: mismatch increase |\n";
    o << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const RobotResult& r : robots) {
      const PaperNnExactness* paper = paper_nn_exactness(r.robot);
      for (const RobotExactness& e : r.exactness) {
        o << "| " << r.robot << " | " << e.planner << " | " << e.checked << " | "
          << pct(e.exact_match_rate) << " | " << (paper ? pct(paper->exact_match_rate) : kNone)
          << " | " << pct(e.distance_increase) << " | " << pct(e.mismatch_increase) << " | "
          << (paper ? pct(paper->mismatch_increase) : kNone) << " |\n";
      }
    }
    for (const MeanExactness& m : mean_exactness(robots)) {
      o << "| mean of " << m.robots << " robots | " << m.planner << " | | "
        << pct(m.exact_match_rate) << " | " << pct(kPaperNnExactnessOverall.exact_match_rate)
        << " | | " << pct(m.mismatch_increase) << " | "
        << pct(kPaperNnExactnessOverall.mismatch_increase) << " |\n";
    }
  }
  return o.str();
}

Json per_robot_json(const std::vector<RobotResult>& robots) {
  Json out = Json::object();
  for (const RobotResult& r : robots) {
    Json comparisons = Json::array();
    for (const PlannerPairing& c : r.pairings) {
      comparisons.push_back({{"planner", c.planner},
                             {"against", c.baseline},
                             {"tasks", c.tasks},
                             {"success", success_json(c.planner_success)},
                             {"success_against", success_json(c.baseline_success)},
                             {"success_difference", difference_json(c.success_difference)},
                             {"iteration_ratio", ratio_json(c.iteration_ratio)},
                             {"path_cost_ratio", ratio_json(c.path_cost_ratio)},
                             {"memory_full_stops", c.planner_memory_full},
                             {"memory_full_stops_against", c.baseline_memory_full},
                             {"iterations_no_worse", verdict_json(c.iterations_no_worse())},
                             {"success_same", verdict_json(c.success_same())}});
    }
    Json exact = Json::array();
    for (const RobotExactness& e : r.exactness) {
      exact.push_back({{"planner", e.planner},
                       {"nn_checked", e.checked},
                       {"nn_exact_match_rate", number_or_null(e.exact_match_rate)},
                       {"nn_distance_increase_mean", number_or_null(e.distance_increase)},
                       {"nn_mismatch_increase_mean", number_or_null(e.mismatch_increase)},
                       {"paper", paper_json(paper_nn_exactness(r.robot))}});
    }
    out[r.robot] = {
        {"settings", r.settings}, {"comparisons", comparisons}, {"nn_exactness", exact}};
  }
  return out;
}

Json per_robot_exactness_mean_json(const std::vector<RobotResult>& robots) {
  Json out = Json::array();
  for (const MeanExactness& m : mean_exactness(robots)) {
    out.push_back({{"planner", m.planner},
                   {"robots", m.robots},
                   {"nn_exact_match_rate", number_or_null(m.exact_match_rate)},
                   {"nn_mismatch_increase_mean", number_or_null(m.mismatch_increase)},
                   {"paper", paper_json(&kPaperNnExactnessOverall)}});
  }
  return out;
}

}  // namespace scalempa::bench_planners
