#include "top/cli/checked_run.h"

#include <filesystem>
#include <optional>

#include "models/util/input_error.h"
#include "top/cli/progress.h"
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
void follow_variant(RunConfig& config, const VariantRegistry& variants, const char* family,
                    const std::string& name, const char* feature_key, bool& feature) {
  const bool on = variants.has_technique(family, name);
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

// The grid engine follows Neighbor Search (grid search needs the node grid, brute force builds
// none); one named by hand must agree with it.
void check_grid_engine(const RunConfig& config, const VariantRegistry& variants) {
  const ArchitectureConfig& a = config.architecture;
  if (a.grid_engine.variant.empty()) return;
  const char* key = "architecture.grid_engine.variant";
  const bool engine = variants.grid_engine.find(a.grid_engine.variant).traits.technique;
  const bool search = variants.neighbor_search.find(a.neighbor_search.variant).traits.technique;
  if (engine != search) {
    throw config.origins.error(
        key, "'" + a.grid_engine.variant + "' contradicts architecture.neighbor_search.variant '" +
                 a.neighbor_search.variant + "' (" +
                 config.origins.source("architecture.neighbor_search.variant") + "), which " +
                 (search ? "searches a node grid" : "keeps no node grid") +
                 "; leave it empty to follow the Neighbor Search variant");
  }
}

// The sample source is one concept with two keys: the Sampling variant (what the hardware
// draws) and planner.sampler (what the software planner draws, so the two plan alike). Either
// given alone sets the other; both given must agree.
void follow_sampler(RunConfig& config, const VariantRegistry& variants) {
  const char* variant_key = "architecture.sampling.variant";
  const char* sampler_key = "planner.sampler";
  std::string& variant = config.architecture.sampling.variant;
  std::string& sampler = config.planner.sampler;
  if (config.origins.has(sampler_key) && !config.origins.has(variant_key)) {
    const std::string follows = variants.sampling.first_with(sampler == "lfsr");
    if (follows.empty())
      throw config.origins.error(sampler_key, "'" + sampler + "': no sampling variant draws it");
    variant = follows;
  }
  const bool lfsr = variants.has_technique("sampling", variant);
  if (config.origins.has(sampler_key) && lfsr != (sampler == "lfsr")) {
    throw config.origins.error(
        sampler_key, "'" + sampler + "' contradicts " + variant_key + " '" + variant + "' (" +
                         config.origins.source(variant_key) + "), which draws from " +
                         (lfsr ? "LFSR lanes" : "the software RNG") +
                         "; set one of the two alone (the other follows it)");
  }
  sampler = lfsr ? "lfsr" : "rng";
}

// The variant's own section as loaded (none if it declares no keys).
VariantKeys own_section(const VariantSections& sections, const std::string& variant) {
  return sections.has(variant) ? sections.of(variant) : VariantKeys();
}

}  // namespace

RunConfig load_checked_config(const std::string& path, const Overrides& overrides,
                              const VariantRegistry* registry) {
  const VariantRegistry builtin = registry ? VariantRegistry() : builtin_variants();
  const VariantRegistry& variants = registry ? *registry : builtin;
  RunConfig config =
      load_run_config(path, overrides, [&](ArchitectureConfig& a) { variants.declare_keys(a); });
  blamed(config, [&] {
    follow_sampler(config, variants);
    const ArchitectureConfig& a = config.architecture;
    FeatureConfig& f = config.planner.features;
    follow_variant(config, variants, "neighbor_search", a.neighbor_search.variant,
                   "planner.features.grid_neighbor_search", f.grid_neighbor_search);
    // The software twins, with the variants' sections as loaded.
    f.neighbor_index = variants.neighbor_search.find(a.neighbor_search.variant).traits.index;
    f.neighbor_index.keys = own_section(a.neighbor_search.variant_keys, a.neighbor_search.variant);
    follow_variant(config, variants, "collision_check", a.collision_check.variant,
                   "planner.features.grid_collision_check", f.grid_collision_check);
    f.collision_filter = variants.collision_check.find(a.collision_check.variant).traits.filter;
    f.collision_filter.keys =
        own_section(a.collision_check.variant_keys, a.collision_check.variant);
    follow_variant(config, variants, "tree_refinement", a.tree_refinement.variant,
                   "planner.features.parallel_batches", f.parallel_batches);
    check_grid_engine(config, variants);
    return 0;
  });
  return config;
}

Workload load_checked_workload(const RunConfig& config, const std::string& tasks_file,
                               bool keep_tasks) {
  return blamed(config, [&] {
    // A task file the config names but that cannot be read is the config key's fault; what is
    // wrong inside a readable one is the file's (its errors name it and the key in it).
    const std::string& named = config.workload.tasks_file;
    std::error_code ec;
    if (tasks_file.empty() && !named.empty() && !std::filesystem::is_regular_file(named, ec))
      throw KeyError("workload.tasks_file", "cannot read task file '" + named + "'");
    const bool generated = tasks_file.empty() && named.empty();
    std::optional<Progress> progress;
    WorkloadOptions options;
    options.keep_tasks = keep_tasks;
    options.on_task = [&](int done, int total) {
      if (!progress)
        progress.emplace("workload", total, generated ? "tasks generated" : "tasks checked");
      progress->update(done);
    };
    return load_workload(config, tasks_file, options);
  });
}

void name_config_inputs(OutputFiles& outputs, const RunConfig& config,
                        const std::string& tasks_file) {
  for (const ConfigSource& s : config.sources)
    outputs.input(s.role == "config" ? "config" : s.role + " file", s.path);
  if (!tasks_file.empty()) {
    outputs.input("--tasks", tasks_file);
  } else {
    outputs.input("workload.tasks_file", config.workload.tasks_file);
  }
}

}  // namespace scalempa
