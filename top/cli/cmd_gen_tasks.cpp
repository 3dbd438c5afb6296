// scalempa gen-tasks --robot NAME [--workspace SIDE] --obstacles M --tasks N --seed S --out FILE
//   [--axis-aligned] [--max-tries K]
//   [--certify [--certify-planner rrtstar|rrtconnect] [--config CONFIG] [--set key=value ...]
//              [--certify-iterations I] [--certify-time S] [--max-draws D]]
//
// --certify keeps a draw only if the certifying planner (models/planning/ompl_certifier.h) finds
// a path for it, stores that path in the task as its certificate, and draws on until N tasks are
// kept or D draws (default 10 N) are spent. The planner works at the budget of a run config:
// CONFIG (default configs/NAME.yaml, the robot's shipped config) with its --set overrides, whose
// robot must be NAME. rrtstar (the default: MPNet's protocol, a task RRT* solves) is OMPL's
// RRTstar with that config's planner settings, stopped at its first solution, within
// planner.max_iterations iterations and a tree of architecture.memories.exploration_tree.nodes
// nodes; rrtconnect is OMPL's RRTConnect within the iterations alone. I (default the config's
// planner.max_iterations) overrides the iterations; S (default 60) caps each solve's CPU time.
// The iteration and node caps decide (the same kept set on every machine); the time cap, in CPU
// time so that a busy host does not shorten it, is a generous safety net, and only a draw it
// cuts short (counted apart on stderr) can depend on the host's speed. The file's setting
// records the planner and its budget. A kept task keeps its draw's id and is the task of that id
// in the set drawn without --certify (same seed), so ids skip the dropped draws.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <optional>

#include "models/config/run_config.h"
#include "models/planning/ompl_certifier.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"
#include "models/util/json_text.h"
#include "models/util/number_text.h"
#include "models/util/output_files.h"
#include "models/workload/task_generator.h"
#include "models/workload/workload.h"
#include "top/cli/args.h"
#include "top/cli/checked_run.h"
#include "top/cli/commands.h"
#include "top/cli/progress.h"

namespace scalempa {

int cmd_gen_tasks(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("gen-tasks"));
  if (!args.positional().empty())
    throw InputError("gen-tasks: unexpected argument " + args.positional()[0]);
  const RobotSpec spec = load_robot_spec(args.required("--robot"), data_config_dir());
  if (spec.kind != "drone" && args.has("--workspace")) {
    throw InputError("--workspace: only the drone takes a workspace; an arm's follows its reach");
  }
  // The ranges of the workload keys these options stand for (models/config/workload_config.h).
  const double side = args.number("--workspace", 40);
  if (!(side > 0 && side <= 1e5))
    throw InputError("--workspace " + args.get("--workspace") + ": must be > 0 and at most 1e5");
  // A whole-number option within [lo, hi]; `what` is the error after the option's name.
  const auto whole = [&args](const char* option, long long fallback, long long lo, long long hi,
                             const std::string& what) {
    const long long v = args.integer(option, fallback);
    if (v < lo || v > hi) throw InputError(option + what);
    return v;
  };
  GeneratorOptions o;
  o.obstacles = static_cast<int>(
      whole("--obstacles", -1, 0, 100000, ": required, a whole number from 0 to 100000"));
  o.tasks = static_cast<int>(
      whole("--tasks", 50, 1, 100000, " " + args.get("--tasks") + ": must be from 1 to 100000"));
  o.seed = static_cast<std::uint64_t>(
      whole("--seed", 1, 0, 9000000000000000LL, " " + args.get("--seed") + ": must be >= 0"));
  o.axis_aligned = args.has("--axis-aligned");
  o.max_tries = static_cast<int>(whole("--max-tries", 10000, 1, 10000000,
                                       " " + args.get("--max-tries") + ": must be from 1 to 1e7"));
  const bool certifying = args.has("--certify");
  for (const char* option :
       {"--certify-iterations", "--certify-time", "--max-draws", "--certify-planner", "--config"}) {
    if (!certifying && args.has(option))
      throw InputError(std::string(option) + ": only with --certify");
  }
  if (!certifying && !args.sets().empty())
    throw InputError("--set " + args.sets().front() + ": only with --certify");
  const std::string planner_option = args.get("--certify-planner", "rrtstar");
  if (planner_option != "rrtstar" && planner_option != "rrtconnect")
    throw InputError("--certify-planner " + planner_option + ": expected rrtstar or rrtconnect");
  const CertifyPlanner certify_planner =
      planner_option == "rrtstar" ? CertifyPlanner::kRrtStar : CertifyPlanner::kRrtConnect;
  // The certifier's budget and planner settings: a run config for this robot.
  PlannerConfig planner_config;
  OutputFiles outputs;
  if (certifying) {
    const std::string config_path =
        args.get("--config", default_config_dir() + "/" + spec.name + ".yaml");
    Overrides overrides;
    for (const auto& s : args.sets()) add_override(overrides, s);
    const RunConfig config = load_checked_config(config_path, overrides);
    if (config.robot.name != spec.name) {
      throw InputError("--config " + config_path + ": robot: the config's robot is '" +
                       config.robot.name + "', --robot is '" + spec.name + "'");
    }
    planner_config = config.planner;
    name_config_inputs(outputs, config, "");
  }
  const std::int64_t certify_iterations =
      whole("--certify-iterations", planner_config.max_iterations, 1, 10000000,
            " " + args.get("--certify-iterations") + ": must be from 1 to 1e7");
  const double certify_time = args.number("--certify-time", 60);
  if (!(certify_time > 0 && certify_time <= 86400))
    throw InputError("--certify-time " + args.get("--certify-time") +
                     ": must be > 0 and at most 86400 seconds");
  const long long max_draws =
      whole("--max-draws", std::min<long long>(10LL * o.tasks, 10000000), o.tasks, 10000000,
            " " + args.get("--max-draws") + ": must be from --tasks to 1e7");
  const std::string out = args.required("--out");
  // The file holds every task, and so does the process writing it.
  if (static_cast<double>(o.tasks) * o.obstacles > kMaxWorkloadObstacles) {
    throw InputError(
        "--tasks " + std::to_string(o.tasks) + ": with --obstacles " + std::to_string(o.obstacles) +
        " that is " + number_text(static_cast<double>(o.tasks) * o.obstacles) +
        " obstacle boxes, more than " +
        std::to_string(static_cast<long long>(kMaxWorkloadObstacles)) + " a task set may hold");
  }

  const auto t0 = std::chrono::steady_clock::now();
  outputs.reserve("--out", out);
  TaskSet set;
  std::string robot_name;
  std::string certify_summary;  // --certify: printed once the file is written
  try {
    const Robot robot = Robot::from_spec(spec, side);
    robot_name = robot.name();
    if (!certifying) {
      Progress progress("gen-tasks", o.tasks, "tasks generated");
      set = generate_tasks(
          robot, o, [&progress](const Task&, int made) { progress.update(made); }, true);
    } else {
      set.robot = robot.name();
      set.setting = generator_setting(robot, o);
      // The config's collision check (its stride / 8 by default, the swept margin) and, for
      // RRTstar, its stride, goal bias, tolerance and tree memory.
      CertifyOptions c = certify_options(certify_planner, planner_config);
      c.max_iterations = certify_iterations;
      c.time_limit_s = certify_time;
      set.setting.certify = true;
      set.setting.certify_planner = certify_planner_name(certify_planner);
      set.setting.certify_iterations = certify_iterations;
      set.setting.certify_nodes = c.node_cap;
      set.setting.certify_time = certify_time;
      long long draws = 0;
      std::map<std::string, long long> dropped;  // by what ended the solve
      Progress progress("gen-tasks", o.tasks, "tasks certified");
      while (static_cast<int>(set.tasks.size()) < o.tasks && draws < max_draws) {
        Task task = generate_task(robot, o, static_cast<int>(draws));
        c.seed = certify_seed(certify_planner, o.seed, static_cast<std::uint64_t>(draws));
        ++draws;
        std::string ended;
        std::optional<Certificate> cert = certify(robot, task, c, &ended);
        if (cert) {
          task.certificate = std::move(cert);
          set.tasks.push_back(std::move(task));
        } else {
          ++dropped[ended];
        }
        progress.update(static_cast<int>(set.tasks.size()));
      }
      const long long kept = static_cast<long long>(set.tasks.size());
      std::string summary = "kept " + std::to_string(kept) + " of " + std::to_string(draws) +
                            " draws (" + std::to_string(draws - kept) + " dropped: no " +
                            set.setting.certify_planner + " path within " +
                            std::to_string(certify_iterations) + " iterations / ";
      if (certify_planner == CertifyPlanner::kRrtStar)
        summary += (c.node_cap > 0 ? std::to_string(c.node_cap) : "unlimited") + " nodes / ";
      summary += number_text(certify_time) + " s";
      // Why, in a fixed order: iterations, memory, time, and a path our check refused.
      const std::pair<const char*, const char*> reasons[] = {{"iteration_cap", "iteration cap"},
                                                             {"memory_full", "memory full"},
                                                             {"time_limit", "time cap"},
                                                             {"rejected", "path rejected"}};
      std::string why;
      for (const auto& [key, text] : reasons) {
        const auto it = dropped.find(key);
        if (it == dropped.end()) continue;
        why += (why.empty() ? "" : ", ") + std::to_string(it->second) + " " + text;
      }
      if (!why.empty()) summary += ": " + why;
      summary += ")";
      if (kept < o.tasks) {  // one error line, as all bad input
        throw InputError("--certify: only " + std::to_string(kept) + " of " +
                         std::to_string(o.tasks) + " tasks certified: " + summary +
                         "; --max-draws " + std::to_string(max_draws) +
                         " reached: allow more draws or iterations, or use a sparser setting");
      }
      certify_summary = summary;
    }
  } catch (const KeyError& e) {
    // The generator names config keys; here they are this command's options.
    static const std::map<std::string, std::string> option = {
        {"workload.obstacles", "--obstacles"},
        {"workload.workspace", "--workspace"},
        {"workload.max_tries", "--max-tries"}};
    const auto it = option.find(e.key());
    const std::string source = it != option.end() ? it->second + " " + args.get(it->second)
                                                  : "--robot " + args.get("--robot");
    throw InputError(source + ": " + e.key() + ": " + e.problem());
  }
  outputs.write(out, json_text(to_json(set), 1));
  outputs.commit();
  if (certifying) std::cerr << "gen-tasks: " << certify_summary << "\n";
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "wrote " << set.tasks.size() << " tasks for " << robot_name << " (" << o.obstacles
            << " obstacles";
  if (spec.kind == "drone") std::cout << ", workspace " << side;
  std::cout << ", seed " << o.seed
            << (certifying ? std::string(", certified by ") + certify_planner_name(certify_planner)
                           : "")
            << ") to " << out << " in " << seconds << " s\n";
  return 0;
}

}  // namespace scalempa
