// The `power` study: the paper's design point on each robot's middle setting (study_power.h).
#include "top/evaluate/study_power.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "top/evaluate/evaluate_study.h"
#include "top/evaluate/evaluate_summary.h"
#include "top/evaluate/markdown_table.h"
#include "top/evaluate/report_fields.h"

namespace scalempa {
namespace {
using Json = nlohmann::ordered_json;

constexpr const char* kDesign = "scalempa-paper";  // configs/arch/scalempa-paper.yaml

// The activity a module's dynamic power follows, named in its reasons: a counted action of the
// module (power.actions) or, for the memories and Tree Refinement (which holds the tree memory),
// its SRAM reads and writes.
struct KeyActivity {
  const char* module;
  const char* action;  // empty: SRAM accesses
  const char* label;
};
constexpr KeyActivity kActivities[] = {
    {"sampling", "samples", "samples"},
    {"neighbor_search", "distance_evals", "distance evaluations"},
    {"collision_check", "sat_tests", "SAT tests"},
    {"tree_refinement", "", "tree-memory accesses"},
    {"multires_hash_grid_memory", "", "SRAM accesses"},
    {"obstacle_hash_grid_memory", "", "SRAM accesses"},
    {"obstacle_obb_memory", "", "SRAM accesses"},
};

const Json* module_of(const Json& list, const std::string& name) {
  if (!list.is_array()) return nullptr;
  for (const Json& m : list)
    if (m.value("name", "") == name) return &m;
  return nullptr;
}

// One module's figures, means over the robots' reports.
struct ModuleMeans {
  double power_mw = 0, dynamic_mw = 0, static_mw = 0;  // static: clock and leakage
  double activity_per_cycle = 0, multiplier_busy = 0;
  double area_mm2 = 0, logic_mm2 = 0, sram_mm2 = 0, sram_kb = 0;
  double multipliers = 0, sequential_bits = 0;
};

std::string pct(double fraction) {
  return num(100 * fraction, 4) + "%";
}

// A count of parts: whole, without an exponent.
std::string whole(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", x);
  return b;
}

// ", N KB of SRAM ..." where the module holds SRAM.
std::string sram_clause(const ModuleMeans& m, const char* what) {
  return m.sram_kb > 0 ? ", " + num(m.sram_kb, 4) + " KB of SRAM" + what : "";
}

std::string signed_pct(double fraction) {
  return (fraction >= 0 ? "+" : "") + num(100 * fraction, 2) + "%";
}

ModuleMeans module_means(const std::string& name, const std::vector<const Json*>& reports) {
  ModuleMeans m;
  const char* action = "";
  for (const KeyActivity& k : kActivities)
    if (name == k.module) action = k.action;
  for (const Json* r : reports) {
    const double cycles = number_or(at(*r, {"summary", "cycles"}), 0);
    const Json* p = module_of((*r)["power"]["modules"], name);
    const Json* a = module_of((*r)["area"]["modules"], name);
    if (!p || !a || cycles <= 0) continue;
    m.power_mw += number_or((*p)["mw"], 0);
    m.dynamic_mw += number_or((*p)["dynamic_mw"], 0);
    m.static_mw += number_or((*p)["clock_mw"], 0) + number_or((*p)["leakage_mw"], 0);
    const Json& ops = (*p)["operations"];
    const double count = *action
                             ? number_or(at((*r)["power"], {"actions", name.c_str(), action}), 0)
                             : number_or(ops.value("sram_reads", Json()), 0) +
                                   number_or(ops.value("sram_writes", Json()), 0);
    m.activity_per_cycle += count / cycles;
    const double multipliers = number_or((*a)["multipliers"], 0);
    if (multipliers > 0)
      m.multiplier_busy += number_or(ops.value("multiplies", Json()), 0) / (cycles * multipliers);
    m.area_mm2 += number_or((*a)["mm2"], 0);
    m.logic_mm2 += number_or((*a)["compute_mm2"], 0);
    m.sram_mm2 += number_or((*a)["buffers_mm2"], 0);
    m.sram_kb += number_or((*a)["sram_kb"], 0);
    m.multipliers += multipliers;
    for (const Json& part : (*a)["parts"]) {
      const std::string primitive = part.value("primitive", "");
      const double c = number_or(part["count"], 0);
      if (primitive == "register_bit" || primitive == "fifo_bit") m.sequential_bits += c;
      if (primitive == "lfsr16") m.sequential_bits += 16 * c;
    }
  }
  const double n = static_cast<double>(reports.size());
  for (double* x :
       {&m.power_mw, &m.dynamic_mw, &m.static_mw, &m.activity_per_cycle, &m.multiplier_busy,
        &m.area_mm2, &m.logic_mm2, &m.sram_mm2, &m.sram_kb, &m.multipliers, &m.sequential_bits})
    *x /= n;
  return m;
}

const char* activity_label(const std::string& name) {
  for (const KeyActivity& k : kActivities)
    if (name == k.module) return k.label;
  return "actions";
}

// The module power that gives it `share` of the total with every other module as measured.
double power_for_share(double share, double module, double total) {
  return share * (total - module) / (1 - share);
}

// Why a module's power share is not the paper's, from its activity and its inventory: the
// module power the paper's share implies, against what its clock and leakage alone draw and what
// its activity draws per counted action.
std::string power_reason(const std::string& name, const ModuleMeans& m, double total_mw,
                         double paper) {
  const double ours = m.power_mw / total_mw;
  const double wanted = power_for_share(paper, m.power_mw, total_mw);
  const double activity_wanted = wanted - m.static_mw;
  const std::string label = activity_label(name);
  std::ostringstream s;
  s << name << " " << pct(ours) << " of power (paper " << pct(paper) << "): ";
  const std::string rate = num(m.activity_per_cycle, 3) + " " + label + " per cycle";
  const std::string busy = m.multipliers > 0
                               ? ", its " + whole(m.multipliers) + " multipliers busy " +
                                     pct(m.multiplier_busy) + " of cycles"
                               : "";
  if (activity_wanted <= 0) {
    s << "its clock and leakage alone, " << num(m.static_mw, 3) << " mW ("
      << whole(m.sequential_bits) << " flip-flop bits clocked every cycle"
      << sram_clause(m, " leaking") << "), are " << pct(m.static_mw / total_mw)
      << " of the design's power; the paper's share leaves it " << num(wanted, 3)
      << " mW, less than that at any activity (ours " << rate << busy << ", "
      << num(m.dynamic_mw, 3) << " mW)";
  } else if (m.dynamic_mw <= 0) {
    s << "it counts no activity; the paper's share needs " << num(activity_wanted, 3)
      << " mW of it beside " << num(m.static_mw, 3) << " mW of clock and leakage";
  } else {
    const double f = activity_wanted / m.dynamic_mw;
    s << "its activity (" << rate << busy << ") draws " << num(m.dynamic_mw, 3) << " mW beside "
      << num(m.static_mw, 3) << " mW of clock and leakage; the paper's share needs "
      << num(activity_wanted, 3) << " mW of activity, " << num(f, 3) << "x ours ("
      << num(m.activity_per_cycle * f, 3) << " " << label << " per cycle"
      << (m.multipliers > 0 ? ", multipliers busy " + pct(m.multiplier_busy * f) : "")
      << (m.multiplier_busy * f > 1 ? ": beyond what its multipliers can do" : "") << ")";
  }
  return s.str();
}

// Why a module's area share is not the paper's, from its inventory.
std::string area_reason(const std::string& name, const ModuleMeans& m, double total_mm2,
                        double paper) {
  const double wanted = power_for_share(paper, m.area_mm2, total_mm2);
  std::ostringstream s;
  s << name << " " << pct(m.area_mm2 / total_mm2) << " of area (paper " << pct(paper)
    << "): " << num(m.area_mm2, 3) << " mm2, " << num(m.logic_mm2, 3) << " of logic ("
    << whole(m.multipliers) << " multipliers, " << whole(m.sequential_bits) << " flip-flop bits)";
  if (m.sram_kb > 0)
    s << " and " << num(m.sram_mm2, 3) << " of SRAM (" << num(m.sram_kb, 4) << " KB)";
  s << "; the paper's share needs " << num(wanted, 3) << " mm2, " << num(wanted / m.area_mm2, 3)
    << "x its inventory";
  return s.str();
}

Json robot_row(const EvalRow& row, const Json& r) {
  return {{"robot", row.robot},
          {"setting", row.setting},
          {"tasks", at(r, {"summary", "tasks"})},
          {"success_rate", at(r, {"summary", "success_rate"})},
          {"cycles", at(r, {"summary", "cycles"})},
          {"area_mm2", at(r, {"area", "total_mm2"})},
          {"sram_kb", at(r, {"area", "sram_kb"})},
          {"power_mw", at(r, {"power", "total_mw"})},
          {"dynamic_mw", at(r, {"power", "dynamic_mw"})},
          {"clock_mw", at(r, {"power", "clock_mw"})},
          {"leakage_mw", at(r, {"power", "leakage_mw"})}};
}

std::vector<EvalPart> power_parts(const std::vector<EvalSetting>& settings,
                                  const std::string& configs) {
  return {zipped_part("power", settings, configs, single_key("architecture", {kDesign}), true)};
}

void power_summarize(const std::string& dir, const std::vector<EvalPart>& parts, Json& e) {
  for (const EvalPart& part : parts)
    if (part.name == "power")
      e["power"] = summarize_power_point(part.rows, part_reports(dir, part));
}

// "0.908 mm2 (+3.1%)".
std::string against_paper(const Json& ours, double paper, const char* unit) {
  return num(number_or(ours, 0), 4) + " " + unit + " (" +
         signed_pct(number_or(ours, 0) / paper - 1) + ")";
}

std::string share_list(const Json& modules, const char* field) {
  std::string out;
  for (const Json& m : modules)
    out += (out.empty() ? "" : ", ") + m["module"].get<std::string>() + " " +
           pct(number_or(m[field], 0));
  return out;
}

void power_claims(const Json& e, std::vector<Claim>& out) {
  const Json s = e.contains("power") ? e["power"] : Json();
  const bool ran = s.is_object() && number_or(s["robots_run"], 0) > 0;
  const std::string evidence =
      "part power (configs/arch/scalempa-paper.yaml on each robot's middle setting); "
      "evaluate.json power";
  Claim totals{"area 0.88 mm², power 89.09 mW, SRAM 202 KB at the paper's design point",
               "0.88 mm², 89.09 mW, 202 KB", "—", "not run", evidence};
  std::string papers, ours;
  for (const PaperModuleShare& p : paper_module_shares()) {
    papers += (papers.empty() ? "" : ", ") + std::string(p.module) + " " + pct(p.power);
  }
  Claim power_shares{"power share per module at the paper's design point", papers, "—", "not run",
                     evidence};
  papers.clear();
  for (const PaperModuleShare& p : paper_module_shares())
    papers += (papers.empty() ? "" : ", ") + std::string(p.module) + " " + pct(p.area);
  Claim area_shares{"area share per module at the paper's design point", papers, "—", "not run",
                    evidence};
  if (ran) {
    std::string robots;
    for (const Json& r : s["robots"])
      if (r["power_mw"].is_number())
        robots += (robots.empty() ? "" : ", ") + r["robot"].get<std::string>() + " " +
                  num(number_or(r["power_mw"], 0), 3);
    totals.ours = against_paper(s["area_mm2"], kPaperAreaMm2, "mm²") + ", " +
                  against_paper(s["power_mw"], kPaperPowerMw, "mW") + " (mean of " + robots +
                  "), " + against_paper(s["sram_kb"], kPaperSramKb, "KB");
    std::string off;
    for (const auto& [key, paper, unit] : {std::tuple{"area_mm2", kPaperAreaMm2, "area"},
                                           {"power_mw", kPaperPowerMw, "power"},
                                           {"sram_kb", kPaperSramKb, "SRAM"}}) {
      const double d = number_or(s[key], 0) / paper - 1;
      if (std::abs(d) > kTotalTolerance)
        off += (off.empty() ? "" : ", ") + std::string(unit) + " " + signed_pct(d);
    }
    totals.verdict = off.empty()
                         ? reproduced(
                               "each within 10%; configs/tech/28nm.yaml is calibrated at this "
                               "point, so this checks the fit, not a prediction")
                         : not_reproduced(off + " beyond 10% of the calibration point");
    for (auto [claim, share, reason] : {std::tuple{&power_shares, "power_share", "power_reason"},
                                        {&area_shares, "area_share", "area_reason"}}) {
      claim->ours = share_list(s["modules"], share);
      std::string reasons;
      for (const Json& m : s["modules"])
        if (m[reason].is_string())
          reasons += (reasons.empty() ? "" : "; ") + m[reason].get<std::string>();
      claim->verdict =
          reasons.empty() ? reproduced("every module within 5 points") : not_reproduced(reasons);
    }
  }
  out.push_back(totals);
  out.push_back(power_shares);
  out.push_back(area_shares);
}

std::string power_markdown(const Json& e) {
  std::ostringstream md;
  md << "## Power and area at the paper's design point\n\n"
     << "configs/arch/scalempa-paper.yaml (the paper's memory sizes, one port per port group) on "
        "each robot's middle setting; the technology table is calibrated at this point "
        "(configs/tech/28nm.yaml).\n\n";
  const Json s = e.contains("power") ? e["power"] : Json();
  if (!s.is_object()) return md.str() + "(not run)\n\n";
  md << markdown_table(s["robots"], {"robot", "setting", "tasks", "area_mm2", "sram_kb", "power_mw",
                                     "dynamic_mw", "clock_mw", "leakage_mw"});
  Json totals = Json::array();
  for (const auto& [what, key, paper] : {std::tuple{"area mm2", "area_mm2", kPaperAreaMm2},
                                         {"power mW (mean)", "power_mw", kPaperPowerMw},
                                         {"SRAM KB", "sram_kb", kPaperSramKb},
                                         {"multipliers", "multipliers", kPaperMultipliers},
                                         {"adders", "adders", kPaperAdders},
                                         {"compute share", "compute_share", kPaperComputeShare}})
    totals.push_back({{"figure", what}, {"ours", s[key]}, {"paper", paper}});
  md << markdown_table(totals, {"figure", "ours", "paper"});
  md << markdown_table(s["modules"], {"module", "area_share", "paper_area_share", "power_mw",
                                      "power_share", "paper_power_share", "activity_per_cycle"});
  for (const Json& m : s["modules"])
    for (const char* reason : {"area_reason", "power_reason"})
      if (m[reason].is_string()) md << "- " << m[reason].get<std::string>() << "\n";
  md << "\n";
  return md.str();
}

}  // namespace

const std::vector<PaperModuleShare>& paper_module_shares() {
  // Sec. V-B, area and power by module (%).
  static const std::vector<PaperModuleShare> shares = {
      {"sampling", 0.0009, 0.0022},
      {"neighbor_search", 0.1432, 0.4895},
      {"collision_check", 0.1842, 0.1740},
      {"tree_refinement", 0.3289, 0.1563},
      {"multires_hash_grid_memory", 0.3106, 0.1575},
      {"obstacle_hash_grid_memory", 0.0232, 0.0130},
      {"obstacle_obb_memory", 0.0091, 0.0075},
  };
  return shares;
}

Json summarize_power_point(const std::vector<EvalRow>& rows, const std::vector<Json>& reports) {
  Json s{{"design", kDesign}, {"robots", Json::array()}};
  std::vector<const Json*> ran;
  for (std::size_t i = 0; i < rows.size() && i < reports.size(); ++i) {
    s["robots"].push_back(robot_row(rows[i], reports[i]));
    if (reports[i].is_object() && at(reports[i], {"power", "total_mw"}).is_number())
      ran.push_back(&reports[i]);
  }
  s["robots_run"] = ran.size();
  if (ran.empty()) return s;
  const double n = static_cast<double>(ran.size());
  double power = 0;
  for (const Json* r : ran) power += number_or(at(*r, {"power", "total_mw"}), 0);
  power /= n;
  // The chip is the same on every robot (built for architecture.max_dof): its area is the first
  // report's.
  const Json& area = (*ran.front())["area"];
  const double area_mm2 = number_or(area["total_mm2"], 0);
  s["area_mm2"] = area_mm2;
  s["power_mw"] = power;
  s["sram_kb"] = area["sram_kb"];
  s["multipliers"] = area["multipliers"];
  s["adders"] = area["adders"];
  s["comparators"] = area["comparators"];
  s["compute_share"] = area["compute_share"];
  s["area_vs_paper"] = area_mm2 / kPaperAreaMm2 - 1;
  s["power_vs_paper"] = power / kPaperPowerMw - 1;
  s["sram_vs_paper"] = number_or(area["sram_kb"], 0) / kPaperSramKb - 1;
  s["within_10pct"] = std::abs(area_mm2 / kPaperAreaMm2 - 1) <= kTotalTolerance &&
                      std::abs(power / kPaperPowerMw - 1) <= kTotalTolerance &&
                      std::abs(number_or(area["sram_kb"], 0) / kPaperSramKb - 1) <= kTotalTolerance;
  s["modules"] = Json::array();
  for (const PaperModuleShare& p : paper_module_shares()) {
    const ModuleMeans m = module_means(p.module, ran);
    const double area_share = m.area_mm2 / area_mm2, power_share = m.power_mw / power;
    Json o{{"module", p.module},
           {"area_mm2", m.area_mm2},
           {"area_share", area_share},
           {"paper_area_share", p.area},
           {"power_mw", m.power_mw},
           {"dynamic_mw", m.dynamic_mw},
           {"clock_and_leakage_mw", m.static_mw},
           {"power_share", power_share},
           {"paper_power_share", p.power},
           {"activity", activity_label(p.module)},
           {"activity_per_cycle", m.activity_per_cycle},
           {"multiplier_busy", m.multipliers > 0 ? Json(m.multiplier_busy) : Json(nullptr)},
           {"flipflop_bits", m.sequential_bits},
           {"sram_kb", m.sram_kb}};
    o["area_reason"] = std::abs(area_share - p.area) > kShareTolerance
                           ? Json(area_reason(p.module, m, area_mm2, p.area))
                           : Json(nullptr);
    o["power_reason"] = std::abs(power_share - p.power) > kShareTolerance
                            ? Json(power_reason(p.module, m, power, p.power))
                            : Json(nullptr);
    s["modules"].push_back(o);
  }
  return s;
}

EvalStudy power_study() {
  return {"power", power_parts, power_summarize, power_claims, power_markdown};
}

}  // namespace scalempa
