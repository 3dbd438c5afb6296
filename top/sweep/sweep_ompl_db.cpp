#include "top/sweep/sweep_ompl_db.h"

#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "top/report/ompl_db.h"
#include "top/sweep/sweep_dir.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

// Adds the complete points of one sweep folder, in sweep order; returns how many.
int add_sweep(OmplDb& db, const std::string& dir) {
  const Json doc = read_sweep_json(dir);
  std::set<std::string> seen;
  int added = 0;
  for (const Json& p : doc["points"]) {
    if (!p.is_object() || !p.contains("key") || !p["key"].is_string())
      throw InputError(dir + "/sweep.json: points: a point has no key");
    const std::string key = p["key"].get<std::string>();
    if (!seen.insert(key).second) continue;  // the same run as an earlier point
    const std::string pd = point_dir(dir, key);
    if (!point_complete(pd)) continue;
    const std::string path = point_report(pd);
    Json report;
    try {
      report = Json::parse(read_json_file(path));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": not valid JSON: " + e.what());
    }
    try {
      db.add_report(report, current_experiment_info(report));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": not a report scalempa wrote: " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(path + ": " + e.what());
    }
    ++added;
  }
  return added;
}

}  // namespace

int write_sweep_ompl_db(const std::string& dir, const std::string& file,
                        const std::string& shown_as) {
  return write_sweeps_ompl_db({dir}, file, shown_as);
}

int write_sweeps_ompl_db(const std::vector<std::string>& dirs, const std::string& file,
                         const std::string& shown_as) {
  // Every folder is a sweep folder, checked before the database is made.
  for (const std::string& dir : dirs) read_sweep_json(dir);
  OmplDb db(file, shown_as);
  int added = 0;
  for (const std::string& dir : dirs) added += add_sweep(db, dir);
  db.finish();
  return added;
}

}  // namespace scalempa
