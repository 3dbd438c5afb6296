#pragma once
// A bounded fork/exec for the tests that run programs as child processes: stdout and stderr
// captured, a child that runs too long killed with its process group (it never hangs the
// suite), an optional signal sent after a delay.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace scalempa::cli_harness {
struct ProcOptions {
  double timeout_s = 20;       // killed (the whole process group) after this long
  double signal_after_s = -1;  // >= 0: send `signal` this long after the start
  int signal = SIGINT;
  std::string cwd;  // empty: inherit
  // RLIMIT_FSIZE of the child, SIGXFSZ ignored: a write past it fails with EFBIG, as on a full
  // disk (no root, no small file system needed).
  rlim_t file_size_limit = RLIM_INFINITY;
};

struct ProcResult {
  int exit_code = -1;          // the exit status, or -1 if it died by a signal / was killed
  int term_signal = 0;         // the signal that ended it (0: it exited)
  bool timed_out = false;      // killed by the harness
  double seconds = 0;          // start to end
  double after_signal_s = -1;  // from the signal sent to the end (if one was sent)
  std::string out, err;

  std::string describe() const {
    std::ostringstream s;
    if (timed_out) {
      s << "TIMED OUT after " << seconds << " s (killed)";
    } else if (term_signal) {
      s << "killed by signal " << term_signal << " (" << strsignal(term_signal) << ")";
    } else {
      s << "exit " << exit_code;
    }
    s << " in " << seconds << " s";
    if (after_signal_s >= 0) s << " (" << after_signal_s << " s after the signal)";
    std::string e = err.size() > 2000 ? err.substr(0, 2000) + "...[truncated]" : err;
    s << "; stderr: " << (e.empty() ? std::string("(empty)") : "<<" + e + ">>");
    return s.str();
  }
};

inline double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Runs argv[0] (a path) with the arguments; stdout and stderr captured through pipes.
inline ProcResult run_process(const std::vector<std::string>& argv, const ProcOptions& o = {}) {
  ProcResult r;
  int out_pipe[2], err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0) {
    r.err = "harness: pipe failed";
    return r;
  }
  const double start = now_s();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    if (!o.cwd.empty() && chdir(o.cwd.c_str()) != 0) _exit(126);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    if (o.file_size_limit != RLIM_INFINITY) {
      signal(SIGXFSZ, SIG_IGN);  // ignored signals stay ignored across exec
      const rlimit limit{o.file_size_limit, o.file_size_limit};
      if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(126);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (pid < 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    r.err = "harness: fork failed";
    return r;
  }
  setpgid(pid, pid);  // (also done in the child; whichever runs first)
  bool out_open = true, err_open = true, exited = false, signalled = false;
  double signal_at = -1, end = -1;
  int status = 0;
  char buf[65536];
  while (out_open || err_open || !exited) {
    const double t = now_s() - start;
    if (!exited) {
      const pid_t w = waitpid(pid, &status, WNOHANG);
      if (w == pid) {
        exited = true;
        end = now_s();
      }
    }
    if (!exited && !r.timed_out && t > o.timeout_s) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      r.timed_out = true;
    }
    if (!exited && !signalled && o.signal_after_s >= 0 && t >= o.signal_after_s) {
      kill(pid, o.signal);
      signalled = true;
      signal_at = now_s();
    }
    if (exited && (out_open || err_open) && now_s() - end > 5) break;  // a grandchild holds them
    pollfd fds[2];
    int n = 0;
    if (out_open) fds[n++] = {out_pipe[0], POLLIN, 0};
    if (err_open) fds[n++] = {err_pipe[0], POLLIN, 0};
    if (n == 0) {
      if (!exited) usleep(2000);
      continue;
    }
    if (poll(fds, n, 10) <= 0) continue;
    for (int i = 0; i < n; ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = read(fds[i].fd, buf, sizeof buf);
      const bool is_out = fds[i].fd == out_pipe[0];
      if (got > 0) {
        // Keep at most 1 MB of each stream.
        std::string& dst = is_out ? r.out : r.err;
        if (dst.size() < (1u << 20)) dst.append(buf, static_cast<std::size_t>(got));
      } else if (got == 0 || (got < 0 && errno != EINTR && errno != EAGAIN)) {
        (is_out ? out_open : err_open) = false;
      }
    }
  }
  close(out_pipe[0]);
  close(err_pipe[0]);
  r.seconds = end - start;
  if (signal_at >= 0) r.after_signal_s = end - signal_at;
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.term_signal = WTERMSIG(status);
  }
  return r;
}

}  // namespace scalempa::cli_harness
