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
#include "top/report/critical_path_report.h"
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

// The share of the baseline's critical path that counts towards `r`'s parts (its unit kinds or
// memory; a memory's latency goes with its accesses). FIFO depths have no part of their own.
double path_share(const Resource& r, const Json& report) {
  std::vector<std::string> names = r.bounds;
  const std::string latency = ".latency";
  if (names.empty() && r.key.rfind("memories.", 0) == 0 && r.key.size() > latency.size() &&
      r.key.compare(r.key.size() - latency.size(), latency.size(), latency) == 0) {
    names.push_back(r.key.substr(9, r.key.size() - 9 - latency.size()) + "_memory");
  }
  double share = 0;
  for (const Json& p : report["critical_path"]["parts"]) {
    const Resource part{"", names, ""};
    if (binds(part, p["part"].get<std::string>())) share += p["share"].get<double>();
  }
  return share;
}

// The largest share of the baseline's cycles one of `r`'s bounds needs (a unit kind's busy
// cycles over its units, a memory's busiest group over its ports): halving a resource more than
// half used doubles that past the cycles, so it must bind, whatever the critical path says.
double used_share(const Resource& r, const Json& bounds) {
  const double cycles = bounds["simulated_cycles"].get<double>();
  double used = 0;
  for (const char* group : {"compute", "memory"}) {
    for (const auto& [name, b] : bounds[group].items()) {
      if (binds(r, name)) used = std::max(used, b.get<double>() / cycles);
    }
  }
  return used;
}

std::string latency_mark(double share) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << 100 * share << "%";
  return share >= kLatencyCriticalShare ? "**yes** (" + o.str() + ")" : "no (" + o.str() + ")";
}

std::string latency_list(const Json& parts) {
  std::string out;
  for (const Json& p : parts) out += (out.empty() ? "" : ", ") + p.get<std::string>();
  return out.empty() ? "none" : out;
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
        << " cycles, binding " << binding << ", latency-critical "
        << latency_list(base["bounds"]["latency_critical"]) << ", schedule efficiency "
        << std::setprecision(2) << base["bounds"]["schedule_efficiency"].get<double>()
        << " (latency-aware " << base["bounds"]["latency_aware_efficiency"].get<double>() << ")\n\n"
        << "Cycles against the baseline: the geometric mean over the tasks both solved of the "
           "per-task ratio, with its 95% bootstrap interval and the number of tasks.\n\n"
        << "A resource is latency-critical when its parts hold at least " << std::setprecision(0)
        << 100 * kLatencyCriticalShare
        << "% of the baseline's critical path (the report's critical_path.parts).\n\n"
        << "| resource (architecture.) | value | half | cycles at half | double | cycles at "
           "double | binding | latency-critical | doubling cuts cycles |\n"
        << "| --- | ---: | ---: | ---: | ---: | ---: | --- | --- | --- |\n";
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
  // The rule the marks stand for: halving a resource that is neither binding nor
  // latency-critical changes cycles by under 5%.
  std::vector<std::string> broken;
  std::size_t ruled = 0, broken_over_half = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point& p = points[k];
    const std::string bind = binding_mark(p.resource, base["bounds"]);
    const double share = path_share(p.resource, base);
    table << "| " << p.resource.key << " | " << p.value << " | " << p.half << " | "
          << cell(2 * k, p.half, p.value) << " | " << p.twice << " | "
          << cell(2 * k + 1, p.twice, p.value) << " | " << bind << " | " << latency_mark(share)
          << " | " << cuts(2 * k + 1, p.twice, p.value) << " |\n";
    if (bind == "no" && share < kLatencyCriticalShare && p.half != p.value &&
        errors[2 * k].empty()) {
      ++ruled;
      const PairedRatio& r = vs[2 * k].ratio("cycles");
      if (r.geomean && std::fabs(*r.geomean - 1) >= 0.05) {
        const double used = used_share(p.resource, base["bounds"]);
        std::ostringstream o;
        o << p.resource.key << " (" << ratio_text(r) << "; " << std::fixed << std::setprecision(0) << 100 * used
          << "% used)";
        broken.push_back(o.str());
        if (used > 0.5) ++broken_over_half;
      }
    }
    Json row = {{"resource", p.resource.key},
                {"value", p.value},
                {"binding", binds(p.resource, binding)},
                {"binding_mark", bind},
                {"latency_share", share},
                {"latency_critical", share >= kLatencyCriticalShare},
                {"used_share", used_share(p.resource, base["bounds"])}};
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
  table << "\nRule: halving a resource that is neither binding nor latency-critical changes "
           "cycles by under 5%: ";
  if (broken.empty()) {
    table << "holds for all " << ruled << " such resources.\n";
  } else {
    table << "broken by " << broken.size() << " of " << ruled << ":";
    for (const std::string& b : broken) table << " " << b << ";";
    table << " " << broken_over_half << " of them more than half used (halving doubles its "
          << "bound past the cycles: a throughput limit, not on the critical path).\n";
  }
  // The top entry of the critical path's stack against the first resource that doubles its
  // part: the stack predicts a cut of at least half the entry's share while the path holds.
  Json top = nullptr;
  const Json& stack = base["critical_path"]["stack"];
  if (!stack.empty()) {
    const Json& entry = stack[0];
    const Resource part{"", {entry["part"].get<std::string>()}, ""};
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Point& p = points[k];
      bool matches = false;
      for (const std::string& b : p.resource.bounds) matches = matches || binds(part, b);
      if (!matches || !errors[2 * k + 1].empty() || p.twice == p.value) continue;
      const PairedRatio& r = vs[2 * k + 1].ratio("cycles");
      const double s = entry["share"].get<double>();
      const double cut = r.geomean ? 1 - *r.geomean : 0;
      table << std::setprecision(1)
            << "Top critical-path entry: " << entry["resource"].get<std::string>() << " "
            << entry["kind"].get<std::string>() << ", " << 100 * s << "% of the stack; doubling "
            << p.resource.key << " cuts cycles by " << 100 * cut << "% (" << ratio_text(r) << "), "
            << (cut >= s / 2 ? "at least" : "less than") << " half its share (" << 100 * s / 2
            << "%).\n";
      top = {{"resource", entry["resource"]},
             {"kind", entry["kind"]},
             {"share", s},
             {"doubled", p.resource.key},
             {"cut", cut},
             {"holds", cut >= s / 2}};
      break;
    }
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
                      {"latency_critical", base["bounds"]["latency_critical"]},
                      {"resources", raw},
                      {"rule_broken_by", broken},
                      {"top_entry", top}};
    outputs.write(args.get("--json"), doc.dump(1) + "\n");
  }
  outputs.commit();
  return 0;
}

}  // namespace scalempa
