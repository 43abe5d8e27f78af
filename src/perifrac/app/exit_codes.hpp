#pragma once
// The exit codes of the commands (commands.hpp, docs/output.md): reads the case and runs
// `body` on it, mapping bad input (and a failed allocation: a case too large) to 2 (the
// reader's message, FILE:LINE: first, on stderr), a numerical failure to 3 and anything else
// to 1; `body` returns 0, 4 for a static solve
// that did not converge, or 5 for a run stopped by SIGTERM or SIGINT.
#include <fmt/format.h>
#include <omp.h>

#include <exception>
#include <new>

#include "perifrac/app/commands.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {

inline constexpr int kExitOk = 0;
// A file that could not be written (a frame, series.csv, a checkpoint: the message names
// it; summary.json says "failed" if it can still be written), or anything unforeseen.
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;      // the case, the options, the output folder, memory
inline constexpr int kExitNumerical = 3;     // NumericalError: the state went unstable
inline constexpr int kExitNotConverged = 4;  // static: max_iterations above the tolerance
// SIGTERM or SIGINT: the current step finished, output and summary.json ("interrupted")
// written. A code of its own, not 128 + signal: the process was not killed, and a script
// can tell a clean stop from a kill.
inline constexpr int kExitInterrupted = 5;

// `body()` with the errors mapped to exit codes as above.
template <typename Body>
inline int with_exit_codes(Body&& body) {
  try {
    return body();
  } catch (const InputError& error) {
    fmt::print(stderr, "{}\n", error.what());
    return kExitBadInput;
  } catch (const NumericalError& error) {
    fmt::print(stderr, "perifrac: error: {}\n", error.what());
    return kExitNumerical;
  } catch (const std::bad_alloc&) {  // the estimate (app/memory_estimate) passed, the machine did not
    fmt::print(stderr, "perifrac: error: out of memory: the case needs more memory than this "
                       "machine could give (perifrac check prints the estimate)\n");
    return kExitBadInput;
  } catch (const std::exception& error) {
    fmt::print(stderr, "perifrac: error: {}\n", error.what());
    return kExitInternal;
  }
}

template <typename Body>
inline int with_error_handling(const RunOptions& options, Body&& body) {
  return with_exit_codes([&] {
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const CaseSpec spec = read_case(options.case_path, options.overrides, options.unsets);
    return body(spec);
  });
}

}  // namespace perifrac
