#include "top/evaluate/evaluate_summary.h"

#include <filesystem>
#include <map>
#include <optional>

#include "models/planning/plan_stats.h"
#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "top/evaluate/evaluate_pooled.h"
#include "top/evaluate/evaluate_study.h"
#include "top/evaluate/path_modules.h"
#include "top/evaluate/report_fields.h"
#include "top/report/report_compare.h"
#include "top/sweep/sweep_dir.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json base_row(const EvalRow& row) {
  return Json{{"robot", row.robot}, {"setting", row.setting}};
}

Json accelerator_row(const EvalRow& row, const Json& r) {
  Json o = base_row(row);
  o["success_rate"] = at(r, {"summary", "success_rate"});
  o["latency_ms_mean"] = at(r, {"summary", "latency_ms", "mean"});
  o["latency_ms_p99"] = at(r, {"summary", "latency_ms", "p99"});
  o["batch_latency_ms_p99"] = at(r, {"summary", "batch_latency_ms", "p99"});
  o["iterations_mean"] = at(r, {"summary", "iterations_mean"});
  o["first_solution_iteration_mean"] = task_mean(r, "first_solution_iteration");
  o["cycles_mean"] = task_mean(r, "cycles");
  o["energy_per_plan_uj"] = at(r, {"power", "energy_uj_per_plan"});
  o["area_mm2"] = at(r, {"area", "total_mm2"});
  o["power_mw"] = at(r, {"power", "total_mw"});
  o["schedule_efficiency"] = at(r, {"bounds", "schedule_efficiency"});
  o["grid_hit_rate"] = stat_at(r, plan_stats().at("grid_hit_rate"));
  o["visited_cells_mean"] = stat_at(r, plan_stats().of(&PlanStats::visited_cells), "mean");
  o["probe_depth_p50"] = stat_at(r, plan_stats().of(&PlanStats::probe_depth), "p50");
  o["probe_depth_p90"] = stat_at(r, plan_stats().of(&PlanStats::probe_depth), "p90");
  o["probe_depth_p99"] = stat_at(r, plan_stats().of(&PlanStats::probe_depth), "p99");
  o["load_factor"] = stat_at(r, plan_stats().of(&PlanStats::load_factor));
  o["memory_kb_hashed"] = stat_at(r, plan_stats().of(&PlanStats::memory_kb_hashed));
  o["memory_kb_dense"] = stat_at(r, plan_stats().of(&PlanStats::memory_kb_dense));
  o["sat_candidates_per_obb"] =
      stat_at(r, plan_stats().of(&PlanStats::sat_candidates_per_obb), "mean");
  o["rewire_rate"] = stat_at(r, plan_stats().at("rewire_rate"));
  return o;
}

Json cpu_row(const EvalRow& row, const std::string& planner, const Json& r) {
  Json o = base_row(row);
  o["planner"] = planner;
  o["success_rate"] = at(r, {"summary", "success_rate"});
  o["wall_ms_mean"] = at(r, {"summary", "wall_ms", "mean"});
  o["path_cost_mean"] = at(r, {"summary", "path_cost"});
  o["iterations_mean"] = at(r, {"summary", "iterations_mean"});
  const Json iterations = stat_at(r, plan_stats().of(&PlanStats::iterations));
  const Json distances = stat_at(r, plan_stats().of(&PlanStats::distance_evals));
  const Json sats = stat_at(r, plan_stats().of(&PlanStats::sat_tests));
  o["distance_evals_per_iteration"] = ratio(distances, iterations);
  o["sat_tests_per_iteration"] = ratio(sats, iterations);
  o["work_per_iteration"] = ratio(work_count(r), iterations);
  return o;
}

// A prior accelerator's row: the accelerator's figures for its design, with the design's name and
// multipliers (ScaleMPA's advantage over it is filled in by add_prior_ratios once every part is
// read).
Json prior_row(const EvalRow& row, const std::string& design, const Json& r) {
  Json o = accelerator_row(row, r);
  o["design"] = design;
  o["multipliers"] = at(r, {"area", "multipliers"});
  return o;
}

// ScaleMPA over each prior row of the same setting, paired over the tasks both solved: speed-up
// (the prior design's latency over ScaleMPA's, per task), area efficiency (plans/s/mm^2: the
// latency ratio times the area ratio), energy efficiency (plans/J: the per-task energy ratio),
// each with its 95% interval and null where either side did not run; and the speed-up per
// iteration, which leaves out that the designs draw different sample streams (MOPED one sample
// per iteration) and so plan for different numbers of iterations.
void add_prior_ratios(Json& e, const std::map<SettingKey, Json>& scalempa,
                      const std::map<SettingKey, Json>& prior_reports) {
  for (Json& p : e["prior"]) {
    Json s = nullptr;
    for (const Json& a : e["accelerator"])
      if (a["robot"] == p["robot"] && a["setting"] == p["setting"]) s = a;
    const SettingKey key{p["robot"].get<std::string>(), p["setting"].get<std::string>()};
    const auto it = scalempa.find(key);
    const auto pr =
        prior_reports.find({key.first + "/" + p["design"].get<std::string>(), key.second});
    const std::optional<ReportComparison> c = it != scalempa.end() && pr != prior_reports.end()
                                                  ? paired(it->second, pr->second)
                                                  : std::nullopt;
    p["both_solved"] = both_solved(c);
    p["speedup"] = geomean(c, "latency_ms");
    p["speedup_ci95"] = ci95(c, "latency_ms");
    p["speedup_per_iteration"] = geomean(c, "latency_ms_per_iteration");
    p["speedup_per_iteration_ci95"] = ci95(c, "latency_ms_per_iteration");
    p["scalempa_sat_candidates_per_obb"] =
        s.is_object() ? s["sat_candidates_per_obb"] : Json(nullptr);
    const Json area = s.is_object() ? s["area_mm2"] : Json(nullptr);
    const double area_ratio = p["area_mm2"].is_number() && area.is_number() && area > 0
                                  ? p["area_mm2"].get<double>() / area.get<double>()
                                  : 0;
    p["area_efficiency_ratio"] = area_ratio > 0 ? geomean(c, "latency_ms", area_ratio) : nullptr;
    p["area_efficiency_ratio_ci95"] = area_ratio > 0 ? ci95(c, "latency_ms", area_ratio) : nullptr;
    p["energy_efficiency_ratio"] = geomean(c, "energy_uj");
    p["energy_efficiency_ratio_ci95"] = ci95(c, "energy_uj");
  }
}

// Each CPU row against the same setting's accelerator and CPU tree planner, paired over the tasks
// both solved: the accelerator's speed-up over this planner (this planner's wall time over the
// accelerator's latency, per task), this planner's speed-up over the tree planner (the tree's
// wall time over this one's) and its path cost against the tree's, each with its 95% interval.
void add_cpu_ratios(Json& e, const std::map<SettingKey, Json>& scalempa,
                    const std::map<SettingKey, Json>& cpu) {
  for (Json& o : e["cpu"]) {
    const std::string robot = o["robot"].get<std::string>(),
                      setting = o["setting"].get<std::string>();
    const auto self = cpu.find({robot + "/" + o["planner"].get<std::string>(), setting});
    const auto acc = scalempa.find({robot, setting});
    const auto tree = cpu.find({robot + "/tree", setting});
    const Json none = nullptr;
    const Json& me = self != cpu.end() ? self->second : none;
    const auto over = paired(acc != scalempa.end() ? acc->second : none, me);
    o["accelerator_speedup"] = geomean(over, "time_ms");
    o["accelerator_speedup_ci95"] = ci95(over, "time_ms");
    o["accelerator_both_solved"] = both_solved(over);
    const auto vs_tree = paired(me, tree != cpu.end() ? tree->second : none);
    o["speedup_over_tree"] = geomean(vs_tree, "wall_ms");
    o["speedup_over_tree_ci95"] = ci95(vs_tree, "wall_ms");
    const auto cost = paired(tree != cpu.end() ? tree->second : none, me);
    o["path_cost_vs_tree"] = geomean(cost, "path_cost");
    o["path_cost_vs_tree_ci95"] = ci95(cost, "path_cost");
    o["tree_both_solved"] = both_solved(cost);
  }
}

}  // namespace

std::vector<Json> part_reports(const std::string& dir, const EvalPart& part) {
  const std::string folder = (fs::path(dir) / part.name).string();
  std::vector<Json> out(part.rows.size());
  if (!fs::exists(fs::path(folder) / "sweep.json")) return out;
  const Json sweep = read_sweep_json(folder);
  for (const Json& p : sweep["points"]) {
    const std::size_t i = p["index"].get<std::size_t>();
    const std::string pd = point_dir(folder, p["key"].get<std::string>());
    if (i < out.size() && point_complete(pd))
      out[i] = Json::parse(read_json_file(point_report(pd)));
  }
  return out;
}

Json summarize_evaluation(const std::string& dir, const std::vector<EvalSetting>& settings,
                          const std::vector<EvalPart>& parts, int tasks_per_setting) {
  Json e;
  e["format"] = "scalempa-evaluate";
  e["version"] = 1;
  e["tasks_per_setting"] = tasks_per_setting;
  Json set = Json::array();
  for (const EvalSetting& s : settings) {
    Json row{{"robot", s.robot},
             {"setting", s.label},
             {"workspace", s.workspace},
             {"obstacles", s.obstacles},
             {"tasks_file", fs::relative(s.tasks_file, dir).string()},
             {"kept", nullptr},
             {"draws", nullptr}};
    if (fs::exists(s.tasks_file)) {
      // A kept task keeps its draw's id, so the last id tells the draws it took.
      const Json tasks = Json::parse(read_json_file(s.tasks_file));
      row["kept"] = tasks["tasks"].size();
      if (!tasks["tasks"].empty()) row["draws"] = tasks["tasks"].back()["id"].get<int>() + 1;
    }
    set.push_back(row);
  }
  e["settings"] = set;
  for (const char* key : {"accelerator", "prior", "cpu", "ablation", "multires", "dse_parallelism",
                          "dse_memory", "dse_levels"})
    e[key] = Json::array();
  e["breakdown"] = Json::object();

  std::map<SettingKey, Json> scalempa, prior;             // prior: by ("robot/design", setting)
  std::map<SettingKey, Json> cpu;                         // by ("robot/planner", setting)
  std::map<std::string, Json> ablation_baseline;          // by robot
  std::map<SettingKey, Json> ablation;                    // by (robot, config)
  std::map<SettingKey, Json> multires;                    // by (robot, "true"/"false")
  std::map<std::string, std::map<SettingKey, Json>> dse;  // by part, then (robot, value)
  for (const EvalPart& part : parts) {
    if (!part.study.empty()) continue;  // a study gathers its own parts, below
    const std::vector<Json> reports = part_reports(dir, part);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      const EvalRow& row = part.rows[i];
      const Json& r = reports[i];
      const Json latency = at(r, {"summary", "latency_ms", "mean"});
      if (part.name == "accelerator") {
        e["accelerator"].push_back(accelerator_row(row, r));
        scalempa[{row.robot, row.setting}] = r;
        // The breakdown of the default design, on the drone's middle setting if it ran.
        const bool first = e["breakdown"].empty();
        if (r.is_object() && (first || (row.robot == "drone" && row.setting == "160/40"))) {
          Json area = Json::object(), power = Json::object();
          for (const Json& m : r["area"]["modules"]) area[m["name"].get<std::string>()] = m["mm2"];
          for (const Json& m : r["power"]["modules"]) power[m["name"].get<std::string>()] = m["mw"];
          e["breakdown"] = Json{{"robot", row.robot},
                                {"setting", row.setting},
                                {"area_mm2", area},
                                {"power_mw", power},
                                {"compute_share", at(r, {"area", "compute_share"})},
                                {"buffers_share", at(r, {"area", "buffers_share"})},
                                {"multipliers", at(r, {"area", "multipliers"})},
                                {"adders", at(r, {"area", "adders"})},
                                {"sram_kb", at(r, {"area", "sram_kb"})}};
        }
      } else if (part.name == "moped" || part.name == "racod") {
        e["prior"].push_back(prior_row(row, part.name, r));
        prior[{row.robot + "/" + part.name, row.setting}] = r;
      } else if (part.name.rfind("cpu-", 0) == 0) {
        e["cpu"].push_back(cpu_row(row, part.name.substr(4), r));
        cpu[{row.robot + "/" + part.name.substr(4), row.setting}] = r;
      } else if (part.name == "ablation") {
        // The speed-up over the baseline: the baseline's latency over this one's, per task.
        if (row.value == "baseline") ablation_baseline[row.robot] = r;
        ablation[{row.robot, row.value}] = r;
        const auto it = ablation_baseline.find(row.robot);
        const auto c = it != ablation_baseline.end() ? paired(r, it->second) : std::nullopt;
        Json o = base_row(row);
        o["config"] = row.value;
        o["latency_ms_mean"] = latency;
        o["speedup"] = geomean(c, "latency_ms");
        o["speedup_ci95"] = ci95(c, "latency_ms");
        o["both_solved"] = both_solved(c);
        // What the speed-up is made of: cycles per iteration and iterations (baseline over this),
        // and where this design's critical path lies, by module.
        o["speedup_per_iteration"] = geomean(c, "cycles_per_iteration");
        o["speedup_per_iteration_ci95"] = ci95(c, "cycles_per_iteration");
        o["iterations_ratio"] = geomean(c, "iterations");
        o["iterations_ratio_ci95"] = ci95(c, "iterations");
        o["path_shares"] = path_shares_by_module(r);
        e["ablation"].push_back(o);
      } else if (part.name == "multires") {
        Json o = base_row(row);
        o["multi_resolution"] = row.value == "true";
        o["latency_ms_mean"] = latency;
        multires[{row.robot, row.value}] = r;
        o["grid_hit_rate"] = stat_at(r, plan_stats().at("grid_hit_rate"));
        o["visited_cells_mean"] = stat_at(r, plan_stats().of(&PlanStats::visited_cells), "mean");
        e["multires"].push_back(o);
      }
      if (part.name.rfind("dse-", 0) == 0) dse[part.name][{row.robot, row.value}] = r;
      if (part.name == "dse-parallelism") {
        Json o = base_row(row);
        o["parallelism"] = std::stoi(row.value);
        o["latency_ms_mean"] = latency;
        o["area_mm2"] = at(r, {"area", "total_mm2"});
        o["power_mw"] = at(r, {"power", "total_mw"});
        o["energy_per_plan_uj"] = at(r, {"power", "energy_uj_per_plan"});
        o["cycles_per_iteration"] =
            ratio(task_mean(r, "cycles"), at(r, {"summary", "iterations_mean"}));
        e["dse_parallelism"].push_back(o);
      } else if (part.name == "dse-memory") {
        Json o = base_row(row);
        o["entries"] = std::stoi(row.value);
        o["memory_kb"] = stat_at(r, plan_stats().of(&PlanStats::memory_kb_hashed));
        o["probe_depth_mean"] = stat_at(r, plan_stats().of(&PlanStats::probe_depth), "mean");
        o["probe_depth_p99"] = stat_at(r, plan_stats().of(&PlanStats::probe_depth), "p99");
        o["load_factor"] = stat_at(r, plan_stats().of(&PlanStats::load_factor));
        o["latency_ms_mean"] = latency;
        o["area_mm2"] = at(r, {"area", "total_mm2"});
        e["dse_memory"].push_back(o);
      } else if (part.name == "dse-levels") {
        Json o = base_row(row);
        o["levels"] = std::stoi(row.value);
        o["latency_ms_mean"] = latency;
        e["dse_levels"].push_back(o);
      }
    }
  }
  add_prior_ratios(e, scalempa, prior);
  add_cpu_ratios(e, scalempa, cpu);
  // Multi-resolution on against off, per task: the latency ratio on / off.
  for (Json& o : e["multires"]) {
    if (o["multi_resolution"] != true) continue;
    const std::string robot = o["robot"].get<std::string>();
    const auto on = multires.find({robot, "true"}), off = multires.find({robot, "false"});
    const auto c = on != multires.end() && off != multires.end() ? paired(off->second, on->second)
                                                                 : std::nullopt;
    o["latency_ratio_to_off"] = geomean(c, "latency_ms");
    o["latency_ratio_to_off_ci95"] = ci95(c, "latency_ms");
    o["both_solved"] = both_solved(c);
  }
  add_pooled_ratios(e, {scalempa, prior, cpu, ablation, multires});
  // Each design-space point against its robot's reference point (the paper's choice, or the
  // smallest memory), paired per task: this point's energy and latency over the reference's.
  struct Reference {
    const char *part, *section, *field, *value;
  };
  constexpr Reference references[] = {{"dse-parallelism", "dse_parallelism", "parallelism", "2"},
                                      {"dse-levels", "dse_levels", "levels", "3"},
                                      {"dse-memory", "dse_memory", "entries", "256"}};
  for (const Reference& ref : references) {
    const auto& reports = dse[ref.part];
    for (Json& o : e[ref.section]) {
      const std::string robot = o["robot"].get<std::string>();
      const auto self = reports.find({robot, o[ref.field].dump()});
      const auto base = reports.find({robot, ref.value});
      const auto c = self != reports.end() && base != reports.end()
                         ? paired(base->second, self->second)
                         : std::nullopt;
      o["reference"] = std::stoi(ref.value);
      o["energy_ratio_to_reference"] = geomean(c, "energy_uj");
      o["energy_ratio_to_reference_ci95"] = ci95(c, "energy_uj");
      o["latency_ratio_to_reference"] = geomean(c, "latency_ms");
      o["latency_ratio_to_reference_ci95"] = ci95(c, "latency_ms");
      o["both_solved"] = both_solved(c);
    }
  }
  // The studies read the sections above (the default design's rows among them).
  for (const EvalStudy& study : evaluation_studies()) {
    std::vector<EvalPart> own;
    for (const EvalPart& part : parts)
      if (part.study == study.name) own.push_back(part);
    if (!own.empty()) study.summarize(dir, own, e);
  }
  return e;
}

}  // namespace scalempa
