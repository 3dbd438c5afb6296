#pragma once
// SIGINT, SIGTERM and SIGHUP held back for the lifetime of the object, so that a handler does not
// run while the process-wide state it reads is being changed; the previous mask comes back after.
#include <csignal>

namespace scalempa {

class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsBlocked() { sigprocmask(SIG_SETMASK, &old_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;
  // The mask before (what a child process should start with).
  const sigset_t& old() const { return old_; }

 private:
  sigset_t old_;
};

}  // namespace scalempa
