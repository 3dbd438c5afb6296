#include "models/config/run_config.h"

#include <cstdlib>

#include "models/config/json_writer.h"

namespace scalempa {

std::string default_config_dir() {
  if (const char* dir = std::getenv("SCALEMPA_CONFIG_DIR")) return dir;
  return SCALEMPA_DEFAULT_CONFIG_DIR;
}

namespace {

// architecture.parallelism sets every key of the parallelism factor that was not given itself.
void apply_parallelism(RunConfig& c) {
  const int n = c.architecture.parallelism;
  const auto derive = [&](const char* key, int& value) {
    if (!c.origins.has(key)) value = n;
  };
  derive("planner.samples_per_batch", c.planner.samples_per_batch);
  derive("architecture.sampling.lfsr_lanes", c.architecture.sampling.lfsr_lanes);
  derive("architecture.neighbor_search.lanes", c.architecture.neighbor_search.lanes);
  derive("architecture.neighbor_search.distance_units",
         c.architecture.neighbor_search.distance_units);
  derive("architecture.collision_check.units", c.architecture.collision_check.units);
}

}  // namespace

RunConfig load_run_config(const std::string& path, const Overrides& overrides) {
  RunConfig config;
  YamlLoader::load(path, config, default_config_dir(), &overrides, &config.origins);
  apply_parallelism(config);
  if (!config.architecture.tech.loaded()) {
    // No tech section anywhere (an override reaching into one would have made it and failed its
    // checks): the default table.
    YamlLoader::load(default_config_dir() + "/tech/" + kDefaultTech + ".yaml",
                     config.architecture.tech, default_config_dir());
  }
  return config;
}

nlohmann::ordered_json resolved_config_json(const RunConfig& config) {
  RunConfig copy = config;  // visit() takes non-const references
  return JsonWriter::write(copy);
}

}  // namespace scalempa
