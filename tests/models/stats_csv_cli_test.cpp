// `plan --csv-dir DIR` and `run --csv-dir DIR`: the statistics' CSV tables, one per kind, whose
// columns are the declared statistics and whose numbers are the report's.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {

using namespace cli_harness;
using Json = nlohmann::json;

// A CSV file as rows of cells (no quoted cells in these tables).
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines(slurp(path))) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(StatsCsv, PlanWritesOneRowPerTaskAndTheMergedRow) {
  TempDir dir("scalempa-stats-csv");
  const std::string report = dir.str("plan.json"), csv_dir = dir.str("csv");
  const ProcResult r =
      scalempa({"plan", config("drone"), "--planner", "grid", "--set", "workload.tasks=3",
                "--no-wall-time", "--report", report, "--csv-dir", csv_dir},
               60);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(entries(csv_dir), (std::set<std::string>{"plan_stats.csv"}));
  const auto rows = read_csv(csv_dir + "/plan_stats.csv");
  ASSERT_EQ(rows.size(), 1u + 3u + 1u);  // header, three tasks, "all"
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "task");
  const std::size_t sat = column(h, "sat_tests (tests)");
  const std::size_t hits = column(h, "nn_hits (queries)");
  const std::size_t queries = column(h, "nn_queries (queries)");
  const std::size_t rate = column(h, "grid_hit_rate (ratio)");
  column(h, "visited_cells_mean (cells)");
  const Json j = Json::parse(slurp(report));
  long long task_sum = 0;
  for (std::size_t i = 1; i <= 3; ++i) {
    EXPECT_EQ(rows[i][0], std::to_string(j["tasks"][i - 1]["id"].get<int>()));
    task_sum += std::stoll(rows[i][sat]);
  }
  const auto& all = rows[4];
  EXPECT_EQ(all[0], "all");
  // The merged row is the report's stats: sums add up, the rate is of the merged counts.
  EXPECT_EQ(std::stoll(all[sat]), task_sum);
  EXPECT_EQ(std::stoll(all[sat]), j["stats"]["sat_tests"].get<long long>());
  EXPECT_EQ(std::stoll(all[queries]), j["stats"]["nn_queries"].get<long long>());
  EXPECT_DOUBLE_EQ(std::stod(all[rate]), j["stats"]["grid_hit_rate"].get<double>());
  EXPECT_DOUBLE_EQ(std::stod(all[rate]), std::stod(all[hits]) / std::stod(all[queries]));
  // Without --nn-check the --nn-check statistics' cells are empty.
  EXPECT_EQ(all[column(h, "nn_exact_match_rate (ratio)")], "");
}

TEST(StatsCsv, RunWritesFifoMemoryAndUnitTablesFromTheReport) {
  TempDir dir("scalempa-stats-csv");
  const std::string report = dir.str("run.json"), csv_dir = dir.str("out/csv");
  const ProcResult r = scalempa({"run", config("drone"), "--set", "workload.tasks=2",
                                 "--no-wall-time", "--report", report, "--csv-dir", csv_dir},
                                120);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(entries(csv_dir),
            (std::set<std::string>{"plan_stats.csv", "fifos.csv", "memories.csv", "units.csv"}));
  const Json j = Json::parse(slurp(report));

  const auto fifos = read_csv(csv_dir + "/fifos.csv");
  ASSERT_EQ(fifos.size(), 1 + j["fifos"].size());
  const std::size_t full = column(fifos[0], "full_stall_cycles (cycles)");
  EXPECT_EQ(fifos[0][0], "name");
  for (std::size_t i = 0; i < j["fifos"].size(); ++i) {
    EXPECT_EQ(fifos[i + 1][0], j["fifos"][i]["name"].get<std::string>());
    EXPECT_EQ(std::stoll(fifos[i + 1][full]), j["fifos"][i]["full_stall_cycles"].get<long long>());
  }

  // A row per port group; its reads and queueing add up to the memory's.
  const auto mem = read_csv(csv_dir + "/memories.csv");
  const std::size_t reads = column(mem[0], "reads (reads)");
  const std::size_t queue = column(mem[0], "port_queue_cycles (cycles)");
  std::size_t groups = 0;
  for (const Json& m : j["memories"]) {
    long long r_sum = 0, q_sum = 0, report_reads = 0;
    for (const auto& [name, b] : m["banks"].items()) report_reads += b["reads"].get<long long>();
    for (std::size_t i = 1; i < mem.size(); ++i) {
      if (mem[i][0] != m["name"].get<std::string>()) continue;
      ++groups;
      EXPECT_TRUE(m["banks"].contains(mem[i][1])) << mem[i][1];
      r_sum += std::stoll(mem[i][reads]);
      q_sum += std::stoll(mem[i][queue]);
    }
    EXPECT_EQ(r_sum, report_reads) << m["name"];
    EXPECT_EQ(q_sum, m["port_queue_cycles"].get<long long>()) << m["name"];
  }
  EXPECT_EQ(groups, mem.size() - 1);

  // A row per unit kind, its busy cycles the sum of its units'.
  const auto units = read_csv(csv_dir + "/units.csv");
  std::map<std::string, long long> busy;
  std::map<std::string, int> count;
  for (const Json& u : j["units"]) {
    busy[u["kind"].get<std::string>()] += u["busy_cycles"].get<long long>();
    ++count[u["kind"].get<std::string>()];
  }
  ASSERT_EQ(units.size(), 1 + busy.size());
  const std::size_t b = column(units[0], "busy_cycles (cycles)");
  const std::size_t n = column(units[0], "units (units)");
  const std::size_t util = column(units[0], "utilisation (ratio)");
  const double cycles = j["summary"]["cycles"].get<double>();
  for (std::size_t i = 1; i < units.size(); ++i) {
    const std::string& kind = units[i][column(units[0], "kind")];
    EXPECT_EQ(std::stoll(units[i][b]), busy[kind]) << kind;
    EXPECT_EQ(std::stoi(units[i][n]), count[kind]) << kind;
    EXPECT_NEAR(std::stod(units[i][util]), busy[kind] / (count[kind] * cycles), 1e-12) << kind;
  }
}

TEST(StatsCsv, ACsvDirThatIsAFileIsAnErrorAndWritesNothing) {
  TempDir dir("scalempa-stats-csv");
  const std::string report = dir.str("plan.json");
  const std::string file = dir.write("taken", "x");
  const ProcResult r = scalempa({"plan", config("drone"), "--planner", "grid", "--set",
                                 "workload.tasks=1", "--report", report, "--csv-dir", file});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(r.err.find("--csv-dir"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(report));
  EXPECT_EQ(slurp(file), "x");
}

}  // namespace
}  // namespace scalempa
