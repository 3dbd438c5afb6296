// A full disk: every write of every output is checked, the VCD's too (SystemC's tracer does not
// check its own), so a write that fails is one exit-2 line naming the output, with the old file
// at every target kept and no temporary left. The disk is made full without root: the child
// runs with RLIMIT_FSIZE set low and SIGXFSZ ignored, so its writes past the limit fail with
// EFBIG as they would with ENOSPC.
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

class FullDisk : public BadInput {
 protected:
  // Runs `args` with files limited to `limit` bytes; expects one exit-2 line naming `flag`,
  // every file of `old` (names in the folder) still holding "old <name>" and nothing else there.
  void expect_failed_write(const Args& args, long long limit, const std::string& flag,
                           const std::vector<std::string>& old) const {
    SCOPED_TRACE(command_line(args) + " (files limited to " + std::to_string(limit) + " bytes)");
    std::set<std::string> names;
    for (const std::string& name : old) {
      dir_->write(name, "old " + name + "\n");
      names.insert(name);
    }
    ProcOptions o;
    o.timeout_s = kKillAfter;
    o.file_size_limit = limit;
    const ProcResult r = scalempa(args, o);
    expect_sane(args, r);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.describe();
    EXPECT_EQ(r.err.rfind("scalempa: error: " + flag + " ", 0), 0u) << r.describe();
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.describe();
    EXPECT_EQ(join(entries(dir())), join(names)) << r.describe();
    for (const std::string& name : old) EXPECT_EQ(slurp(dir() / name), "old " + name + "\n");
    for (const auto& e : entries(dir())) fs::remove_all(dir() / e);
  }

  std::uintmax_t size(const std::string& name) const { return fs::file_size(dir() / name); }
};

const Args kRun = cat({"run", config("drone")}, kSmall);
const Args kPlan = cat({"plan", config("drone")}, kSmall);

TEST_F(FullDisk, AVcdCutShortIsAnError) {
  // The run: the VCD is the largest output. Unlimited first, for the sizes.
  const Args args = {"run",      config("drone"), "--set", "workload.tasks=2",
                     "--report", path("r.json"),  "--vcd", path("v.vcd")};
  const ProcResult full = run(args);
  ASSERT_EQ(full.exit_code, 0) << full.describe();
  const std::uintmax_t vcd = size("v.vcd"), report = size("r.json");
  ASSERT_GT(vcd, 2 * report + 2) << "the VCD is not the largest output";
  fs::remove(path("v.vcd"));
  fs::remove(path("r.json"));
  // Room for the report, and half the VCD: was exit 0 with the VCD committed cut short.
  expect_failed_write(args, static_cast<long long>(vcd / 2), "--vcd", {"r.json", "v.vcd"});
  // No room at all: the VCD fails first (it is written while the simulation runs).
  expect_failed_write(args, 0, "--vcd", {"r.json", "v.vcd"});
}

TEST_F(FullDisk, EveryOtherOutputFailsProperly) {
  expect_failed_write(cat(kRun, {"--report", path("r.json")}), 0, "--report", {"r.json"});
  expect_failed_write(cat(kRun, {"--report", path("r.json"), "--trace", path("t.json")}), 0,
                      "--trace", {"r.json", "t.json"});
  expect_failed_write(cat(kPlan, {"--report", path("p.json"), "--csv", path("c.csv")}), 0, "--csv",
                      {"p.json", "c.csv"});
  expect_failed_write({"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1", "--out",
                       path("t.json")},
                      0, "--out", {"t.json"});
  expect_failed_write({"netlist", config("drone"), "--dot", path("d.dot")}, 0, "--dot", {"d.dot"});
}

TEST_F(FullDisk, TheDatabaseFailsProperly) {
  // The database is written last: give the report room and the database not.
  const Args args = cat(kPlan, {"--report", path("p.json"), "--ompl-db", path("b.db")});
  const ProcResult full = run(args);
  ASSERT_EQ(full.exit_code, 0) << full.describe();
  const std::uintmax_t db = size("b.db"), report = size("p.json");
  fs::remove(path("b.db"));
  fs::remove(path("p.json"));
  if (db <= report + 1024) GTEST_SKIP() << "the database is not larger than the report";
  // Halfway between the two: a report's wall times change its size by a few bytes a run.
  const long long limit = static_cast<long long>((report + db) / 2);
  SCOPED_TRACE("limit " + std::to_string(limit));
  ProcOptions o;
  o.file_size_limit = limit;
  dir_->write("b.db", "old b.db\n");
  dir_->write("p.json", "old p.json\n");
  const ProcResult r = scalempa(args, o);
  expect_sane(args, r);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.describe();
  EXPECT_NE(r.err.find("--ompl-db"), std::string::npos) << r.describe();
  EXPECT_EQ(join(entries(dir())), join({"b.db", "p.json"})) << r.describe();
  EXPECT_EQ(slurp(path("b.db")), "old b.db\n");
  EXPECT_EQ(slurp(path("p.json")), "old p.json\n");
}

}  // namespace
}  // namespace scalempa
