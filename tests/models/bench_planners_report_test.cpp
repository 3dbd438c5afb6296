// `scalempa bench-planners` on the drone settings with two tasks each: the work-and-time table
// (per planner work, distance evaluations and SAT tests per iteration, and the grid planner's
// work reduction, speed-up and path-cost change against tree and tree-brute) and the grid
// lookup-quality table (hit rate, visited cells, SAT candidates, probe depths, nearest-neighbour
// exact match from the --nn-check pass), in the Markdown and in the JSON, consistent with each
// other and with the per-task counts; a second run gives the same JSON apart from wall times; a
// planner that solves nothing shows "–", never NaN.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using Json = nlohmann::ordered_json;

const char* const kNone = "\u2013";

// The cells of a Markdown table row "| a | b |" (trimmed).
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row.substr(1));
  std::string c;
  while (std::getline(in, c, '|')) {
    const auto b = c.find_first_not_of(' ');
    const auto e = c.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
  }
  return out;
}

// The table whose header row starts with `header_start`: its header and body rows, as cells.
std::vector<std::vector<std::string>> table(const std::string& markdown,
                                            const std::string& header_start) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(markdown);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside) {
      if (starts_with(line, header_start)) {
        inside = true;
        rows.push_back(cells(line));
      }
      continue;
    }
    if (!starts_with(line, "|")) break;
    if (starts_with(line, "| ---")) continue;
    rows.push_back(cells(line));
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column '" << name << "'";
  return 0;
}

// "12.5%" -> 0.125.
double percent(const std::string& cell) {
  EXPECT_FALSE(cell.empty());
  EXPECT_EQ(cell.back(), '%') << cell;
  return std::stod(cell) / 100;
}

// The JSON without what depends on the host's clock.
Json without_wall_times(Json j) {
  if (j.is_object()) {
    Json out = Json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& k = it.key();
      if (k == "host" || k == "build" || k == "total_wall_s" || k == "generate_ms" ||
          k.find("wall_ms") != std::string::npos || k.find("speedup") != std::string::npos)
        continue;
      out[k] = without_wall_times(it.value());
    }
    return out;
  }
  if (j.is_array()) {
    Json out = Json::array();
    for (const Json& e : j) out.push_back(without_wall_times(e));
    return out;
  }
  return j;
}

const std::vector<std::string> kPlanners = {"tree", "tree-brute", "grid"};

std::vector<std::string> bench_args(const TempDir& dir, const std::string& name) {
  return {"bench-planners",
          "--tasks",
          "2",
          "--settings",
          "drone",
          "--planners",
          "tree,tree-brute,grid",
          "--json",
          dir.str(name + ".json"),
          "--out",
          dir.str(name + ".md")};
}

TEST(BenchPlannersReport, GivesWorkTimeAndGridLookupQualityPerSetting) {
  TempDir dir("scalempa-bench-planners");
  const ProcResult run = scalempa(bench_args(dir, "a"), 600);
  ASSERT_EQ(run.exit_code, 0) << run.describe();

  // ---- JSON ----
  const Json j = read_json(dir.str("a.json"));
  EXPECT_EQ(j.at("format"), "scalempa-bench-planners");
  EXPECT_EQ(j.at("planners"), Json(kPlanners));
  const double sat_multiplies = j.at("sat_multiplies").get<double>();
  ASSERT_GT(sat_multiplies, 0);
  const Json& settings = j.at("settings");
  ASSERT_FALSE(settings.empty());
  for (const Json& s : settings) {
    SCOPED_TRACE(s.at("name").get<std::string>());
    EXPECT_EQ(s.at("robot"), "drone");
    ASSERT_FALSE(s.contains("error"));
    EXPECT_EQ(s.at("tasks"), 2);
    const double dof = s.at("dof").get<double>();
    ASSERT_GT(dof, 0);
    const Json& per = s.at("planners");
    for (const std::string& p : kPlanners) {
      SCOPED_TRACE(p);
      const Json& t = per.at(p);
      // The keys that were there before stay.
      for (const char* k :
           {"tasks", "successes", "success_rate", "mean_wall_ms", "total_wall_ms", "mean_path_cost",
            "iterations", "sat_tests", "distance_evals", "work", "per_task"})
        EXPECT_TRUE(t.contains(k)) << k;
      const double it = t.at("iterations").get<double>();
      const double sat = t.at("sat_tests").get<double>();
      const double dist = t.at("distance_evals").get<double>();
      ASSERT_GT(it, 0);
      EXPECT_DOUBLE_EQ(t.at("work").get<double>(), sat * sat_multiplies + dist * dof);
      EXPECT_GT(t.at("work_per_iteration").get<double>(), 0);
      EXPECT_DOUBLE_EQ(t.at("work_per_iteration").get<double>(), t.at("work").get<double>() / it);
      EXPECT_DOUBLE_EQ(t.at("distance_evals_per_iteration").get<double>(), dist / it);
      EXPECT_DOUBLE_EQ(t.at("sat_tests_per_iteration").get<double>(), sat / it);
      // The merged stats add up the per-task counts.
      double task_sat = 0, task_dist = 0, task_it = 0;
      for (const Json& task : t.at("per_task")) {
        task_sat += task.at("sat_tests").get<double>();
        task_dist += task.at("distance_evals").get<double>();
        task_it += task.at("iterations").get<double>();
      }
      EXPECT_EQ(t.at("stats").at("sat_tests").get<double>(), task_sat);
      EXPECT_EQ(t.at("stats").at("distance_evals").get<double>(), task_dist);
      EXPECT_EQ(it, task_it);
      EXPECT_EQ(t.contains("grid_lookup"), p == "grid");
    }

    const Json& grid = per.at("grid");
    const Json& g = grid.at("grid_lookup");
    const Json& st = grid.at("stats");
    ASSERT_GT(g.at("nn_queries").get<double>(), 0);
    EXPECT_EQ(g.at("nn_queries"), st.at("nn_queries"));
    const double hit = g.at("nn_hit_rate").get<double>();
    EXPECT_GE(hit, 0);
    EXPECT_LE(hit, 1);
    EXPECT_DOUBLE_EQ(hit, st.at("grid_hit_rate").get<double>());
    EXPECT_GE(g.at("visited_cells_per_query_mean").get<double>(), 1);
    EXPECT_DOUBLE_EQ(g.at("visited_cells_per_query_mean").get<double>(),
                     st.at("visited_cells").at("mean").get<double>());
    EXPECT_GE(g.at("sat_candidates_per_obb_mean").get<double>(), 0);
    EXPECT_DOUBLE_EQ(g.at("sat_candidates_per_obb_mean").get<double>(),
                     st.at("sat_candidates_per_obb").at("mean").get<double>());
    EXPECT_GE(g.at("probe_depth_mean").get<double>(), 1);
    EXPECT_GE(g.at("probe_depth_p99").get<double>(), 1);
    EXPECT_LE(g.at("probe_depth_p99").get<double>(), st.at("probe_depth").at("max").get<double>());
    EXPECT_GE(g.at("obstacle_probe_depth_mean").get<double>(), 1);
    // The --nn-check pass checks every query of the same plans.
    EXPECT_TRUE(g.at("nn_check_same_plan").get<bool>());
    EXPECT_EQ(g.at("nn_checked"), g.at("nn_queries"));
    const double exact = g.at("nn_exact_match_rate").get<double>();
    EXPECT_GE(exact, 0);
    EXPECT_LE(exact, 1);
    const double increase = g.at("nn_distance_increase_mean").get<double>();
    EXPECT_GE(increase, 0);
    if (exact < 1) {
      EXPECT_GT(increase, 0);  // an inexact answer is farther than the exact one
    } else {
      EXPECT_LT(increase, 1e-9);
    }

    // The comparisons, recomputed from the planners' numbers.
    const Json& vs = s.at("grid_vs");
    EXPECT_FALSE(vs.contains("grid"));
    for (const char* base : {"tree", "tree-brute"}) {
      SCOPED_TRACE(base);
      const Json& b = per.at(base);
      const Json& c = vs.at(base);
      EXPECT_DOUBLE_EQ(c.at("work_per_iteration_reduction").get<double>(),
                       1 - grid.at("work_per_iteration").get<double>() /
                               b.at("work_per_iteration").get<double>());
      EXPECT_DOUBLE_EQ(c.at("work_reduction").get<double>(),
                       1 - grid.at("work").get<double>() / b.at("work").get<double>());
      EXPECT_DOUBLE_EQ(c.at("speedup").get<double>(),
                       b.at("mean_wall_ms").get<double>() / grid.at("mean_wall_ms").get<double>());
      double sum = 0;
      int both = 0;
      for (std::size_t i = 0; i < grid.at("per_task").size(); ++i) {
        const Json& tg = grid.at("per_task")[i];
        const Json& tb = b.at("per_task")[i];
        ASSERT_EQ(tg.at("id"), tb.at("id"));
        if (!tg.at("success").get<bool>() || !tb.at("success").get<bool>()) continue;
        sum += tg.at("path_cost").get<double>() / tb.at("path_cost").get<double>() - 1;
        ++both;
      }
      EXPECT_EQ(c.at("path_cost_tasks"), both);
      if (both > 0) {
        EXPECT_NEAR(c.at("path_cost_change").get<double>(), sum / both, 1e-12);
      } else {
        EXPECT_TRUE(c.at("path_cost_change").is_null());
      }
    }
    EXPECT_EQ(s.at("work_reduction_grid_vs_tree"), vs.at("tree").at("work_reduction"));
    EXPECT_EQ(s.at("speedup_tree_over_grid"), vs.at("tree").at("speedup"));
  }

  // ---- Markdown: stdout and --out, two tables ----
  const std::string md = slurp(dir.str("a.md"));
  EXPECT_EQ(run.out, md);
  for (const char* bad : {"nan", "NaN", "inf"}) EXPECT_EQ(md.find(bad), std::string::npos) << bad;
  EXPECT_NE(md.find("### Work and time"), std::string::npos);
  EXPECT_NE(md.find("### Grid lookup quality"), std::string::npos);

  const auto work = table(md, "| setting | planner |");
  ASSERT_EQ(work.size(), 1 + settings.size() * kPlanners.size());
  const auto& wh = work[0];
  const int w_planner = column(wh, "planner");
  const int w_work = column(wh, "work / iteration");
  const int w_dist = column(wh, "distance evals / iteration");
  const int w_sat = column(wh, "SAT tests / iteration");
  const int w_success = column(wh, "success");
  const int w_iterations = column(wh, "iterations");
  const int w_reduction = column(wh, "grid: work / iteration reduction");
  const int w_speedup = column(wh, "grid: speed-up");
  const int w_cost = column(wh, "grid: path cost");
  column(wh, "mean ms");
  column(wh, "mean path cost");
  for (std::size_t r = 1; r < work.size(); ++r) {
    const auto& row = work[r];
    ASSERT_EQ(row.size(), wh.size());
    const Json& s = settings[(r - 1) / kPlanners.size()];
    const std::string& p = kPlanners[(r - 1) % kPlanners.size()];
    SCOPED_TRACE(s.at("name").get<std::string>() + " " + p);
    EXPECT_EQ(row[0], s.at("name").get<std::string>());
    EXPECT_EQ(row[static_cast<std::size_t>(w_planner)], p);
    const Json& t = s.at("planners").at(p);
    EXPECT_EQ(row[static_cast<std::size_t>(w_iterations)],
              std::to_string(t.at("iterations").get<long long>()));
    EXPECT_NEAR(percent(row[static_cast<std::size_t>(w_success)]),
                t.at("success_rate").get<double>(), 1e-3);
    for (const auto& [col, key] : {std::pair{w_work, "work_per_iteration"},
                                   std::pair{w_dist, "distance_evals_per_iteration"},
                                   std::pair{w_sat, "sat_tests_per_iteration"}}) {
      const double v = t.at(key).get<double>();
      // Shown with 2 digits below 10, 1 below 100, none above: within half the last digit.
      EXPECT_NEAR(std::stod(row[static_cast<std::size_t>(col)]), v, 0.0051 * (1 + v)) << key;
    }
    if (p == "grid") {
      EXPECT_EQ(row[static_cast<std::size_t>(w_reduction)], "");
      EXPECT_EQ(row[static_cast<std::size_t>(w_speedup)], "");
      EXPECT_EQ(row[static_cast<std::size_t>(w_cost)], "");
    } else {
      const Json& c = s.at("grid_vs").at(p);
      EXPECT_NEAR(percent(row[static_cast<std::size_t>(w_reduction)]),
                  c.at("work_per_iteration_reduction").get<double>(), 1e-3);
      const std::string& speedup = row[static_cast<std::size_t>(w_speedup)];
      ASSERT_FALSE(speedup.empty());
      EXPECT_EQ(speedup.back(), 'x');
      EXPECT_GT(std::stod(speedup), 0);
      const std::string& cost = row[static_cast<std::size_t>(w_cost)];
      if (c.at("path_cost_tasks").get<int>() > 0) {
        EXPECT_NEAR(std::stod(cost) / 100, c.at("path_cost_change").get<double>(), 1e-3);
        EXPECT_NE(cost.find("(" + std::to_string(c.at("path_cost_tasks").get<int>()) + ")"),
                  std::string::npos);
      } else {
        EXPECT_EQ(cost, kNone);
      }
    }
  }

  // One row per setting and grid planner (grid alone here).
  const auto lookup = table(md, "| setting | planner | NN queries |");
  ASSERT_EQ(lookup.size(), 1 + settings.size());
  const auto& lh = lookup[0];
  const int l_hit = column(lh, "NN hit rate");
  const int l_exact = column(lh, "NN exact match");
  const int l_visited = column(lh, "visited cells / NN query");
  const int l_depth99 = column(lh, "node-grid probe depth p99");
  const int l_mismatch = column(lh, "NN mismatch increase");
  const int l_paper = column(lh, "paper: exact match");
  for (const char* name :
       {"SAT candidates / OBB", "node-grid probe depth mean", "obstacle-grid probe depth mean",
        "NN distance increase", "paper: mismatch increase"})
    column(lh, name);
  for (std::size_t r = 1; r < lookup.size(); ++r) {
    const auto& row = lookup[r];
    ASSERT_EQ(row.size(), lh.size());
    const Json& g = settings[r - 1].at("planners").at("grid").at("grid_lookup");
    EXPECT_EQ(row[0], settings[r - 1].at("name").get<std::string>());
    EXPECT_EQ(row[1], "grid");
    EXPECT_EQ(row[static_cast<std::size_t>(l_paper)], "93.1%");  // the paper's Table II, drone
    // Over the misses only, so at least the mean over all queries.
    if (g.at("nn_exact_match_rate").get<double>() < 1) {
      EXPECT_GE(g.at("nn_mismatch_increase_mean").get<double>(),
                g.at("nn_distance_increase_mean").get<double>());
      EXPECT_NEAR(percent(row[static_cast<std::size_t>(l_mismatch)]),
                  g.at("nn_mismatch_increase_mean").get<double>(), 1e-3);
    }
    const double hit = percent(row[static_cast<std::size_t>(l_hit)]);
    EXPECT_GE(hit, 0);
    EXPECT_LE(hit, 1);
    EXPECT_NEAR(hit, g.at("nn_hit_rate").get<double>(), 1e-3);
    const double exact = percent(row[static_cast<std::size_t>(l_exact)]);
    EXPECT_GE(exact, 0);
    EXPECT_LE(exact, 1);
    EXPECT_NEAR(exact, g.at("nn_exact_match_rate").get<double>(), 1e-3);
    EXPECT_GE(std::stod(row[static_cast<std::size_t>(l_visited)]), 1);
    EXPECT_EQ(std::stod(row[static_cast<std::size_t>(l_depth99)]),
              g.at("probe_depth_p99").get<double>());
  }

  // ---- deterministic apart from wall times ----
  const ProcResult again = scalempa(bench_args(dir, "b"), 600);
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_EQ(without_wall_times(read_json(dir.str("b.json"))), without_wall_times(j));
}

// With one iteration per task nothing is solved: the path costs and their comparison show "–"
// (null in the JSON), never NaN.
TEST(BenchPlannersReport, NothingSolvedShowsADash) {
  TempDir dir("scalempa-bench-planners");
  const std::filesystem::path configs = dir.path() / "configs";
  std::filesystem::copy(SCALEMPA_CONFIGS, configs, std::filesystem::copy_options::recursive);
  std::string yaml = slurp(configs / "drone.yaml");
  const std::string planner = "\nplanner:\n";
  const auto at = yaml.find(planner);
  ASSERT_NE(at, std::string::npos) << "configs/drone.yaml has no planner section";
  yaml.insert(at + planner.size(), "  max_iterations: 1\n");
  std::ofstream(configs / "drone.yaml", std::ios::binary | std::ios::trunc) << yaml;
  ProcOptions o;
  o.timeout_s = 300;
  const ProcResult run =
      run_process({"/usr/bin/env", "SCALEMPA_CONFIG_DIR=" + configs.string(), binary(),
                   "bench-planners", "--tasks", "1", "--settings", "drone", "--planners",
                   "tree,grid", "--json", dir.str("n.json")},
                  o);
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  for (const char* bad : {"nan", "NaN", "inf"})
    EXPECT_EQ(run.out.find(bad), std::string::npos) << bad;

  const Json j = read_json(dir.str("n.json"));
  const auto work = table(run.out, "| setting | planner |");
  ASSERT_EQ(work.size(), 1 + 2 * j.at("settings").size());
  const int success = column(work[0], "success");
  const int cost = column(work[0], "mean path cost");
  const int grid_cost = column(work[0], "grid: path cost");
  for (std::size_t r = 1; r < work.size(); ++r) {
    EXPECT_EQ(work[r][static_cast<std::size_t>(success)], "0.0%");
    EXPECT_EQ(work[r][static_cast<std::size_t>(cost)], kNone);
  }
  for (const Json& s : j.at("settings")) {
    for (const char* p : {"tree", "grid"}) {
      EXPECT_EQ(s.at("planners").at(p).at("successes"), 0);
      EXPECT_TRUE(s.at("planners").at(p).at("mean_path_cost").is_null());
    }
    EXPECT_EQ(s.at("grid_vs").at("tree").at("path_cost_tasks"), 0);
    EXPECT_TRUE(s.at("grid_vs").at("tree").at("path_cost_change").is_null());
  }
  for (std::size_t r = 1; r < work.size(); r += 2) {  // the tree rows
    EXPECT_EQ(work[r][1], "tree");
    EXPECT_EQ(work[r][static_cast<std::size_t>(grid_cost)], kNone);
  }
}

}  // namespace
}  // namespace scalempa
