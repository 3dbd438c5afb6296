#include "top/sweep/sweep_dir.h"

#include <filesystem>
#include <set>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "models/util/json_text.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json axis_values(const SweepSpec& spec, const SweepPoint& point) {
  Json values = Json::object();
  for (std::size_t a = 0; a < spec.axes.size(); ++a) values[spec.axes[a].key] = point.values[a];
  return values;
}

std::string sweep_json_text(const std::string& dir, const SweepSpec& spec,
                            const std::vector<SweepPoint>& points) {
  Json axes = Json::array();
  for (const SweepAxis& axis : spec.axes) axes.push_back(axis.key);
  Json list = Json::array();
  for (const SweepPoint& p : points) {
    list.push_back(
        {{"index", p.index},
         {"key", p.key},
         {"axes", axis_values(spec, p)},
         {"command", point_command_text(p, "scalempa", point_report(point_dir(dir, p.key)))}});
  }
  const Json doc = {{"format", "scalempa-sweep"}, {"version", 1}, {"command", spec.command},
                    {"mode", spec.mode},          {"axes", axes}, {"points", list}};
  return json_text(doc, 1);
}

std::string point_json_text(const SweepSpec& spec, const SweepPoint& point) {
  const Json doc = {{"format", "scalempa-sweep-point"},
                    {"version", 1},
                    {"key", point.key},
                    {"axes", axis_values(spec, point)},
                    {"argv", point.argv}};
  return json_text(doc, 1);
}

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

}  // namespace

std::string point_dir(const std::string& dir, const std::string& key) {
  return (fs::path(dir) / "points" / key).string();
}
std::string point_report(const std::string& point_dir) {
  return (fs::path(point_dir) / "report.json").string();
}
std::string point_error(const std::string& point_dir) {
  return (fs::path(point_dir) / "error.txt").string();
}
bool point_complete(const std::string& point_dir) {
  std::error_code ec;
  return fs::is_regular_file(point_report(point_dir), ec);
}

std::string lay_out_sweep(const std::string& dir_arg, const SweepSpec& spec,
                          const std::vector<SweepPoint>& points, bool resume) {
  const std::string dir = fs::absolute(dir_arg).lexically_normal().string();
  const fs::path sweep_json = fs::path(dir) / "sweep.json";
  const std::string text = sweep_json_text(dir, spec, points);
  std::error_code ec;
  if (present(dir)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir_arg + ": exists and is not a folder");
    if (present(sweep_json)) {
      if (!resume && read_file(sweep_json.string()) != text) {
        throw InputError(dir_arg +
                         ": holds a different sweep (its sweep.json differs); use --resume to "
                         "continue it with this sweep file, or another --out");
      }
    } else if (!fs::is_empty(dir, ec)) {
      throw InputError(dir_arg +
                       ": exists and is not a sweep folder (no sweep.json); use "
                       "another --out");
    }
  }
  fs::create_directories(fs::path(dir) / "points", ec);
  if (ec) throw InputError(dir_arg + ": cannot create the folder: " + ec.message());
  std::set<std::string> written;
  for (const SweepPoint& p : points) {
    if (!written.insert(p.key).second) continue;
    const std::string pd = point_dir(dir, p.key);
    fs::create_directories(pd, ec);
    if (ec) throw InputError(pd + ": cannot create the folder: " + ec.message());
    const std::string path = (fs::path(pd) / "point.json").string();
    const std::string content = point_json_text(spec, p);
    // Rewritten only if it changed: a point that is running elsewhere reads a stable file.
    if (!present(path) || read_file(path) != content) write_file_atomically(path, content);
  }
  // Last: a sweep.json is the mark of a folder whose point files are all in place.
  write_file_atomically(sweep_json.string(), text);
  return dir;
}

std::vector<SweepPoint> incomplete_points(const std::string& dir,
                                          const std::vector<SweepPoint>& points) {
  std::vector<SweepPoint> todo;
  std::set<std::string> seen;
  for (const SweepPoint& p : points) {
    if (!seen.insert(p.key).second) continue;
    if (!point_complete(point_dir(dir, p.key))) todo.push_back(p);
  }
  return todo;
}

Json read_sweep_json(const std::string& dir) {
  const std::string path = (fs::path(dir) / "sweep.json").string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(dir + ": not a sweep folder (no sweep.json)");
  Json doc;
  try {
    doc = Json::parse(read_json_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object() || doc.value("format", "") != "scalempa-sweep" || !doc.contains("points") ||
      !doc["points"].is_array() || !doc.contains("axes") || !doc["axes"].is_array()) {
    throw InputError(path + ": not a sweep.json written by scalempa sweep");
  }
  return doc;
}

}  // namespace scalempa
