// The in-process check: each batch of cases runs in a forked child (under a memory limit), which
// reports every case's outcome through a pipe, so a crash or a hang is one failing case, not the
// end of the suite.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "fuzz_harness.h"

namespace scalempa::fuzz {
using namespace cli_harness;

// An InputError message: one non-empty line starting with a source and ':'.
Outcome judge_input_error(const std::string& what, const std::vector<std::string>& sources) {
  if (what.empty()) return {2, "InputError with an empty message"};
  if (what.find('\n') != std::string::npos)
    return {2, "InputError message of several lines: " + printable(what)};
  const std::string problem = error_line_problem("scalempa: error: " + what + "\n", sources);
  if (!problem.empty()) return {2, "InputError message: " + problem + ": " + printable(what)};
  return {1, what};
}

// Runs `body` for every case in forked children; a case that kills its child or runs longer
// than kCaseTimeout is a failure of that case, and the next child goes on after it.
std::vector<Outcome> run_isolated(int n, const std::function<Outcome(int)>& body) {
  std::vector<Outcome> results(static_cast<std::size_t>(n));
  std::vector<bool> done(static_cast<std::size_t>(n), false);
  int next = 0;
  while (next < n) {
    int p[2];
    if (pipe2(p, O_CLOEXEC) != 0) {
      ADD_FAILURE() << "pipe failed";
      return results;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid == 0) {
      close(p[0]);
#if !defined(__SANITIZE_ADDRESS__)  // ASan's shadow memory alone is far beyond any such limit
      rlimit lim{};
      lim.rlim_cur = lim.rlim_max = 6ull << 30;  // a runaway allocation throws bad_alloc
      setrlimit(RLIMIT_AS, &lim);
#endif
      const int devnull = open("/dev/null", O_WRONLY);
      if (devnull >= 0) {
        dup2(devnull, 1);
        dup2(devnull, 2);
      }
      auto send = [&](std::int32_t index, std::int32_t kind, const std::string& s) {
        std::string frame(12, '\0');
        const std::uint32_t len = static_cast<std::uint32_t>(s.size());
        std::memcpy(&frame[0], &index, 4);
        std::memcpy(&frame[4], &kind, 4);
        std::memcpy(&frame[8], &len, 4);
        frame += s;
        std::size_t off = 0;
        while (off < frame.size()) {
          const ssize_t w = write(p[1], frame.data() + off, frame.size() - off);
          if (w <= 0) _exit(3);
          off += static_cast<std::size_t>(w);
        }
      };
      for (int i = next; i < n; ++i) {
        send(i, -1, "");
        Outcome o;
        try {
          o = body(i);
        } catch (const std::exception& e) {
          o = {2, std::string("harness: ") + typeid(e).name() + ": " + e.what()};
        }
        send(i, o.kind, o.detail.substr(0, 4000));
      }
      _exit(0);
    }
    close(p[1]);
    int current = -1;
    double started = now_s();
    std::string buf;
    bool hung = false;
    char chunk[65536];
    for (;;) {
      pollfd fd{p[0], POLLIN, 0};
      const int pr = poll(&fd, 1, 100);
      if (pr > 0) {
        const ssize_t got = read(p[0], chunk, sizeof chunk);
        if (got <= 0) break;
        buf.append(chunk, static_cast<std::size_t>(got));
        while (buf.size() >= 12) {
          std::int32_t index, kind;
          std::uint32_t len;
          std::memcpy(&index, &buf[0], 4);
          std::memcpy(&kind, &buf[4], 4);
          std::memcpy(&len, &buf[8], 4);
          if (buf.size() < 12 + len) break;
          const std::string s = buf.substr(12, len);
          buf.erase(0, 12 + len);
          if (kind < 0) {
            current = index;
            started = now_s();
          } else {
            results[static_cast<std::size_t>(index)] = {kind, s};
            done[static_cast<std::size_t>(index)] = true;
            current = -1;
          }
        }
      }
      if (current >= 0 && now_s() - started > kCaseTimeout) {
        kill(pid, SIGKILL);
        hung = true;
        break;
      }
    }
    close(p[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (current >= 0 && !done[static_cast<std::size_t>(current)]) {
      std::string why;
      if (hung) {
        why = "still running after " + std::to_string(kCaseTimeout) + " s (killed)";
      } else if (WIFSIGNALED(status)) {
        why = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
              strsignal(WTERMSIG(status)) + ")";
      } else {
        why = "the child exited with status " + std::to_string(WEXITSTATUS(status));
      }
      results[static_cast<std::size_t>(current)] = {2, why};
      done[static_cast<std::size_t>(current)] = true;
    }
    next = n;
    for (int i = 0; i < n; ++i) {
      if (!done[static_cast<std::size_t>(i)]) {
        next = i;
        break;
      }
    }
    if (next < n && current < 0 && !hung && !WIFSIGNALED(status) && WEXITSTATUS(status) != 0) {
      // The child died between cases: count the next case as the failure to make progress.
      results[static_cast<std::size_t>(next)] = {2, "the child died before the case"};
      done[static_cast<std::size_t>(next)] = true;
    }
  }
  return results;
}

}  // namespace scalempa::fuzz
