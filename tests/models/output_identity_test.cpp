// Outputs are compared as files, not as strings: two spellings of one file (D/./x, D//x, a hard
// link, a symbolic link to a folder) are the same output, an input named as an output is
// refused, a symbolic link at an output path is followed (its target gets the new content, the
// link stays), and an empty output path names its flag. Each refusal is one exit-2 line naming
// both flags, with the files on disk as they were.
#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bad_input_harness.h"
#include "cli_harness.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using namespace bad_input;

class OutputIdentity : public BadInput {
 protected:
  // `args` is refused with one line holding every one of `parts`, and the folder holds exactly
  // `kept` (name -> content) afterwards, plus the folders and links in `others`.
  void expect_refused(const Args& args, const std::vector<std::string>& parts,
                      const std::map<std::string, std::string>& kept,
                      const std::set<std::string>& others = {}) const {
    std::set<std::string> names = others;
    for (const auto& [name, content] : kept) names.insert(name);
    expect_rejected(args, parts, names);
    for (const auto& [name, content] : kept)
      EXPECT_EQ(slurp(dir() / name), content) << name << " changed by " << command_line(args);
  }

  std::string tasks_file() const { return drone_task_file("tasks.json", "", ""); }
};

const Args kRun = cat({"run", config("drone")}, kSmall);
const Args kPlan = cat({"plan", config("drone")}, kSmall);

TEST_F(OutputIdentity, TwoSpellingsOfOneOutputAreRefused) {
  // Was exit 0 with the VCD in x.json and the report lost.
  expect_refused(cat(kRun, {"--report", path("x.json"), "--vcd", dir().string() + "/./x.json"}),
                 {"--vcd", "--report"}, {});
  // Was exit 2 with a half-written y.json left.
  expect_refused(cat(kPlan, {"--report", path("y.json"), "--csv", dir().string() + "//y.json"}),
                 {"--csv", "--report"}, {});
  expect_refused(cat(kRun, {"--report", path("z.json"), "--trace", path("sub/../z.json")}),
                 {"--trace", "--report"}, {});
  fs::create_directories(path("sub"));
  expect_refused(cat(kRun, {"--report", path("z.json"), "--trace", path("sub/../z.json")}),
                 {"--trace", "--report"}, {}, {"sub"});
}

TEST_F(OutputIdentity, AHardLinkOrALinkedFolderIsTheSameFile) {
  dir_->write("old.json", "old\n");
  ASSERT_EQ(link(path("old.json").c_str(), path("hard.json").c_str()), 0);
  expect_refused(cat(kRun, {"--report", path("old.json"), "--trace", path("hard.json")}),
                 {"--trace", "--report"}, {{"old.json", "old\n"}, {"hard.json", "old\n"}});
  fs::create_directories(path("real"));
  fs::create_directory_symlink("real", path("alias"));
  expect_refused(cat(kPlan, {"--report", path("real/p.json"), "--csv", path("alias/p.json")}),
                 {"--csv", "--report"}, {{"old.json", "old\n"}, {"hard.json", "old\n"}},
                 {"real", "alias"});
}

TEST_F(OutputIdentity, AnInputNamedAsAnOutputIsRefused) {
  const std::string tasks = tasks_file();
  const std::string text = slurp(tasks);
  // Was: the task file overwritten by the report.
  expect_refused(cat(kRun, {"--tasks", tasks, "--report", tasks}), {"--tasks", "--report"},
                 {{"tasks.json", text}});
  expect_refused(cat(kPlan, {"--tasks", tasks, "--report", path("p.json"), "--csv",
                             dir().string() + "/./tasks.json"}),
                 {"--tasks", "--csv"}, {{"tasks.json", text}});
  // The task file the config names.
  expect_refused(
      cat(kPlan, {"--set", "workload.tasks_file=" + tasks, "--report", path("tasks.json")}),
      {"workload.tasks_file", "--report"}, {{"tasks.json", text}});
  // The config itself, and a file it loads (the robot file).
  const std::string config_text = slurp(config("drone"));
  const std::string cfg = dir_->write("drone.yaml", config_text);
  expect_refused({"plan", cfg, "--report", cfg}, {"config", "--report"},
                 {{"tasks.json", text}, {"drone.yaml", config_text}});
  // (A copy beside the copied config, which is where the config's `robot: drone` is found.)
  const std::string robot_text = slurp(configs() + "/robots/drone.yaml");
  const std::string robot = dir_->write("robots/drone.yaml", robot_text);
  expect_refused(
      {"netlist", cfg, "--dot", robot}, {"robot file", "--dot"},
      {{"tasks.json", text}, {"drone.yaml", config_text}, {"robots/drone.yaml", robot_text}},
      {"robots"});
  // compare's reports, and a symbolic link to an input.
  const std::string a = dir_->write("a.json", "{}\n");
  const std::map<std::string, std::string> all = {{"tasks.json", text},
                                                  {"drone.yaml", config_text},
                                                  {"robots/drone.yaml", robot_text},
                                                  {"a.json", "{}\n"}};
  expect_refused({"compare", a, a, "--json", a}, {"--json", "A"}, all, {"robots"});
  fs::create_symlink("tasks.json", path("link.json"));
  expect_refused(cat(kRun, {"--tasks", tasks, "--report", path("link.json")}),
                 {"--tasks", "--report"}, all, {"robots", "link.json"});
}

TEST_F(OutputIdentity, TheSweepFolderIsNoPlaceForTheDatabase) {
  fs::create_directories(path("s/points/k"));
  const std::set<std::string> made = {"s", "s/points", "s/points/k"};
  expect_refused({"sweep", "collect", path("s"), "--ompl-db", path("s/results.csv")},
                 {"--ompl-db", "results.csv"}, {}, made);
  expect_refused({"sweep", "collect", path("s"), "--ompl-db", path("s/points/k/report.json")},
                 {"--ompl-db", "points"}, {}, made);
  // An earlier emission's manifest, which queued array tasks still read.
  dir_->write("s/manifest-2.tsv", "0\tk\n");
  expect_refused({"sweep", "collect", path("s"), "--ompl-db", path("s/manifest-2.tsv")},
                 {"--ompl-db", "manifest-2.tsv"}, {{"s/manifest-2.tsv", "0\tk\n"}}, made);
}

TEST_F(OutputIdentity, BenchOutputsAreComparedBeforeAnyRun) {
  const ProcResult r =
      expect_rejected({"bench-planners", "--tasks", "1", "--settings", "drone", "--out",
                       path("b.md"), "--json", dir().string() + "/./b.md"},
                      {"--json", "--out"});
  EXPECT_LT(r.seconds, 5) << "the outputs were not checked before the runs";
}

TEST_F(OutputIdentity, ASymbolicLinkAtAnOutputIsFollowed) {
  dir_->write("target.json", "old\n");
  fs::create_symlink("target.json", path("report.json"));
  fs::create_directories(path("sub"));
  fs::create_symlink("sub/csv.txt", path("csv-link"));  // dangling: its target is created
  const Args args =
      cat(kPlan, {"--report", path("report.json"), "--csv", path("csv-link"), "--no-wall-time"});
  const ProcResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << command_line(args) << ": " << r.describe();
  for (const char* name : {"report.json", "csv-link"}) {
    std::error_code ec;
    EXPECT_TRUE(fs::is_symlink(path(name), ec)) << name << " is no longer a link";
  }
  EXPECT_EQ(fs::read_symlink(path("report.json")), fs::path("target.json"));
  EXPECT_EQ(report_problem(path("target.json")), "");
  EXPECT_TRUE(fs::is_regular_file(path("sub/csv.txt")));
  EXPECT_EQ(join(entries(dir())),
            join({"target.json", "report.json", "sub", "sub/csv.txt", "csv-link"}));
  // The same through write_file_atomically (gen-tasks --out) and for a run's VCD.
  fs::create_symlink("sub/tasks.json", path("tasks-link"));
  const ProcResult g = run({"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1",
                            "--out", path("tasks-link")});
  ASSERT_EQ(g.exit_code, 0) << g.describe();
  EXPECT_TRUE(fs::is_symlink(path("tasks-link")));
  EXPECT_TRUE(fs::is_regular_file(path("sub/tasks.json")));
  dir_->write("sub/old.vcd", "old\n");
  fs::create_symlink("sub/old.vcd", path("v.vcd"));
  const ProcResult v = run(cat(kRun, {"--report", path("r.json"), "--vcd", path("v.vcd")}));
  ASSERT_EQ(v.exit_code, 0) << v.describe();
  EXPECT_TRUE(fs::is_symlink(path("v.vcd")));
  EXPECT_NE(slurp(path("sub/old.vcd")).find("$enddefinitions"), std::string::npos);
  EXPECT_EQ(temporaries(dir()), std::vector<std::string>{});
}

TEST_F(OutputIdentity, AnEmptyOutputPathNamesItsFlag) {
  for (const auto& [args, flag] : std::vector<std::pair<Args, std::string>>{
           {cat(kRun, {"--report", ""}), "--report"},
           {cat(kRun, {"--report", path("r.json"), "--vcd", ""}), "--vcd"},
           {cat(kRun, {"--report", path("r.json"), "--trace", ""}), "--trace"},
           {cat(kPlan, {"--report", path("r.json"), "--csv", ""}), "--csv"},
           {cat(kPlan, {"--report", path("r.json"), "--ompl-db", ""}), "--ompl-db"},
           {{"netlist", config("drone"), "--dot", ""}, "--dot"},
           {{"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1", "--out", ""},
            "--out"}}) {
    const ProcResult r = expect_rejected(args, {flag + ": "});
    EXPECT_EQ(r.err.rfind("scalempa: error: " + flag + ": ", 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace scalempa
