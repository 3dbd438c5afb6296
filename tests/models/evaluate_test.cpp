// `scalempa evaluate` on a small slice (the drone, one task per setting, five parts): it
// certifies a task set per setting, runs each part as a sweep, and writes evaluate.json and
// report.md with the paper's numbers beside ours; a second run reruns nothing and gives the same
// numbers (host times aside); the prior accelerators' designs run on the same tasks, with
// ScaleMPA's speed-up and efficiency ratios over each; unknown parts and robots are bad input.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using Json = nlohmann::ordered_json;

// evaluate.json without what depends on the host: timing and the CPU planners' wall times.
Json without_host_times(Json e) {
  e.erase("timing");
  for (Json& r : e["cpu"]) r.erase("wall_ms_mean");
  Json kept = Json::array();
  for (Json& c : e["paper_comparison"])
    if (c["section"] != "cpu") kept.push_back(c);
  e["paper_comparison"] = kept;
  return e;
}

const std::vector<std::string> kArgs = {"evaluate",
                                        "--tasks-per-setting",
                                        "1",
                                        "-j",
                                        "2",
                                        "--robots",
                                        "drone",
                                        "--parts",
                                        "accelerator,moped,racod,cpu-grid,ablation",
                                        "--no-plots"};

TEST(Evaluate, WritesTheComparisonAndTheTablesAndResumesWithoutRerunning) {
  TempDir dir("scalempa-evaluate");
  std::vector<std::string> args = kArgs;
  args.push_back("--out");
  args.push_back(dir.str("ev"));
  args.push_back("--ompl-db");
  args.push_back(dir.str("ev.db"));
  const ProcResult first = scalempa(args, 300);
  ASSERT_EQ(first.exit_code, 0) << first.describe();
  // Every point is an experiment of the OMPL database (its tables are ompl_db_test's).
  EXPECT_NE(first.out.find("(25 experiments)"), std::string::npos) << first.out;
  std::ifstream db(dir.str("ev.db"), std::ios::binary);
  std::string magic(15, '\0');
  db.read(magic.data(), 15);
  EXPECT_EQ(magic, "SQLite format 3");

  // One certified task file per drone setting.
  for (const char* f :
       {"drone-40-10", "drone-80-20", "drone-160-40", "drone-320-80", "drone-640-160"}) {
    const Json tasks = read_json(dir.str(std::string("ev/tasks/") + f + ".json"));
    EXPECT_EQ(tasks["tasks"].size(), 1u) << f;
    EXPECT_TRUE(tasks["setting"]["certify"].get<bool>()) << f;
    // MPNet's protocol at the design's budget (configs/drone.yaml: 20,000 iterations, 4,096 nodes).
    EXPECT_EQ(tasks["setting"]["certify_planner"], "RRTstar") << f;
    EXPECT_EQ(tasks["setting"]["certify_nodes"], 4096) << f;
    EXPECT_TRUE(tasks["tasks"][0].contains("certificate")) << f;
  }
  const Json e = read_json(dir.str("ev/evaluate.json"));
  ASSERT_EQ(e["accelerator"].size(), 5u);
  for (const Json& r : e["accelerator"]) {
    EXPECT_EQ(r["robot"], "drone");
    ASSERT_TRUE(r["latency_ms_mean"].is_number()) << r.dump();
    EXPECT_GT(r["latency_ms_mean"].get<double>(), 0);
    EXPECT_TRUE(r["energy_per_plan_uj"].is_number());
  }
  // The prior designs on every setting, with the ratios paired per task over the tasks both
  // solved: with one task each, the ratio of that task, its interval collapsed on it.
  ASSERT_EQ(e["prior"].size(), 10u);
  for (const Json& r : e["prior"]) {
    SCOPED_TRACE(r.dump());
    const Json* ours = nullptr;
    for (const Json& a : e["accelerator"])
      if (a["setting"] == r["setting"]) ours = &a;
    ASSERT_NE(ours, nullptr);
    ASSERT_TRUE(r["latency_ms_mean"].is_number());
    EXPECT_DOUBLE_EQ(r["speedup"].get<double>(),
                     r["latency_ms_mean"].get<double>() / (*ours)["latency_ms_mean"].get<double>());
    EXPECT_DOUBLE_EQ(
        r["energy_efficiency_ratio"].get<double>(),
        r["energy_per_plan_uj"].get<double>() / (*ours)["energy_per_plan_uj"].get<double>());
    EXPECT_EQ(r["both_solved"], 1);
    EXPECT_DOUBLE_EQ(r["speedup_ci95"][0].get<double>(), r["speedup"].get<double>());
    EXPECT_DOUBLE_EQ(r["speedup_ci95"][1].get<double>(), r["speedup"].get<double>());
    EXPECT_TRUE(r["area_efficiency_ratio"].is_number());
    EXPECT_TRUE(r["speedup_per_iteration"].is_number());
    // Equal multiplier budgets, within a few per cent.
    EXPECT_NEAR(r["multipliers"].get<double>(), 519, 10);
  }
  EXPECT_EQ(e["prior"][0]["design"], "moped");
  EXPECT_EQ(e["prior"][5]["design"], "racod");
  int prior_rows = 0;
  for (const Json& c : e["paper_comparison"])
    if (c["section"] == "prior accelerators") prior_rows += c["within"].is_boolean();
  EXPECT_EQ(prior_rows, 5);
  ASSERT_EQ(e["cpu"].size(), 5u);
  for (const Json& r : e["cpu"]) {
    EXPECT_EQ(r["planner"], "grid");
    EXPECT_TRUE(r["work_per_iteration"].is_number());
  }
  // The ablation on the middle setting: the baseline is 1x by definition, the full design faster.
  ASSERT_EQ(e["ablation"].size(), 5u);
  EXPECT_EQ(e["ablation"][0]["config"], "baseline");
  EXPECT_EQ(e["ablation"][0]["speedup"].get<double>(), 1.0);  // exactly: paired with itself
  EXPECT_EQ(e["ablation"][0]["speedup_ci95"], Json::array({1.0, 1.0}));
  EXPECT_EQ(e["ablation"][4]["config"], "all");
  EXPECT_GT(e["ablation"][4]["speedup"].get<double>(), 1.0);
  EXPECT_TRUE(e["multires"].empty());  // not asked for

  // The comparison: the drone's latency has a number, the other robots' are marked not run.
  bool drone_latency = false, viperx_not_run = false;
  for (const Json& c : e["paper_comparison"]) {
    if (c["quantity"] == "mean latency, drone (ms)") {
      drone_latency = c["within"].is_boolean() && c["paper"] == "3.6";
    }
    if (c["quantity"] == "mean latency, viperx300 (ms)") {
      viperx_not_run = c["within"].is_null() && c["ours"] == "not run";
    }
  }
  EXPECT_TRUE(drone_latency);
  EXPECT_TRUE(viperx_not_run);
  std::ifstream md(dir.str("ev/report.md"));
  const std::string report((std::istreambuf_iterator<char>(md)), {});
  for (const char* heading :
       {"## hardware", "## cpu", "## ablation", "## Accelerator per setting",
        "## prior accelerators", "## Prior accelerators per setting", "## Host time per part"})
    EXPECT_NE(report.find(heading), std::string::npos) << heading;

  // Again: every point is complete, so nothing runs and the numbers are the same.
  std::vector<fs::file_time_type> before;
  for (const auto& p : fs::recursive_directory_iterator(dir.path() / "ev"))
    if (p.path().filename() == "report.json") before.push_back(fs::last_write_time(p.path()));
  const ProcResult second = scalempa(args, 300);
  ASSERT_EQ(second.exit_code, 0) << second.describe();
  std::vector<fs::file_time_type> after;
  for (const auto& p : fs::recursive_directory_iterator(dir.path() / "ev"))
    if (p.path().filename() == "report.json") after.push_back(fs::last_write_time(p.path()));
  EXPECT_EQ(before, after);
  EXPECT_EQ(without_host_times(read_json(dir.str("ev/evaluate.json"))), without_host_times(e));
}

TEST(Evaluate, UnknownPartOrRobotIsOneErrorLine) {
  TempDir dir("scalempa-evaluate");
  const ProcResult part =
      scalempa({"evaluate", "--parts", "accelerator,speed", "--out", dir.str("a")});
  EXPECT_EQ(part.exit_code, 2) << part.describe();
  EXPECT_NE(part.err.find("--parts: unknown part 'speed'"), std::string::npos) << part.err;
  const ProcResult robot = scalempa({"evaluate", "--robots", "r2d2", "--out", dir.str("b")});
  EXPECT_EQ(robot.exit_code, 2) << robot.describe();
  EXPECT_NE(robot.err.find("--robots: unknown robot 'r2d2'"), std::string::npos) << robot.err;
  EXPECT_FALSE(fs::exists(dir.path() / "a"));
  EXPECT_FALSE(fs::exists(dir.path() / "b"));
}

}  // namespace
}  // namespace scalempa
