// scalempa bench-sim [--tasks N] [--no-certify] [-j N] [--parallelism 1,2,4,8] [--set k=v ...]
//                    [--out FILE.md] [--json FILE]
//
// A benchmark, not a test (issues 4 and 10): for each robot's ready config (configs/<robot>.yaml)
// it certifies N tasks (default 20) of the config's setting (top/cli/certified_tasks.h;
// --no-certify: the config's generated tasks instead), runs the untimed grid planner (`scalempa
// plan --planner grid`) and the accelerator model (`scalempa run`) on them, each in its own
// process (SystemC elaborates once per process; -j runs several at once, which makes the host
// times noisier), and tabulates
//  - the simulation's host time against the planner's, paired per task (the target: at most 3x
//    slower);
//  - the simulated mean latency and p99 batch latency against the paper's (Sec. V-B: 3.6, 1.0,
//    4.0 and 4.6 ms for drone, ViperX 300, ROZUM and Baxter; 0.018 ms p99 iteration latency),
//    with the iterations to the first solution beside them, so a reader can tell workload from
//    hardware;
//  - with --parallelism, the model at each parallelism factor (the scalempa-pN presets) against
//    the first factor listed (N = 1 if it is listed), paired over the tasks both solved
//    (top/report/report_compare.h): success with its Wilson interval, and the geometric-mean
//    ratios of latency, cycles per iteration and energy per task with their bootstrap intervals;
//    and which N is the most power-efficient (least energy per task; the paper finds N = 2),
//    named only when its energy ratio against every other N has an interval below 1.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "models/config/run_config.h"
#include "models/util/input_error.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/certified_tasks.h"
#include "top/cli/child_runs.h"
#include "top/cli/commands.h"
#include "top/report/report_compare.h"
#include "top/sweep/sweep_points.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct Robot4 {
  const char* name;
  double paper_ms;
};
constexpr Robot4 kRobots[] = {{"drone", 3.6}, {"viperx300", 1.0}, {"rozum", 4.0}, {"baxter", 4.6}};
constexpr double kPaperP99IterationMs = 0.018;

double host_ms(const Json& report) {
  double sum = 0;
  for (const auto& t : report["tasks"]) sum += t["wall_ms"].get<double>();
  return sum;
}

// Mean iterations to the first solution over the solved tasks (0 if none was solved).
double first_solution_mean(const Json& report) {
  double sum = 0;
  int n = 0;
  for (const auto& t : report["tasks"]) {
    if (t["first_solution_iteration"].get<long long>() < 0) continue;
    sum += t["first_solution_iteration"].get<double>();
    ++n;
  }
  return n > 0 ? sum / n : 0;
}

std::vector<int> parse_list(const std::string& text) {
  std::vector<int> out;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1 || v > 64)
      throw InputError("--parallelism: " + quote_value(item) + " is not a factor between 1 and 64");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

// The most power-efficient factor: the least energy per task (geometric mean against the
// reference), named only if its paired energy ratio against every other factor lies below 1.
// Appends the verdict line to `text` and returns it as JSON.
Json power_verdict(const std::string& robot, const std::vector<int>& factors,
                   const std::vector<Json>& reports, const std::vector<ReportComparison>& vs,
                   std::ostringstream& text) {
  std::size_t best = 0;
  for (std::size_t f = 0; f < factors.size(); ++f) {
    const PairedRatio& e = vs[f].ratio("energy_uj");
    const PairedRatio& b = vs[best].ratio("energy_uj");
    if (e.geomean && (!b.geomean || *e.geomean < *b.geomean)) best = f;
  }
  Json against = Json::array();
  bool resolved = vs[best].ratio("energy_uj").geomean.has_value();
  std::string all, failing;
  for (std::size_t f = 0; f < factors.size(); ++f) {
    if (f == best) continue;
    const ReportComparison c = compare_reports(reports[f], reports[best], robot, robot);
    const PairedRatio& r = c.ratio("energy_uj");
    against.push_back({{"n", factors[f]}, {"energy_ratio", ratio_json(r)}});
    const std::string item = "N = " + std::to_string(factors[f]) + ": " + ratio_text(r);
    all += (all.empty() ? "" : ", ") + item;
    if (!r.below_one()) {
      resolved = false;
      failing += (failing.empty() ? "" : ", ") + item;
    }
  }
  text << "- " << robot << ": ";
  if (factors.size() < 2) {
    resolved = false;
    text << "one factor only, nothing to compare\n";
  } else if (resolved) {
    text << "N = " << factors[best] << " is the most power-efficient (its energy per task against "
         << all << ")\n";
  } else {
    text << "the most power-efficient N is not resolved (N = " << factors[best]
         << " has the least energy per task, but its interval against " << failing
         << " does not lie below 1)\n";
  }
  return {{"n", factors[best]}, {"resolved", resolved}, {"against", against}};
}

}  // namespace

int cmd_bench_sim(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("bench-sim"));
  if (!args.positional().empty()) throw InputError("bench-sim: takes no positional arguments");
  const long long tasks = args.integer("--tasks", 20);
  const long long jobs = args.integer("-j", 1);
  if (tasks < 1 || tasks > 100000) throw InputError("--tasks: must be from 1 to 100000");
  if (jobs < 1) throw InputError("-j: must be >= 1");
  const bool certified = !args.has("--no-certify");
  const std::vector<int> factors =
      args.has("--parallelism") ? parse_list(args.get("--parallelism")) : std::vector<int>{};
  // The reference the other factors are paired against: N = 1 if listed, else the first.
  std::size_t ref = 0;
  for (std::size_t f = 0; f < factors.size(); ++f)
    if (factors[f] == 1) ref = f;
  // Reserved before the runs: a bad path (or --out and --json the same file) fails at once.
  OutputFiles outputs;
  outputs.input_folder("the config folder", default_config_dir());  // the runs' configs
  if (args.has("--out")) outputs.reserve("--out", args.get("--out"));
  if (args.has("--json")) outputs.reserve("--json", args.get("--json"));
  const std::string who = "bench-sim";
  const std::string exe = self_path(who);
  const ScratchDir scratch(who);
  const fs::path& dir = scratch.path();
  std::vector<ChildRun> runs;
  for (const Robot4& r : kRobots) {
    const std::string config =
        (fs::path(default_config_dir()) / (std::string(r.name) + ".yaml")).string();
    const std::string stem = (dir / r.name).string();
    // --set applies to every run of every robot (e.g. planner.termination=budget for
    // iso-work rows) and to the certification of its tasks.
    std::string set;
    for (const std::string& s : args.sets()) set += " --set " + shell_word(s);
    set += certified ? certified_tasks_option(who, exe, config, args.sets(),
                                              static_cast<int>(tasks), stem + "-tasks.json")
                     : " --set workload.tasks=" + std::to_string(tasks);
    runs.push_back(
        {exe + " plan " + config + " --planner grid --report " + stem + "-plan.json" + set,
         stem + "-plan.json"});
    runs.push_back(
        {exe + " run " + config + " --report " + stem + "-run.json" + set, stem + "-run.json"});
    for (int n : factors) {
      const std::string report = stem + "-p" + std::to_string(n) + ".json";
      runs.push_back({exe + " run " + config + " --no-wall-time --report " + report + set +
                          " --set architecture=scalempa-p" + std::to_string(n),
                      report});
    }
  }
  std::cerr << who << ": " << runs.size() << " runs, " << jobs << " at a time\n";
  std::vector<std::string> errors;
  const std::vector<Json> results = run_children(who, runs, static_cast<int>(jobs), &errors);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!errors[i].empty()) throw InputError(errors[i]);
  }

  std::ostringstream table;
  table << std::fixed;
  table << "Tasks per robot: " << tasks
        << (certified ? " certified (gen-tasks --certify) of each config's setting"
                      : " generated from each config's setting, not certified")
        << ". Success with its 95% Wilson interval; a ratio is the geometric mean over the "
           "tasks both solved of the per-task ratio, with its 95% bootstrap interval.\n\n";
  table << "| robot | tasks | success | iterations to first solution | planner host ms/task | "
           "model host ms/task | model / planner (per task) | simulated latency ms (mean) | "
           "paper latency ms | p99 batch latency ms | paper p99 iteration ms |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  const int ref_n = factors.empty() ? 0 : factors[ref];
  std::ostringstream by_factor;
  by_factor << std::fixed << "Against N = " << ref_n << " on the same tasks.\n\n"
            << "| robot | N | success | both solved | latency ratio | cycles per iteration "
               "ratio | area mm² | power mW | energy per task ratio |\n"
            << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::ostringstream verdicts;
  Json raw = Json::array();
  const std::size_t per_robot = 2 + factors.size();
  for (std::size_t k = 0; k < std::size(kRobots); ++k) {
    const Robot4& r = kRobots[k];
    const Json& plan = results[k * per_robot];
    const Json& run = results[k * per_robot + 1];
    const double plan_ms = host_ms(plan) / static_cast<double>(tasks);
    const double model_ms =
        run["host"]["wall_seconds"].get<double>() * 1000.0 / static_cast<double>(tasks);
    const ReportComparison host = compare_reports(plan, run, r.name, r.name);
    const Json& s = run["summary"];
    table << "| " << r.name << " | " << tasks << " | " << success_text(host.b) << " | "
          << std::setprecision(0) << first_solution_mean(run) << " | " << std::setprecision(2)
          << plan_ms << " | " << model_ms << " | " << ratio_text(host.ratio("wall_ms"), 2) << " | "
          << std::setprecision(3) << s["latency_ms"]["mean"].get<double>() << " | " << r.paper_ms
          << " | " << s["batch_latency_ms"]["p99"].get<double>() << " | " << kPaperP99IterationMs
          << " |\n";
    Json row = {{"robot", r.name},
                {"tasks", tasks},
                {"certified", certified},
                {"planner_host_ms_per_task", plan_ms},
                {"model_host_ms_per_task", model_ms},
                {"model_over_planner", comparison_json(host)},
                {"first_solution_iterations_mean", first_solution_mean(run)},
                {"summary", s},
                {"bounds", run["bounds"]},
                {"paper_latency_ms", r.paper_ms},
                {"paper_p99_iteration_ms", kPaperP99IterationMs}};
    std::vector<Json> reports;
    std::vector<ReportComparison> vs;
    for (std::size_t f = 0; f < factors.size(); ++f)
      reports.push_back(results[k * per_robot + 2 + f]);
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const Json& p = reports[f];
      vs.push_back(compare_reports(reports[ref], p, r.name, r.name));
      const ReportComparison& c = vs.back();
      by_factor << "| " << r.name << " | " << factors[f] << " | " << success_text(c.b) << " | "
                << c.both_solved << " | " << ratio_text(c.ratio("latency_ms")) << " | "
                << ratio_text(c.ratio("cycles_per_iteration")) << " | " << std::setprecision(3)
                << p["area"]["total_mm2"].get<double>() << " | " << std::setprecision(2)
                << p["power"]["total_mw"].get<double>() << " | " << ratio_text(c.ratio("energy_uj"))
                << " |\n";
      row["parallelism"].push_back({{"factor", factors[f]},
                                    {"summary", p["summary"]},
                                    {"area_mm2", p["area"]["total_mm2"]},
                                    {"power_mw", p["power"]["total_mw"]},
                                    {"energy_uj_per_plan", p["power"]["energy_uj_per_plan"]},
                                    {"against_n", ref_n},
                                    {"paired", comparison_json(c)}});
    }
    if (!factors.empty())
      row["most_power_efficient"] = power_verdict(r.name, factors, reports, vs, verdicts);
    raw.push_back(row);
  }
  std::string out = table.str();
  if (!factors.empty()) out += "\n" + by_factor.str() + "\n" + verdicts.str();
  std::cout << out;
  if (args.has("--out")) outputs.write(args.get("--out"), out);
  if (args.has("--json")) outputs.write(args.get("--json"), raw.dump(1) + "\n");
  outputs.commit();
  return 0;
}

}  // namespace scalempa
