#include "top/cli/command_options.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "models/planning/planner.h"

#ifndef SCALEMPA_VERSION
#error "SCALEMPA_VERSION comes from the CMake project version (top/CMakeLists.txt)"
#endif

namespace scalempa {
namespace {

std::string planner_choices(const char* separator) {
  std::string s;
  for (const std::string& n : planner_names()) s += (s.empty() ? "" : separator) + n;
  return s;
}

OptionSpec set_option() {
  return {"--set", "KEY.PATH=VALUE", "", "override one config key (repeatable)"};
}
OptionSpec ompl_db_option() {
  return {"--ompl-db", "FILE", "", "also write the reports as an OMPL benchmark database (SQLite)"};
}
OptionSpec wall_time_option() {
  return {"--no-wall-time", "", "", "leave host times out of the report (bit-identical reruns)"};
}

std::vector<CommandSpec> make_specs() {
  const std::string tasks_meaning = "the task file (gen-tasks) to plan";
  const std::string workload = "the config's workload";
  std::vector<CommandSpec> s;
  s.push_back(
      {"gen-tasks",
       "",
       "draw a task set (obstacle field, start, goal) for a robot into a JSON task file",
       {{"--robot", "NAME", "required", "the robot (a name in configs/robots/ or a file)"},
        {"--workspace", "SIDE", "40", "the drone's workspace side (arms follow their reach)"},
        {"--obstacles", "M", "required", "obstacle boxes per task"},
        {"--tasks", "N", "50", "tasks to keep"},
        {"--seed", "S", "1", "the draw's seed"},
        {"--out", "FILE", "required", "the task file to write"},
        {"--axis-aligned", "", "", "draw axis-aligned boxes only"},
        {"--max-tries", "K", "10000", "draws per task before giving up"},
        {"--certify", "", "", "keep only tasks a planner solves, with its path as certificate"},
        {"--certify-planner", "rrtstar|rrtconnect", "rrtstar", "the certifying planner"},
        {"--config", "CONFIG", "configs/ROBOT.yaml", "the run config whose budget certifies"},
        set_option(),
        {"--certify-iterations", "I", "the config's planner.max_iterations",
         "iterations per certifying solve"},
        {"--certify-time", "S", "60", "CPU seconds per certifying solve"},
        {"--max-draws", "D", "10 x --tasks", "draws before giving up"}},
       ""});
  s.push_back({"check-config",
               "CONFIG",
               "validate a config and print it resolved (or every key's reference)",
               {set_option(),
                {"--keys", "", "", "print every key with its value, range and meaning instead"}},
               ""});
  s.push_back({"netlist",
               "CONFIG",
               "print the design a config builds, without simulating it",
               {{"--dot", "FILE", "", "also write the design as a Graphviz block diagram"},
                {"--dot-detail", "modules|units", "units",
                 "with --dot: modules only, or also lanes, units and stage buffers"},
                set_option()},
               ""});
  s.push_back({"run",
               "CONFIG",
               "simulate the accelerator on every task and write a JSON report",
               {{"--tasks", "FILE", workload, tasks_meaning},
                {"--report", "FILE", "required", "the JSON report to write"},
                {"--vcd", "FILE", "", "write a VCD of every FIFO's occupancy and unit's busy flag"},
                {"--trace", "FILE", "", "write a Chrome trace-event JSON of every transaction"},
                {"--trace-window", "TASK[:FIRST-LAST]", "every task and batch",
                 "trace only task id TASK (and its batches FIRST to LAST)"},
                {"--csv-dir", "DIR", "", "also write plan_stats, fifos, memories and units CSVs"},
                {"--lookup-cycles", "", "",
                 "also report each nearest lookup's cycles (stats.nn_lookup_cycles)"},
                ompl_db_option(),
                wall_time_option(),
                set_option()},
               ""});
  s.push_back(
      {"plan",
       "CONFIG",
       "run a software planner on every task and write a JSON report",
       {{"--tasks", "FILE", workload, tasks_meaning},
        {"--planner", "NAME", "grid", "the software planner: " + planner_choices(", ")},
        {"--report", "FILE", "required", "the JSON report to write"},
        {"--nn-check", "", "", "check every nearest-neighbour lookup against an exact search"},
        {"--csv", "FILE", "", "write per-batch statistics as CSV"},
        {"--csv-dir", "DIR", "", "also write the statistics per task as DIR/plan_stats.csv"},
        ompl_db_option(),
        wall_time_option(),
        set_option()},
       ""});
  s.push_back(
      {"bench-sim",
       "",
       "benchmark: simulator host time and latency against the planner and the paper",
       {{"--tasks", "N", "20", "certified tasks per robot"},
        {"--no-certify", "", "", "use the configs' generated tasks instead of certified ones"},
        {"-j", "N", "1", "runs at once"},
        {"--parallelism", "1,2,4,8", "", "also compare these parallelism factors"},
        set_option(),
        {"--out", "FILE.md", "", "also write the tables to a Markdown file"},
        {"--json", "FILE", "", "write the raw results as JSON"}},
       ""});
  s.push_back(
      {"bench-resources",
       "CONFIG",
       "benchmark: cycles with each resource of a design halved and doubled",
       {{"--tasks", "N", "20", "certified tasks"},
        {"--no-certify", "", "", "use the config's generated tasks instead of certified ones"},
        {"-j", "N", "2", "runs at once"},
        {"--out", "FILE.md", "", "also write the table to a Markdown file"},
        {"--json", "FILE", "", "write the raw results as JSON"},
        set_option()},
       ""});
  s.push_back(
      {"evaluate",
       "",
       "the paper's evaluation: certified task sets, every part as a sweep, a report",
       {{"--tasks-per-setting", "K", "50", "certified tasks per robot and setting"},
        {"-j", "N", "1", "runs at once"},
        {"--out", "DIR", "evaluate-out", "the evaluation folder (reused when rerun)"},
        {"--parts", "P,...", "every part", "only these parts"},
        {"--robots", "R,...", "drone,viperx300,rozum,baxter", "only these robots"},
        ompl_db_option(),
        {"--no-plots", "", "", "skip the figures (drawn when python3-matplotlib is there)"}},
       "evaluate: takes options only (see the usage)"});
  s.push_back(
      {"bench-planners",
       "",
       "benchmark: the software planners on the standard settings (the paper's CPU comparison)",
       {{"--tasks", "N", "10", "tasks per setting"},
        {"--seed", "S", "1", "the tasks' seed"},
        {"--planners", "P,...", "tree,grid-serial,grid,ompl",
         "the planners to run, of " + planner_choices(", ")},
        {"--settings", "all|drone|arms|ROBOT", "all", "the settings to run"},
        {"--set", "KEY.PATH=VALUE", "", "override one config key in every setting (repeatable)"},
        {"--out", "FILE.md", "", "also write the tables to a Markdown file"},
        {"--json", "FILE", "", "write the raw results as JSON"}},
       ""});
  s.push_back({"compare",
               "A.json B.json",
               "pair two reports of the same tasks: success and ratios B/A with 95% intervals",
               {{"--json", "FILE", "", "also write the comparison as JSON"}},
               ""});
  s.push_back(
      {"sweep",
       "SWEEP.yaml",
       "run every point of a sweep file, each in its own process, into one results table",
       {{"-j", "N", "1", "points at once (1 to 256)"},
        {"--out", "DIR", "sweep-out", "the sweep folder"},
        {"--resume", "", "", "keep the points already done"},
        {"--emit", "slurm|parallel", "", "write a job script for a scheduler instead of running"},
        {"--max-array-size", "N", "1001", "with --emit slurm: the cluster's MaxArraySize"},
        ompl_db_option()},
       "sweep: --set: give fixed values under set: in the sweep file"});
  s.push_back({"sweep collect",
               "DIR",
               "merge a sweep folder's finished points into its results table",
               {ompl_db_option(),
                {"--baseline", "POINT", "", "also pair every point against POINT, per task"}},
               "sweep collect: expects one sweep folder"});
  s.push_back({"sweep point",
               "DIR/points/KEY",
               "run one point of a sweep folder (what a scheduler's job calls)",
               {},
               "sweep point: expects one point folder (DIR/points/KEY)"});
  return s;
}

std::string synopsis(const CommandSpec& spec) {
  return "scalempa " + spec.name + (spec.positional.empty() ? "" : " " + spec.positional) +
         (spec.options.empty() ? "" : " [options]");
}

// `text` padded with spaces to `width` (at least one space after it).
std::string padded(const std::string& text, std::size_t width) {
  return text + std::string(text.size() < width ? width - text.size() : 1, ' ');
}

}  // namespace

const OptionSpec* CommandSpec::find(const std::string& option) const {
  for (const OptionSpec& o : options)
    if (o.name == option) return &o;
  return nullptr;
}

const std::vector<CommandSpec>& command_specs() {
  static const std::vector<CommandSpec> specs = make_specs();
  return specs;
}

const CommandSpec* find_command_spec(const std::string& name) {
  for (const CommandSpec& s : command_specs())
    if (s.name == name) return &s;
  return nullptr;
}

const CommandSpec& command_spec(const std::string& name) {
  const CommandSpec* s = find_command_spec(name);
  if (s == nullptr) throw std::logic_error("no option table for the command " + name);
  return *s;
}

std::string command_help(const CommandSpec& spec) {
  std::ostringstream out;
  out << "usage: " << synopsis(spec) << "\n" << spec.summary << "\n\noptions:\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const OptionSpec& o : spec.options) {
    std::string meaning = o.meaning;
    if (!o.fallback.empty())
      meaning += o.fallback == "required" ? " (required)" : " (default: " + o.fallback + ")";
    rows.emplace_back(o.name + (o.value.empty() ? "" : " " + o.value), meaning);
  }
  rows.emplace_back("-h, --help", "print this help and exit");
  std::size_t width = 0;
  for (const auto& [left, right] : rows) width = std::max(width, left.size() + 2);
  for (const auto& [left, right] : rows) out << "  " << padded(left, width) << right << "\n";
  // A command's subcommands ("sweep collect"), each with its own help.
  std::vector<const CommandSpec*> subs;
  std::size_t sub_width = 0;
  for (const CommandSpec& sub : command_specs()) {
    if (sub.name.rfind(spec.name + " ", 0) != 0) continue;
    subs.push_back(&sub);
    sub_width = std::max(sub_width, synopsis(sub).size() + 2);
  }
  if (!subs.empty()) out << "\nsubcommands (each with --help):\n";
  for (const CommandSpec* sub : subs)
    out << "  " << padded(synopsis(*sub), sub_width) << sub->summary << "\n";
  return out.str();
}

std::string global_usage() {
  std::ostringstream out;
  out << "usage: scalempa COMMAND [ARGUMENTS] [options]\n"
      << "       scalempa COMMAND --help   (the command's options, their arguments and defaults)\n"
      << "       scalempa --version\n\ncommands:\n";
  std::size_t width = 0;
  for (const CommandSpec& s : command_specs()) width = std::max(width, synopsis(s).size() + 2);
  for (const CommandSpec& s : command_specs())
    out << "  " << padded(synopsis(s), width) << s.summary << "\n";
  out << "\nplanners (plan --planner, bench-planners --planners): " << planner_choices(", ")
      << "\n";
  return out.str();
}

std::string version_text() {
  return std::string("scalempa ") + SCALEMPA_VERSION + "\n";
}

}  // namespace scalempa
