#include "top/cli/checked_run.h"

#include "models/power/power_model.h"
#include "models/util/input_error.h"
#include "top/sim/variants.h"

namespace scalempa {
namespace {

// Runs `f`, turning a KeyError (a key without its source) into the config's one-line error.
template <class F>
auto blamed(const RunConfig& config, F&& f) {
  try {
    return f();
  } catch (const KeyError& e) {
    throw config.origins.error(e.key(), e.problem());
  }
}

}  // namespace

RunConfig load_checked_config(const std::string& path, const Overrides& overrides) {
  RunConfig config = load_run_config(path, overrides);
  blamed(config, [&] {
    const ArchitectureConfig& a = config.architecture;
    (void)find_variant("sampling", a.sampling.variant);
    (void)find_variant("neighbor_search", a.neighbor_search.variant);
    (void)find_variant("collision_check", a.collision_check.variant);
    (void)find_variant("tree_refinement", a.tree_refinement.variant);
    (void)evaluate_area(build_design(a, config.planner), a.tech);
    return 0;
  });
  return config;
}

Workload load_checked_workload(const RunConfig& config, const std::string& tasks_file) {
  return blamed(config, [&] { return load_workload(config, tasks_file); });
}

}  // namespace scalempa
