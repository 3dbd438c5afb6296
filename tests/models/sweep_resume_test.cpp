// An interrupted sweep resumes: SIGINT (the sweep stops, writes what is complete, exits 130) and
// SIGKILL (nothing written after the kill), each sent to the sweep process once its first point
// is complete. `--resume` then finishes it: the final results.csv equals an uninterrupted run's
// row for row (host_* columns aside), and no point that was complete ran again (its report.json
// is the same file, same inode and modification time).
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

// results.csv without its host_* columns, as lines of cells (no field here holds a comma: the
// sweep has no failing point).
std::vector<std::vector<std::string>> rows_without_host(const std::string& dir) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(dir + "/results.csv"));
  std::vector<bool> host;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (line.back() == ',') cells.emplace_back();
    if (host.empty()) {
      for (const auto& c : cells) host.push_back(starts_with(c, "host_"));
    }
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i >= host.size() || !host[i]) kept.push_back(cells[i]);
    }
    rows.push_back(kept);
  }
  return rows;
}

// The report files of the complete points: path -> (inode, mtime in ns).
std::map<std::string, std::pair<ino_t, long long>> complete_reports(const std::string& dir) {
  std::map<std::string, std::pair<ino_t, long long>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir + "/points", ec)) {
    const std::string report = (e.path() / "report.json").string();
    struct stat st {};
    if (::stat(report.c_str(), &st) == 0) {
      found[report] = {
          st.st_ino, static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
    }
  }
  return found;
}

// Starts `scalempa ARGS` (output to files in `tmp`), waits for the first complete point under
// `out`, sends `sig` to the sweep process alone and returns its wait status.
int interrupt_after_first_point(const TempDir& tmp, const std::vector<std::string>& args,
                                const std::string& out, int sig) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = ::open(tmp.str("sweep.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(tmp.str("sweep.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(binary().c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const double start = now_s();
  while (complete_reports(out).empty() && now_s() - start < 60) ::usleep(5000);
  ::kill(pid, sig);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (now_s() - start > 90) {
      ::kill(pid, SIGKILL);
      ADD_FAILURE() << "the interrupted sweep did not end";
    }
    ::usleep(5000);
  }
  return status;
}

class SweepResume : public ::testing::TestWithParam<int> {};

TEST_P(SweepResume, AnInterruptedSweepResumesToTheUninterruptedResultsWithoutRerunningPoints) {
  const int sig = GetParam();
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write(
      "s.yaml", "base: " + config("drone") +
                    "\nset:\n  workload.tasks: 2\n  workload.workspace: 40\n"
                    "  workload.obstacles: 10\naxes:\n  workload.seed: [1, 2, 3, 4, 5]\n");
  const std::string whole = tmp.str("whole"), cut = tmp.str("cut");
  const ProcResult reference = scalempa({"sweep", file, "--out", whole}, 90);
  ASSERT_EQ(reference.exit_code, 0) << reference.describe();

  const int status = interrupt_after_first_point(tmp, {"sweep", file, "--out", cut}, cut, sig);
  const std::string err = slurp(tmp.str("sweep.err"));
  if (sig == SIGINT) {
    ASSERT_TRUE(WIFEXITED(status)) << err;
    EXPECT_EQ(WEXITSTATUS(status), 130) << err;
    EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
    // What is complete is in the table; the rest is pending, not failed.
    const std::string csv = slurp(cut + "/results.csv");
    EXPECT_NE(csv.find(",ok,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",pending,"), std::string::npos) << csv;
    EXPECT_EQ(csv.find(",failed,"), std::string::npos) << csv;
  } else {
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
  }
  // The children go with the sweep (no orphan finishes points behind the resume's back).
  ::usleep(300000);
  const auto before = complete_reports(cut);
  ASSERT_GE(before.size(), 1u);
  ASSERT_LT(before.size(), 5u) << "the sweep ended before the signal: the test proves nothing";
  // (A SIGKILL may land while a file is being written and leave its temporary: nothing to do.)
  if (sig == SIGINT) {
    EXPECT_TRUE(temporaries(cut).empty()) << join(entries(cut));
  }

  const ProcResult resumed = scalempa({"sweep", file, "--out", cut, "--resume"}, 90);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.describe();
  EXPECT_NE(resumed.out.find(std::to_string(5 - before.size()) + " run now"), std::string::npos)
      << resumed.out;
  EXPECT_EQ(rows_without_host(cut), rows_without_host(whole));
  const auto after = complete_reports(cut);
  EXPECT_EQ(after.size(), 5u);
  for (const auto& [report, id] : before) {
    ASSERT_TRUE(after.count(report)) << report;
    EXPECT_EQ(after.at(report), id) << report << " was written again: its point ran twice";
  }
}

INSTANTIATE_TEST_SUITE_P(SweepSignals, SweepResume, ::testing::Values(SIGINT, SIGKILL),
                         [](const auto& info) {
                           return std::string(info.param == SIGINT ? "Sigint" : "Sigkill");
                         });

}  // namespace
}  // namespace scalempa
