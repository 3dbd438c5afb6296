#pragma once
// Child processes of a sweep, started with fork/exec (not system(): no shell between, so a
// signal reaches the child itself and its exit status is its own). A child is registered for
// signal forwarding (sweep_signals.h) from birth to reaping, and gets SIGTERM if its parent dies
// (a sweep killed with SIGKILL leaves no orphans running points behind its back).
#include <sys/types.h>

#include <string>
#include <vector>

namespace scalempa {

struct ChildStatus {
  int exit_code = -1;  // the exit status, or -1 if a signal ended it
  int signal = 0;      // the signal that ended it, 0 if it exited
};

// Starts argv[0] (a path) with its arguments; its stdin is /dev/null, its stdout and stderr the
// given descriptors (-1: /dev/null). Throws std::runtime_error if it cannot fork.
pid_t spawn_child(const std::vector<std::string>& argv, int out_fd = -1, int err_fd = -1);

// Waits for `pid` to end (through any signals).
ChildStatus wait_child(pid_t pid);

// Without waiting: true (and its status) if `pid` has ended. Only the given child is reaped, so
// a caller's other children are left to their owners.
bool reap_child(pid_t pid, ChildStatus* status);

// "exit status 3", "killed by signal 9 (Killed)".
std::string describe(const ChildStatus& status);

// 128 + the signal for a child ended by SIGINT, SIGTERM or SIGHUP, or that exited with such a
// status (an interrupted scalempa); else 0.
int interrupted_status(const ChildStatus& status);

}  // namespace scalempa
