#include "top/report/critical_path_report.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

// Waiting, not work: what the dependence bound leaves out.
bool waiting(PathKind k) {
  return k == PathKind::kQueue || k == PathKind::kPortWait || k == PathKind::kFifoFull;
}

double share(std::int64_t cycles, std::int64_t total) {
  return total > 0 ? static_cast<double>(cycles) / static_cast<double>(total) : 0.0;
}

// Largest first; ties in name order, so the report is the same on every run.
template <class Row>
void sort_rows(std::vector<Row>& rows) {
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.cycles != b.cycles) return a.cycles > b.cycles;
    return a.key < b.key;
  });
}

struct EntryRow {
  std::int64_t cycles;
  std::string key;
  const PathEntry* entry;
};

Json stack_json(const std::vector<PathEntry>& entries,
                const std::vector<std::pair<int, std::int64_t>>& cycles, std::int64_t total,
                bool with_part) {
  std::vector<EntryRow> rows;
  for (const auto& [e, c] : cycles) {
    if (c == 0) continue;
    const PathEntry& pe = entries[static_cast<std::size_t>(e)];
    rows.push_back({c, pe.resource + " " + to_string(pe.kind), &pe});
  }
  sort_rows(rows);
  Json out = Json::array();
  for (const EntryRow& r : rows) {
    Json j = {{"resource", r.entry->resource}, {"kind", to_string(r.entry->kind)}};
    if (with_part) j["part"] = r.entry->part;
    j["cycles"] = r.cycles;
    j["share"] = share(r.cycles, total);
    out.push_back(j);
  }
  return out;
}

}  // namespace

Json critical_path_json(const CriticalPathResult& path) {
  std::vector<std::pair<int, std::int64_t>> cycles;
  std::int64_t total = 0, dependence = 0;
  std::map<std::string, std::int64_t> parts;
  for (std::size_t e = 0; e < path.stack.size(); ++e) {
    const std::int64_t c = path.stack[e];
    if (c == 0) continue;
    cycles.emplace_back(static_cast<int>(e), c);
    total += c;
    if (!waiting(path.entries[e].kind)) dependence += c;
    parts[path.entries[e].part] += c;
  }
  struct PartRow {
    std::int64_t cycles;
    std::string key;
  };
  std::vector<PartRow> part_rows;
  for (const auto& [name, c] : parts) part_rows.push_back({c, name});
  sort_rows(part_rows);
  Json parts_j = Json::array(), critical = Json::array();
  for (const PartRow& p : part_rows) {
    parts_j.push_back({{"part", p.key}, {"cycles", p.cycles}, {"share", share(p.cycles, total)}});
    if (share(p.cycles, total) >= kLatencyCriticalShare) critical.push_back(p.key);
  }
  Json j = {{"cycles", total},
            {"stack", stack_json(path.entries, cycles, total, true)},
            {"parts", parts_j},
            {"latency_critical", critical},
            {"dependence_bound_cycles", dependence},
            {"chain",
             {{"commits", path.chain.batches},
              {"after_previous_commit", path.chain.after_previous},
              {"after_dependence", path.chain.after_dependence}}}};
  if (!path.batches.empty()) {
    Json batches = Json::array();
    for (const BatchPathRecord& b : path.batches) {
      std::int64_t cycles_b = 0;
      for (const auto& ec : b.cycles) cycles_b += ec.second;
      batches.push_back({{"task", b.task},
                         {"batch", b.batch},
                         {"after", b.after},
                         {"on_chain", b.on_chain},
                         {"start_cycle", b.start},
                         {"end_cycle", b.end},
                         {"cycles", cycles_b},
                         {"stack", stack_json(path.entries, b.cycles, cycles_b, false)}});
    }
    j["batches"] = batches;
  }
  return j;
}

std::string critical_path_text(const Json& section) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << "  critical path:";
  const Json& stack = section["stack"];
  for (std::size_t i = 0; i < stack.size() && i < 5; ++i) {
    o << (i == 0 ? " " : ", ") << 100 * stack[i]["share"].get<double>() << "% "
      << stack[i]["resource"].get<std::string>() << " " << stack[i]["kind"].get<std::string>();
  }
  o << "\n    latency-critical (>= " << std::setprecision(0) << 100 * kLatencyCriticalShare
    << "% of it):";
  if (section["latency_critical"].empty()) o << " none";
  bool first = true;
  for (const Json& p : section["parts"]) {
    const double s = p["share"].get<double>();
    if (s < kLatencyCriticalShare) break;
    o << (first ? " " : ", ") << p["part"].get<std::string>() << " " << std::setprecision(1)
      << 100 * s << "%";
    first = false;
  }
  const Json& chain = section["chain"];
  o << "; " << chain["commits"].get<long long>() << " commits on it, "
    << chain["after_dependence"].get<long long>()
    << " reached through a front waiting for commit k - D\n";
  return o.str();
}

}  // namespace scalempa
