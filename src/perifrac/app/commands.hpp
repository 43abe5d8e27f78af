#pragma once
// The `perifrac` subcommands, as functions returning the process exit code (exit_codes.hpp):
// 0 success, 2 bad input (a truncated or foreign checkpoint too), 3 numerical failure,
// 4 static solver not converged (time.max_iterations reached above the tolerance),
// 5 interrupted (SIGTERM, SIGINT), 1 a file that could not be written, or anything else.
#include <cstddef>
#include <string>
#include <vector>

namespace perifrac {

struct RunOptions {
  std::string case_path;
  std::string output_dir;  // empty: beside the case, named after it
  std::vector<std::string> overrides;  // --set key.path=value
  std::vector<std::string> unsets;     // --unset key.path (applied before the --set)
  int threads = 0;  // 0: OpenMP default
  // --max-memory: refuse (exit 2) a case whose estimated peak memory exceeds it, in bytes;
  // 0: only the machine's available memory bounds it (app/memory_estimate.hpp).
  std::size_t max_memory = 0;
  bool overwrite = false;  // run: replace another run's files in output_dir (output_folder.hpp)
  std::string restart_dir;  // run --restart DIR: continue from DIR/checkpoint.h5 (no case_path)
};

int run_command(const RunOptions& options);
int check_command(const RunOptions& options);

// `perifrac keys`: every key the case file accepts (path, type, default, bounds, doc).
enum class KeysFormat { text, json, markdown };
int keys_command(KeysFormat format);

}  // namespace perifrac
