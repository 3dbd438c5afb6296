#pragma once
// Signals during a sweep. main() makes SIGINT, SIGTERM and SIGHUP end the program at once
// (output_files.h); a sweep must instead stop starting points, let the running ones end, write
// what is complete and exit 128 + the signal. While a SweepSignals lives, those signals are only
// recorded, and a signal sent by a process (kill, a job scheduler) is passed on to every child
// started through spawn_child (subprocess.h); one from the terminal (Ctrl-C) already reached
// them through the process group, so it is not sent twice.
#include <sys/types.h>

namespace scalempa {

class SweepSignals {
 public:
  SweepSignals();   // installs the handlers
  ~SweepSignals();  // puts the previous ones back
  SweepSignals(const SweepSignals&) = delete;
  SweepSignals& operator=(const SweepSignals&) = delete;

  // The first signal received while installed, or 0.
  static int received();
};

// The children a forwarded signal goes to. Called by spawn_child and wait_child with the
// signals blocked (a handler may read the table at any moment).
void add_forwarded_child(pid_t pid);
void remove_forwarded_child(pid_t pid);

}  // namespace scalempa
