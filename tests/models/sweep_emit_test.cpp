// Scale-out: `--emit parallel` and `--emit slurm` lay out the sweep and run nothing; the lines
// they write run points from anywhere (here /bin/sh and bash stand in for GNU parallel and
// Slurm), and `sweep collect` merges what ran into the same rows a local sweep gives.
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

// A results.csv line without its last column (host_ms_per_task, the one host-time column).
std::string without_host(const std::string& line) {
  return line.substr(0, line.rfind(','));
}

ProcOptions timeout(double seconds) {
  ProcOptions o;
  o.timeout_s = seconds;
  return o;
}

std::string sweep_text() {
  return "base: " + config("drone") +
         "\nset:\n  workload.tasks: 1\n  workload.workspace: 40\n  workload.obstacles: 10\n"
         "axes:\n  architecture.parallelism: [1, 2]\n  workload.seed: [3, 4]\n";
}

TEST(SweepEmit, ParallelJobsRunAnywhereAndCollectGivesTheLocalRows) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text());
  const std::string local = tmp.str("local"), emitted = tmp.str("emitted");
  const ProcResult e = scalempa({"sweep", file, "--emit", "parallel", "--out", emitted});
  ASSERT_EQ(e.exit_code, 0) << e.describe();
  const std::vector<std::string> jobs = lines(slurp(emitted + "/jobs.txt"));
  ASSERT_EQ(jobs.size(), 4u);
  for (const auto& entry : entries(emitted))
    EXPECT_EQ(entry.find("report.json"), std::string::npos) << "emit ran " << entry;
  for (const std::size_t i : {std::size_t{1}, std::size_t{2}}) {
    const ProcResult job = run_process({"/bin/sh", "-c", jobs[i]}, timeout(30));
    ASSERT_EQ(job.exit_code, 0) << jobs[i] << ": " << job.describe();
  }
  const ProcResult c = scalempa({"sweep", "collect", emitted});
  EXPECT_EQ(c.exit_code, 1) << "two points are not run yet: " << c.describe();
  ASSERT_EQ(scalempa({"sweep", file, "--out", local}, 60).exit_code, 0);

  const auto got = lines(slurp(emitted + "/results.csv"));
  const auto want = lines(slurp(local + "/results.csv"));
  ASSERT_EQ(got.size(), 5u);
  ASSERT_EQ(want.size(), 5u);
  EXPECT_EQ(got[0], want[0]);
  for (const std::size_t row : {std::size_t{2}, std::size_t{3}})
    EXPECT_EQ(without_host(got[row]), without_host(want[row])) << "row " << row;
  for (const std::size_t row : {std::size_t{1}, std::size_t{4}})
    EXPECT_NE(got[row].find(",pending,"), std::string::npos) << got[row];
}

TEST(SweepEmit, SlurmScriptMapsTheArrayTaskToItsPoint) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text());
  const std::string out = tmp.str("out");
  const ProcResult e = scalempa({"sweep", file, "--emit", "slurm", "--out", out});
  ASSERT_EQ(e.exit_code, 0) << e.describe();
  const std::string script = slurp(out + "/sweep-1.slurm");
  EXPECT_NE(script.find("\n#SBATCH --array=0-3\n"), std::string::npos) << script;
  EXPECT_NE(script.find(binary() + " sweep point"), std::string::npos) << script;
  const auto manifest = lines(slurp(out + "/manifest-1.tsv"));
  ASSERT_EQ(manifest.size(), 4u);
  const auto sweep = nlohmann::json::parse(slurp(out + "/sweep.json"));
  for (std::size_t i = 0; i < manifest.size(); ++i) {
    const std::string key = sweep["points"][i]["key"].get<std::string>();
    EXPECT_TRUE(starts_with(manifest[i], std::to_string(i) + "\t" + key + "\t")) << manifest[i];
    EXPECT_TRUE(fs::exists(out + "/points/" + key + "/point.json"));
  }
  EXPECT_FALSE(
      fs::exists(out + "/points/" + sweep["points"][0]["key"].get<std::string>() + "/report.json"));

  ::setenv("SLURM_ARRAY_TASK_ID", "0", 1);
  const ProcResult task = run_process({"/bin/bash", out + "/sweep-1.slurm"}, timeout(30));
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ASSERT_EQ(task.exit_code, 0) << task.describe();
  const std::string key0 = sweep["points"][0]["key"].get<std::string>();
  EXPECT_TRUE(fs::exists(out + "/points/" + key0 + "/report.json"));
  EXPECT_EQ(report_problem(out + "/points/" + key0 + "/report.json"), "");
  scalempa({"sweep", "collect", out});
  const auto rows = lines(slurp(out + "/results.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_NE(rows[1].find("," + key0 + ",ok,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[2].find(",pending,"), std::string::npos) << rows[2];
}

}  // namespace
}  // namespace scalempa
