// scalempa bench-resources CONFIG [--tasks N] [--no-certify] [-j N] [--out FILE.md] [--json FILE]
//                          [--set ...]
//
// A benchmark, not a test: the resource sensitivity of one design. On N certified
// tasks of the config's setting (default 20, top/cli/certified_tasks.h; --no-certify: the
// config's generated tasks) it runs the design as configured, then with each resource halved and
// doubled (every memory's ports and latency, the lanes and units of every module, every FIFO's
// depth), each run in its own process (SystemC elaborates once per process), and tabulates the
// cycles against the baseline, paired per task over the tasks both solved (the geometric mean of
// the per-task cycle ratio with its 95% bootstrap interval, top/report/report_compare.h), beside
// whether the baseline's report called that resource binding. The house rule it shows: doubling
// the binding resource must cut cycles visibly, halving one with slack must hardly change them.
// "doubling X cuts cycles" is said only where the interval of the doubled ratio lies below 1.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "models/util/input_error.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/certified_tasks.h"
#include "top/cli/checked_run.h"
#include "top/cli/child_runs.h"
#include "top/cli/commands.h"
#include "top/cli/resource_list.h"
#include "top/report/report_compare.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

const Json& at_key(const Json& arch, const std::string& key) {
  const Json* j = &arch;
  std::istringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) j = &(*j)[part];
  return *j;
}

bool binds(const Resource& r, const std::string& binding) {
  for (const std::string& b : r.bounds) {
    if (binding == b) return true;
    if (binding.size() >= b.size() && binding.compare(binding.size() - b.size(), b.size(), b) == 0)
      return true;
  }
  return false;
}

// "yes" for the binding resource, "with it" for one the report says binds within 10% of it.
std::string binding_mark(const Resource& r, const Json& bounds) {
  if (binds(r, bounds["binding_resource"].get<std::string>())) return "**yes**";
  for (const auto& name : bounds["co_binding"]) {
    if (binds(r, name.get<std::string>())) return "with it";
  }
  return "no";
}

}  // namespace

int cmd_bench_resources(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("bench-resources"));
  if (args.positional().size() != 1) throw InputError("bench-resources: expected one CONFIG");
  const std::string config = args.positional()[0];
  const long long tasks = args.integer("--tasks", 20);
  const bool certified = !args.has("--no-certify");
  const long long jobs = args.integer("-j", 2);
  if (tasks < 1 || tasks > 100000) throw InputError("--tasks: must be from 1 to 100000");
  if (jobs < 1) throw InputError("-j: must be >= 1");
  // Reserved before the runs: a bad path, --out and --json the same file, or an output that is
  // the CONFIG fails at once.
  OutputFiles outputs;
  outputs.input("CONFIG", config);
  if (args.has("--out")) outputs.reserve("--out", args.get("--out"));
  if (args.has("--json")) outputs.reserve("--json", args.get("--json"));
  const std::string who = "bench-resources";
  const std::string exe = self_path(who);
  const ScratchDir scratch(who);
  const fs::path& dir = scratch.path();
  std::string sets = " --no-wall-time";
  for (const std::string& s : args.sets()) sets += " --set '" + s + "'";
  sets += certified ? certified_tasks_option(who, exe, config, args.sets(), static_cast<int>(tasks),
                                             (dir / "tasks.json").string())
                    : " --set workload.tasks=" + std::to_string(tasks);
  auto run_of = [&](const std::string& tag, const std::string& extra) {
    const std::string report = (dir / (tag + ".json")).string();
    return ChildRun{exe + " run '" + config + "' --report " + report + sets + extra, report};
  };

  // What the design builds, and each part's own resources (HardwarePart::tunables): the design
  // needs the robot, not the tasks. Checked before any run, on the runs' own path.
  Overrides overrides;
  for (const std::string& s : args.sets()) add_override(overrides, s);
  const RunConfig checked = load_checked_config(config, overrides);
  Workload design_only;
  design_only.robot = Robot::from_spec(checked.robot, checked.workload.workspace);
  const BuiltParts built = built_parts(describe_design(checked, design_only));

  std::cerr << who << ": baseline\n";
  const Json base = run_child(who, run_of("base", "").command, (dir / "base.json").string());
  const Json& arch = base["config"]["architecture"];
  const double base_cycles = base["bounds"]["simulated_cycles"].get<double>();
  const std::string binding = base["bounds"]["binding_resource"].get<std::string>();

  struct Point {
    Resource resource;
    int value, half, twice;
  };
  std::vector<Point> points;
  std::vector<ChildRun> runs;
  for (const Resource& r : resources(base["config"], built)) {
    if (r.free_reason == kNotBuilt) continue;  // a knob of a part this design does not have
    const int v = at_key(arch, r.key).get<int>();
    if (v < 1) continue;  // an unbanked memory (banks 0) has nothing to halve or double
    Point p{r, v, std::max(1, v / 2), 2 * v};
    runs.push_back(run_of(std::to_string(points.size()) + "-half",
                          " --set architecture." + r.key + "=" + std::to_string(p.half)));
    runs.push_back(run_of(std::to_string(points.size()) + "-double",
                          " --set architecture." + r.key + "=" + std::to_string(p.twice)));
    points.push_back(p);
  }
  // A balanced design binds on several resources at once; doubling all of them together shows
  // what doubling only one cannot.
  std::string together, together_sets;
  for (const Point& p : points) {
    if (binding_mark(p.resource, base["bounds"]) == "no") continue;
    together += (together.empty() ? "" : " + ") + p.resource.key;
    together_sets += " --set architecture." + p.resource.key + "=" + std::to_string(p.twice);
  }
  const bool several = together.find(" + ") != std::string::npos;
  if (several) runs.push_back(run_of("together", together_sets));
  std::cerr << who << ": " << runs.size() << " runs, " << jobs << " at a time\n";
  std::vector<std::string> errors;
  const std::vector<Json> results = run_children(who, runs, static_cast<int>(jobs), &errors);
  // Every run against the baseline, task by task.
  std::vector<ReportComparison> vs(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (errors[i].empty()) vs[i] = compare_reports(base, results[i], "baseline", runs[i].report);
  }

  std::ostringstream table;
  const ReportComparison self = compare_reports(base, base, "baseline", "baseline");
  table << "Baseline `" << config << "`, " << tasks
        << (certified ? " certified tasks" : " generated tasks (not certified)") << ", success "
        << success_text(self.a) << ": " << std::fixed << std::setprecision(0) << base_cycles
        << " cycles, binding " << binding << ", schedule efficiency " << std::setprecision(2)
        << base["bounds"]["schedule_efficiency"].get<double>() << "\n\n"
        << "Cycles against the baseline: the geometric mean over the tasks both solved of the "
           "per-task ratio, with its 95% bootstrap interval and the number of tasks.\n\n"
        << "| resource (architecture.) | value | half | cycles at half | double | cycles at "
           "double | binding | doubling cuts cycles |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | --- | --- |\n";
  Json raw = Json::array();
  auto cell = [&](std::size_t i, int value, int base_value) -> std::string {
    if (value == base_value) return "—";
    if (!errors[i].empty()) return "failed";
    std::string text = ratio_text(vs[i].ratio("cycles"));
    if (vs[i].b.successes != vs[i].a.successes) text += ", success " + success_text(vs[i].b);
    return text;
  };
  // Whether doubling cuts cycles: only an interval below 1 says so.
  auto cuts = [&](std::size_t i, int value, int base_value) -> std::string {
    if (value == base_value || !errors[i].empty()) return "—";
    const PairedRatio& r = vs[i].ratio("cycles");
    // A cut the interval resolves but the table's three decimals round away still says so.
    if (r.below_one()) return r.ci95->hi > 0.9995 ? "yes, by under 0.05%" : "yes";
    if (r.above_one()) return "no (more cycles)";
    return r.geomean ? "not resolved" : "no tasks both solved";
  };
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point& p = points[k];
    table << "| " << p.resource.key << " | " << p.value << " | " << p.half << " | "
          << cell(2 * k, p.half, p.value) << " | " << p.twice << " | "
          << cell(2 * k + 1, p.twice, p.value) << " | " << binding_mark(p.resource, base["bounds"])
          << " | " << cuts(2 * k + 1, p.twice, p.value) << " |\n";
    Json row = {
        {"resource", p.resource.key}, {"value", p.value}, {"binding", binds(p.resource, binding)}};
    for (int side = 0; side < 2; ++side) {
      const std::size_t i = 2 * k + static_cast<std::size_t>(side);
      const char* name = side == 0 ? "half" : "double";
      row[name] = {
          {"value", side == 0 ? p.half : p.twice},
          {"cycles", errors[i].empty() ? results[i]["bounds"]["simulated_cycles"] : Json(nullptr)},
          {"paired", errors[i].empty() ? comparison_json(vs[i]) : Json(nullptr)},
          {"error", errors[i]}};
    }
    raw.push_back(row);
  }
  if (several) {
    const std::size_t i = runs.size() - 1;
    table << "\nAll binding resources doubled together (" << together << "): cycles "
          << cell(i, 0, 1) << "; doubling them cuts cycles: " << cuts(i, 0, 1) << "\n";
  }
  std::cout << table.str();
  if (args.has("--out")) outputs.write(args.get("--out"), table.str());
  if (args.has("--json")) {
    const Json doc = {{"config", config},
                      {"tasks", tasks},
                      {"certified", certified},
                      {"success", success_json(self.a)},
                      {"baseline_cycles", base_cycles},
                      {"binding_resource", binding},
                      {"resources", raw}};
    outputs.write(args.get("--json"), doc.dump(1) + "\n");
  }
  outputs.commit();
  return 0;
}

}  // namespace scalempa
