#include "top/evaluate/report_fields.h"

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

}  // namespace scalempa
