#pragma once
// A run config: a robot, a workload, planner parameters and an architecture. The robot, the
// architecture and its technology table may be given inline or by name (robots/NAME.yaml,
// arch/NAME.yaml, tech/NAME.yaml), found by resolve_config.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "models/config/architecture_config.h"
#include "models/config/key_origins.h"
#include "models/config/planner_config.h"
#include "models/config/workload_config.h"
#include "models/config/yaml_loader.h"
#include "models/robot/robot_spec.h"

namespace scalempa {

constexpr int kConfigFormatVersion = 1;

// Copies the hash-grid memories' sizes into the planner's grid configs.
inline void copy_memory_sizes(const MemoriesConfig& m, PlannerConfig& p) {
  const auto copy = [](const HashMemoryConfig& from, auto& to) {
    to.entries = from.entries;
    to.local_capacity = from.local_capacity;
    to.linked_chunks = from.linked_chunks;
    to.chunk_capacity = from.chunk_capacity;
  };
  copy(m.multires_hash_grid, p.node_grid);
  copy(m.obstacle_hash_grid, p.obstacle_grid);
  p.tree_capacity = m.exploration_tree.nodes;
}

struct RunConfig {
  int format_version = kConfigFormatVersion;
  RobotSpec robot;
  WorkloadConfig workload;
  PlannerConfig planner;
  ArchitectureConfig architecture;
  // Where each key was set (not a key itself): checks made after loading blame its line.
  KeyOrigins origins;
  // The files loaded, in load order (not a key either): reports list them as config_sources.
  ConfigSources sources;

  template <class V>
  void visit(V& v) {
    v.integer("format_version", format_version, between(1, kConfigFormatVersion),
              "config format version");
    v.section("robot", robot, "robots");
    v.section("workload", workload);
    v.section("planner", planner);
    v.section("architecture", architecture, "arch");
    v.check(!robot.name.empty(), "robot", "a run config must name a robot");
    // The grid memories' sizes are the architecture's; the software planner plans with them.
    copy_memory_sizes(architecture.memories, planner);
    planner.speculation_depth = architecture.tree_refinement.speculation_depth;
    planner.reexecute_stale = architecture.tree_refinement.reexecute;
    planner.datapath = architecture.datapath;
    const auto& node = architecture.memories.multires_hash_grid;
    const auto& obstacle = architecture.memories.obstacle_hash_grid;
    v.check(
        static_cast<double>(planner.node_grid.levels) * node.entries * (node.local_capacity + 1) +
                static_cast<double>(node.linked_chunks) * (node.chunk_capacity + 1) <=
            kMaxGridIds,
        "architecture.memories.multires_hash_grid.entries",
        "planner.node_grid.levels x entries x local_capacity + linked_chunks x chunk_capacity "
        "is more than 2^26 node IDs (a 256 MiB memory on the host)");
    v.check(static_cast<double>(obstacle.entries) * (obstacle.local_capacity + 1) +
                    static_cast<double>(obstacle.linked_chunks) * (obstacle.chunk_capacity + 1) <=
                kMaxGridIds,
            "architecture.memories.obstacle_hash_grid.entries",
            "entries x local_capacity + linked_chunks x chunk_capacity is more than 2^26 obstacle "
            "IDs (a 256 MiB memory on the host)");
    // One chip for every robot: its datapaths and memory words are built for max_dof joints and
    // its link registers for as many link OBBs.
    const int dof = robot.kind == "drone" ? 3 : static_cast<int>(robot.joints.size());
    const int links = robot.kind == "drone" ? 1 : static_cast<int>(robot.links.size());
    v.check(dof <= architecture.max_dof && links <= architecture.max_dof, "robot",
            "robot '" + robot.name + "' has " + std::to_string(dof) + " DOF and " +
                std::to_string(links) + " link OBBs; the architecture is built for at most " +
                std::to_string(architecture.max_dof) + " of each (architecture.max_dof)");
  }
};

// Loads and checks a run config; throws InputError naming the file, line and key. A config that
// names no technology table gets tech/28nm.yaml (kDefaultTech), resolved as if the architecture's
// file (or, inline, the top file) had named it. `declare`, if given, gives the architecture's
// families their variants' own key sections before loading (a variant registry does:
// top/cli/checked_run.h); without it a variant's own key is unknown.
RunConfig load_run_config(const std::string& path, const Overrides& overrides = {},
                          const std::function<void(ArchitectureConfig&)>& declare = {});

// The resolved config, as written into every report.
nlohmann::ordered_json resolved_config_json(const RunConfig& config);

// The files the config was loaded from, in load order, as written into every report:
//   [{"role": "config", "path": TOP}, {"role": "robot", "path", "named_by", "found"}, ...]
// role: the key the file supplied (robot, architecture, architecture.tech); path: as resolved,
// spelled from the top file's path as given (relative stays relative); named_by: the file and
// line, or the --set, that named it ("default" for a table nobody named); found: the rule of
// resolve_config that found it (path, config root, SCALEMPA_CONFIG_DIR, data dir).
nlohmann::ordered_json config_sources_json(const RunConfig& config);
// The same as YAML comment lines ("# config_sources:" and one "#   - ..." per file), so that
// check-config's output stays a config that loads.
std::string config_sources_comment(const RunConfig& config);

}  // namespace scalempa
