#pragma once
// The results of a sweep: DIR/results.csv and DIR/results.md, one row per point of sweep.json in
// sweep order. Columns: one per axis key (its value), key, status (ok | failed | pending: not run
// yet, or interrupted), error (the child's one line), the metrics below, and last the host-time
// columns (host_*), the only ones that differ between two runs of the same sweep.
//
// Metrics come from the point's report.json: summary (success_rate, latency_ms mean/p50/p99),
// the tasks (cycles and iterations, averaged), bounds (binding_resource, schedule_efficiency),
// area (total_mm2) and power (total_mw, energy_uj_per_plan); edp_uj_ms is energy per plan times
// the mean latency. A `plan` report has no accelerator: its latency is host time (it goes in
// host_ms_per_task) and its accelerator columns are empty. Numbers are printed with %.6g.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace scalempa {

// The metric columns, in order (host_* last).
const std::vector<std::string>& sweep_metric_columns();

struct PointRow {
  std::string status = "pending";  // ok | failed | pending
  std::string error;
  std::vector<std::string> metrics;  // sweep_metric_columns() order; empty cells for pending
};

// The row of one point folder (a report that cannot be read is an error row, not an exception).
PointRow read_point_row(const std::string& point_dir);

// The metrics of one report, in sweep_metric_columns() order.
std::vector<std::string> report_metrics(const nlohmann::json& report);

struct SweepTotals {
  int points = 0, ok = 0, failed = 0, pending = 0;
};

// The table of one sweep folder, kept in memory so that a sweep re-reads only the point that
// just finished before rewriting the files.
class SweepResults {
 public:
  explicit SweepResults(std::string dir);  // reads sweep.json and every point
  void refresh(const std::string& key);    // re-reads one point
  // Writes results.csv and results.md (atomically) and returns the counts over the rows.
  SweepTotals write() const;

 private:
  std::string dir_;
  std::vector<std::string> axis_keys_;
  struct Row {
    std::vector<std::string> values;
    std::string key;
  };
  std::vector<Row> rows_;
  std::map<std::string, PointRow> points_;  // by key
};

// Reads every point of the sweep folder and writes its results files.
SweepTotals collect(const std::string& dir);

}  // namespace scalempa
