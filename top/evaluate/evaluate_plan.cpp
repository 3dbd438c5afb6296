#include "top/evaluate/evaluate_plan.h"

#include <filesystem>

#include "models/util/input_error.h"
#include "top/evaluate/evaluate_study.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

// The paper's settings (Sec. V-A): the drone's workspace grows with its obstacle count, the arms
// take 5 to 25 obstacles within reach. The middle ones are what configs/ROBOT.yaml hold.
struct DroneSetting {
  int workspace, obstacles;
};
constexpr DroneSetting kDroneSettings[] = {{40, 10}, {80, 20}, {160, 40}, {320, 80}, {640, 160}};
constexpr int kArmObstacles[] = {5, 10, 15, 20, 25};
constexpr const char* kRobots[] = {"drone", "viperx300", "rozum", "baxter"};

}  // namespace

std::string config_of(const std::string& configs, const std::string& robot) {
  return (fs::path(configs) / (robot + ".yaml")).string();
}

EvalPart zipped_part(const std::string& name, const std::vector<EvalSetting>& settings,
                     const std::string& configs, const StudiedValues& study, bool middle_only,
                     const std::string& command, const std::string& planner) {
  EvalPart part;
  part.name = name;
  SweepSpec& spec = part.spec;
  spec.source = "evaluate " + name;
  spec.command = command;
  spec.planner = planner;
  spec.mode = "zip";
  spec.axes.push_back({kBaseAxis, {}});
  spec.axes.push_back({kTasksAxis, {}});
  for (const std::string& key : study.keys) spec.axes.push_back({key, {}});
  for (const EvalSetting& s : settings) {
    if (middle_only && !s.middle) continue;
    const std::size_t n = study.names.empty() ? 1 : study.names.size();
    for (std::size_t v = 0; v < n; ++v) {
      spec.axes[0].values.push_back(config_of(configs, s.robot));
      spec.axes[1].values.push_back(s.tasks_file);
      for (std::size_t k = 0; k < study.keys.size(); ++k)
        spec.axes[2 + k].values.push_back(study.values[v][k]);
      part.rows.push_back({s.robot, s.label, study.names.empty() ? "" : study.names[v]});
    }
  }
  if (spec.axes[0].values.empty()) throw InputError("evaluate: no settings for part " + name);
  spec.base = spec.axes[0].values.front();
  return part;
}

StudiedValues single_key(const std::string& key, const std::vector<std::string>& values) {
  StudiedValues s;
  s.keys = {key};
  for (const std::string& v : values) {
    s.values.push_back({v});
    s.names.push_back(v);
  }
  return s;
}

const std::vector<std::string>& evaluation_part_names() {
  static const std::vector<std::string> names = {
      "accelerator",     "moped",           "racod",     "cpu-tree", "cpu-tree-brute",
      "cpu-grid",        "cpu-grid-serial", "cpu-ompl",  "ablation", "multires",
      "dse-parallelism", "dse-memory",      "dse-levels"};
  static const std::vector<std::string> all = [] {
    std::vector<std::string> out = names;
    for (const EvalStudy& s : evaluation_studies()) out.push_back(s.name);
    return out;
  }();
  return all;
}

const std::vector<AblationConfig>& ablation_configs() {
  // The paper's five (Sec. V-D): T1 parallel RRT* iterations (the speculative Tree Refinement and
  // its batches), T2 grid-based neighbour search, T3 grid-based collision check.
  static const std::vector<AblationConfig> configs = {
      {"baseline", "serial", "brute", "brute"}, {"T1", "speculative", "brute", "brute"},
      {"T2", "serial", "grid", "brute"},        {"T3", "serial", "brute", "grid"},
      {"all", "speculative", "grid", "grid"},
  };
  return configs;
}

std::vector<EvalSetting> evaluation_settings(const std::vector<std::string>& robots,
                                             const std::string& dir) {
  std::vector<EvalSetting> out;
  const fs::path tasks = fs::path(dir) / "tasks";
  for (const char* robot : kRobots) {
    bool wanted = robots.empty();
    for (const std::string& r : robots) wanted = wanted || r == robot;
    if (!wanted) continue;
    const std::string name = robot;
    if (name == "drone") {
      for (const DroneSetting& d : kDroneSettings) {
        const std::string w = std::to_string(d.workspace), m = std::to_string(d.obstacles);
        out.push_back({name, d.workspace, d.obstacles, w + "/" + m,
                       (tasks / (name + "-" + w + "-" + m + ".json")).string(),
                       d.workspace == 160});
      }
    } else {
      for (int m : kArmObstacles) {
        out.push_back({name, 0, m, std::to_string(m),
                       (tasks / (name + "-" + std::to_string(m) + ".json")).string(), m == 15});
      }
    }
  }
  for (const std::string& r : robots) {
    bool known = false;
    for (const char* robot : kRobots) known = known || r == robot;
    if (!known)
      throw InputError("--robots: unknown robot " + quote_value(r) +
                       " (drone, viperx300, rozum, baxter)");
  }
  return out;
}

std::vector<EvalPart> evaluation_parts(const std::vector<EvalSetting>& settings,
                                       const std::string& configs,
                                       const std::vector<std::string>& parts) {
  for (const std::string& p : parts) {
    bool known = false;
    for (const std::string& n : evaluation_part_names()) known = known || p == n;
    if (!known) throw InputError("--parts: unknown part " + quote_value(p));
  }
  std::vector<EvalPart> out;
  for (const std::string& name : evaluation_part_names()) {
    bool wanted = parts.empty();
    for (const std::string& p : parts) wanted = wanted || p == name;
    if (!wanted) continue;
    if (name == "accelerator") {
      out.push_back(zipped_part(name, settings, configs, {}, false));
    } else if (name == "moped" || name == "racod") {
      // The prior accelerator's design, configs/arch/NAME.yaml, in place of the config's own.
      out.push_back(
          zipped_part(name, settings, configs, single_key("architecture", {name}), false));
    } else if (name.rfind("cpu-", 0) == 0) {
      out.push_back(zipped_part(name, settings, configs, {}, false, "plan", name.substr(4)));
    } else if (name == "ablation") {
      StudiedValues s;
      s.keys = {"architecture.tree_refinement.variant", "architecture.neighbor_search.variant",
                "architecture.collision_check.variant"};
      for (const AblationConfig& c : ablation_configs()) {
        s.values.push_back({c.tree_refinement, c.neighbor_search, c.collision_check});
        s.names.push_back(c.name);
      }
      out.push_back(zipped_part(name, settings, configs, s, true));
    } else if (name == "multires") {
      out.push_back(zipped_part(name, settings, configs,
                                single_key("planner.features.multi_resolution", {"true", "false"}),
                                true));
    } else if (name == "dse-parallelism") {
      out.push_back(zipped_part(name, settings, configs,
                                single_key("architecture.parallelism", {"1", "2", "4", "8", "16"}),
                                true));
    } else if (name == "dse-memory") {
      out.push_back(zipped_part(name, settings, configs,
                                single_key("architecture.memories.multires_hash_grid.entries",
                                           {"256", "512", "1024", "2048", "4096"}),
                                true));
    } else if (name == "dse-levels") {
      out.push_back(zipped_part(name, settings, configs,
                                single_key("planner.node_grid.levels", {"1", "2", "3", "4", "5"}),
                                true));
    }
  }
  for (const EvalStudy& study : evaluation_studies()) {
    bool wanted = parts.empty();
    for (const std::string& p : parts) wanted = wanted || p == study.name;
    if (!wanted) continue;
    for (EvalPart& part : study.parts(settings, configs)) {
      part.study = study.name;
      out.push_back(std::move(part));
    }
  }
  return out;
}

}  // namespace scalempa
