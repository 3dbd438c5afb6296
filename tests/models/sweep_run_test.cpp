// `scalempa sweep` run locally: a point the child rejects is a failed row with the child's error
// while the others complete (exit 1); the same sweep twice gives the same results.csv apart from
// the host_* columns; `command: plan` fills what a plan report has; a folder holding another
// sweep is refused without --resume.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

using Table = std::vector<std::vector<std::string>>;

// RFC 4180 enough for results.csv: fields quoted when they hold a comma, quote or newline.
Table parse_csv(const std::string& text) {
  Table rows(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field);
      field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field);
      field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

Table results(const std::string& dir) {
  return parse_csv(slurp(dir + "/results.csv"));
}

// The table without its host_* columns (the only ones allowed to differ between runs).
Table without_host(const Table& t) {
  Table out;
  for (const auto& row : t) {
    std::vector<std::string> kept;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!starts_with(t[0][c], "host_")) kept.push_back(row[c]);
    }
    out.push_back(kept);
  }
  return out;
}

std::string column(const Table& t, std::size_t row, const std::string& name) {
  for (std::size_t c = 0; c < t[0].size(); ++c) {
    if (t[0][c] == name) return t[row][c];
  }
  ADD_FAILURE() << "no column " << name;
  return "";
}

std::string small_sweep(const std::string& rest) {
  return "base: " + config("drone") +
         "\nset:\n  workload.tasks: 1\n  workload.workspace: 40\n  workload.obstacles: 10\n" + rest;
}

TEST(SweepRun, APointTheChildRejectsFailsWithItsErrorAndTheOthersComplete) {
  TempDir tmp("scalempa-sweep");
  const std::string file =
      tmp.write("s.yaml", small_sweep("axes:\n  architecture.parallelism: [1, 0, 2]\n"));
  const std::string out = tmp.str("out");
  const ProcResult r = scalempa({"sweep", file, "--out", out, "-j", "2"}, 60);
  EXPECT_EQ(r.exit_code, 1) << r.describe();
  EXPECT_NE(r.err.find("1 of 3 points failed"), std::string::npos) << r.err;
  const Table t = results(out);
  ASSERT_EQ(t.size(), 4u) << slurp(out + "/results.csv");
  EXPECT_EQ(column(t, 1, "status"), "ok");
  EXPECT_EQ(column(t, 3, "status"), "ok");
  EXPECT_EQ(column(t, 1, "success_rate"), "1");
  EXPECT_NE(column(t, 1, "latency_ms_mean"), "");
  EXPECT_NE(column(t, 1, "area_mm2"), "");
  EXPECT_EQ(column(t, 2, "architecture.parallelism"), "0");
  EXPECT_EQ(column(t, 2, "status"), "failed");
  const std::string error = column(t, 2, "error");
  // The child's own line: the --set it was given and the key's accepted range.
  EXPECT_TRUE(starts_with(error, "scalempa: error: --set architecture.parallelism=0:")) << error;
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  EXPECT_EQ(column(t, 2, "success_rate"), "");
  const std::string failed = out + "/points/" + column(t, 2, "key");
  EXPECT_TRUE(fs::exists(failed + "/error.txt"));
  EXPECT_FALSE(fs::exists(failed + "/report.json"));
  EXPECT_TRUE(fs::exists(out + "/points/" + column(t, 1, "key") + "/report.json"));
  EXPECT_NE(slurp(out + "/results.md").find("| failed |"), std::string::npos);
}

TEST(SweepRun, TheSameSweepTwiceGivesTheSameResultsApartFromHostTime) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", "base: " + config("drone") +
                                                   "\nset:\n  workload.tasks: 2\n"
                                                   "  workload.workspace: 40\n"
                                                   "  workload.obstacles: 10\naxes:\n"
                                                   "  architecture.parallelism: [1, 4]\n"
                                                   "  workload.seed: [1, 2]\n");
  const ProcResult a = scalempa({"sweep", file, "--out", tmp.str("a"), "-j", "2"}, 60);
  const ProcResult b = scalempa({"sweep", file, "--out", tmp.str("b")}, 60);
  ASSERT_EQ(a.exit_code, 0) << a.describe();
  ASSERT_EQ(b.exit_code, 0) << b.describe();
  const Table ta = results(tmp.str("a")), tb = results(tmp.str("b"));
  ASSERT_EQ(ta.size(), 5u);
  EXPECT_EQ(ta[0].back(), "host_ms_per_task") << "host-time columns come last";
  EXPECT_EQ(without_host(ta), without_host(tb));
  // Not trivially equal: the points differ from each other, and the host column is filled.
  EXPECT_NE(column(ta, 1, "cycles_mean"), column(ta, 3, "cycles_mean"));
  EXPECT_NE(column(ta, 1, "binding_resource"), "");
  EXPECT_NE(column(ta, 1, "edp_uj_ms"), "");
  EXPECT_NE(column(ta, 1, "host_ms_per_task"), "");
}

TEST(SweepRun, PlanCommandFillsWhatAPlanReportHas) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write(
      "s.yaml", small_sweep("command: plan\nplanner: tree\naxes:\n  planner.stride: [2, 3]\n"));
  const std::string out = tmp.str("out");
  const ProcResult r = scalempa({"sweep", file, "--out", out}, 60);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const Table t = results(out);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(column(t, 1, "success_rate"), "1");
  EXPECT_NE(column(t, 1, "iterations_mean"), "");
  EXPECT_NE(column(t, 1, "host_ms_per_task"), "");
  // No accelerator: its latency is host time, and there is no cycle, area or power.
  for (const char* c : {"latency_ms_mean", "cycles_mean", "binding_resource", "area_mm2",
                        "power_mw", "energy_per_plan_uj", "edp_uj_ms"})
    EXPECT_EQ(column(t, 1, c), "") << c;
  const std::string command = slurp(out + "/sweep.json");
  EXPECT_NE(command.find("--planner tree"), std::string::npos) << command;
}

TEST(SweepRun, AFolderHoldingAnotherSweepIsRefusedWithoutResume) {
  TempDir tmp("scalempa-sweep");
  const std::string a = tmp.write("a.yaml", small_sweep("axes:\n  planner.stride: [2]\n"));
  const std::string b = tmp.write("b.yaml", small_sweep("axes:\n  planner.stride: [3]\n"));
  const std::string out = tmp.str("out");
  ASSERT_EQ(scalempa({"sweep", a, "--out", out}, 60).exit_code, 0);
  const std::string before = slurp(out + "/results.csv");
  const ProcResult r = scalempa({"sweep", b, "--out", out}, 60);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out + "/results.csv"), before);
  // The same sweep again is taken up where it was: nothing to run, the same results.
  const ProcResult again = scalempa({"sweep", a, "--out", out}, 60);
  EXPECT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_NE(again.out.find("0 run now"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace scalempa
