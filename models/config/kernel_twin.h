#pragma once
// A module variant's software twin: the kernel neighbour index (models/planning/index/) or
// collision pre-filter (models/planning/checker/) that the software grid planner builds so that
// it plans what the variant does. Not a config key: the checked config sets it from the
// variant's registration (top/sim/variant_list.h), with the variant's own keys as loaded, as it
// sets planner.features.grid_neighbor_search from the variant's technique. An empty twin (a
// planner config built in C++ that says nothing) follows the feature switch alone: T2 on, the
// grid index, off, brute force; T3 likewise. The built-in twins, by name:
// models/planning/kernel_twins.h.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "models/config/variant_keys.h"

namespace scalempa {

class CollisionChecker;
class Deadline;
class ExplorationTree;
class NeighborIndex;
class Robot;
struct Obb;
struct PlannerConfig;

struct NeighborIndexTwin {
  using Make = std::function<std::unique_ptr<NeighborIndex>(
      const ExplorationTree& tree, const Robot& robot, const PlannerConfig& config,
      const VariantKeys& keys)>;
  std::string name;  // empty: none (follow grid_neighbor_search)
  Make make;
  // The keys it reads, with their defaults: they join the variant's own section.
  VariantKeys declared;
  // The variant's section as loaded (set by the checked config).
  VariantKeys keys;
};

struct CollisionFilterTwin {
  using Make = std::function<std::unique_ptr<CollisionChecker>(
      const Robot& robot, const std::vector<Obb>& obstacles, const PlannerConfig& config,
      const Deadline& deadline, const VariantKeys& keys)>;
  std::string name;  // empty: none (follow grid_collision_check)
  Make make;
  VariantKeys declared;
  VariantKeys keys;
};

}  // namespace scalempa
