#include "models/config/run_config.h"

#include "models/config/json_writer.h"
#include "models/util/input_error.h"

namespace scalempa {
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

RunConfig load_run_config(const std::string& path, const Overrides& overrides,
                          const std::function<void(ArchitectureConfig&)>& declare) {
  RunConfig config;
  if (declare) declare(config.architecture);
  config.sources.push_back({"config", path, "", ""});
  YamlLoader::load(path, config, data_config_dir(), &overrides, &config.origins, &config.sources);
  apply_parallelism(config);
  if (!config.architecture.tech.loaded()) {
    // No tech section anywhere (an override reaching into one would have made it and failed its
    // checks): the default table, looked up from where the architecture came from.
    ConfigReference ref;
    ref.folder = "tech";
    ref.name = kDefaultTech;
    ref.referrer = path;
    for (const ConfigSource& s : config.sources)
      if (s.role == "architecture") ref.referrer = s.path;
    const Resolution found = resolve_config(ref);
    if (!found.ok()) {
      throw config.origins.error("architecture.tech", "names no table and the default '" +
                                                          ref.name + "' is nowhere (looked for " +
                                                          found.looked_list() + ")");
    }
    YamlLoader::load(found.path, config.architecture.tech, data_config_dir());
    config.sources.push_back({"architecture.tech", found.path, "default", found.found});
  }
  return config;
}

nlohmann::ordered_json resolved_config_json(const RunConfig& config) {
  RunConfig copy = config;  // visit() takes non-const references
  return JsonWriter::write(copy);
}

nlohmann::ordered_json config_sources_json(const RunConfig& config) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ConfigSource& s : config.sources) {
    nlohmann::ordered_json e = {{"role", s.role}, {"path", s.path}};
    if (!s.named_by.empty()) e["named_by"] = s.named_by;
    if (!s.found.empty()) e["found"] = s.found;
    list.push_back(e);
  }
  return list;
}

std::string config_sources_comment(const RunConfig& config) {
  std::string text = "# config_sources:\n";
  // JSON flow maps are YAML too; a path that is not UTF-8 is shown with U+FFFD, as in reports.
  for (const auto& e : config_sources_json(config)) {
    text +=
        "#   - " + e.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  }
  return text;
}

}  // namespace scalempa
