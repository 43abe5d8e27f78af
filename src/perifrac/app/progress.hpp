#pragma once
// Progress reporting: a self-overwriting line with an ETA on a terminal,
// sparse log lines (every 10 %) otherwise.
#include <chrono>
#include <cstdio>

namespace perifrac {

class Progress {
 public:
  Progress(long total_steps, std::FILE* stream);
  void update(long step, double time);
  void finish(long step, double time);
  double elapsed_seconds() const;

 private:
  long total_;
  std::FILE* stream_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  long next_log_step_ = 0;
};

}  // namespace perifrac
