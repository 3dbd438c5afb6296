#include "top/evaluate/report_fields.h"

#include <cmath>
#include <cstdio>

#include "models/geometry/sat.h"
#include "models/util/input_error.h"

namespace scalempa {
using Json = nlohmann::ordered_json;

Json at(const Json& j, std::initializer_list<const char*> path) {
  const Json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p->is_number() || p->is_boolean() ? *p : Json(nullptr);
}

const StatTable<PlanStats>& plan_stats() {
  return PlanStats::table();
}

Json stat_at(const Json& r, const StatDecl<PlanStats>& d, const char* field) {
  const Json* p = r.is_object() && r.contains("stats") ? &r["stats"] : nullptr;
  std::vector<std::string> path = d.path();
  if (field) path.push_back(field);
  for (const std::string& k : path) {
    if (!p || !p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p->is_number() || p->is_boolean() ? *p : Json(nullptr);
}

double number_or(const Json& j, double otherwise) {
  return j.is_number() ? j.get<double>() : otherwise;
}

int dof_of(const Json& report) {
  if (!report.is_object() || !report.contains("config")) return 0;
  const Json& robot = report["config"]["robot"];
  if (robot.value("kind", "") == "drone") return 3;
  return robot.contains("joints") ? static_cast<int>(robot["joints"].size()) : 0;
}

Json work_count(const Json& report) {
  const Json distances = stat_at(report, plan_stats().of(&PlanStats::distance_evals));
  const Json sats = stat_at(report, plan_stats().of(&PlanStats::sat_tests));
  if (!distances.is_number() || !sats.is_number()) return nullptr;
  return sats.get<double>() * sat_full_op_count().multiplies +
         distances.get<double>() * dof_of(report);
}

Json task_mean(const Json& report, const char* field) {
  if (!report.is_object() || !report.contains("tasks")) return nullptr;
  double sum = 0;
  int n = 0;
  for (const Json& t : report["tasks"]) {
    if (t.contains(field) && t[field].is_number()) {
      sum += t[field].get<double>();
      ++n;
    }
  }
  return n > 0 ? Json(sum / n) : Json(nullptr);
}

Json ratio(const Json& a, const Json& b) {
  if (!a.is_number() || !b.is_number() || b.get<double>() == 0) return nullptr;
  return a.get<double>() / b.get<double>();
}

std::optional<ReportComparison> paired(const Json& a, const Json& b) {
  if (!a.is_object() || !b.is_object()) return std::nullopt;
  try {
    return compare_reports(a, b, "A", "B");
  } catch (const InputError&) {
    return std::nullopt;
  }
}

Json geomean(const std::optional<ReportComparison>& c, const char* measure, double scale) {
  if (!c || !c->has(measure) || !c->ratio(measure).geomean) return nullptr;
  return *c->ratio(measure).geomean * scale;
}

Json ci95(const std::optional<ReportComparison>& c, const char* measure, double scale) {
  if (!c || !c->has(measure) || !c->ratio(measure).ci95) return nullptr;
  return Json::array({c->ratio(measure).ci95->lo * scale, c->ratio(measure).ci95->hi * scale});
}

Json both_solved(const std::optional<ReportComparison>& c) {
  return c ? Json(c->both_solved) : Json(nullptr);
}

PairedRatio pooled_ratio(const std::vector<ReportPair>& pairs, const std::string& measure,
                         const std::string& measure_b, bool per_iteration) {
  const std::string& mb = measure_b.empty() ? measure : measure_b;
  // The task's value of `m`, per iteration when asked; NaN when it has none.
  auto value = [per_iteration](const Json& t, const std::string& m) -> double {
    if (!t.contains(m) || !t[m].is_number()) return NAN;
    const double v = t[m].get<double>();
    if (!per_iteration) return v;
    const double it = t.value("iterations", 0.0);
    return it > 0 ? v / it : NAN;
  };
  std::vector<double> a, b;
  for (const auto& [ra, rb] : pairs) {
    if (!paired(ra, rb)) continue;  // not run, or not the same tasks
    const Json& ta = ra["tasks"];
    const Json& tb = rb["tasks"];
    for (std::size_t i = 0; i < ta.size() && i < tb.size(); ++i) {
      if (!ta[i].value("success", false) || !tb[i].value("success", false)) continue;
      const double x = value(ta[i], measure), y = value(tb[i], mb);
      if (std::isnan(x) || std::isnan(y)) continue;
      a.push_back(x);
      b.push_back(y);
    }
  }
  return paired_ratio(a, b);
}

std::string ratio_claim_text(const PairedRatio& r, const std::string& unit) {
  if (!r.geomean) return "not run";
  char text[128];
  if (r.ci95)
    std::snprintf(text, sizeof text, "%.3g%s [%.3g, %.3g], n %d", *r.geomean, unit.c_str(),
                  r.ci95->lo, r.ci95->hi, r.n);
  else
    std::snprintf(text, sizeof text, "%.3g%s, n %d", *r.geomean, unit.c_str(), r.n);
  return text;
}

}  // namespace scalempa
