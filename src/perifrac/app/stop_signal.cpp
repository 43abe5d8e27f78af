// SIGTERM and SIGINT during a run (stop_signal.hpp).
#include "perifrac/app/stop_signal.hpp"

#include <signal.h>

#include <csignal>
#include <initializer_list>

namespace perifrac {

namespace {

// volatile sig_atomic_t: the one type the C and C++ standards let a handler write.
volatile std::sig_atomic_t g_stop_signal = 0;

void record_stop_signal(int signal_number) { g_stop_signal = signal_number; }

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = record_stop_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the next signal has its default effect, so a second Ctrl-C still kills
  // a run whose current step (or output) takes long. SA_RESTART: a write in progress is
  // not cut short by EINTR.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  for (const int signal_number : {SIGTERM, SIGINT}) {
    // A signal the parent ignores stays ignored (a background job of a non-interactive
    // shell has SIGINT ignored: a Ctrl-C meant for the foreground must not stop it).
    struct sigaction old {};
    if (sigaction(signal_number, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(signal_number, &action, nullptr);
  }
}

int stop_signal() { return g_stop_signal; }

}  // namespace perifrac
