#include "top/sweep/sweep_results.h"

#include <cmath>
#include <filesystem>
#include <initializer_list>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "top/sweep/sweep_dir.h"
#include "top/sweep/sweep_table.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

// The number at `path` in `j`, if there is one.
bool find_number(const Json& j, std::initializer_list<const char*> path, double* out) {
  const Json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return false;
    at = &(*at)[key];
  }
  if (!at->is_number()) return false;
  *out = at->get<double>();
  return true;
}

std::string cell(const Json& j, std::initializer_list<const char*> path) {
  double x = 0;
  return find_number(j, path, &x) ? table_number(x) : "";
}

// The mean of tasks[i][field] over the tasks that have it.
bool task_mean(const Json& report, const char* field, double* out) {
  if (!report.contains("tasks") || !report["tasks"].is_array()) return false;
  double sum = 0;
  int n = 0;
  for (const Json& t : report["tasks"]) {
    if (t.is_object() && t.contains(field) && t[field].is_number()) {
      sum += t[field].get<double>();
      ++n;
    }
  }
  if (n == 0) return false;
  *out = sum / n;
  return true;
}

std::string task_mean_cell(const Json& report, const char* field) {
  double x = 0;
  return task_mean(report, field, &x) ? table_number(x) : "";
}

}  // namespace

const std::vector<std::string>& sweep_metric_columns() {
  static const std::vector<std::string> columns = {
      "success_rate",    "latency_ms_mean", "latency_ms_p50",     "latency_ms_p99",
      "cycles_mean",     "iterations_mean", "binding_resource",   "schedule_efficiency",
      "area_mm2",        "power_mw",        "energy_per_plan_uj", "edp_uj_ms",
      "host_ms_per_task"};
  return columns;
}

std::vector<std::string> report_metrics(const Json& r) {
  std::string binding;
  if (r.contains("bounds") && r["bounds"].is_object() && r["bounds"].contains("binding_resource") &&
      r["bounds"]["binding_resource"].is_string())
    binding = r["bounds"]["binding_resource"].get<std::string>();
  double energy = 0, latency = 0;
  const bool edp = find_number(r, {"power", "energy_uj_per_plan"}, &energy) &&
                   find_number(r, {"summary", "latency_ms", "mean"}, &latency);
  return {cell(r, {"summary", "success_rate"}),
          cell(r, {"summary", "latency_ms", "mean"}),
          cell(r, {"summary", "latency_ms", "p50"}),
          cell(r, {"summary", "latency_ms", "p99"}),
          task_mean_cell(r, "cycles"),
          task_mean_cell(r, "iterations"),
          binding,
          cell(r, {"bounds", "schedule_efficiency"}),
          cell(r, {"area", "total_mm2"}),
          cell(r, {"power", "total_mw"}),
          cell(r, {"power", "energy_uj_per_plan"}),
          edp ? table_number(energy * latency) : "",
          task_mean_cell(r, "wall_ms")};
}

PointRow read_point_row(const std::string& point_dir) {
  PointRow row;
  row.metrics.assign(sweep_metric_columns().size(), "");
  std::error_code ec;
  if (point_complete(point_dir)) {
    try {
      row.metrics = report_metrics(Json::parse(read_json_file(point_report(point_dir))));
      row.status = "ok";
    } catch (const std::exception& e) {
      row.status = "failed";
      row.error = one_line(point_report(point_dir) + ": unreadable report: " + e.what());
    }
  } else if (fs::is_regular_file(point_error(point_dir), ec)) {
    row.status = "failed";
    try {
      row.error = one_line(read_file(point_error(point_dir)));
      while (!row.error.empty() && (row.error.back() == ' ' || row.error.back() == ';'))
        row.error.pop_back();  // one_line turned the final newline into "; "
    } catch (const InputError& e) {
      row.error = e.what();
    }
  }
  return row;
}

SweepResults::SweepResults(std::string dir) : dir_(std::move(dir)) {
  const auto doc = read_sweep_json(dir_);
  try {
    for (const auto& k : doc["axes"]) axis_keys_.push_back(k.get<std::string>());
    for (const auto& p : doc["points"]) {
      Row row;
      row.key = p.at("key").get<std::string>();
      for (const std::string& k : axis_keys_)
        row.values.push_back(p.at("axes").at(k).get<std::string>());
      if (!points_.count(row.key)) points_[row.key] = read_point_row(point_dir(dir_, row.key));
      rows_.push_back(std::move(row));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(dir_ + "/sweep.json: points: not as scalempa sweep writes them (" +
                     std::string(e.what()) + ")");
  }
}

void SweepResults::refresh(const std::string& key) {
  points_[key] = read_point_row(point_dir(dir_, key));
}

SweepTotals SweepResults::write() const {
  std::vector<std::string> header = axis_keys_;
  header.insert(header.end(), {"key", "status", "error"});
  const auto& metrics = sweep_metric_columns();
  header.insert(header.end(), metrics.begin(), metrics.end());

  SweepTotals totals;
  std::vector<std::vector<std::string>> table;
  for (const Row& row : rows_) {
    const PointRow& p = points_.at(row.key);
    std::vector<std::string> cells = row.values;
    cells.insert(cells.end(), {row.key, p.status, p.error});
    cells.insert(cells.end(), p.metrics.begin(), p.metrics.end());
    table.push_back(std::move(cells));
    ++totals.points;
    if (p.status == "ok")
      ++totals.ok;
    else if (p.status == "failed")
      ++totals.failed;
    else
      ++totals.pending;
  }
  write_sweep_table(dir_, "results", header, table);
  return totals;
}

SweepTotals collect(const std::string& dir) {
  return SweepResults(dir).write();
}

}  // namespace scalempa
