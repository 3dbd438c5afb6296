// The study `multires-conditions`: when the multi-resolution grid pays, and how much (Sec. IV-A,
// V-E). Single resolution charges every cell its ring expansion probes (GridLookup), so the
// conditions are the ones that make those probes many: a finer finest cell and more DOF. Parts,
// each on every robot's middle setting:
//   multires-conditions        multi-resolution on and off
//   multires-conditions-cell   the finest cell at 0.5x and 2x the config's own (10 x stride), on
//                              and off (1x is the part above)
//   multires-conditions-ratio  the level ratio 1.5, 3 and 4 (2 is the default), on
// Its evaluate.json section `multires_conditions` holds the rows (latency, the worst task, the
// fraction of nearest queries landing in an empty cell, cells probed per query, the dense and
// hashed grid footprints) and per robot and cell the latency ratio on / off, paired per task.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "models/planning/plan_stats.h"
#include "top/cli/checked_run.h"
#include "top/evaluate/evaluate_study.h"
#include "top/evaluate/evaluate_summary.h"
#include "top/evaluate/markdown_table.h"
#include "top/evaluate/report_fields.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

constexpr const char* kName = "multires-conditions";
constexpr const char* kMulti = "planner.features.multi_resolution";
constexpr const char* kCell = "planner.node_grid.finest_cell";
constexpr const char* kRatio = "planner.node_grid.level_ratio";
// The finest cell against the config's own, and the level ratios beside the default 2.
constexpr double kCellFactors[] = {0.5, 2};
constexpr const char* kRatios[] = {"1.5", "3", "4"};
// The 7-DOF arm of the paper's claims.
constexpr const char* kSevenDof = "baxter";

// The paper's numbers (Sec. I, V-E).
constexpr double kPaperRatioLo = 1 - 0.985, kPaperRatioHi = 1 - 0.466;
constexpr double kPaperWorstOffMs = 465, kPaperWorstOnMs = 5;
constexpr double kPaperEmptyRate = 0.96;
constexpr double kPaperDenseKb = 84332;
// Tolerances of the single numbers (no interval to judge them by): the empty-cell fraction within
// 5 points, the dense footprint within 10%, the worst-task reduction within a factor 3 of 93x.
constexpr double kRateTolerance = 0.05, kKbTolerance = 0.10, kWorstFactor = 3;

std::string text(double x, int digits = 3) {
  return num(x, digits);
}

// The row label of a cell factor ("0.5x").
std::string factor_label(double f) {
  return text(f) + "x";
}

// The config's own finest cell (planner.node_grid.finest_cell, 0 meaning 10 x stride).
double own_cell(const std::string& configs, const std::string& robot) {
  const RunConfig c = load_checked_config(config_of(configs, robot), {});
  return c.planner.node_grid.cell(c.planner.stride);
}

// Appends `more`'s points and rows to `into` (parts of the same keys).
void append(EvalPart& into, const EvalPart& more) {
  for (std::size_t a = 0; a < into.spec.axes.size(); ++a) {
    auto& v = into.spec.axes[a].values;
    v.insert(v.end(), more.spec.axes[a].values.begin(), more.spec.axes[a].values.end());
  }
  into.rows.insert(into.rows.end(), more.rows.begin(), more.rows.end());
}

std::vector<EvalPart> study_parts(const std::vector<EvalSetting>& settings,
                                  const std::string& configs) {
  std::vector<EvalPart> parts;
  parts.push_back(
      zipped_part(kName, settings, configs, single_key(kMulti, {"true", "false"}), true));
  // The finest cell: absolute per robot (their strides differ), so one zipped sweep per robot,
  // joined into one part. Row value "F/on" or "F/off".
  EvalPart cell;
  for (const EvalSetting& s : settings) {
    if (!s.middle) continue;
    const double own = own_cell(configs, s.robot);
    StudiedValues v;
    v.keys = {kCell, kMulti};
    for (double f : kCellFactors) {
      for (const char* on : {"true", "false"}) {
        std::ostringstream value;
        value.precision(17);
        value << own * f;
        v.values.push_back({value.str(), on});
        v.names.push_back(factor_label(f) + "/" + (std::string(on) == "true" ? "on" : "off"));
      }
    }
    EvalPart p = zipped_part(std::string(kName) + "-cell", {s}, configs, v, true);
    if (cell.rows.empty()) {
      cell = std::move(p);
    } else {
      append(cell, p);
    }
  }
  if (!cell.rows.empty()) parts.push_back(std::move(cell));
  parts.push_back(zipped_part(std::string(kName) + "-ratio", settings, configs,
                              single_key(kRatio, {kRatios[0], kRatios[1], kRatios[2]}), true));
  // Every point reports its nearest lookups' cycles (stats.nn_lookup_cycles).
  for (EvalPart& p : parts) p.spec.flags.push_back("--lookup-cycles");
  return parts;
}

// The largest tasks[i][field], or null.
Json task_max(const Json& report, const char* field) {
  if (!report.is_object() || !report.contains("tasks")) return nullptr;
  Json best = nullptr;
  for (const Json& t : report["tasks"]) {
    if (t.contains(field) && t[field].is_number() &&
        (best.is_null() || t[field].get<double>() > best.get<double>()))
      best = t[field];
  }
  return best;
}

// A point's numbers. The empty-cell fraction is that of the level each batch selected (a single
// level with multi-resolution off): 1 - the grid hit rate.
Json point_row(const EvalRow& row, const Json& r) {
  Json o{{"robot", row.robot}, {"setting", row.setting}};
  // The finest cell in use (0 in the config: 10 x stride).
  const Json cell = at(r, {"config", "planner", "node_grid", "finest_cell"});
  const Json stride = at(r, {"config", "planner", "stride"});
  o["finest_cell"] = cell.is_number() && cell.get<double>() > 0 ? cell
                     : stride.is_number()                       ? Json(10 * stride.get<double>())
                                                                : Json(nullptr);
  o["success_rate"] = at(r, {"summary", "success_rate"});
  o["latency_ms_mean"] = at(r, {"summary", "latency_ms", "mean"});
  o["worst_task_ms"] = task_max(r, "latency_ms");
  o["cycles_per_iteration"] = ratio(task_mean(r, "cycles"), at(r, {"summary", "iterations_mean"}));
  const Json hit = stat_at(r, plan_stats().at("grid_hit_rate"));
  o["empty_cell_rate"] = hit.is_number() ? Json(1 - hit.get<double>()) : Json(nullptr);
  const auto& probed = plan_stats().of(&PlanStats::visited_cells);
  o["cells_probed_mean"] = stat_at(r, probed, "mean");
  o["cells_probed_p99"] = stat_at(r, probed, "p99");
  o["cells_probed_max"] = stat_at(r, probed, "max");
  o["nn_queries"] = stat_at(r, plan_stats().of(&PlanStats::nn_queries));
  // The model's nearest lookups (Grid Search Engine): the mean and the worst, in cycles.
  const auto& cycles = plan_stats().of(&PlanStats::nn_lookup_cycles);
  o["lookup_cycles_mean"] = stat_at(r, cycles, "mean");
  o["lookup_cycles_max"] = stat_at(r, cycles, "max");
  o["memory_kb_dense"] = stat_at(r, plan_stats().of(&PlanStats::memory_kb_dense));
  o["memory_kb_hashed"] = stat_at(r, plan_stats().of(&PlanStats::memory_kb_hashed));
  return o;
}

// On against off of `robot` (and `cell`): the latency ratio on / off, paired per task.
void add_ratio(Json& o, const Json& on, const Json& off) {
  const auto c = paired(off, on);
  o["latency_ratio_on_off"] = geomean(c, "latency_ms");
  o["latency_ratio_on_off_ci95"] = ci95(c, "latency_ms");
  o["both_solved"] = both_solved(c);
  o["worst_task_ms_on"] = task_max(on, "latency_ms");
  o["worst_task_ms_off"] = task_max(off, "latency_ms");
}

void summarize(const std::string& dir, const std::vector<EvalPart>& parts, Json& evaluation) {
  Json section{{"on_off", Json::array()},
               {"ratio_on_off", Json::array()},
               {"cell", Json::array()},
               {"cell_ratio_on_off", Json::array()},
               {"level_ratio", Json::array()}};
  std::map<std::string, std::pair<Json, Json>> on_off;  // robot -> (on, off) reports
  std::map<std::pair<std::string, std::string>, std::pair<Json, Json>> by_cell;
  for (const EvalPart& part : parts) {
    const std::vector<Json> reports = part_reports(dir, part);
    for (std::size_t i = 0; i < part.rows.size(); ++i) {
      const EvalRow& row = part.rows[i];
      const Json& r = reports[i];
      Json o = point_row(row, r);
      if (part.name == kName) {
        const bool on = row.value == "true";
        o["multi_resolution"] = on;
        (on ? on_off[row.robot].first : on_off[row.robot].second) = r;
        section["on_off"].push_back(o);
      } else if (part.name == std::string(kName) + "-cell") {
        const std::string factor = row.value.substr(0, row.value.find('/'));
        const bool on = row.value.substr(row.value.find('/') + 1) == "on";
        o["cell_factor"] = factor;
        o["multi_resolution"] = on;
        (on ? by_cell[{row.robot, factor}].first : by_cell[{row.robot, factor}].second) = r;
        section["cell"].push_back(o);
      } else {
        o["level_ratio"] = std::stod(row.value);
        // Against the default ratio (2), multi-resolution on, per task.
        const auto c = on_off.count(row.robot) ? paired(on_off[row.robot].first, r)
                                               : std::optional<ReportComparison>();
        o["latency_ratio_to_default"] = geomean(c, "latency_ms");
        o["latency_ratio_to_default_ci95"] = ci95(c, "latency_ms");
        o["both_solved"] = both_solved(c);
        section["level_ratio"].push_back(o);
      }
    }
  }
  for (const auto& [robot, reports] : on_off) {
    Json o{{"robot", robot}};
    add_ratio(o, reports.first, reports.second);
    section["ratio_on_off"].push_back(o);
    // The 1x cell of the cell sweep is this part's.
    by_cell[{robot, factor_label(1)}] = reports;
  }
  for (const auto& [key, reports] : by_cell) {
    Json o{{"robot", key.first}, {"cell_factor", key.second}};
    add_ratio(o, reports.first, reports.second);
    section["cell_ratio_on_off"].push_back(o);
  }
  evaluation["multires_conditions"] = std::move(section);
}

// ------------------------------------------------------------------------------------------
// The ledger

std::string ratio_text(const Json& o) {
  if (!o.value("latency_ratio_on_off", Json()).is_number()) return "— (n 0)";
  return text(o["latency_ratio_on_off"].get<double>()) + " " +
         cell(o.value("latency_ratio_on_off_ci95", Json())) + ", n " +
         cell(o.value("both_solved", Json()));
}

// The interval of a ratio row, or nothing.
bool interval(const Json& o, double& lo, double& hi) {
  const Json ci = o.value("latency_ratio_on_off_ci95", Json());
  if (!ci.is_array() || ci.size() != 2 || !ci[0].is_number()) return false;
  lo = ci[0].get<double>();
  hi = ci[1].get<double>();
  return true;
}

// A ratio within the paper's range, by its interval.
bool in_paper_range(const Json& o) {
  double lo = 0, hi = 0;
  return interval(o, lo, hi) && lo >= kPaperRatioLo && hi <= kPaperRatioHi;
}

const Json* row_of(const Json& rows, const std::string& robot, const char* field = nullptr,
                   const Json& value = Json()) {
  for (const Json& o : rows) {
    if (o.value("robot", "") != robot) continue;
    if (field && o.value(field, Json()) != value) continue;
    return &o;
  }
  return nullptr;
}

void multires_claim(const Json& s, std::vector<Claim>& out) {
  Claim c{"multi-resolution grid latency (-76%, -46.6% to -98.5%)", "on / off 0.24 (0.015 – 0.534)",
          "", "", "multires-conditions: multires_conditions.ratio_on_off, .cell_ratio_on_off"};
  std::ostringstream ours;
  std::vector<std::string> met, unmet;
  for (const Json& o : s["ratio_on_off"]) {
    ours << (ours.tellp() > 0 ? "; " : "") << o["robot"].get<std::string>() << " " << ratio_text(o);
    (in_paper_range(o) ? met : unmet).push_back(o["robot"].get<std::string>());
  }
  c.ours = ours.str().empty() ? "not run" : ours.str();
  if (s["ratio_on_off"].empty()) {
    c.verdict = "not run";
  } else if (unmet.empty()) {
    c.verdict = reproduced("every robot's interval within 0.015 – 0.534");
  } else {
    // The conditions of the cell sweep under which the ratio falls within the paper's range.
    std::vector<std::string> conditions;
    for (const Json& o : s["cell_ratio_on_off"])
      if (in_paper_range(o))
        conditions.push_back(o["robot"].get<std::string>() + " with the finest cell " +
                             o["cell_factor"].get<std::string>() + " the config's (on / off " +
                             ratio_text(o) + ")");
    if (!conditions.empty()) {
      std::string cond;
      for (const std::string& x : conditions) cond += (cond.empty() ? "" : "; ") + x;
      c.verdict = holds_when(cond);
    } else {
      // The cause: what single resolution probes against multi-resolution, per robot.
      std::ostringstream cause;
      cause << "no robot or finest cell gives an on / off interval within 0.015 – 0.534;";
      for (const std::string& robot : unmet) {
        const Json* off = row_of(s["on_off"], robot, "multi_resolution", false);
        const Json* on = row_of(s["on_off"], robot, "multi_resolution", true);
        if (!off || !on) continue;
        cause << " " << robot << " single resolution probes "
              << cell(off->value("cells_probed_mean", Json())) << " cells per query (p99 "
              << cell(off->value("cells_probed_p99", Json())) << ") against "
              << cell(on->value("cells_probed_mean", Json())) << ", at "
              << cell(off->value("cycles_per_iteration", Json()))
              << " cycles per iteration against " << cell(on->value("cycles_per_iteration", Json()))
              << ";";
      }
      c.verdict = not_reproduced(cause.str());
    }
  }
  out.push_back(c);
}

void worst_claim(const Json& s, std::vector<Claim>& out) {
  Claim c{"worst 7-DOF planning query 465 ms -> 5 ms (multi-resolution)", "465 -> 5 ms (93x)", "",
          "", "multires-conditions: multires_conditions.ratio_on_off, .cell_ratio_on_off (baxter)"};
  const double paper = kPaperWorstOffMs / kPaperWorstOnMs;
  auto reduction = [](const Json& o) {
    return number_or(o.value("worst_task_ms_off", Json()), NAN) /
           number_or(o.value("worst_task_ms_on", Json()), NAN);
  };
  const Json* o = row_of(s["ratio_on_off"], kSevenDof);
  if (!o) {
    c.ours = c.verdict = "not run";
    out.push_back(c);
    return;
  }
  const double x = reduction(*o);
  c.ours = text(number_or(o->value("worst_task_ms_off", Json()), NAN)) + " -> " +
           text(number_or(o->value("worst_task_ms_on", Json()), NAN)) + " ms (" + text(x) +
           "x), baxter 15";
  if (x >= paper / kWorstFactor) {
    c.verdict = reproduced("within a factor " + text(kWorstFactor) + " of 93x");
  } else {
    std::string cond;
    for (const Json& r : s["cell_ratio_on_off"]) {
      if (r.value("robot", "") != kSevenDof) continue;
      const double y = reduction(r);
      if (y >= paper / kWorstFactor)
        cond += (cond.empty() ? "" : "; ") + std::string("the finest cell is ") +
                r["cell_factor"].get<std::string>() + " the config's (" +
                text(number_or(r.value("worst_task_ms_off", Json()), NAN)) + " -> " +
                text(number_or(r.value("worst_task_ms_on", Json()), NAN)) + " ms, " + text(y) +
                "x)";
    }
    c.verdict = !cond.empty()
                    ? holds_when(cond)
                    : not_reproduced("the worst single-resolution task is " + text(x) +
                                     "x the multi-resolution one at every finest cell swept "
                                     "(paper 93x): its misses probe few cells within the "
                                     "explored box");
  }
  out.push_back(c);
}

// A single-resolution (or any) row of `robot` in the cell sweep that meets `ok`, as a condition.
template <class Ok>
std::string cell_condition(const Json& rows, const std::string& robot, bool single, Ok ok,
                           const char* field) {
  std::string cond;
  for (const Json& r : rows) {
    if (r.value("robot", "") != robot) continue;
    if (single && r.value("multi_resolution", Json()) != false) continue;
    if (!ok(number_or(r.value(field, Json()), NAN))) continue;
    cond += (cond.empty() ? "" : "; ") + std::string("the finest cell is ") +
            r["cell_factor"].get<std::string>() + " the config's (" +
            cell(r.value("finest_cell", Json())) + "): " + field + " " +
            cell(r.value(field, Json()));
  }
  return cond;
}

void empty_cell_claim(const Json& s, std::vector<Claim>& out) {
  Claim c{"96% of single-resolution nearest queries land in empty cells (7-DOF)", "96%", "", "",
          "multires-conditions: multires_conditions.on_off, .cell (baxter, off)"};
  const Json* o = row_of(s["on_off"], kSevenDof, "multi_resolution", false);
  if (!o) {
    c.ours = c.verdict = "not run";
    out.push_back(c);
    return;
  }
  const double rate = number_or(o->value("empty_cell_rate", Json()), NAN);
  c.ours = text(100 * rate) + "% of " + cell(o->value("nn_queries", Json())) +
           " queries, baxter 15, single resolution";
  auto ok = [](double x) { return std::abs(x - kPaperEmptyRate) <= kRateTolerance; };
  if (ok(rate)) {
    c.verdict = reproduced("within " + text(100 * kRateTolerance) + " points");
  } else {
    const std::string cond = cell_condition(s["cell"], kSevenDof, true, ok, "empty_cell_rate");
    c.verdict = !cond.empty() ? holds_when(cond)
                              : not_reproduced("at the default finest cell " + text(100 * rate) +
                                               "% of queries miss; the AABB clamp keeps queries "
                                               "inside the explored region");
  }
  out.push_back(c);
}

// The finest cell at which our dense footprint of `robot` would be `kb`: log-log interpolation
// between the two swept cells (multi-resolution on) whose footprints bracket it; NaN if none do.
double cell_for_kb(const Json& s, const std::string& robot, double kb) {
  std::vector<std::pair<double, double>> points;  // (cell, dense KB)
  for (const char* rows : {"on_off", "cell"}) {
    for (const Json& r : s[rows]) {
      if (r.value("robot", "") != robot || r.value("multi_resolution", Json()) != true) continue;
      const double c = number_or(r.value("finest_cell", Json()), NAN);
      const double k = number_or(r.value("memory_kb_dense", Json()), NAN);
      if (c > 0 && k > 0) points.emplace_back(c, k);
    }
  }
  std::sort(points.begin(), points.end());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const auto [c0, k0] = points[i];
    const auto [c1, k1] = points[i + 1];
    if ((kb - k0) * (kb - k1) > 0 || k0 == k1) continue;
    const double t = std::log(kb / k0) / std::log(k1 / k0);
    return c0 * std::pow(c1 / c0, t);
  }
  return std::nan("");
}

void dense_claim(const Json& s, std::vector<Claim>& out) {
  Claim c{"dense grid footprint 84,332 KB (7-DOF, finest cell)", "84,332 KB", "", "",
          "multires-conditions: multires_conditions.on_off, .cell (baxter, memory_kb_dense)"};
  const Json* o = row_of(s["on_off"], kSevenDof, "multi_resolution", true);
  if (!o) {
    c.ours = c.verdict = "not run";
    out.push_back(c);
    return;
  }
  const double kb = number_or(o->value("memory_kb_dense", Json()), NAN);
  c.ours = text(kb) + " KB at the default finest cell " + cell(o->value("finest_cell", Json())) +
           " (node and obstacle grids, every level, stored densely)";
  auto ok = [](double x) { return std::abs(x / kPaperDenseKb - 1) <= kKbTolerance; };
  if (ok(kb)) {
    c.verdict = reproduced("within " + text(100 * kKbTolerance) + "%");
  } else {
    std::string cond = cell_condition(s["cell"], kSevenDof, false, ok, "memory_kb_dense");
    const double at_cell = cell_for_kb(s, kSevenDof, kPaperDenseKb);
    if (cond.empty() && !std::isnan(at_cell))
      cond = "the finest cell is " + text(at_cell) +
             " (log-log between the swept cells whose dense footprints bracket 84,332 KB)";
    c.verdict = !cond.empty()
                    ? holds_when(cond)
                    : not_reproduced("our dense grid is " + text(kb / kPaperDenseKb) +
                                     "x the paper's at the default cell, and no swept cell "
                                     "brackets 84,332 KB");
  }
  out.push_back(c);
}

void claims(const Json& evaluation, std::vector<Claim>& out) {
  const Json empty{{"on_off", Json::array()},
                   {"ratio_on_off", Json::array()},
                   {"cell", Json::array()},
                   {"cell_ratio_on_off", Json::array()},
                   {"level_ratio", Json::array()}};
  const Json& s =
      evaluation.contains("multires_conditions") ? evaluation["multires_conditions"] : empty;
  multires_claim(s, out);
  worst_claim(s, out);
  empty_cell_claim(s, out);
  dense_claim(s, out);
}

std::string markdown(const Json& evaluation) {
  if (!evaluation.contains("multires_conditions")) return "";
  const Json& s = evaluation["multires_conditions"];
  const std::vector<std::string> fields = {"robot",
                                           "setting",
                                           "success_rate",
                                           "latency_ms_mean",
                                           "worst_task_ms",
                                           "cycles_per_iteration",
                                           "empty_cell_rate",
                                           "cells_probed_mean",
                                           "cells_probed_p99",
                                           "cells_probed_max",
                                           "lookup_cycles_mean",
                                           "lookup_cycles_max",
                                           "memory_kb_dense",
                                           "memory_kb_hashed"};
  std::vector<std::string> on_off = fields;
  on_off.insert(on_off.begin() + 2, "multi_resolution");
  std::vector<std::string> by_cell = on_off;
  by_cell.insert(by_cell.begin() + 2, {"cell_factor", "finest_cell"});
  std::ostringstream md;
  md << "## When multi-resolution pays (multires-conditions)\n\n"
     << "Single resolution charges every cell its ring expansion probes. Middle settings; "
        "latency ratio on / off paired per task over the tasks both solved.\n\n"
     << markdown_table(s["on_off"], on_off)
     << markdown_table(s["ratio_on_off"],
                       {"robot", "latency_ratio_on_off", "latency_ratio_on_off_ci95", "both_solved",
                        "worst_task_ms_off", "worst_task_ms_on"})
     << "### The finest cell (against the config's own, 10 x stride)\n\n"
     << markdown_table(s["cell"], by_cell)
     << markdown_table(s["cell_ratio_on_off"],
                       {"robot", "cell_factor", "latency_ratio_on_off", "latency_ratio_on_off_ci95",
                        "both_solved", "worst_task_ms_off", "worst_task_ms_on"})
     << "### The level ratio (multi-resolution on; against the default 2)\n\n"
     << markdown_table(s["level_ratio"],
                       {"robot", "setting", "level_ratio", "latency_ms_mean",
                        "latency_ratio_to_default", "latency_ratio_to_default_ci95", "both_solved",
                        "worst_task_ms", "empty_cell_rate", "cells_probed_mean"});
  return md.str();
}

}  // namespace

EvalStudy multires_conditions_study() {
  return {kName, study_parts, summarize, claims, markdown};
}

}  // namespace scalempa
