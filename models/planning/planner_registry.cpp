// The planners by name: one line each. A new planner is a new file plus one line here.
#include <functional>
#include <map>

#include "models/planning/checker/brute_force_checker.h"
#include "models/planning/checker/rtree_checker.h"
#include "models/planning/grid_planner.h"
#include "models/planning/index/brute_force_index.h"
#include "models/planning/index/kd_tree_index.h"
#include "models/planning/ompl_planner.h"
#include "models/planning/planner.h"
#include "models/planning/rrt_star.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {

using Factory = std::function<std::unique_ptr<Planner>(const PlannerConfig&, const Robot&)>;

// Sequential RRT* (batch size 1, each sample on the whole tree) over a neighbour index and a
// collision checker. The config's speculation depth is the accelerator's: a sequential planner
// has no batches in flight, so it runs at depth 1 (at the config's depth it searched a tree one
// sample stale, and was not the CPU baseline it is named for).
template <class Index, class Checker>
std::unique_ptr<Planner> sequential_rrt(const PlannerConfig& config, const Robot& robot) {
  PlannerConfig c = config;
  c.speculation_depth = 1;
  c.reexecute_stale = false;
  const double res = c.resolution();
  const bool swept = c.swept_margin;
  return std::make_unique<RrtStarPlanner>(
      c, robot, 1, [](const ExplorationTree& t) { return std::make_unique<Index>(t); },
      [&robot, res, swept](const std::vector<Obb>& obs, const Deadline&) {
        return std::make_unique<Checker>(robot, obs, res, swept);
      });
}

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> planners = {
      {"tree-brute", sequential_rrt<BruteForceIndex, BruteForceChecker>},
      {"tree", sequential_rrt<KdTreeIndex, RtreeChecker>},
      {"ompl", make_ompl_planner},
      {"grid", make_grid_planner},
      {"grid-serial", make_grid_serial_planner},
  };
  return planners;
}

}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& [name, f] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerConfig& config,
                                      const Robot& robot) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--planner " + name + ": unknown planner (known: " + known + ")");
  }
  return it->second(config, robot);
}

}  // namespace scalempa
