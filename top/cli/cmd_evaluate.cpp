// scalempa evaluate [--tasks-per-setting K] [-j N] [--out DIR] [--parts P,...] [--robots R,...]
//                   [--ompl-db FILE] [--no-plots]
//
// The paper's evaluation section in one command (top/evaluate/): certified task sets for every
// robot and setting (gen-tasks --certify --certify-planner rrtstar at the robot's config, kept
// in DIR/tasks and reused), then each part as a
// sweep in DIR/PART (each point its own process, up to N at a time; an interrupted evaluation
// picks up where it stopped), then DIR/evaluate.json, DIR/report.md (the paper's numbers beside
// ours) and, when Debian's python3-matplotlib is there, the figures of scripts/plot.py in
// DIR/figures; with --ompl-db, every point's report as an experiment of one OMPL benchmark
// database (reserved before anything runs, written whole at the end). Exit status 0, or 1 if a
// point failed, 2 for bad input, 128 + a signal.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "models/config/run_config.h"
#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/child_runs.h"
#include "top/cli/commands.h"
#include "top/evaluate/claims_ledger.h"
#include "top/evaluate/evaluate_plan.h"
#include "top/evaluate/evaluate_report.h"
#include "top/evaluate/evaluate_summary.h"
#include "top/sweep/sweep_ompl_db.h"
#include "top/sweep/sweep_points.h"
#include "top/sweep/sweep_runner.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// A task file made for `k` tasks and certified by RRTstar is reused; anything else there (an
// RRTConnect-certified set of an older evaluation, too) is made again.
bool usable_task_file(const std::string& path, long long k) {
  if (!fs::exists(path)) return false;
  try {
    const Json j = Json::parse(read_json_file(path));
    return static_cast<long long>(j.at("tasks").size()) == k &&
           j.at("setting").value("certify", false) &&
           j.at("setting").value("certify_planner", "") == "RRTstar";
  } catch (const std::exception&) {
    return false;
  }
}

// MPNet's protocol at the design's budget: a task is kept if OMPL's RRTstar solves it within the
// iterations and tree memory of the robot's config (the config the accelerator points run), on
// a seed stream of its own (ompl_certifier.h: certify_seed), so that the certifier is never one
// of the planners compared.
void make_task_sets(const std::vector<EvalSetting>& settings, long long k, int jobs,
                    const std::string& exe, const std::string& configs) {
  std::vector<std::string> runs;
  for (const EvalSetting& s : settings) {
    if (usable_task_file(s.tasks_file, k)) continue;
    std::string cmd = shell_word(exe) + " gen-tasks --robot " + s.robot;
    if (s.workspace > 0) cmd += " --workspace " + std::to_string(s.workspace);
    cmd += " --obstacles " + std::to_string(s.obstacles) + " --tasks " + std::to_string(k) +
           " --seed 1 --certify --certify-planner rrtstar --config " +
           shell_word((fs::path(configs) / (s.robot + ".yaml")).string()) + " --out " +
           shell_word(s.tasks_file);
    runs.push_back(cmd);
  }
  if (runs.empty()) return;
  std::cerr << "evaluate: certifying " << runs.size() << " task sets of " << k << " tasks\n";
  // gen-tasks writes its file whole or not at all, so a failed set leaves nothing to reuse.
  const std::vector<std::string> errors = run_commands("evaluate", runs, jobs);
  for (const std::string& e : errors)
    if (!e.empty()) throw InputError(e);
}

bool matplotlib_present() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
}

}  // namespace

int cmd_evaluate(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("evaluate"));
  if (!args.positional().empty()) throw InputError("evaluate: takes options only (see the usage)");
  const long long k = args.integer("--tasks-per-setting", 50);
  if (k < 1 || k > 10000) throw InputError("--tasks-per-setting: must be 1 to 10000");
  const long long jobs = args.integer("-j", 1);
  if (jobs < 1 || jobs > 256) throw InputError("-j: must be 1 to 256");
  const std::string dir = fs::absolute(args.get("--out", "evaluate-out")).lexically_normal();
  const std::string configs = default_config_dir();
  const std::vector<EvalSetting> settings =
      evaluation_settings(split_list(args.get("--robots")), dir);
  const std::vector<EvalPart> parts =
      evaluation_parts(settings, configs, split_list(args.get("--parts")));
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--out " + dir + ": exists and is not a folder");
  fs::create_directories(fs::path(dir) / "tasks");
  // The database may go into DIR, but not over a file or into a folder the evaluation writes.
  OutputFiles outputs;
  for (const char* name : {"evaluate.json", "report.md", "claims.md"})
    outputs.input("the evaluation's", (fs::path(dir) / name).string());
  for (const char* name : {"tasks", "figures"})
    outputs.input_folder("the evaluation's", (fs::path(dir) / name).string());
  for (const EvalPart& part : parts)
    outputs.input_folder("the evaluation's", (fs::path(dir) / part.name).string());
  const std::string ompl_db = args.get("--ompl-db");
  const std::string ompl_db_temporary =
      args.has("--ompl-db") ? outputs.reserve("--ompl-db", ompl_db) : "";

  const auto start = std::chrono::steady_clock::now();
  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const std::string exe = self_path("evaluate");
  make_task_sets(settings, k, static_cast<int>(jobs), exe, configs);
  Json timing = Json::array();
  timing.push_back({{"part", "tasks"},
                    {"points", static_cast<int>(settings.size())},
                    {"seconds", seconds_since(start)}});

  int failed = 0;
  for (const EvalPart& part : parts) {
    std::cerr << "evaluate: " << part.name << " (" << part.rows.size() << " points)\n";
    SweepOptions options;
    options.jobs = static_cast<int>(jobs);
    options.resume = true;  // an evaluation folder is always taken up where it was left
    const auto t0 = std::chrono::steady_clock::now();
    const SweepOutcome o = run_sweep(part.spec, (fs::path(dir) / part.name).string(), options);
    timing.push_back({{"part", part.name},
                      {"points", static_cast<int>(part.rows.size())},
                      {"seconds", seconds_since(t0)}});
    failed += o.totals.failed;
    if (o.signal != 0) {
      std::cerr << "scalempa: evaluate: interrupted in " << part.name
                << "; run the same command again to go on\n";
      return 128 + o.signal;
    }
  }

  Json evaluation = summarize_evaluation(dir, settings, parts, static_cast<int>(k));
  compare_with_paper(evaluation);
  evaluation["timing"] = timing;
  const std::vector<Claim> claims = evaluation_claims(evaluation);
  evaluation["claims"] = claims_json(claims);
  write_file_atomically((fs::path(dir) / "evaluate.json").string(), evaluation.dump(1) + "\n");
  write_file_atomically((fs::path(dir) / "report.md").string(),
                        evaluation_report_markdown(evaluation));
  write_file_atomically((fs::path(dir) / "claims.md").string(),
                        claims_markdown(claims, static_cast<int>(k)));
  std::cout << "evaluate: " << parts.size() << " parts in " << seconds_since(start) << " s\n"
            << "  report: " << dir << "/report.md\n  claims: " << dir << "/claims.md\n"
            << "  numbers: " << dir << "/evaluate.json\n";
  if (args.has("--ompl-db")) {
    std::vector<std::string> dirs;
    for (const EvalPart& part : parts) dirs.push_back((fs::path(dir) / part.name).string());
    const int experiments =
        write_sweeps_ompl_db(dirs, ompl_db_temporary, outputs.shown_as(ompl_db));
    outputs.commit();
    std::cout << "  OMPL benchmark database: " << ompl_db << " (" << experiments
              << " experiments)\n";
  }

  if (!args.has("--no-plots")) {
    const std::string plot = (fs::path(configs).parent_path() / "scripts" / "plot.py").string();
    if (!matplotlib_present()) {
      std::cout << "  figures: skipped, matplotlib is missing (apt-get install "
                   "python3-matplotlib, then: /usr/bin/python3 "
                << plot << " " << dir << ")\n";
    } else if (std::system(
                   ("/usr/bin/python3 " + shell_word(plot) + " " + shell_word(dir) + " > /dev/null")
                       .c_str()) != 0) {
      std::cerr << "scalempa: evaluate: " << plot << " failed\n";
      return 1;
    } else {
      std::cout << "  figures: " << dir << "/figures\n";
    }
  }
  if (failed > 0) {
    std::cerr << "scalempa: evaluate: " << failed
              << " points failed (their errors are in DIR/PART/results.csv)\n";
    return 1;
  }
  return 0;
}

}  // namespace scalempa
