#include "top/sweep/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "models/util/signals_blocked.h"
#include "top/sweep/sweep_signals.h"

namespace scalempa {
namespace {

ChildStatus status_of(int raw) {
  ChildStatus s;
  if (WIFEXITED(raw)) s.exit_code = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) s.signal = WTERMSIG(raw);
  return s;
}

void forget(pid_t pid) {
  SignalsBlocked blocked;
  remove_forwarded_child(pid);
}

}  // namespace

pid_t spawn_child(const std::vector<std::string>& argv, int out_fd, int err_fd) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  // Blocked from before the fork until the child is in the table, so a signal arriving in
  // between is not lost for it.
  SignalsBlocked blocked;
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(128 + SIGTERM);  // the parent died before prctl
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      sigaction(s, nullptr, &old);
      if (old.sa_handler != SIG_IGN) ::signal(s, SIG_DFL);
    }
    sigprocmask(SIG_SETMASK, &blocked.old(), nullptr);
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::dup2(out_fd >= 0 ? out_fd : null_fd, 1);
    ::dup2(err_fd >= 0 ? err_fd : null_fd, 2);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  add_forwarded_child(pid);
  return pid;
}

ChildStatus wait_child(pid_t pid) {
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0) {
    if (errno != EINTR) {
      forget(pid);
      return {};
    }
  }
  forget(pid);
  return status_of(raw);
}

bool reap_child(pid_t pid, ChildStatus* status) {
  int raw = 0;
  const pid_t got = ::waitpid(pid, &raw, WNOHANG);
  if (got == 0 || (got < 0 && errno == EINTR)) return false;
  forget(pid);
  *status = got == pid ? status_of(raw) : ChildStatus{};
  return true;
}

std::string describe(const ChildStatus& status) {
  if (status.signal != 0) {
    return "killed by signal " + std::to_string(status.signal) + " (" + ::strsignal(status.signal) +
           ")";
  }
  return "exit status " + std::to_string(status.exit_code);
}

int interrupted_status(const ChildStatus& status) {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    if (status.signal == s || status.exit_code == 128 + s) return 128 + s;
  }
  return 0;
}

}  // namespace scalempa
