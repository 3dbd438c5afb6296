// bench-planners' report: the Markdown table (stdout and --out) and the JSON file (--json), with
// the host and build they were measured on.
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

namespace scalempa::bench_planners {
namespace {

std::string fmt_pct(double fraction) {
  return fixed(100 * fraction, 1) + "%";
}

int index_of(const std::vector<std::string>& planners, const std::string& name) {
  const auto it = std::find(planners.begin(), planners.end(), name);
  return it == planners.end() ? -1 : static_cast<int>(it - planners.begin());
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
            {"per_task", t.per_task}};
  return j;
}

}  // namespace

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
                     const std::string& host, const std::string& build) {
  const int tree = index_of(planners, "tree");
  const int grid = index_of(planners, "grid");
  const bool compare = tree >= 0 && grid >= 0;
  std::ostringstream o;
  o << "## CPU planner comparison (scalempa bench-planners)\n\n";
  o << "Host: " << host << "; build: " << build
    << ". Each planner runs single-threaded, one task after another.\n\n";
  o << tasks << " tasks per setting, generator seed " << seed
    << "; planner parameters from configs/<robot>.yaml (stride 2 for the drone, 0.1 for the "
       "arms).\n";
  o << "Mean ms: host wall time per task (PlanResult.wall_ms), over all tasks including failed "
       "ones. "
       "Speed-up tree/grid: mean ms of tree over mean ms of grid. Mean path cost: over the tasks a "
       "planner "
       "solved.\n";
  o << "Work = SAT tests x " << sat_full_op_count().multiplies
    << " + distance evaluations x D, in multiplications: " << sat_full_op_count().multiplies
    << " per full 15-axis OBB SAT test (sat_full_op_count().multiplies), D per distance in the "
       "robot's "
       "D-dimensional C-space (";
  std::vector<std::string> seen;
  for (const SettingResult& r : results) {
    if (r.dof == 0 || std::find(seen.begin(), seen.end(), r.setting.robot) != seen.end()) continue;
    o << (seen.empty() ? "" : ", ") << r.setting.robot << " D = " << r.dof;
    seen.push_back(r.setting.robot);
  }
  o << "). Work reduction = 1 - work_grid / work_tree.\n\n";

  std::vector<std::string> head = {"setting", "tasks"};
  for (const auto& p : planners) head.push_back("success " + p);
  for (const auto& p : planners) head.push_back("mean ms " + p);
  if (compare) {
    head.push_back("speed-up tree/grid");
    head.push_back("work reduction grid vs tree");
  }
  for (const char* p : {"tree", "grid"}) {
    if (index_of(planners, p) >= 0) head.push_back(std::string("mean path cost ") + p);
  }
  o << "|";
  for (const auto& h : head) o << " " << h << " |";
  o << "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) o << (i < 2 ? " --- |" : " ---: |");
  o << "\n";

  for (const SettingResult& r : results) {
    if (!r.error.empty()) {
      o << "| " << r.setting.name() << " | 0 | tasks could not be generated: " << r.error << " |\n";
      continue;
    }
    o << "| " << r.setting.name() << " | " << r.tasks << " |";
    for (const Totals& t : r.planners) o << " " << fmt_pct(t.success_rate()) << " |";
    for (const Totals& t : r.planners) o << " " << fmt_ms(t.mean_ms()) << " |";
    if (compare) {
      const Totals& a = r.planners[static_cast<std::size_t>(tree)];
      const Totals& b = r.planners[static_cast<std::size_t>(grid)];
      o << " " << (b.mean_ms() > 0 ? fixed(a.mean_ms() / b.mean_ms(), 1) + "x" : "-") << " |";
      const double wa = a.work(r.dof), wb = b.work(r.dof);
      o << " " << (wa > 0 ? fmt_pct(1 - wb / wa) : "-") << " |";
    }
    for (const char* p : {"tree", "grid"}) {
      const int i = index_of(planners, p);
      if (i < 0) continue;
      const double c = r.planners[static_cast<std::size_t>(i)].mean_cost();
      o << " " << (std::isnan(c) ? "-" : fixed(c, 2)) << " |";
    }
    o << "\n";
  }
  return o.str();
}

Json results_json(const std::vector<SettingResult>& results,
                  const std::vector<std::string>& planners, int tasks, std::int64_t seed,
                  const std::string& host, const std::string& build, double total_s) {
  Json root;
  root["format"] = "scalempa-bench-planners";
  root["version"] = 1;
  root["host"] = host;
  root["build"] = build;
  root["tasks_per_setting"] = tasks;
  root["seed"] = seed;
  root["planners"] = planners;
  root["work_definition"] = "sat_tests * sat_multiplies + distance_evals * dof";
  root["sat_multiplies"] = sat_full_op_count().multiplies;
  root["total_wall_s"] = total_s;
  const int tree = index_of(planners, "tree");
  const int grid = index_of(planners, "grid");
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
    settings.push_back(s);
  }
  root["settings"] = settings;
  return root;
}

}  // namespace scalempa::bench_planners
