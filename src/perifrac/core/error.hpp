#pragma once
// The project's error types. The library never calls exit(): the command maps
// each type to its exit code (InputError -> 2, NumericalError -> 3).
#include <stdexcept>
#include <string>

namespace perifrac {

// A problem with the user's case file. Carries where it is so that the message
// reads `case.yaml:12:5: error: what (key: a.b.c)`.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string key, std::string what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& bare_message() const { return bare_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string bare_;
};

// The simulation went unstable (NaN, blow-up, time step violated).
class NumericalError : public std::runtime_error {
 public:
  NumericalError(long step, double time, long point, std::string cause);
  long step() const { return step_; }
  double time() const { return time_; }
  long point() const { return point_; }
  const std::string& cause() const { return cause_; }  // what() without the step and time

 private:
  std::string cause_;
  long step_;
  double time_;
  long point_;
};

}  // namespace perifrac
