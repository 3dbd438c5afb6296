#include "top/sweep/sweep_signals.h"

#include <signal.h>

#include <stdexcept>

namespace scalempa {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kMaxChildren = 1024;

// Static storage: all a signal handler may touch.
volatile sig_atomic_t g_received = 0;
pid_t g_children[kMaxChildren];
volatile sig_atomic_t g_child_count = 0;
struct sigaction g_previous[3];

extern "C" void on_signal(int sig, siginfo_t* info, void*) {
  if (g_received == 0) g_received = sig;
  // si_code <= 0: sent by a process (kill, sigqueue, tgkill), not by the terminal.
  if (info != nullptr && info->si_code <= 0) {
    for (int i = 0; i < g_child_count; ++i) ::kill(g_children[i], sig);
  }
}

}  // namespace

SweepSignals::SweepSignals() {
  g_received = 0;
  struct sigaction action {};
  action.sa_sigaction = on_signal;
  action.sa_flags = SA_SIGINFO;  // no SA_RESTART: a wait is interrupted, to notice the signal
  sigemptyset(&action.sa_mask);
  for (int s : kSignals) sigaddset(&action.sa_mask, s);
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &action, &g_previous[i]);
}

SweepSignals::~SweepSignals() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
}

int SweepSignals::received() {
  return g_received;
}

void add_forwarded_child(pid_t pid) {
  if (g_child_count >= kMaxChildren) throw std::logic_error("too many child processes");
  g_children[g_child_count] = pid;
  g_child_count = g_child_count + 1;
}

void remove_forwarded_child(pid_t pid) {
  for (int i = 0; i < g_child_count; ++i) {
    if (g_children[i] == pid) {
      g_children[i] = g_children[g_child_count - 1];
      g_child_count = g_child_count - 1;
      return;
    }
  }
}

}  // namespace scalempa
