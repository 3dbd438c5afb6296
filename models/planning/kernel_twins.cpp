#include "models/planning/kernel_twins.h"

#include <stdexcept>

#include "models/planning/checker/brute_force_checker.h"
#include "models/planning/checker/grid_checker.h"
#include "models/planning/checker/mbr_tree_checker.h"
#include "models/planning/index/brute_force_index.h"
#include "models/planning/index/grid_index.h"
#include "models/planning/index/mbr_tree_index.h"

namespace scalempa {

NeighborIndexTwin builtin_index_twin(const std::string& name) {
  NeighborIndexTwin t;
  t.name = name;
  if (name == "grid") {
    t.make = [](const ExplorationTree& tree, const Robot& robot, const PlannerConfig& config,
                const VariantKeys&) { return std::make_unique<GridIndex>(tree, robot, config); };
  } else if (name == "brute") {
    t.make = [](const ExplorationTree& tree, const Robot&, const PlannerConfig&,
                const VariantKeys&) { return std::make_unique<BruteForceIndex>(tree); };
  } else if (name == "mbr_tree") {
    // The fan-out changes only the work counted (the answers are exact whatever it is);
    // nn_leaves > 0 makes nearest queries approximate, which changes what is planned.
    t.declared
        .integer("fanout", 8, between(4, 64),
                 "entries per MBR-tree node (MOPED gives none; ours: 8)")
        .integer("nn_leaves", 0, between(0, 1 << 20),
                 "leaf records a nearest query reads at most (0: exact)");
    t.make = [](const ExplorationTree& tree, const Robot&, const PlannerConfig&,
                const VariantKeys& keys) {
      return std::make_unique<MbrTreeIndex>(tree, static_cast<int>(keys.integer_value("fanout")),
                                            static_cast<int>(keys.integer_value("nn_leaves")));
    };
  } else {
    throw std::logic_error("no built-in neighbour index '" + name + "'");
  }
  t.keys = t.declared;  // until a loaded section replaces them
  return t;
}

CollisionFilterTwin builtin_filter_twin(const std::string& name) {
  CollisionFilterTwin t;
  t.name = name;
  if (name == "grid") {
    t.make = [](const Robot& robot, const std::vector<Obb>& obstacles, const PlannerConfig& config,
                const Deadline& deadline, const VariantKeys&) -> std::unique_ptr<CollisionChecker> {
      return std::make_unique<GridChecker>(robot, obstacles, config, deadline);
    };
  } else if (name == "brute") {
    t.make = [](const Robot& robot, const std::vector<Obb>& obstacles, const PlannerConfig& config,
                const Deadline&, const VariantKeys&) -> std::unique_ptr<CollisionChecker> {
      return std::make_unique<BruteForceChecker>(robot, obstacles, config.resolution(),
                                                 config.swept_margin, config.datapath);
    };
  } else if (name == "mbr_tree") {
    // The fan-out changes which SAT tests are made, never their answers.
    t.declared.integer("fanout", 8, between(2, 64),
                       "entries per obstacle MBR-tree node (MOPED gives none; ours: 8)");
    t.make = [](const Robot& robot, const std::vector<Obb>& obstacles, const PlannerConfig& config,
                const Deadline&, const VariantKeys& keys) -> std::unique_ptr<CollisionChecker> {
      return std::make_unique<MbrTreeChecker>(robot, obstacles, config,
                                              static_cast<int>(keys.integer_value("fanout")));
    };
  } else {
    throw std::logic_error("no built-in collision pre-filter '" + name + "'");
  }
  t.keys = t.declared;
  return t;
}

NeighborIndexTwin FeatureConfig::index() const {
  if (neighbor_index.make) return neighbor_index;
  return builtin_index_twin(grid_neighbor_search ? "grid" : "brute");
}

CollisionFilterTwin FeatureConfig::filter() const {
  if (collision_filter.make) return collision_filter;
  return builtin_filter_twin(grid_collision_check ? "grid" : "brute");
}

}  // namespace scalempa
