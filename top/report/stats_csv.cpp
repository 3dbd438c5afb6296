#include "top/report/stats_csv.h"

#include <filesystem>
#include <map>
#include <system_error>

#include "models/util/input_error.h"

namespace scalempa {

std::string plan_stats_csv(const std::vector<PlanResult>& results) {
  const StatTable<PlanStats>& t = PlanStats::table();
  std::string out = t.csv_header({"task"});
  PlanStats all;
  for (const PlanResult& r : results) {
    out += t.csv_row(r.stats, {std::to_string(r.task_id)});
    all.merge(r.stats);
  }
  return out + t.csv_row(all, {"all"});
}

std::string fifos_csv(const std::vector<FifoStats>& fifos) {
  std::string out = FifoStats::table().csv_header();
  for (const FifoStats& f : fifos) out += FifoStats::table().csv_row(f);
  return out;
}

std::string memories_csv(const std::vector<MemoryStats>& memories) {
  const StatTable<MemoryStats>& t = MemoryStats::table();
  std::string out = t.csv_header({"memory", "port_group"});
  for (const MemoryStats& m : memories) {
    for (std::size_t g = 0; g < m.banks.size(); ++g)
      out += t.csv_row(m.port_group(g), {m.name, m.banks[g].name});
  }
  return out;
}

std::string units_csv(const std::vector<UnitStats>& units) {
  const StatTable<UnitStats>& t = UnitStats::table();
  std::map<std::string, UnitStats> by_kind;  // in kind order, as the report's bounds
  for (const UnitStats& u : units) {
    auto [it, fresh] = by_kind.emplace(u.kind, u);
    if (!fresh) t.merge(it->second, u);
  }
  std::string out = t.csv_header();
  for (const auto& [kind, u] : by_kind) out += t.csv_row(u);
  return out;
}

std::vector<std::string> reserve_stats_csvs(OutputFiles& outputs, const std::string& flag,
                                            const std::string& folder, bool timed) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    throw InputError(flag + " " + folder + ": not a folder that can be made (" +
                     (ec ? ec.message() : "a file is in the way") + ")");
  std::vector<std::string> names = {"plan_stats.csv"};
  if (timed) names.insert(names.end(), {"fifos.csv", "memories.csv", "units.csv"});
  std::vector<std::string> paths;
  for (const std::string& n : names) {
    paths.push_back((std::filesystem::path(folder) / n).string());
    outputs.reserve(flag, paths.back());
  }
  return paths;
}

}  // namespace scalempa
