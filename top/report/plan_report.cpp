#include "top/report/plan_report.h"

#include <iomanip>
#include <sstream>

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

Json config_vector(const Config& q) {
  Json a = Json::array();
  for (int i = 0; i < q.size(); ++i) a.push_back(q[i]);
  return a;
}

}  // namespace

Json task_json(const PlanResult& r, const ReportOptions& options) {
  Json path = Json::array();
  for (const Config& q : r.path) path.push_back(config_vector(q));
  Json t = {{"id", r.task_id},
            {"success", r.success},
            {"termination", r.termination},
            {"path_cost", r.path_cost},
            {"iterations", r.iterations},
            {"first_solution_iteration", r.first_solution_iteration},
            {"nodes", r.nodes}};
  if (options.include_wall_time) t["wall_ms"] = r.wall_ms;
  t["path"] = path;
  return t;
}

Json plan_report(const std::string& command, const std::string& planner, const RunConfig& config,
                 const Workload& workload, const std::vector<PlanResult>& results,
                 const ReportOptions& options) {
  Json report;
  report["format"] = "scalempa-report";
  report["version"] = 1;
  report["command"] = command;
  report["planner"] = planner;
  report["config"] = resolved_config_json(config);
  report["config_sources"] = config_sources_json(config);
  const TaskSetting& s = workload.tasks.setting;
  report["workload"] = {{"source", workload.source},
                        {"robot", workload.tasks.robot},
                        {"setting",
                         {{"workspace", s.workspace},
                          {"obstacles", s.obstacles},
                          {"tasks", s.tasks},
                          {"seed", s.seed},
                          {"axis_aligned", s.axis_aligned}}}};
  PlanStats merged;
  RealDistribution wall, cost;
  int successes = 0;
  Json tasks = Json::array();
  for (const PlanResult& r : results) {
    tasks.push_back(task_json(r, options));
    merged.merge(r.stats);
    wall.add(r.wall_ms);
    if (r.success) {
      ++successes;
      cost.add(r.path_cost);
    }
  }
  report["tasks"] = tasks;
  report["stats"] = merged.to_json();
  Json summary = {
      {"tasks", results.size()},
      {"success_rate", results.empty() ? 0.0 : static_cast<double>(successes) / results.size()},
      {"path_cost", cost.mean()},
      {"iterations_mean", merged.iterations / std::max<double>(1, results.size())}};
  if (options.include_wall_time)
    summary["wall_ms"] = {{"mean", wall.mean()}, {"p99", wall.quantile(0.99)}};
  if (config.planner.budget()) {
    // Iso-work figures: every task drew the same budget of samples (unless its memory filled
    // or its time ran out, which its termination says), so work per iteration compares
    // planners and designs without the success or first-solution luck of each task.
    summary["termination"] = "budget";
    summary["budget_iterations"] = config.planner.max_iterations;
    if (options.include_wall_time) {
      double wall_total = 0;
      for (const PlanResult& r : results) wall_total += r.wall_ms;
      summary["wall_us_per_iteration"] =
          merged.iterations > 0 ? 1e3 * wall_total / static_cast<double>(merged.iterations) : 0.0;
    }
  }
  report["summary"] = summary;
  return report;
}

std::string plan_summary_text(const Json& report) {
  std::ostringstream o;
  const Json& s = report["summary"];
  const Json& st = report["stats"];
  o << std::fixed << std::setprecision(3);
  o << report["planner"].get<std::string>() << " on "
    << report["workload"]["robot"].get<std::string>() << ": " << s["tasks"].get<int>()
    << " tasks, success rate " << s["success_rate"].get<double>() << ", mean path cost "
    << s["path_cost"].get<double>() << ", mean iterations " << s["iterations_mean"].get<double>()
    << "\n";
  if (s.contains("wall_ms")) {
    o << "  wall time per task: mean " << s["wall_ms"]["mean"].get<double>() << " ms, p99 "
      << s["wall_ms"]["p99"].get<double>() << " ms\n";
  }
  if (s.value("termination", "") == "budget") {
    o << "  budget: " << s["budget_iterations"].get<long long>() << " iterations per task";
    if (s.contains("wall_us_per_iteration"))
      o << ", " << s["wall_us_per_iteration"].get<double>() << " us wall time per iteration";
    o << "\n";
  }
  // The statistics' lines, each printed when the statistics it names ran.
  for (const std::string& line : PlanStats::text_lines())
    PlanStats::table().write_text(o, line, st);
  return o.str();
}

std::string batch_csv(const std::vector<PlanResult>& results) {
  std::ostringstream o;
  o << "task,batch,samples,sat_tests,distance_evals\n";
  for (const PlanResult& r : results) {
    for (const BatchWork& b : r.stats.per_batch) {
      o << r.task_id << ',' << b.batch << ',' << b.samples << ',' << b.sat_tests << ','
        << b.distance_evals << '\n';
    }
  }
  return o.str();
}

}  // namespace scalempa
