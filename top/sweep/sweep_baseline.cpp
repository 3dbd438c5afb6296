#include "top/sweep/sweep_baseline.h"

#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "top/report/report_compare.h"
#include "top/sweep/sweep_dir.h"
#include "top/sweep/sweep_table.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct Point {
  std::size_t index = 0;
  std::string key;
  std::vector<std::string> values;  // per axis
};

// The point POINT names (see the header).
const Point& find_baseline(const std::vector<Point>& points, const std::vector<std::string>& axes,
                           const std::string& name) {
  const auto fail = [&name](const std::string& why) -> const Point& {
    throw InputError("--baseline " + name + ": " + why);
  };
  if (name.find('=') == std::string::npos) {
    for (const Point& p : points)
      if (p.key == name || std::to_string(p.index) == name) return p;
    return fail("no point has this index or key (see sweep.json)");
  }
  std::map<std::string, std::string> wanted;
  std::istringstream in(name);
  for (std::string item; std::getline(in, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) return fail("'" + item + "' is not axis=value");
    wanted[item.substr(0, eq)] = item.substr(eq + 1);
  }
  for (const auto& [axis, value] : wanted) {
    bool known = false;
    for (const std::string& a : axes) known |= a == axis;
    if (!known) return fail("'" + axis + "' is not an axis of the sweep");
  }
  const Point* found = nullptr;
  for (const Point& p : points) {
    bool match = true;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const auto it = wanted.find(axes[a]);
      if (it != wanted.end() && it->second != p.values[a]) match = false;
    }
    if (!match) continue;
    if (found && found->key != p.key) return fail("matches more than one point");
    found = &p;
  }
  if (!found) return fail("matches no point");
  return *found;
}

}  // namespace

void write_baseline_comparison(const std::string& dir, const std::string& baseline) {
  const auto doc = read_sweep_json(dir);
  std::vector<std::string> axes;
  std::vector<Point> points;
  try {
    for (const auto& k : doc["axes"]) axes.push_back(k.get<std::string>());
    for (const auto& p : doc["points"]) {
      Point point;
      point.index = p.at("index").get<std::size_t>();
      point.key = p.at("key").get<std::string>();
      for (const std::string& a : axes)
        point.values.push_back(p.at("axes").at(a).get<std::string>());
      points.push_back(std::move(point));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(dir + "/sweep.json: points: not as scalempa sweep writes them (" +
                     std::string(e.what()) + ")");
  }
  const Point& base = find_baseline(points, axes, baseline);
  const std::string base_dir = point_dir(dir, base.key);
  if (!point_complete(base_dir))
    throw InputError("--baseline " + baseline + ": point " + base.key + " has no report");
  const std::string base_name = point_report(base_dir);
  Json base_report;
  try {
    base_report = Json::parse(read_json_file(base_name));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(base_name + ": not JSON (" + std::string(e.what()) + ")");
  }

  std::vector<std::string> header = axes;
  header.insert(header.end(), {"key", "status", "error", "tasks", "both_solved", "success",
                               "success_lo", "success_hi"});
  for (const std::string& m : compared_measures())
    header.insert(header.end(), {m, m + "_lo", m + "_hi", m + "_n"});
  std::vector<std::vector<std::string>> rows;
  for (const Point& p : points) {
    std::vector<std::string> row = p.values;
    row.push_back(p.key);
    std::string status = "pending", error;
    std::vector<std::string> cells(header.size() - row.size() - 2, "");
    const std::string pd = point_dir(dir, p.key);
    if (point_complete(pd)) {
      try {
        const std::string name = point_report(pd);
        const ReportComparison c =
            compare_reports(base_report, Json::parse(read_json_file(name)), base_name, name);
        status = "ok";
        cells = {std::to_string(c.tasks), std::to_string(c.both_solved), table_number(c.b.rate),
                 table_number(c.b.ci95.lo), table_number(c.b.ci95.hi)};
        for (const std::string& m : compared_measures()) {
          if (!c.has(m) || !c.ratio(m).geomean) {
            cells.insert(cells.end(), {"", "", "", c.has(m) ? "0" : ""});
            continue;
          }
          const PairedRatio& r = c.ratio(m);
          cells.insert(cells.end(), {table_number(*r.geomean), table_number(r.ci95->lo),
                                     table_number(r.ci95->hi), std::to_string(r.n)});
        }
      } catch (const InputError& e) {
        status = "different tasks";
        error = one_line(e.what());
      } catch (const nlohmann::json::exception& e) {
        status = "failed";
        error = one_line(point_report(pd) + ": unreadable report: " + e.what());
      }
    } else if (fs::is_regular_file(point_error(pd))) {
      status = "failed";
    }
    row.insert(row.end(), {status, error});
    row.insert(row.end(), cells.begin(), cells.end());
    rows.push_back(std::move(row));
  }

  write_sweep_table(dir, "baseline", header, rows,
                    "Every point against point " + base.key + " (index " +
                        std::to_string(base.index) +
                        "): per-task ratio point / baseline, geometric mean over the tasks "
                        "both solved, 95% bootstrap interval; success with its 95% Wilson "
                        "interval.\n\n");
}

}  // namespace scalempa
