#include "top/cli/checked_run.h"

#include <filesystem>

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

// One key per concept: the variant decides whether its family's technique (T1, T2, T3) is on, for
// the planner too. The planner's feature switch follows it, and may be given only if it agrees.
void follow_variant(RunConfig& config, const char* family, const std::string& name,
                    const char* feature_key, bool& feature) {
  const bool on = variant_has_technique(family, name);
  if (config.origins.has(feature_key) && feature != on) {
    const std::string variant_key = std::string("architecture.") + family + ".variant";
    throw config.origins.error(
        feature_key, std::string(feature ? "true" : "false") + " contradicts " + variant_key +
                         " '" + name + "' (" + config.origins.source(variant_key) + "), which " +
                         (on ? "has" : "does not have") +
                         " it; set the variant alone (the planner follows it)");
  }
  feature = on;
}

}  // namespace

RunConfig load_checked_config(const std::string& path, const Overrides& overrides) {
  RunConfig config = load_run_config(path, overrides);
  blamed(config, [&] {
    const ArchitectureConfig& a = config.architecture;
    (void)find_variant("sampling", a.sampling.variant);
    FeatureConfig& f = config.planner.features;
    follow_variant(config, "neighbor_search", a.neighbor_search.variant,
                   "planner.features.grid_neighbor_search", f.grid_neighbor_search);
    follow_variant(config, "collision_check", a.collision_check.variant,
                   "planner.features.grid_collision_check", f.grid_collision_check);
    follow_variant(config, "tree_refinement", a.tree_refinement.variant,
                   "planner.features.parallel_batches", f.parallel_batches);
    // The design as the planner will run it (the features above are final).
    (void)evaluate_area(build_design(a, config.planner), a.tech);
    return 0;
  });
  return config;
}

Workload load_checked_workload(const RunConfig& config, const std::string& tasks_file) {
  return blamed(config, [&] {
    // A task file the config names but that cannot be read is the config key's fault; what is
    // wrong inside a readable one is the file's (its errors name it and the key in it).
    const std::string& named = config.workload.tasks_file;
    std::error_code ec;
    if (tasks_file.empty() && !named.empty() && !std::filesystem::is_regular_file(named, ec))
      throw KeyError("workload.tasks_file", "cannot read task file '" + named + "'");
    return load_workload(config, tasks_file);
  });
}

}  // namespace scalempa
