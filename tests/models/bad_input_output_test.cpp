// Bad input, the outputs: nothing is written unless the whole command succeeds, only regular
// files are replaced (a folder, a character device or a FIFO is an error), and SIGINT/SIGTERM
// stop a run within a second with no temporary left (bad_input_harness.h has the promise).
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstring>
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

// --- outputs ---------------------------------------------------------------------------------

TEST_F(BadInput, VcdIntoAMissingFolder) {
  // Was SystemC's E701, two lines.
  const std::string vcd = path("nodir/v.vcd");
  const Args args = cat(cat({"run", config("drone")}, kSmall),
                        {"--report", path("r.json"), "--vcd", vcd, "--trace", path("t.json")});
  expect_rejected(args, {vcd});
}

TEST_F(BadInput, NoOutputLeftWhenTheReportCannotBeWritten) {
  const Args run_args =
      cat(cat({"run", config("drone")}, kSmall),
          {"--trace", path("t.json"), "--vcd", path("v.vcd"), "--report", path("nodir/r.json")});
  expect_rejected(run_args, {path("nodir/r.json")});
  const Args plan_args =
      cat(cat({"plan", config("drone")}, kSmall),
          {"--planner", "grid", "--csv", path("c.csv"), "--report", path("nodir/p.json")});
  expect_rejected(plan_args, {path("nodir/p.json")});
}

TEST_F(BadInput, AFolderAsAnOutput) {
  fs::create_directories(path("out"));
  const std::set<std::string> inputs = {"out"};
  expect_rejected(cat(cat({"run", config("drone")}, kSmall),
                      {"--report", path("out"), "--trace", path("t.json")}),
                  {path("out")}, inputs);
  expect_rejected(cat(cat({"run", config("drone")}, kSmall),
                      {"--report", path("r.json"), "--vcd", path("out")}),
                  {path("out")}, inputs);
  expect_rejected(
      cat(cat({"plan", config("drone")}, kSmall), {"--planner", "grid", "--report", path("out")}),
      {path("out")}, inputs);
  expect_rejected(cat(cat({"plan", config("drone")}, kSmall),
                      {"--planner", "grid", "--report", path("p.json"), "--csv", path("out")}),
                  {path("out")}, inputs);
  expect_rejected(
      {"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1", "--out", path("out")},
      {path("out")}, inputs);
  EXPECT_TRUE(fs::is_directory(path("out")));
}

TEST_F(BadInput, ACharacterDeviceAsAnOutput) {
  const std::string dev = path("fakedev");
  if (mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
    GTEST_SKIP() << "mknod failed (not root?)";
  }
  const std::set<std::string> inputs = {"fakedev"};
  const std::vector<Args> commands = {
      cat(cat({"run", config("drone")}, kSmall), {"--report", dev}),
      cat(cat({"run", config("drone")}, kSmall), {"--report", path("r.json"), "--vcd", dev}),
      cat(cat({"run", config("drone")}, kSmall), {"--report", path("r.json"), "--trace", dev}),
      cat(cat({"plan", config("drone")}, kSmall), {"--planner", "grid", "--report", dev}),
      cat(cat({"plan", config("drone")}, kSmall),
          {"--planner", "grid", "--report", path("p.json"), "--csv", dev}),
      {"gen-tasks", "--robot", "drone", "--obstacles", "2", "--tasks", "1", "--out", dev}};
  for (const Args& args : commands) {
    expect_rejected(args, {dev}, inputs);
    struct stat st {};
    ASSERT_EQ(lstat(dev.c_str(), &st), 0) << "the device node is gone after " << command_line(args);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced by " << command_line(args);
    EXPECT_EQ(st.st_rdev, makedev(1, 7));
    if (!S_ISCHR(st.st_mode)) {  // put it back for the next command
      fs::remove(dev);
      ASSERT_EQ(mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
    }
  }
}

TEST_F(BadInput, AFifoAsAnOutput) {
  const std::string fifo = path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0666), 0);
  const std::set<std::string> inputs = {"fifo"};
  for (const Args& args :
       {cat(cat({"run", config("drone")}, kSmall), {"--report", fifo}),
        cat(cat({"plan", config("drone")}, kSmall), {"--planner", "grid", "--report", fifo})}) {
    expect_rejected(args, {fifo}, inputs, 10);
    struct stat st {};
    ASSERT_EQ(lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by " << command_line(args);
    if (!S_ISFIFO(st.st_mode)) {
      fs::remove(fifo);
      ASSERT_EQ(mkfifo(fifo.c_str(), 0666), 0);
    }
  }
}

// --- signals ---------------------------------------------------------------------------------

TEST_F(BadInput, InterruptStopsARunAndRemovesTemporaries) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(strsignal(sig));
    const Args args = {"run",      config("drone"), "--set", "workload.tasks=400",
                       "--report", path("r.json"),  "--vcd", path("v.vcd"),
                       "--trace",  path("t.json")};
    ProcOptions o;
    o.timeout_s = 10;
    o.signal_after_s = 0.5;
    o.signal = sig;
    std::vector<std::string> argv{binary()};
    argv.insert(argv.end(), args.begin(), args.end());
    const ProcResult r = run_process(argv, o);
    ASSERT_GT(r.seconds, 0.5) << "finished before the signal: " << r.describe();
    EXPECT_FALSE(r.timed_out) << r.describe();
    EXPECT_LE(r.after_signal_s, 1.0) << command_line(args) << ": " << r.describe();
    EXPECT_NE(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.exit_code, 3) << r.describe();
    EXPECT_EQ(join(entries(dir())), join({})) << "left after the signal: " << r.describe();
    for (const auto& e : entries(dir())) fs::remove_all(dir() / e);
  }
}

}  // namespace
}  // namespace scalempa
