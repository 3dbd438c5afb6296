// Named config files resolve where the user put them (resolve_config): a copy of configs/ used
// from that copy loads the copy's robot, architecture and technology table, also for a name
// typed in --set; SCALEMPA_CONFIG_DIR and then the build's data folder fill in what the copy
// lacks; every file loaded is listed (config_sources) by check-config and in the reports; a
// name found nowhere is one error line naming the file, line and key and every place looked.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "models/config/resolve_config.h"
#include "models/config/run_config.h"
#include "models/util/input_error.h"

namespace scalempa::cli_harness {
namespace {

// Sets SCALEMPA_CONFIG_DIR for the scope of a test (in this process).
class ConfigDirEnv {
 public:
  explicit ConfigDirEnv(const std::string& dir) {
    if (const char* old = std::getenv("SCALEMPA_CONFIG_DIR")) {
      old_ = old;
      had_ = true;
    }
    ::setenv("SCALEMPA_CONFIG_DIR", dir.c_str(), 1);
  }
  ~ConfigDirEnv() {
    if (had_) {
      ::setenv("SCALEMPA_CONFIG_DIR", old_.c_str(), 1);
    } else {
      ::unsetenv("SCALEMPA_CONFIG_DIR");
    }
  }
  ConfigDirEnv(const ConfigDirEnv&) = delete;
  ConfigDirEnv& operator=(const ConfigDirEnv&) = delete;

 private:
  std::string old_;
  bool had_ = false;
};

// Replaces the one line starting `key:` in `file`.
void set_line(const fs::path& file, const std::string& key, const std::string& line) {
  std::string text = slurp(file);
  const std::size_t at = text.rfind("\n" + key + ":") + 1;
  ASSERT_NE(at, 0u) << file << " has no " << key;
  text.replace(at, text.find('\n', at) - at, line);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

// A copy of configs/ named `copy` (not `configs`: its robots/, arch/ and tech/ folders make it a
// config root) whose default architecture runs at 250 MHz and whose p4 preset at 125 MHz.
class CopiedConfigs : public ::testing::Test {
 protected:
  void SetUp() override {
    copy_ = dir_.path() / "copy";
    fs::copy(configs(), copy_, fs::copy_options::recursive);
    set_line(copy_ / "arch/scalempa.yaml", "clock_mhz", "clock_mhz: 250");
    set_line(copy_ / "arch/scalempa-p4.yaml", "clock_mhz", "clock_mhz: 125");
  }
  std::string in_copy(const std::string& name) const { return (copy_ / name).string(); }

  TempDir dir_{"scalempa-resolve"};
  fs::path copy_;
};

void expect_source(const ConfigSource& s, const std::string& role, const std::string& path,
                   const std::string& found) {
  EXPECT_EQ(s.role, role);
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.found, found);
}

TEST_F(CopiedConfigs, NamesResolveInTheCopyTheConfigIsIn) {
  const RunConfig c = load_run_config(in_copy("drone.yaml"));
  EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 250);
  ASSERT_EQ(c.sources.size(), 4u);
  expect_source(c.sources[0], "config", in_copy("drone.yaml"), "");
  expect_source(c.sources[1], "robot", in_copy("robots/drone.yaml"), "config root");
  EXPECT_EQ(c.sources[1].named_by, in_copy("drone.yaml") + ":2");
  expect_source(c.sources[2], "architecture", in_copy("arch/scalempa.yaml"), "config root");
  EXPECT_EQ(c.sources[2].named_by, in_copy("drone.yaml") + ":10");
  // The architecture's tech: 28nm, from arch/: the root above it.
  expect_source(c.sources[3], "architecture.tech", in_copy("tech/28nm.yaml"), "config root");
  EXPECT_EQ(c.sources[3].named_by, in_copy("arch/scalempa.yaml") + ":5");
  // The shipped configs are untouched: still 500 MHz.
  EXPECT_DOUBLE_EQ(load_run_config(config("drone")).architecture.clock_mhz, 500);
}

TEST_F(CopiedConfigs, ATechTableEditedInTheCopyIsTheOneUsed) {
  set_line(copy_ / "tech/28nm.yaml", "name", "name: copied-28nm");
  EXPECT_EQ(load_run_config(in_copy("drone.yaml")).architecture.tech.name, "copied-28nm");
  // The default table of a config that names none comes from the same root.
  dir_.write("copy/bare.yaml", "robot: drone\n");
  const RunConfig bare = load_run_config(in_copy("bare.yaml"));
  EXPECT_EQ(bare.architecture.tech.name, "copied-28nm");
  ASSERT_EQ(bare.sources.size(), 3u);
  expect_source(bare.sources[2], "architecture.tech", in_copy("tech/28nm.yaml"), "config root");
  EXPECT_EQ(bare.sources[2].named_by, "default");
}

TEST_F(CopiedConfigs, ANameInASetResolvesAsIfTheTopFileNamedIt) {
  Overrides o;
  add_override(o, "architecture=scalempa-p4");
  const RunConfig c = load_run_config(in_copy("drone.yaml"), o);
  EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 125);
  EXPECT_EQ(c.architecture.parallelism, 4);
  ASSERT_EQ(c.sources.size(), 4u);
  expect_source(c.sources[2], "architecture", in_copy("arch/scalempa-p4.yaml"), "config root");
  EXPECT_EQ(c.sources[2].named_by, "--set architecture=scalempa-p4");
  expect_source(c.sources[3], "architecture.tech", in_copy("tech/28nm.yaml"), "config root");
}

TEST_F(CopiedConfigs, AConfigInASubfolderUsesTheRootAboveIt) {
  dir_.write("copy/studies/fast.yaml", "robot: viperx300\narchitecture: scalempa\n");
  const RunConfig c = load_run_config(in_copy("studies/fast.yaml"));
  EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 250);
  ASSERT_EQ(c.sources.size(), 4u);
  expect_source(c.sources[1], "robot", in_copy("robots/viperx300.yaml"), "config root");
  expect_source(c.sources[2], "architecture", in_copy("arch/scalempa.yaml"), "config root");
}

TEST_F(CopiedConfigs, WhatARootLacksComesFromConfigDirThenTheData) {
  // A user's folder with an architecture of its own and nothing else.
  const fs::path mine = dir_.path() / "mine";
  fs::create_directories(mine / "arch");
  fs::copy_file(copy_ / "arch/scalempa.yaml", mine / "arch/slow.yaml");
  set_line(mine / "arch/slow.yaml", "clock_mhz", "clock_mhz: 100");
  const std::string top = dir_.write("mine/run.yaml", "robot: drone\narchitecture: slow\n");
  RunConfig c = load_run_config(top);
  EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 100);
  ASSERT_EQ(c.sources.size(), 4u);
  expect_source(c.sources[1], "robot", data_config_dir() + "/robots/drone.yaml", "data dir");
  expect_source(c.sources[2], "architecture", (mine / "arch/slow.yaml").string(), "config root");
  expect_source(c.sources[3], "architecture.tech", data_config_dir() + "/tech/28nm.yaml",
                "data dir");
  {
    // With SCALEMPA_CONFIG_DIR the copy fills in before the data folder.
    set_line(copy_ / "tech/28nm.yaml", "name", "name: env-28nm");
    const ConfigDirEnv env(copy_.string());
    c = load_run_config(top);
    EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 100);  // the root still comes first
    expect_source(c.sources[1], "robot", in_copy("robots/drone.yaml"), "SCALEMPA_CONFIG_DIR");
    expect_source(c.sources[3], "architecture.tech", in_copy("tech/28nm.yaml"),
                  "SCALEMPA_CONFIG_DIR");
    EXPECT_EQ(c.architecture.tech.name, "env-28nm");
  }
}

TEST_F(CopiedConfigs, AFileOutsideAnyRootUsesConfigDir) {
  const std::string lone = dir_.write("lone.yaml", "robot: drone\narchitecture: scalempa\n");
  EXPECT_DOUBLE_EQ(load_run_config(lone).architecture.clock_mhz, 500);  // the data folder's
  const ConfigDirEnv env(copy_.string());
  const RunConfig c = load_run_config(lone);
  EXPECT_DOUBLE_EQ(c.architecture.clock_mhz, 250);
  expect_source(c.sources[2], "architecture", in_copy("arch/scalempa.yaml"), "SCALEMPA_CONFIG_DIR");
  // Its tech: 28nm is beside the architecture file, in the copy's root.
  expect_source(c.sources[3], "architecture.tech", in_copy("tech/28nm.yaml"), "config root");
}

TEST_F(CopiedConfigs, APathIsTakenFromTheFileAndNowhereElse) {
  fs::copy_file(copy_ / "arch/scalempa.yaml", dir_.path() / "other.yaml");
  const std::string top = dir_.write("copy/p.yaml", "robot: drone\narchitecture: ../other.yaml\n");
  const RunConfig c = load_run_config(top);
  expect_source(c.sources[2], "architecture", (dir_.path() / "other.yaml").string(), "path");
  // A path typed in --set is the working directory's; here an absolute one.
  Overrides o;
  add_override(o, "architecture=" + in_copy("arch/scalempa-p4.yaml"));
  EXPECT_DOUBLE_EQ(load_run_config(top, o).architecture.clock_mhz, 125);
}

// check-config from the copy, run where the copy is (relative paths stay relative).
TEST_F(CopiedConfigs, CheckConfigFromTheCopyShowsItsValuesAndFiles) {
  const ProcResult r = scalempa({"check-config", "copy/drone.yaml"}, 20, dir_.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n  clock_mhz: 250.0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# copy/drone.yaml: valid. Resolved config:\n"
                       "# config_sources:\n"
                       "#   - {\"role\":\"config\",\"path\":\"copy/drone.yaml\"}\n"
                       "#   - {\"role\":\"robot\",\"path\":\"copy/robots/drone.yaml\",\"named_by\":"
                       "\"copy/drone.yaml:2\",\"found\":\"config root\"}\n"
                       "#   - {\"role\":\"architecture\",\"path\":\"copy/arch/scalempa.yaml\","
                       "\"named_by\":\"copy/drone.yaml:10\",\"found\":\"config root\"}\n"
                       "#   - {\"role\":\"architecture.tech\",\"path\":\"copy/tech/28nm.yaml\","
                       "\"named_by\":\"copy/arch/scalempa.yaml:5\",\"found\":\"config root\"}\n"),
            std::string::npos)
      << r.out;
  // From inside the copy the same files, spelled from there.
  const ProcResult in = scalempa(
      {"check-config", "drone.yaml", "--set", "architecture=scalempa-p4"}, 20, copy_.string());
  ASSERT_EQ(in.exit_code, 0) << in.err;
  EXPECT_NE(in.out.find("\n  clock_mhz: 125.0\n"), std::string::npos) << in.out;
  EXPECT_NE(in.out.find("{\"role\":\"architecture\",\"path\":\"arch/scalempa-p4.yaml\","
                        "\"named_by\":\"--set architecture=scalempa-p4\",\"found\":\"config "
                        "root\"}"),
            std::string::npos)
      << in.out;
}

TEST_F(CopiedConfigs, PlanReportListsTheFilesLoaded) {
  const ProcResult r = scalempa({"plan", "copy/drone.yaml", "--planner", "grid", "--set",
                                 "workload.tasks=1", "--no-wall-time", "--report", "plan.json"},
                                60, dir_.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(dir_.path() / "plan.json"));
  const auto& sources = report.at("config_sources");
  ASSERT_EQ(sources.size(), 4u) << sources;
  EXPECT_EQ(sources[0], nlohmann::json({{"role", "config"}, {"path", "copy/drone.yaml"}}));
  EXPECT_EQ(sources[2].at("path"), "copy/arch/scalempa.yaml");
  EXPECT_EQ(sources[3].at("path"), "copy/tech/28nm.yaml");
  EXPECT_EQ(report.at("config").at("architecture").at("clock_mhz"), 250.0);
}

TEST_F(CopiedConfigs, SetConfigDirReachesAConfigOutsideAnyRoot) {
  dir_.write("lone.yaml", "robot: drone\narchitecture: scalempa\n");
  ProcOptions o;
  o.cwd = dir_.path().string();
  const ProcResult r = run_process(
      {"/usr/bin/env", "SCALEMPA_CONFIG_DIR=copy", binary(), "check-config", "lone.yaml"}, o);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n  clock_mhz: 250.0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"role\":\"architecture\",\"path\":\"copy/arch/scalempa.yaml\","
                       "\"named_by\":\"lone.yaml:2\",\"found\":\"SCALEMPA_CONFIG_DIR\"}"),
            std::string::npos)
      << r.out;
}

TEST_F(CopiedConfigs, ANameFoundNowhereIsOneLineListingWhereItLooked) {
  dir_.write("copy/typo.yaml", "robot: drone\narchitecture: scalemap\n");
  const std::vector<std::string> args{"check-config", "copy/typo.yaml"};
  ProcOptions o;
  o.cwd = dir_.path().string();
  std::vector<std::string> argv{"/usr/bin/env", "SCALEMPA_CONFIG_DIR=elsewhere", binary()};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcResult r = run_process(argv, o);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(error_line_problem(r.err, command_sources({"check-config", "copy/typo.yaml"})), "")
      << r.err;
  // The names the folders looked in hold: the copy's and the data folder's (the same files).
  const auto known = [](const std::string& folder) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(fs::path(configs()) / folder))
      if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return list;
  };
  EXPECT_EQ(r.err,
            "scalempa: error: copy/typo.yaml:2: architecture: cannot find 'scalemap' "
            "(known architectures: " +
                known("arch") +
                "; looked for copy/arch/scalemap.yaml, elsewhere/arch/scalemap.yaml, " +
                data_config_dir() + "/arch/scalemap.yaml)\n");
  // A typo in a --set: blamed on the --set.
  const ProcResult set =
      scalempa({"check-config", "copy/drone.yaml", "--set", "robot=dron"}, 20, o.cwd);
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_EQ(set.err,
            "scalempa: error: --set robot=dron: robot: cannot find 'dron' (known robots: " +
                known("robots") + "; looked for copy/robots/dron.yaml, " + data_config_dir() +
                "/robots/dron.yaml)\n");
}

}  // namespace
}  // namespace scalempa::cli_harness
