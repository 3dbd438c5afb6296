// Sweeps run on a cluster: what `--emit slurm` writes is quoted the way sbatch and bash read it
// (a folder with a space, a quote and a % in its name), every emission has its own manifest that
// a later one never rewrites (the tasks of an earlier array still queued run the points they
// listed), arrays are split at Slurm's MaxArraySize, `--emit parallel`'s job list run by GNU
// parallel gives the local sweep's results, and a SIGTERM that lands after the last point still
// ends the sweep as an interrupted one (143). The single-node Slurm run is
// scripts/slurm_local.sh run-test (.ci/run).
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

// results.csv without its host_* columns (no cell here holds a comma: no point fails).
std::vector<std::string> rows_without_host(const std::string& dir) {
  std::vector<std::string> rows;
  std::vector<bool> host;
  for (const std::string& line : lines(slurp(dir + "/results.csv"))) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (host.empty()) {
      for (const auto& c : cells) host.push_back(starts_with(c, "host_"));
    }
    std::string kept;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i >= host.size() || !host[i]) kept += cells[i] + ",";
    }
    rows.push_back(kept);
  }
  return rows;
}

std::string sweep_text(const std::string& seeds) {
  return "base: " + config("drone") +
         "\nset:\n  workload.tasks: 1\n  workload.workspace: 40\n  workload.obstacles: 10\n"
         "axes:\n  workload.seed: " +
         seeds + "\n";
}

std::vector<std::string> keys_of(const std::string& dir) {
  std::vector<std::string> keys;
  if (!fs::exists(dir + "/sweep.json")) return keys;
  const auto doc = nlohmann::json::parse(slurp(dir + "/sweep.json"));
  for (const auto& p : doc["points"]) keys.push_back(p["key"].get<std::string>());
  return keys;
}

ProcOptions timeout(double seconds) {
  ProcOptions o;
  o.timeout_s = seconds;
  return o;
}

// bash's reading of `words` (shell-quoted text): the words, one per element.
std::vector<std::string> shell_words(const std::string& words) {
  ProcOptions o;
  o.timeout_s = 10;
  const ProcResult r = run_process(
      {"/bin/bash", "-c", "eval \"set -- $1\" && printf '%s\\0' \"$@\"", "bash", words}, o);
  std::vector<std::string> out;
  if (r.exit_code != 0) return {"<bash failed: " + r.describe() + ">"};
  std::size_t start = 0;
  for (std::size_t i = 0; i < r.out.size(); ++i) {
    if (r.out[i] == '\0') {
      out.push_back(r.out.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

// The line of `text` starting with `prefix`, less the prefix ("" if none).
std::string line_after(const std::string& text, const std::string& prefix) {
  for (const std::string& line : lines(text)) {
    if (starts_with(line, prefix)) return line.substr(prefix.size());
  }
  return "";
}

// Array task `task` of a Slurm script, run by bash as slurmd would.
ProcResult run_array_task(const std::string& script, int task) {
  ProcOptions o;
  o.timeout_s = 60;
  return run_process(
      {"/usr/bin/env", "SLURM_ARRAY_TASK_ID=" + std::to_string(task), "/bin/bash", script}, o);
}

// The files directly in `dir` whose name ends with `suffix`, sorted.
std::vector<std::string> files_ending(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> found;
  for (const auto& name : entries(dir)) {
    if (name.find('/') == std::string::npos && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      found.push_back(dir + "/" + name);
  }
  return found;
}

std::pair<ino_t, long long> identity(const std::string& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return {0, -1};
  return {st.st_ino, static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
}

TEST(SweepCluster, SlurmScriptQuotesEveryPathAsSbatchAndBashReadThem) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text("[3, 4]"));
  // sbatch splits an #SBATCH line into words as a shell does (quotes honoured), and reads % in
  // an output name as a pattern (%% is a %).
  const std::string out = tmp.str("sweep out/it's 100%");
  const ProcResult e = scalempa({"sweep", file, "--emit", "slurm", "--out", out}, 60);
  ASSERT_EQ(e.exit_code, 0) << e.describe();
  const std::vector<std::string> scripts = files_ending(out, ".slurm");
  ASSERT_EQ(scripts.size(), 1u) << join(entries(out));
  const std::string script_path = scripts[0];
  EXPECT_EQ(script_path, out + "/sweep-1.slurm");
  const std::string script = slurp(script_path);

  std::string literal;
  for (const char c : out) literal += c == '%' ? std::string("%%") : std::string(1, c);
  EXPECT_EQ(shell_words(line_after(script, "#SBATCH ")),
            std::vector<std::string>{"--job-name=scalempa-sweep"});
  const std::vector<std::string> output = shell_words(line_after(script, "#SBATCH --output="));
  EXPECT_EQ(output, std::vector<std::string>{literal + "/slurm-%A_%a.out"}) << script;
  // The commands in its comments and in the command's own output paste into a shell.
  EXPECT_EQ(shell_words(line_after(script, "#   ")),
            (std::vector<std::string>{"sbatch", script_path}))
      << script;
  EXPECT_EQ(shell_words(line_after(script, "# then, once the tasks are done: ")),
            (std::vector<std::string>{"scalempa", "sweep", "collect", out}))
      << script;
  EXPECT_EQ(shell_words(line_after(e.out, "  submit: ")),
            (std::vector<std::string>{"sbatch", script_path}))
      << e.out;
  EXPECT_EQ(shell_words(line_after(e.out, "  then: ")),
            (std::vector<std::string>{"scalempa", "sweep", "collect", out}))
      << e.out;

  // The script runs its point in that folder, and so does the manifest's command.
  const std::vector<std::string> keys = keys_of(out);
  const ProcResult task = run_array_task(script_path, 1);
  ASSERT_EQ(task.exit_code, 0) << task.describe();
  EXPECT_EQ(report_problem(out + "/points/" + keys[1] + "/report.json"), "");
  const std::vector<std::string> manifests = files_ending(out, ".tsv");
  ASSERT_EQ(manifests.size(), 1u) << join(entries(out));
  const std::string command = lines(slurp(manifests[0]))[0];
  ASSERT_EQ(std::count(command.begin(), command.end(), '\t'), 2) << command;
  const ProcResult row =
      run_process({"/bin/sh", "-c", command.substr(command.rfind('\t') + 1)}, timeout(60));
  ASSERT_EQ(row.exit_code, 0) << row.describe();
  EXPECT_EQ(report_problem(out + "/points/" + keys[0] + "/report.json"), "");
  EXPECT_EQ(scalempa({"sweep", "collect", out}).exit_code, 0);
}

TEST(SweepCluster, AFolderAJobListCannotNameIsAnErrorLineWithNothingWritten) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text("[3, 4]"));
  for (const std::string kind : {"slurm", "parallel"}) {
    const std::string out = tmp.str("new\nline " + kind);
    const std::vector<std::string> args{"sweep", file, "--emit", kind, "--out", out};
    const ProcResult r = scalempa(args);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(error_line_problem(r.err, {"--out " + out}), "") << r.err;
    EXPECT_FALSE(fs::exists(out)) << kind;
  }
  // A backslash turns sbatch's log-name patterns off: refused for slurm only.
  const std::string out = tmp.str("back\\slash");
  const ProcResult r = scalempa({"sweep", file, "--emit", "slurm", "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, {"--out " + out}), "") << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(scalempa({"sweep", file, "--emit", "parallel", "--out", out}).exit_code, 0);
}

TEST(SweepCluster, EachSlurmEmissionHasItsOwnManifestThatALaterOneNeverRewrites) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text("[1, 2, 3, 4]"));
  const std::string out = tmp.str("out");
  ASSERT_EQ(scalempa({"sweep", file, "--emit", "slurm", "--out", out}, 60).exit_code, 0);
  const std::vector<std::string> keys = keys_of(out);
  ASSERT_EQ(keys.size(), 4u);
  const std::string first = out + "/sweep-1.slurm", manifest1 = out + "/manifest-1.tsv";
  const std::string manifest1_text = slurp(manifest1);
  ASSERT_EQ(lines(manifest1_text).size(), 4u) << manifest1_text;
  const auto manifest1_id = identity(manifest1);

  // Task 1 of the first array runs; the rest of that array is still queued when the sweep is
  // emitted again for what is left.
  ASSERT_EQ(run_array_task(first, 1).exit_code, 0);
  const ProcResult again =
      scalempa({"sweep", file, "--emit", "slurm", "--out", out, "--resume"}, 60);
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_NE(again.out.find("3 points (1 already complete)"), std::string::npos) << again.out;
  const std::string second = out + "/sweep-2.slurm", manifest2 = out + "/manifest-2.tsv";
  ASSERT_TRUE(fs::exists(second)) << join(entries(out));
  EXPECT_NE(slurp(second).find("MANIFEST=" + manifest2 + "\n"), std::string::npos) << slurp(second);
  const auto manifest2_rows = lines(slurp(manifest2));
  ASSERT_EQ(manifest2_rows.size(), 3u);
  EXPECT_TRUE(starts_with(manifest2_rows[2], "2\t" + keys[3] + "\t")) << manifest2_rows[2];
  EXPECT_EQ(slurp(manifest1), manifest1_text);
  EXPECT_EQ(identity(manifest1), manifest1_id) << "manifest-1.tsv was rewritten";

  // A queued task of the first array runs the point its own manifest listed ...
  const ProcResult late = run_array_task(first, 3);
  ASSERT_EQ(late.exit_code, 0) << late.describe();
  const std::string report3 = out + "/points/" + keys[3] + "/report.json";
  EXPECT_EQ(report_problem(report3), "");
  EXPECT_FALSE(fs::exists(out + "/points/" + keys[2] + "/report.json"));
  // ... and the second array's task for the same point finds it complete and runs nothing.
  const auto report3_id = identity(report3);
  const ProcResult dup = run_array_task(second, 2);
  EXPECT_EQ(dup.exit_code, 0) << dup.describe();
  EXPECT_EQ(identity(report3), report3_id) << "the point ran twice";
  // An index past its array is an error, not another point.
  const ProcResult past = run_array_task(first, 4);
  EXPECT_EQ(past.exit_code, 2) << past.describe();

  const ProcResult c = scalempa({"sweep", "collect", out});
  EXPECT_EQ(c.exit_code, 1) << "point 2 is not run: " << c.describe();
  const auto rows = lines(slurp(out + "/results.csv"));
  ASSERT_EQ(rows.size(), 5u);
  for (const int i : {0, 2})
    EXPECT_NE(rows[1 + i].find(",pending,"), std::string::npos) << rows[1 + i];
  for (const int i : {1, 3}) EXPECT_NE(rows[1 + i].find(",ok,"), std::string::npos) << rows[1 + i];
}

TEST(SweepCluster, SlurmArraysAreSplitAtMaxArraySize) {
  TempDir tmp("scalempa-sweep");
  // 1,002 points: one more than Slurm's default MaxArraySize (1001: indices 0..1000).
  const std::string file = tmp.write("s.yaml", sweep_text("{from: 1, to: 1002}"));
  const std::string out = tmp.str("big sweep");
  const ProcResult e = scalempa({"sweep", file, "--emit", "slurm", "--out", out}, 300);
  ASSERT_EQ(e.exit_code, 0) << e.describe();
  const std::string a = out + "/sweep-1-1.slurm", b = out + "/sweep-1-2.slurm";
  EXPECT_EQ(line_after(slurp(a), "#SBATCH --array="), "0-1000");
  EXPECT_EQ(line_after(slurp(b), "#SBATCH --array="), "0-0");
  EXPECT_FALSE(fs::exists(out + "/sweep-1.slurm"));
  EXPECT_FALSE(fs::exists(out + "/sweep-1-3.slurm"));
  EXPECT_EQ(lines(slurp(out + "/manifest-1.tsv")).size(), 1002u);
  // The printed command submits both (here to an sbatch that lists what it is given).
  const std::string submit = line_after(e.out, "  submit them all: ");
  const std::string fake =
      tmp.write("bin/sbatch", "#!/bin/sh\nprintf '%s\\n' \"$@\" >> \"$0.log\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  const ProcResult sub = run_process(
      {"/usr/bin/env", "PATH=" + tmp.str("bin") + ":/usr/bin:/bin", "/bin/bash", "-c", submit},
      timeout(10));
  ASSERT_EQ(sub.exit_code, 0) << submit << ": " << sub.describe();
  EXPECT_EQ(slurp(fake + ".log"), a + "\n" + b + "\n") << submit;
  // The second array's task 0 is the sweep's last point.
  const std::vector<std::string> keys = keys_of(out);
  const ProcResult last = run_array_task(b, 0);
  ASSERT_EQ(last.exit_code, 0) << last.describe();
  EXPECT_EQ(report_problem(out + "/points/" + keys[1001] + "/report.json"), "");
  EXPECT_EQ(run_array_task(b, 1).exit_code, 2);

  // --max-array-size sets the limit: 4 points in arrays of 3 and 1.
  const std::string small_file = tmp.write("t.yaml", sweep_text("[1, 2, 3, 4]"));
  const std::string small = tmp.str("small");
  const ProcResult s = scalempa(
      {"sweep", small_file, "--emit", "slurm", "--out", small, "--max-array-size", "3"}, 60);
  ASSERT_EQ(s.exit_code, 0) << s.describe();
  EXPECT_EQ(line_after(slurp(small + "/sweep-1-1.slurm"), "#SBATCH --array="), "0-2");
  EXPECT_EQ(line_after(slurp(small + "/sweep-1-2.slurm"), "#SBATCH --array="), "0-0");
  const std::vector<std::string> small_keys = keys_of(small);
  ASSERT_EQ(run_array_task(small + "/sweep-1-2.slurm", 0).exit_code, 0);
  EXPECT_EQ(report_problem(small + "/points/" + small_keys[3] + "/report.json"), "");
  ASSERT_EQ(run_array_task(small + "/sweep-1-1.slurm", 2).exit_code, 0);
  EXPECT_EQ(report_problem(small + "/points/" + small_keys[2] + "/report.json"), "");

  for (const std::string bad : {"0", "-1", "4000002", "x"}) {
    const std::vector<std::string> args{"sweep", small_file,     "--emit",           "slurm",
                                        "--out", tmp.str("bad"), "--max-array-size", bad};
    const ProcResult r = scalempa(args);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.describe();
    EXPECT_EQ(error_line_problem(r.err, {"--max-array-size " + bad}), "") << r.err;
  }
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sweep", small_file, "--out", tmp.str("bad"), "--max-array-size",
                                 "3"},
        std::vector<std::string>{"sweep", small_file, "--emit", "parallel", "--out", tmp.str("bad"),
                                 "--max-array-size", "3"}}) {
    const ProcResult r = scalempa(args);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(error_line_problem(r.err, {"--max-array-size"}), "") << r.err;
  }
  EXPECT_FALSE(fs::exists(tmp.str("bad")));
}

std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(dirs, d, ':');) {
    const std::string p = d + "/" + name;
    if (!d.empty() && ::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

TEST(SweepCluster, GnuParallelRunsTheJobListToTheLocalSweepsResults) {
  const std::string parallel = find_program("parallel");
  if (parallel.empty()) GTEST_SKIP() << "GNU parallel is not installed (scripts/packages.txt)";
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text("[3, 4, 5]"));
  const std::string local = tmp.str("local"), emitted = tmp.str("emitted by 'parallel'");
  const ProcResult e = scalempa({"sweep", file, "--emit", "parallel", "--out", emitted}, 60);
  ASSERT_EQ(e.exit_code, 0) << e.describe();
  ProcOptions o;
  o.timeout_s = 120;
  const ProcResult run = run_process({"/bin/sh", "-c", "exec \"$1\" --will-cite -j 2 < \"$2\"",
                                      "sh", parallel, emitted + "/jobs.txt"},
                                     o);
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  const ProcResult c = scalempa({"sweep", "collect", emitted});
  ASSERT_EQ(c.exit_code, 0) << c.describe();
  ASSERT_EQ(scalempa({"sweep", file, "--out", local}, 120).exit_code, 0);
  const auto got = rows_without_host(emitted), want = rows_without_host(local);
  EXPECT_EQ(got.size(), 4u);
  EXPECT_EQ(got, want);
}

// The sweep process is blocked writing to its stderr (fd 2): /proc/PID/syscall names the call
// it sleeps in and its first argument.
bool blocked_writing_stderr(pid_t pid) {
  const std::string text = slurp("/proc/" + std::to_string(pid) + "/syscall");
  return starts_with(text, std::to_string(SYS_write) + " 0x2 ");
}

// Writes to the non-blocking `fd` until the pipe is full.
void fill(int fd) {
  const std::string filler(4096, '.');
  while (::write(fd, filler.data(), filler.size()) > 0) {
  }
}

// Reads what the non-blocking `fd` holds now.
std::string drain_now(int fd) {
  std::string text;
  char buf[65536];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(n));
  return text;
}

TEST(SweepCluster, ASigtermAfterTheLastPointEndsTheSweepInterrupted) {
  TempDir tmp("scalempa-sweep");
  const std::string file = tmp.write("s.yaml", sweep_text("[3, 4]"));
  const std::string out = tmp.str("out");
  // The sweep's stderr is a pipe kept full: its last write, the final progress line after the
  // last point, waits there while the signal is sent. (A progress line written earlier, in a
  // sweep slower than the 5 s a plain line waits for, is let through and the pipe filled again.)
  int err_pipe[2];
  ASSERT_EQ(::pipe2(err_pipe, O_CLOEXEC), 0);
  // Non-blocking descriptions of their own for this side; the sweep's stays blocking.
  const int filler = ::open(("/proc/self/fd/" + std::to_string(err_pipe[1])).c_str(),
                            O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(filler, 0);
  ::fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);
  fill(filler);
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = ::open(tmp.str("sweep.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(err_pipe[1], 2);
    const std::vector<std::string> args{binary(), "sweep", file, "--out", out};
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(err_pipe[1]);
  std::string err;
  const double start = now_s();
  bool held = false;
  while (!held && now_s() - start < 120) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "the sweep ended before its last line (status " << status << ")";
      ::close(filler);
      ::close(err_pipe[0]);
      return;
    }
    if (blocked_writing_stderr(pid)) {
      const std::vector<std::string> keys = keys_of(out);
      held = keys.size() == 2 && fs::exists(out + "/points/" + keys[0] + "/report.json") &&
             fs::exists(out + "/points/" + keys[1] + "/report.json");
      if (!held) {
        err += drain_now(err_pipe[0]);
        fill(filler);
      }
    }
    ::usleep(10000);
  }
  ::close(filler);
  if (!held) ::kill(pid, SIGKILL);
  EXPECT_TRUE(held) << "the sweep never waited on its stderr after its last point";
  ::kill(pid, SIGTERM);
  ::fcntl(err_pipe[0], F_SETFL, 0);
  char buf[65536];
  for (ssize_t n; (n = ::read(err_pipe[0], buf, sizeof buf)) != 0;) {
    if (n > 0) {
      err.append(buf, static_cast<std::size_t>(n));
    } else if (errno != EINTR) {
      break;
    }
  }
  ::close(err_pipe[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  err.erase(std::remove(err.begin(), err.end(), '.'), err.end());  // the filler (and dots)
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << err;
  EXPECT_NE(err.find("interrupted (Terminated)"), std::string::npos) << err;
  // Every point is complete and stays so: the resume runs nothing and ends well.
  const ProcResult resumed = scalempa({"sweep", file, "--out", out, "--resume"}, 60);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.describe();
  EXPECT_NE(resumed.out.find("2 ok, 0 failed (0 run now"), std::string::npos) << resumed.out;
}

}  // namespace
}  // namespace scalempa
