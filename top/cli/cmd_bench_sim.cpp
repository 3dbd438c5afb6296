// scalempa bench-sim [--tasks N] [-j N] [--parallelism 1,2,4,8] [--out FILE.md] [--json FILE]
//
// A benchmark, not a test (issues 4 and 10): for each robot's ready config (configs/<robot>.yaml)
// it runs the untimed grid planner (`scalempa plan --planner grid`) and the accelerator model
// (`scalempa run`) on the same tasks, each in its own process (SystemC elaborates once per
// process; -j runs several at once, which makes the host times noisier), and tabulates
//  - the simulation's host time against the planner's (the target: at most 3x slower);
//  - the simulated mean latency and p99 batch latency against the paper's (Sec. V-B: 3.6, 1.0,
//    4.0 and 4.6 ms for drone, ViperX 300, ROZUM and Baxter; 0.018 ms p99 iteration latency),
//    with the iterations to the first solution beside them, so a reader can tell workload from
//    hardware;
//  - with --parallelism, the model at each parallelism factor (the scalempa-pN presets):
//    latency, cycles per iteration, area and energy per plan (the paper finds N = 2 the most
//    power-efficient).
#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "models/config/run_config.h"
#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "top/cli/args.h"
#include "top/cli/child_runs.h"
#include "top/cli/commands.h"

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
      throw InputError("--parallelism: '" + item + "' is not a factor between 1 and 64");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace

int cmd_bench_sim(int argc, char** argv) {
  const Args args(argc, argv, 2, {"--tasks", "-j", "--parallelism", "--out", "--json"}, {});
  if (!args.positional().empty()) throw InputError("bench-sim: takes no positional arguments");
  const long long tasks = args.integer("--tasks", 10);
  const long long jobs = args.integer("-j", 1);
  if (tasks < 1) throw InputError("--tasks: must be >= 1");
  if (jobs < 1) throw InputError("-j: must be >= 1");
  const std::vector<int> factors =
      args.has("--parallelism") ? parse_list(args.get("--parallelism")) : std::vector<int>{};
  const std::string who = "bench-sim";
  const std::string exe = self_path(who);
  const fs::path dir =
      fs::temp_directory_path() / ("scalempa-bench-sim-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string set = " --set workload.tasks=" + std::to_string(tasks);
  std::vector<ChildRun> runs;
  for (const Robot4& r : kRobots) {
    const std::string config =
        (fs::path(default_config_dir()) / (std::string(r.name) + ".yaml")).string();
    const std::string stem = (dir / r.name).string();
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
  fs::remove_all(dir);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!errors[i].empty()) throw InputError(errors[i]);
  }

  std::ostringstream table;
  table << std::fixed;
  table << "| robot | tasks | success | iterations to first solution | planner host ms/task | "
           "model host ms/task | model / planner | simulated latency ms (mean) | paper "
           "latency ms | p99 batch latency ms | paper p99 iteration ms |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::ostringstream by_factor;
  by_factor << std::fixed
            << "| robot | N | success | latency ms (mean) | cycles per iteration | area mm² | "
               "power mW | energy µJ per plan |\n"
            << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  Json raw = Json::array();
  const std::size_t per_robot = 2 + factors.size();
  for (std::size_t k = 0; k < std::size(kRobots); ++k) {
    const Robot4& r = kRobots[k];
    const Json& plan = results[k * per_robot];
    const Json& run = results[k * per_robot + 1];
    const double plan_ms = host_ms(plan) / static_cast<double>(tasks);
    const double model_ms =
        run["host"]["wall_seconds"].get<double>() * 1000.0 / static_cast<double>(tasks);
    const Json& s = run["summary"];
    table << "| " << r.name << " | " << tasks << " | " << std::setprecision(2)
          << s["success_rate"].get<double>() << " | " << std::setprecision(0)
          << first_solution_mean(run) << " | " << std::setprecision(2) << plan_ms << " | "
          << model_ms << " | " << std::setprecision(1) << model_ms / plan_ms << "x | "
          << std::setprecision(3) << s["latency_ms"]["mean"].get<double>() << " | " << r.paper_ms
          << " | " << s["batch_latency_ms"]["p99"].get<double>() << " | " << kPaperP99IterationMs
          << " |\n";
    Json row = {{"robot", r.name},
                {"tasks", tasks},
                {"planner_host_ms_per_task", plan_ms},
                {"model_host_ms_per_task", model_ms},
                {"first_solution_iterations_mean", first_solution_mean(run)},
                {"summary", s},
                {"bounds", run["bounds"]},
                {"paper_latency_ms", r.paper_ms},
                {"paper_p99_iteration_ms", kPaperP99IterationMs}};
    for (std::size_t f = 0; f < factors.size(); ++f) {
      const Json& p = results[k * per_robot + 2 + f];
      const Json& ps = p["summary"];
      const double iterations = ps["iterations_mean"].get<double>() * ps["tasks"].get<double>();
      by_factor << "| " << r.name << " | " << factors[f] << " | " << std::setprecision(2)
                << ps["success_rate"].get<double>() << " | " << std::setprecision(3)
                << ps["latency_ms"]["mean"].get<double>() << " | " << std::setprecision(1)
                << ps["cycles"].get<double>() / iterations << " | " << std::setprecision(3)
                << p["area"]["total_mm2"].get<double>() << " | " << std::setprecision(2)
                << p["power"]["total_mw"].get<double>() << " | " << std::setprecision(3)
                << p["power"]["energy_uj_per_plan"].get<double>() << " |\n";
      row["parallelism"].push_back({{"factor", factors[f]},
                                    {"summary", ps},
                                    {"area_mm2", p["area"]["total_mm2"]},
                                    {"power_mw", p["power"]["total_mw"]},
                                    {"energy_uj_per_plan", p["power"]["energy_uj_per_plan"]}});
    }
    raw.push_back(row);
  }
  std::string out = table.str();
  if (!factors.empty()) out += "\n" + by_factor.str();
  std::cout << out;
  if (args.has("--out")) write_file_atomically(args.get("--out"), out);
  if (args.has("--json")) write_file_atomically(args.get("--json"), raw.dump(1) + "\n");
  return 0;
}

}  // namespace scalempa
