#pragma once
// SIGTERM and SIGINT during `perifrac run`: the handler only records the signal (an
// async-signal-safe store); the run checks stop_requested() between steps, finishes the
// current one, writes its output and summary.json with status "interrupted", and exits
// with kExitInterrupted (exit_codes.hpp). A second signal of either kind ends the
// process at once (the handler is installed with SA_RESETHAND).
namespace perifrac {

// Installs the handler for SIGTERM and SIGINT, unless the signal is ignored already.
void install_stop_handlers();
// The signal that asked the run to stop; 0 if none has.
int stop_signal();
inline bool stop_requested() { return stop_signal() != 0; }

}  // namespace perifrac
