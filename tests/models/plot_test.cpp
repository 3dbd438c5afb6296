// scripts/plot.py, run with Debian's /usr/bin/python3 on a small evaluate.json (two robots, a
// few rows per part, some nulls): every figure is written as a PNG and an SVG, a rerun writes
// the same bytes, a part left out or empty skips only its figure, and a missing evaluate.json is
// one line and exit status 2. Skipped when /usr/bin/python3 cannot import matplotlib
// (apt-get install python3-matplotlib; scripts/packages.txt lists it).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

const char* const kPython = "/usr/bin/python3";
const std::vector<std::string> kFigures = {"latency_per_setting", "ablation",   "multires",
                                           "dse_parallelism",     "dse_memory", "dse_levels",
                                           "breakdown",           "scaling"};

// SCALEMPA_CONFIGS is <source>/configs (tests/CMakeLists.txt).
std::string plot_script() {
  return (fs::path(SCALEMPA_CONFIGS).parent_path() / "scripts" / "plot.py").string();
}

bool have_matplotlib() {
  ProcOptions o;
  o.timeout_s = 60;
  return run_process({kPython, "-c", "import matplotlib"}, o).exit_code == 0;
}

ProcResult plot(const fs::path& dir) {
  ProcOptions o;
  o.timeout_s = 120;  // a loaded 2-core machine; a run takes about 3 s
  return run_process({kPython, plot_script(), dir.string()}, o);
}

// Two robots, a few rows per part, a null here and there (as a part that did not run leaves).
nlohmann::json fixture() {
  return nlohmann::json::parse(R"json({
 "format": "scalempa-evaluate", "version": 1, "tasks_per_setting": 2,
 "settings": [
  {"robot": "drone", "setting": "40/10", "workspace": 40, "obstacles": 10, "kept": 2},
  {"robot": "drone", "setting": "80/20", "workspace": 80, "obstacles": 20, "kept": 2},
  {"robot": "rozum", "setting": "5", "workspace": null, "obstacles": 5, "kept": 2},
  {"robot": "rozum", "setting": "10", "workspace": null, "obstacles": 10, "kept": 1}],
 "accelerator": [
  {"robot": "drone", "setting": "40/10", "success_rate": 1.0, "latency_ms_mean": 0.05},
  {"robot": "drone", "setting": "80/20", "success_rate": 1.0, "latency_ms_mean": 0.09},
  {"robot": "rozum", "setting": "5", "success_rate": 0.5, "latency_ms_mean": 2.5},
  {"robot": "rozum", "setting": "10", "success_rate": null, "latency_ms_mean": null}],
 "cpu": [
  {"robot": "drone", "setting": "40/10", "planner": "grid", "wall_ms_mean": 3.1},
  {"robot": "drone", "setting": "40/10", "planner": "ompl", "wall_ms_mean": 12.0},
  {"robot": "drone", "setting": "80/20", "planner": "grid", "wall_ms_mean": 5.0},
  {"robot": "drone", "setting": "80/20", "planner": "ompl", "wall_ms_mean": null},
  {"robot": "rozum", "setting": "5", "planner": "grid", "wall_ms_mean": 80.0},
  {"robot": "rozum", "setting": "10", "planner": "grid", "wall_ms_mean": 120.0}],
 "ablation": [
  {"robot": "drone", "setting": "80/20", "config": "baseline", "speedup": 1.0},
  {"robot": "drone", "setting": "80/20", "config": "T1", "speedup": 2.0},
  {"robot": "drone", "setting": "80/20", "config": "all", "speedup": 10.0},
  {"robot": "rozum", "setting": "10", "config": "baseline", "latency_ms_mean": 20.0},
  {"robot": "rozum", "setting": "10", "config": "T1", "speedup": null},
  {"robot": "rozum", "setting": "10", "config": "all", "latency_ms_mean": 4.0}],
 "multires": [
  {"robot": "drone", "setting": "80/20", "multi_resolution": true, "latency_ms_mean": 0.09},
  {"robot": "drone", "setting": "80/20", "multi_resolution": false, "latency_ms_mean": 0.3},
  {"robot": "rozum", "setting": "10", "multi_resolution": true, "latency_ms_mean": 3.0},
  {"robot": "rozum", "setting": "10", "multi_resolution": false, "latency_ms_mean": null}],
 "dse_parallelism": [
  {"robot": "drone", "parallelism": 1,
   "latency_ms_mean": 0.17, "area_mm2": 1.21, "energy_per_plan_uj": 16.2},
  {"robot": "drone", "parallelism": 2,
   "latency_ms_mean": 0.10, "area_mm2": 1.38, "energy_per_plan_uj": 13.1},
  {"robot": "drone", "parallelism": 4,
   "latency_ms_mean": 0.08, "area_mm2": 1.72, "energy_per_plan_uj": 16.0},
  {"robot": "rozum", "parallelism": 1,
   "latency_ms_mean": 5.0, "area_mm2": 1.21, "energy_per_plan_uj": 550.0},
  {"robot": "rozum", "parallelism": 2,
   "latency_ms_mean": null, "area_mm2": null, "energy_per_plan_uj": null},
  {"robot": "rozum", "parallelism": 4,
   "latency_ms_mean": 2.0, "area_mm2": 1.72, "energy_per_plan_uj": 440.0}],
 "dse_memory": [
  {"robot": "drone", "entries": 512, "memory_kb": 53.0,
   "probe_depth_mean": 1.4, "probe_depth_p99": 6, "load_factor": 0.9},
  {"robot": "drone", "entries": 1024, "memory_kb": 106.0,
   "probe_depth_mean": 1.1, "probe_depth_p99": 3, "load_factor": 0.6},
  {"robot": "rozum", "entries": 512, "memory_kb": 53.0,
   "probe_depth_mean": 2.0, "probe_depth_p99": 9, "load_factor": 1.0},
  {"robot": "rozum", "entries": 1024, "memory_kb": 106.0,
   "probe_depth_mean": null, "probe_depth_p99": null, "load_factor": null}],
 "dse_levels": [
  {"robot": "drone", "levels": 2, "latency_ms_mean": 0.12},
  {"robot": "drone", "levels": 3, "latency_ms_mean": 0.1},
  {"robot": "rozum", "levels": 2, "latency_ms_mean": 3.5},
  {"robot": "rozum", "levels": 3, "latency_ms_mean": null}],
 "breakdown": {
  "area_mm2": {"sampling": 0.001, "neighbor_search": 0.2, "collision_check": 0.4,
               "memories": 0.6},
  "power_mw": {"sampling": 0.1, "neighbor_search": 30.0, "collision_check": 45.0,
               "memories": null}},
 "scaling": {"tree_setting": "640/160",
  "tree": [
   {"design": "scalempa", "unit": "cycles", "nodes_mean": 1400, "cost_per_iteration": 73,
    "complete": true},
   {"design": "scalempa", "unit": "cycles", "nodes_mean": 2800, "cost_per_iteration": 74,
    "complete": true},
   {"design": "moped", "unit": "cycles", "nodes_mean": 1400, "cost_per_iteration": 140,
    "complete": true},
   {"design": "moped", "unit": "cycles", "nodes_mean": 2800, "cost_per_iteration": null,
    "complete": false},
   {"design": "tree", "unit": "host ns", "nodes_mean": 1400, "cost_per_iteration": 40000,
    "complete": true},
   {"design": "tree", "unit": "host ns", "nodes_mean": 2800, "cost_per_iteration": 52000,
    "complete": true}],
  "slopes": [{"design": "scalempa", "slope": 0.02, "slope_ci95": [-0.1, 0.14]},
             {"design": "tree", "slope": 0.38, "slope_ci95": null, "work_slope": 0.3}]},
 "paper_comparison": [{"section": "hardware", "quantity": "latency drone (ms)",
                       "paper": "3.6", "ours": "0.1", "within": false, "note": "fixture"}]
})json");
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The figure files under DIR/figures, by name.
std::map<std::string, std::string> figure_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : entries(dir / "figures")) files[e] = slurp(dir / "figures" / e);
  return files;
}

std::string png_problem(const std::string& bytes) {
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  if (!starts_with(bytes, kSignature)) return "does not start with the PNG signature";
  if (bytes.find("IEND") == std::string::npos) return "has no IEND chunk";
  if (bytes.find("Software") != std::string::npos) return "names the software (metadata)";
  return "";
}

std::string svg_problem(const std::string& text) {
  if (!starts_with(text, "<?xml")) return "does not start with an XML declaration";
  if (text.find("<svg") == std::string::npos) return "has no <svg> element";
  const std::string body = text.substr(0, text.find_last_not_of(" \n") + 1);
  if (body.size() < 6 || body.compare(body.size() - 6, 6, "</svg>") != 0)
    return "does not end with </svg>";
  if (text.find("<dc:date>") != std::string::npos) return "holds a date";
  return "";
}

class PlotTest : public ::testing::Test {
 protected:
  // One run on the whole fixture, shared by the tests that only read its figures.
  static void SetUpTestSuite() {
    if (!have_matplotlib()) return;
    dir_ = new TempDir("scalempa-plot");
    dir_->write("evaluate.json", fixture().dump(1));
    first_ = new ProcResult(plot(dir_->path()));
  }
  static void TearDownTestSuite() {
    delete first_;
    delete dir_;
    first_ = nullptr;
    dir_ = nullptr;
  }
  void SetUp() override {
    if (first_ == nullptr)
      GTEST_SKIP() << kPython << " cannot import matplotlib "
                   << "(apt-get install --no-install-recommends python3-matplotlib)";
  }
  static TempDir* dir_;
  static ProcResult* first_;
};
TempDir* PlotTest::dir_ = nullptr;
ProcResult* PlotTest::first_ = nullptr;

TEST_F(PlotTest, WritesEveryFigureAsPngAndSvg) {
  ASSERT_EQ(first_->exit_code, 0) << first_->describe();
  EXPECT_EQ(count_lines(first_->out), kFigures.size()) << first_->out;
  EXPECT_EQ(first_->err.find("skipped"), std::string::npos) << first_->err;
  const auto files = figure_files(dir_->path());
  EXPECT_EQ(files.size(), 2 * kFigures.size())
      << "figures/: " << join(entries(dir_->path() / "figures"));
  for (const auto& name : kFigures) {
    SCOPED_TRACE(name);
    EXPECT_NE(first_->out.find(name + ".png"), std::string::npos) << first_->out;
    ASSERT_TRUE(files.count(name + ".png")) << "no " << name << ".png";
    ASSERT_TRUE(files.count(name + ".svg")) << "no " << name << ".svg";
    EXPECT_EQ(png_problem(files.at(name + ".png")), "");
    EXPECT_EQ(svg_problem(files.at(name + ".svg")), "");
  }
  // Each SVG parses as XML with an <svg> root (Python's own parser; no matplotlib needed).
  std::vector<std::string> argv{kPython, "-c",
                                "import sys, xml.etree.ElementTree as E\n"
                                "for f in sys.argv[1:]: print(E.parse(f).getroot().tag)"};
  for (const auto& name : kFigures)
    argv.push_back((dir_->path() / "figures" / (name + ".svg")).string());
  const ProcResult xml = run_process(argv);
  ASSERT_EQ(xml.exit_code, 0) << xml.describe();
  std::string roots;
  for (std::size_t i = 0; i < kFigures.size(); ++i) roots += "{http://www.w3.org/2000/svg}svg\n";
  EXPECT_EQ(xml.out, roots);
}

TEST_F(PlotTest, RerunWritesTheSameBytes) {
  ASSERT_EQ(first_->exit_code, 0) << first_->describe();
  const auto before = figure_files(dir_->path());
  const ProcResult again = plot(dir_->path());
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_EQ(again.out, first_->out);
  const auto after = figure_files(dir_->path());
  ASSERT_EQ(before.size(), after.size()) << join(entries(dir_->path() / "figures"));
  for (const auto& [name, bytes] : before) {
    ASSERT_TRUE(after.count(name)) << name;
    EXPECT_TRUE(after.at(name) == bytes) << name << " differs between two runs";
  }
  EXPECT_TRUE(temporaries(dir_->path()).empty());
}

TEST_F(PlotTest, LeftOutOrEmptyPartSkipsOnlyItsFigure) {
  TempDir dir("scalempa-plot");
  nlohmann::json j = fixture();
  j.erase("ablation");
  j["dse_levels"] = nlohmann::json::array();
  j.erase("cpu");  // latency_per_setting is still drawn, the accelerator alone
  dir.write("evaluate.json", j.dump(1));
  const ProcResult r = plot(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(count_lines(r.out), kFigures.size() - 2) << r.out;
  std::size_t skipped = 0;
  for (std::size_t at = 0; (at = r.err.find("plot.py: skipped ", at)) != std::string::npos; ++at)
    ++skipped;
  EXPECT_EQ(skipped, 2u) << r.err;
  EXPECT_NE(r.err.find("skipped ablation: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped dse_levels: "), std::string::npos) << r.err;
  const auto files = figure_files(dir.path());
  for (const auto& name : kFigures) {
    const bool left_out = name == "ablation" || name == "dse_levels";
    EXPECT_EQ(files.count(name + ".png"), left_out ? 0u : 1u) << name;
    EXPECT_EQ(files.count(name + ".svg"), left_out ? 0u : 1u) << name;
  }
}

TEST_F(PlotTest, EveryPartNullSkipsEveryFigureWithoutFailing) {
  TempDir dir("scalempa-plot");
  nlohmann::json j = fixture();
  for (const char* part :
       {"accelerator", "ablation", "multires", "dse_parallelism", "dse_memory", "dse_levels"}) {
    for (auto& row : j[part])
      for (auto& [key, value] : row.items())
        if (value.is_number()) value = nullptr;
  }
  for (auto& row : j["scaling"]["tree"])
    for (auto& [key, value] : row.items())
      if (value.is_number()) value = nullptr;
  for (auto& [module, value] : j["breakdown"]["area_mm2"].items()) value = nullptr;
  for (auto& [module, value] : j["breakdown"]["power_mw"].items()) value = nullptr;
  dir.write("evaluate.json", j.dump(1));
  const ProcResult r = plot(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(r.out, "");
  for (const auto& name : kFigures)
    EXPECT_NE(r.err.find("skipped " + name + ": "), std::string::npos) << name << ": " << r.err;
  EXPECT_TRUE(figure_files(dir.path()).empty());
}

TEST_F(PlotTest, MissingEvaluateJsonIsOneLineAndExitTwo) {
  TempDir dir("scalempa-plot");
  const ProcResult r = plot(dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find((dir.path() / "evaluate.json").string()), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir.path() / "figures"));
}

}  // namespace
}  // namespace scalempa
