#pragma once
// The exit codes of the commands (commands.hpp): reads the case and runs `body` on it,
// mapping bad input to 2 (the reader's message, FILE:LINE: first, on stderr), a numerical
// failure to 3 and anything else to 1; `body` returns 0, or 4 for a static solve that did
// not converge.
#include <fmt/format.h>
#include <omp.h>

#include <exception>

#include "perifrac/app/commands.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {

template <typename Body>
inline int with_error_handling(const RunOptions& options, Body&& body) {
  try {
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const CaseSpec spec = read_case(options.case_path, options.overrides, options.unsets);
    return body(spec);
  } catch (const InputError& error) {
    fmt::print(stderr, "{}\n", error.what());
    return 2;
  } catch (const NumericalError& error) {
    fmt::print(stderr, "perifrac: error: {}\n", error.what());
    return 3;
  } catch (const std::exception& error) {
    fmt::print(stderr, "perifrac: error: {}\n", error.what());
    return 1;
  }
}

}  // namespace perifrac
