// The study `moped-conditions`: under which conditions ScaleMPA is 4.7-44.4x faster than MOPED
// (the paper, Sec. V). The MOPED-like design (configs/arch/moped.yaml) is run with exact against
// approximate nearest search (neighbor_search.mbr_tree.nn_leaves 0 / 2) and with its records on
// chip against off chip behind a cache (the Exploration Tree Memory with cache and backing:
// plumbing/ported_memory.h) of a few sizes, backing latencies and bandwidths; ScaleMPA's default
// design runs on the same tasks in the same part, so every speed-up is paired per task. Parts:
//   moped-conditions       each condition on drone 160/40 and 640/160 and each arm's middle
//                          setting (the settings where the tree grows large enough to matter)
//   moped-conditions-tree  drone 160/40 at planner.termination budget, 1,000 to 16,000 samples
//                          (trees to ~16,000 nodes, a 65,536-node tree memory), for the
//                          conditions that matter most, as the tree grows
// The ledger row "speed-up over MOPED (4.7-44.4x)" holds when some measured condition's interval
// lies at or above 4.7x, and names the conditions; else it is not reproduced, with the largest
// measured speed-up as the cause. A row where either design's tasks ended with a memory full is
// no evidence either way (its latency is not that of the samples asked for).
#include <algorithm>
#include <map>
#include <sstream>

#include "top/evaluate/evaluate_study.h"
#include "top/evaluate/evaluate_summary.h"
#include "top/evaluate/markdown_table.h"
#include "top/evaluate/report_fields.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kMain = "moped-conditions";
constexpr const char* kTree = "moped-conditions-tree";
constexpr const char* kReference = "scalempa";
constexpr double kPaperLow = 4.7;

// One design condition: the design and its tree memory.
struct Condition {
  const char* name;
  const char* architecture;
  int nn_leaves;  // 0: exact nearest search
  int cache_kb;   // 0: records on chip
  int latency;    // backing latency (cycles)
  int bytes_per_cycle;
};

// ScaleMPA first (the reference), then MOPED-like: exact and approximate on chip, and off chip
// behind caches of 8 and 32 KB (4-way, 64-byte lines) with DRAM-like 100 and 400 cycles (200 ns
// and 800 ns at 500 MHz) and 8 or 2 bytes per cycle (4 and 1 GB/s).
const std::vector<Condition>& conditions() {
  static const std::vector<Condition> c = {
      {kReference, "scalempa", 0, 0, 0, 0},
      {"exact/on-chip", "moped", 0, 0, 0, 0},
      {"approx/on-chip", "moped", 2, 0, 0, 0},
      {"exact/8KB/100cy/8Bpc", "moped", 0, 8, 100, 8},
      {"approx/8KB/100cy/8Bpc", "moped", 2, 8, 100, 8},
      {"approx/32KB/100cy/8Bpc", "moped", 2, 32, 100, 8},
      {"approx/8KB/400cy/8Bpc", "moped", 2, 8, 400, 8},
      {"exact/8KB/400cy/8Bpc", "moped", 0, 8, 400, 8},
      {"approx/8KB/100cy/2Bpc", "moped", 2, 8, 100, 2},
  };
  return c;
}

// The tree-size part's conditions: the reference, MOPED as configured, exact on chip, and the
// default off-chip point.
bool in_tree_part(const Condition& c) {
  const std::string n = c.name;
  return n == kReference || n == "approx/on-chip" || n == "exact/on-chip" ||
         n == "approx/8KB/100cy/8Bpc";
}

const std::vector<std::string>& tree_budgets() {
  static const std::vector<std::string> b = {"1000", "4000", "16000"};
  return b;
}

const std::vector<std::string> kConditionKeys = {
    "architecture",
    "architecture.neighbor_search.mbr_tree.nn_leaves",
    "architecture.memories.exploration_tree.cache.kb",
    "architecture.memories.exploration_tree.backing.latency",
    "architecture.memories.exploration_tree.backing.bytes_per_cycle",
};

std::vector<std::string> condition_values(const Condition& c) {
  return {c.architecture, std::to_string(c.nn_leaves), std::to_string(c.cache_kb),
          std::to_string(c.latency), std::to_string(c.bytes_per_cycle)};
}

bool large_tree_setting(const EvalSetting& s) {
  if (s.robot == "drone") return s.label == "160/40" || s.label == "640/160";
  return s.middle;
}

std::vector<EvalPart> parts(const std::vector<EvalSetting>& settings, const std::string& configs) {
  std::vector<EvalSetting> large;
  for (const EvalSetting& s : settings)
    if (large_tree_setting(s)) large.push_back(s);
  std::vector<EvalPart> out;
  if (!large.empty()) {
    StudiedValues v;
    v.keys = kConditionKeys;
    for (const Condition& c : conditions()) {
      v.values.push_back(condition_values(c));
      v.names.push_back(c.name);
    }
    out.push_back(zipped_part(kMain, large, configs, v, false));
  }
  std::vector<EvalSetting> drone;
  for (const EvalSetting& s : settings)
    if (s.robot == "drone" && s.middle) drone.push_back(s);
  if (!drone.empty()) {
    StudiedValues v;
    v.keys = kConditionKeys;
    // Memories that hold the largest tree: 65,536 nodes in the tree memory, and ScaleMPA's
    // node grid four times its default (a 16,000-sample tree fills the default's at ~6,900
    // nodes, which would end its tasks `memory_full`, early and cheap).
    for (const char* k : {"planner.termination", "planner.max_iterations",
                          "architecture.memories.exploration_tree.nodes",
                          "architecture.memories.multires_hash_grid.entries",
                          "architecture.memories.multires_hash_grid.linked_chunks"})
      v.keys.emplace_back(k);
    for (const std::string& budget : tree_budgets()) {
      for (const Condition& c : conditions()) {
        if (!in_tree_part(c)) continue;
        std::vector<std::string> values = condition_values(c);
        for (const char* x : {"budget", budget.c_str(), "65536", "4096", "4096"})
          values.emplace_back(x);
        v.values.push_back(values);
        v.names.push_back(std::string(c.name) + "@" + budget);
      }
    }
    out.push_back(zipped_part(kTree, drone, configs, v, false));
  }
  return out;
}

// The condition and the budget of a row label ("approx/on-chip@4000").
std::pair<std::string, std::string> split_label(const std::string& value) {
  const auto at_sign = value.find('@');
  if (at_sign == std::string::npos) return {value, ""};
  return {value.substr(0, at_sign), value.substr(at_sign + 1)};
}

// The solved tasks of a run report that ended because a memory was full (a path found, then
// the tree stopped growing: their latency is not that of the samples asked for), or null. A
// task that filled a memory before any path is unsolved, and the pairing leaves it out.
Json memory_full_tasks(const Json& r) {
  if (!r.is_object() || !r.contains("tasks")) return nullptr;
  int n = 0;
  for (const Json& t : r["tasks"])
    n += t.value("termination", "") == "memory_full" && t.value("success", false);
  return n;
}

// The Exploration Tree Memory's cache statistics of a run report, or nulls.
Json tree_cache(const Json& r) {
  if (!r.is_object() || !r.contains("memories")) return nullptr;
  for (const Json& m : r["memories"]) {
    const std::string name = m.value("name", "");
    if (name.find("exploration_tree_memory") == std::string::npos) continue;
    if (!m.contains("cache")) return nullptr;
    return m["cache"];
  }
  return nullptr;
}

void summarize(const std::string& dir, const std::vector<EvalPart>& ps, Json& evaluation) {
  Json rows = Json::array();
  for (const EvalPart& part : ps) {
    const std::vector<Json> reports = part_reports(dir, part);
    // The reference of each setting (and budget): ScaleMPA's point of the same part.
    std::map<std::pair<std::string, std::string>, Json> reference;
    for (std::size_t i = 0; i < reports.size(); ++i) {
      const auto [condition, budget] = split_label(part.rows[i].value);
      if (condition == kReference)
        reference[{part.rows[i].robot + " " + part.rows[i].setting, budget}] = reports[i];
    }
    for (std::size_t i = 0; i < reports.size(); ++i) {
      const EvalRow& row = part.rows[i];
      const Json& r = reports[i];
      const auto [condition, budget] = split_label(row.value);
      const auto ref = reference.find({row.robot + " " + row.setting, budget});
      const bool self = condition == kReference;
      const auto c = !self && ref != reference.end() ? paired(ref->second, r) : std::nullopt;
      Json o = Json::object();
      o["part"] = part.name;
      o["robot"] = row.robot;
      o["setting"] = row.setting;
      o["condition"] = condition;
      o["budget"] = budget.empty() ? Json(nullptr) : Json(std::stoi(budget));
      o["success_rate"] = at(r, {"summary", "success_rate"});
      o["latency_ms_mean"] = at(r, {"summary", "latency_ms", "mean"});
      o["iterations_mean"] = at(r, {"summary", "iterations_mean"});
      o["nodes_mean"] = task_mean(r, "nodes");
      // Both designs' solved tasks that ended with a memory full: a row with any is no evidence.
      const Json full = memory_full_tasks(r);
      const Json ref_full = ref != reference.end() ? memory_full_tasks(ref->second) : Json(nullptr);
      o["memory_full_tasks"] = full.is_number() && ref_full.is_number()
                                   ? Json(full.get<int>() + (self ? 0 : ref_full.get<int>()))
                                   : Json(nullptr);
      o["cycles_per_iteration"] =
          ratio(task_mean(r, "cycles"), at(r, {"summary", "iterations_mean"}));
      o["speedup"] = self ? Json(nullptr) : geomean(c, "latency_ms");
      o["speedup_ci95"] = self ? Json(nullptr) : ci95(c, "latency_ms");
      o["speedup_per_iteration"] = self ? Json(nullptr) : geomean(c, "latency_ms_per_iteration");
      o["both_solved"] = self ? Json(nullptr) : both_solved(c);
      o["energy_efficiency_ratio"] = self ? Json(nullptr) : geomean(c, "energy_uj");
      o["energy_efficiency_ratio_ci95"] = self ? Json(nullptr) : ci95(c, "energy_uj");
      const Json cache = tree_cache(r);
      o["tree_hit_rate"] = cache.is_object() ? cache["hit_rate"] : Json(nullptr);
      o["backing_mb"] =
          cache.is_object() ? Json(cache["backing_bytes"].get<double>() / 1e6) : Json(nullptr);
      o["area_mm2"] = at(r, {"area", "total_mm2"});
      o["sram_kb"] = at(r, {"area", "sram_kb"});
      o["energy_per_plan_uj"] = at(r, {"power", "energy_uj_per_plan"});
      rows.push_back(o);
    }
  }
  evaluation["moped_conditions"] = rows;
}

std::string describe(const Json& row) {
  std::ostringstream o;
  o << "MOPED-like " << row["condition"].get<std::string>();
  if (row["budget"].is_number()) o << ", " << row["budget"].get<int>() << "-sample budget";
  o << " on " << row["robot"].get<std::string>() << " " << row["setting"].get<std::string>() << ": "
    << cell(row["speedup"]) << "x " << cell(row["speedup_ci95"]) << ", n "
    << cell(row["both_solved"]);
  return o.str();
}

double low_end(const Json& row) {
  const Json& ci = row["speedup_ci95"];
  return ci.is_array() && ci.size() == 2 && ci[0].is_number() ? ci[0].get<double>() : 0.0;
}

void claims(const Json& evaluation, std::vector<Claim>& out) {
  Claim c;
  c.claim = "speed-up over MOPED (4.7-44.4x)";
  c.paper = "4.7 – 44.4x";
  c.evidence = "parts moped-conditions, moped-conditions-tree; evaluate.json moped_conditions";
  const Json rows =
      evaluation.contains("moped_conditions") ? evaluation["moped_conditions"] : Json::array();
  std::vector<const Json*> measured, holding;
  const Json* as_configured = nullptr;
  for (const Json& r : rows) {
    if (!r["speedup"].is_number() || r["memory_full_tasks"] != 0) continue;
    measured.push_back(&r);
    if (low_end(r) >= kPaperLow) holding.push_back(&r);
    if (r["condition"] == "approx/on-chip" && r["budget"].is_null() &&
        (!as_configured || (r["robot"] == "drone" && r["setting"] == "160/40")))
      as_configured = &r;
  }
  if (measured.empty()) {
    c.ours = "—";
    c.verdict = "not run";
    out.push_back(c);
    return;
  }
  c.ours = as_configured ? describe(*as_configured) : describe(*measured.front());
  const auto by_low = [](const Json* a, const Json* b) { return low_end(*a) > low_end(*b); };
  if (!holding.empty()) {
    std::sort(holding.begin(), holding.end(), by_low);
    std::string when;
    for (std::size_t i = 0; i < holding.size() && i < 3; ++i)
      when += (i ? "; " : "") + describe(*holding[i]);
    if (holding.size() > 3) when += "; and " + std::to_string(holding.size() - 3) + " more";
    c.verdict = holds_when(when + " (interval at or above 4.7x)");
  } else {
    const Json* best =
        *std::max_element(measured.begin(), measured.end(), [](const Json* a, const Json* b) {
          return a->at("speedup").get<double>() < b->at("speedup").get<double>();
        });
    c.verdict = not_reproduced("no measured condition's interval reaches 4.7x; the largest is " +
                               describe(*best));
  }
  out.push_back(c);
}

std::string markdown(const Json& evaluation) {
  if (!evaluation.contains("moped_conditions")) return "";
  std::ostringstream md;
  md << "\n## MOPED-like design conditions (study moped-conditions)\n\n"
     << "ScaleMPA's speed-up over the MOPED-like design per condition (nearest search exact or "
        "approximate; tree records on chip, or off chip behind a cache: KB, backing latency, "
        "bytes per cycle), paired per task over the tasks both solved, with its 95% interval; "
        "the tree memory's hit rate and the bytes its backing channel moved; area and energy "
        "of the condition's design.\n\n"
     << markdown_table(evaluation["moped_conditions"],
                       {"robot", "setting", "condition", "budget", "nodes_mean",
                        "memory_full_tasks", "cycles_per_iteration", "speedup", "speedup_ci95",
                        "speedup_per_iteration", "both_solved", "tree_hit_rate", "backing_mb",
                        "area_mm2", "energy_per_plan_uj", "energy_efficiency_ratio"});
  return md.str();
}

}  // namespace

EvalStudy moped_conditions_study() {
  return {kMain, parts, summarize, claims, markdown};
}

}  // namespace scalempa
