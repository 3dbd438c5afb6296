// `scalempa sweep` expansion, seen through `--emit parallel` (which lays out the sweep folder and
// runs nothing): the order of cross and zip points, ranges, keys from the resolved config, and
// bad sweep files, which end in one error line naming the file and the key, exit status 2.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using Json = nlohmann::json;

// A sweep of the drone config on tiny workloads, with `rest` (mode, axes) after the fixed part.
std::string small_sweep(const std::string& rest) {
  return "base: " + config("drone") +
         "\nset:\n  workload.tasks: 1\n  workload.workspace: 40\n  workload.obstacles: 10\n" + rest;
}

// Expands the sweep file `text` into a fresh folder and returns its sweep.json.
Json expand(const TempDir& tmp, const std::string& text, const std::string& name = "s") {
  const std::string file = tmp.write(name + ".yaml", text);
  const std::string out = tmp.str(name + "-out");
  const ProcResult r = scalempa({"sweep", file, "--emit", "parallel", "--out", out});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  return Json::parse(slurp(out + "/sweep.json"));
}

std::vector<std::string> values_of(const Json& sweep, const std::string& axis) {
  std::vector<std::string> v;
  for (const auto& p : sweep["points"]) v.push_back(p["axes"][axis].get<std::string>());
  return v;
}

TEST(SweepExpand, CrossModeVariesTheFirstAxisSlowestAndRangesAreInclusive) {
  TempDir tmp("scalempa-sweep");
  const Json s = expand(tmp, small_sweep("axes:\n  architecture.parallelism: [1, 2]\n"
                                         "  architecture.memories.exploration_tree.ports: "
                                         "{from: 1, to: 3, step: 1}\n"));
  ASSERT_EQ(s["points"].size(), 6u);
  EXPECT_EQ(values_of(s, "architecture.parallelism"),
            (std::vector<std::string>{"1", "1", "1", "2", "2", "2"}));
  EXPECT_EQ(values_of(s, "architecture.memories.exploration_tree.ports"),
            (std::vector<std::string>{"1", "2", "3", "1", "2", "3"}));
  std::set<std::string> keys;
  for (std::size_t i = 0; i < s["points"].size(); ++i) {
    const Json& p = s["points"][i];
    EXPECT_EQ(p["index"].get<int>(), static_cast<int>(i));
    const std::string key = p["key"].get<std::string>();
    EXPECT_EQ(key.size(), 16u);
    EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos) << key;
    keys.insert(key);
    const std::string command = p["command"].get<std::string>();
    EXPECT_NE(command.find("--set architecture.parallelism=" +
                           p["axes"]["architecture.parallelism"].get<std::string>()),
              std::string::npos)
        << command;
    EXPECT_NE(command.find("--set workload.tasks=1"), std::string::npos) << command;
    EXPECT_NE(command.find("--report "), std::string::npos) << command;
  }
  EXPECT_EQ(keys.size(), 6u) << "six different configs must have six keys";
}

TEST(SweepExpand, ZipModePairsTheAxesValueByValue) {
  TempDir tmp("scalempa-sweep");
  const Json s = expand(tmp, small_sweep("mode: zip\naxes:\n  architecture.parallelism: [1, 2, 4]\n"
                                         "  architecture.memories.exploration_tree.ports: "
                                         "[3, 2, 1]\n"));
  ASSERT_EQ(s["points"].size(), 3u);
  EXPECT_EQ(values_of(s, "architecture.parallelism"), (std::vector<std::string>{"1", "2", "4"}));
  EXPECT_EQ(values_of(s, "architecture.memories.exploration_tree.ports"),
            (std::vector<std::string>{"3", "2", "1"}));
}

TEST(SweepExpand, FractionalRangeStepsAreComputedWithoutDrift) {
  TempDir tmp("scalempa-sweep");
  const Json s =
      expand(tmp, small_sweep("axes:\n  planner.stride: {from: 0.5, to: 1.1, step: 0.1}\n"));
  EXPECT_EQ(values_of(s, "planner.stride"),
            (std::vector<std::string>{"0.5", "0.6", "0.7", "0.8", "0.9", "1", "1.1"}));
}

TEST(SweepExpand, KeysFollowTheResolvedConfigNotTheSpelling) {
  TempDir tmp("scalempa-sweep");
  // The drone config's stride is 2.0: "2.0" and "2" resolve to the same config, 3.0 does not.
  const std::string base = tmp.write("drone.yaml", slurp(config("drone")));
  const std::string text = "base: drone.yaml\naxes:\n  planner.stride: [2.0, 2, 3.0]\n";
  const Json a = expand(tmp, text, "a");
  ASSERT_EQ(a["points"].size(), 3u);
  EXPECT_EQ(a["points"][0]["key"], a["points"][1]["key"]);
  EXPECT_NE(a["points"][0]["key"], a["points"][2]["key"]);

  // An edit to the base config changes the keys of the points it changes.
  std::string edited = slurp(base);
  const auto at = edited.find("seed: 1");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 7, "seed: 2");
  tmp.write("drone.yaml", edited);
  const Json b = expand(tmp, text, "b");
  EXPECT_NE(a["points"][0]["key"], b["points"][0]["key"]);
  EXPECT_NE(a["points"][2]["key"], b["points"][2]["key"]);
}

struct BadSweep {
  const char* name;
  std::string body;  // after base:
  const char* key;   // the key path the error must name
};

class SweepBadFile : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepBadFile, EndsInOneErrorLineNamingTheFileAndKey) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("bad.yaml", GetParam().body);
  const std::string out = tmp.str("out");
  const ProcResult r = scalempa({"sweep", file, "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, {file}), "") << r.err;
  EXPECT_TRUE(starts_with(r.err, "scalempa: error: " + file)) << r.err;
  EXPECT_NE(r.err.find(GetParam().key), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a bad sweep must not leave a folder behind";
}

const std::string kAxis = "axes:\n  architecture.parallelism: [1, 2]\n";

INSTANTIATE_TEST_SUITE_P(
    SweepFiles, SweepBadFile,
    ::testing::Values(
        BadSweep{"UnknownTopLevelKey", small_sweep(kAxis + "points: 3\n"), "points: unknown key"},
        BadSweep{"NoBase", kAxis, "base:"},
        BadSweep{"MissingBaseFile", "base: nowhere.yaml\n" + kAxis, "base: cannot read"},
        BadSweep{"ZeroStep",
                 small_sweep("axes:\n  architecture.parallelism: {from: 1, to: 4, step: 0}\n"),
                 "axes.architecture.parallelism.step: must be > 0"},
        BadSweep{"NegativeStep",
                 small_sweep("axes:\n  architecture.parallelism: {from: 1, to: 4, step: -1}\n"),
                 "axes.architecture.parallelism.step"},
        BadSweep{"UnknownRangeKey",
                 small_sweep("axes:\n  architecture.parallelism: {from: 1, upto: 4}\n"),
                 "axes.architecture.parallelism.upto"},
        BadSweep{"ZipOfUnequalLengths",
                 small_sweep("mode: zip\naxes:\n  architecture.parallelism: [1, 2]\n"
                             "  planner.stride: [1, 2, 3]\n"),
                 "axes.planner.stride: has 3 values"},
        BadSweep{"NoAxes", small_sweep("axes: {}\n"), "axes: a sweep needs at least one axis"},
        BadSweep{"AxesMissing", small_sweep(""), "axes:"},
        BadSweep{"EmptyAxis", small_sweep("axes:\n  architecture.parallelism: []\n"),
                 "axes.architecture.parallelism: has no values"},
        BadSweep{"UnknownMode", small_sweep("mode: diagonal\n" + kAxis), "mode: 'diagonal'"},
        BadSweep{"PlannerWithRun", small_sweep("planner: grid\n" + kAxis), "planner: only with"},
        BadSweep{"AxisAlsoFixed", small_sweep("axes:\n  workload.tasks: [1, 2]\n"),
                 "axes.workload.tasks: also fixed under set"},
        BadSweep{"DuplicateKey", small_sweep(kAxis + "axes:\n  planner.stride: [1]\n"), "axes"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace scalempa
