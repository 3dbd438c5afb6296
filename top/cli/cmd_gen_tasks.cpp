// scalempa gen-tasks --robot NAME [--workspace SIDE] --obstacles M --tasks N --seed S --out FILE
#include <chrono>
#include <iostream>
#include <map>

#include "models/config/run_config.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"
#include "models/util/json_text.h"
#include "models/util/output_files.h"
#include "models/workload/task_generator.h"
#include "top/cli/args.h"
#include "top/cli/commands.h"

namespace scalempa {

int cmd_gen_tasks(int argc, char** argv) {
  const Args args(
      argc, argv, 2,
      {"--robot", "--workspace", "--obstacles", "--tasks", "--seed", "--out", "--max-tries"},
      {"--axis-aligned"});
  if (!args.positional().empty())
    throw InputError("gen-tasks: unexpected argument " + args.positional()[0]);
  const RobotSpec spec = load_robot_spec(args.required("--robot"), default_config_dir());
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
  const std::string out = args.required("--out");

  const auto t0 = std::chrono::steady_clock::now();
  OutputFiles outputs;
  outputs.reserve(out);
  TaskSet set;
  std::string robot_name;
  try {
    const Robot robot = Robot::from_spec(spec, side);
    robot_name = robot.name();
    set = generate_tasks(robot, o);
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
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "wrote " << set.tasks.size() << " tasks for " << robot_name << " (" << o.obstacles
            << " obstacles";
  if (spec.kind == "drone") std::cout << ", workspace " << side;
  std::cout << ", seed " << o.seed << ") to " << out << " in " << seconds << " s\n";
  return 0;
}

}  // namespace scalempa
