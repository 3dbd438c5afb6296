#include "top/sweep/sweep_points.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "models/config/json_writer.h"
#include "models/config/run_config.h"
#include "models/util/atomic_file.h"
#include "top/cli/checked_run.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

// The point's run config and task file: the sweep's, unless a `base` or `tasks` axis names them.
struct PointFiles {
  std::string base, tasks;
};
PointFiles point_files(const SweepSpec& spec, const std::vector<std::string>& values) {
  PointFiles f{spec.base, spec.tasks};
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (spec.axes[a].key == kBaseAxis) f.base = values[a];
    if (spec.axes[a].key == kTasksAxis) f.tasks = values[a];
  }
  return f;
}

bool is_file_axis(const SweepAxis& axis) {
  return axis.key == kBaseAxis || axis.key == kTasksAxis;
}

std::vector<std::string> child_argv(const SweepSpec& spec, const std::vector<std::string>& values) {
  const PointFiles files = point_files(spec, values);
  std::vector<std::string> argv = {spec.command, fs::absolute(files.base).string()};
  if (spec.command == "plan") {
    argv.push_back("--planner");
    argv.push_back(spec.planner.empty() ? "grid" : spec.planner);
  }
  argv.insert(argv.end(), spec.flags.begin(), spec.flags.end());
  if (!files.tasks.empty()) {
    argv.push_back("--tasks");
    argv.push_back(fs::absolute(files.tasks).string());
  }
  for (const auto& [key, value] : spec.sets) {
    argv.push_back("--set");
    argv.push_back(key + "=" + value);
  }
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (is_file_axis(spec.axes[a])) continue;
    argv.push_back("--set");
    argv.push_back(spec.axes[a].key + "=" + values[a]);
  }
  return argv;
}

// What decides the point's result, as bytes; throws if the config does not load.
std::string resolved_identity(const SweepSpec& spec, const std::vector<std::string>& values,
                              const std::vector<std::string>& argv) {
  const PointFiles files = point_files(spec, values);
  Overrides overrides;
  for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
    if (argv[i] == "--set") add_override(overrides, argv[i + 1]);
  }
  const RunConfig config = load_checked_config(files.base, overrides);
  std::string id = "command\n" + spec.command + "\nplanner\n" +
                   (spec.command == "plan" ? (spec.planner.empty() ? "grid" : spec.planner) : "") +
                   "\nconfig\n" + resolved_config_json(config).dump() + "\ntasks\n";
  // Flags change the report, so they are part of what the point is (none: as before).
  for (const std::string& flag : spec.flags) id = "flag\n" + flag + "\n" + id;
  // The tasks the child plans: the --tasks file, else the one the config names (else the
  // config's workload section, already part of the config).
  const std::string& tasks = files.tasks.empty() ? config.workload.tasks_file : files.tasks;
  if (!tasks.empty()) id += read_file(tasks);
  return id;
}

std::string point_key(const SweepSpec& spec, const std::vector<std::string>& values,
                      const std::vector<std::string>& argv) {
  try {
    return fnv1a64_hex(resolved_identity(spec, values, argv));
  } catch (const std::exception&) {
    // The child will reject this point with its own message; key it by what it runs.
    std::string raw = "raw";
    for (const std::string& word : argv) raw += std::string(1, '\0') + word;
    return fnv1a64_hex(raw);
  }
}

}  // namespace

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::vector<SweepPoint> expand(const SweepSpec& spec) {
  check_sweep_spec(spec);
  std::vector<std::vector<std::string>> rows;
  if (spec.mode == "zip") {
    for (std::size_t i = 0; i < spec.axes.front().values.size(); ++i) {
      std::vector<std::string> row;
      for (const SweepAxis& axis : spec.axes) row.push_back(axis.values[i]);
      rows.push_back(std::move(row));
    }
  } else {
    // An odometer over the axes, the last one turning fastest.
    std::vector<std::size_t> at(spec.axes.size(), 0);
    while (true) {
      std::vector<std::string> row;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) row.push_back(spec.axes[a].values[at[a]]);
      rows.push_back(std::move(row));
      std::size_t a = spec.axes.size();
      while (a > 0 && ++at[a - 1] == spec.axes[a - 1].values.size()) at[--a] = 0;
      if (a == 0) break;
    }
  }
  std::vector<SweepPoint> points;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SweepPoint p;
    p.index = static_cast<int>(i);
    p.values = rows[i];
    p.argv = child_argv(spec, p.values);
    p.key = point_key(spec, p.values, p.argv);
    points.push_back(std::move(p));
  }
  return points;
}

std::string shell_word(const std::string& word) {
  bool plain = !word.empty();
  for (const unsigned char c : word)
    plain = plain && (std::isalnum(c) ||
                      std::string("/._-=,:+@%").find(static_cast<char>(c)) != std::string::npos);
  if (plain) return word;
  std::string q = "'";
  for (const char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string point_command_text(const SweepPoint& point, const std::string& program,
                               const std::string& report) {
  std::string text = shell_word(program);
  for (const std::string& word : point.argv) text += " " + shell_word(word);
  return text + " --report " + shell_word(report);
}

}  // namespace scalempa
