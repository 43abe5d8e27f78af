#include "perifrac/core/error.hpp"

#include <fmt/format.h>

namespace perifrac {

namespace {
std::string format_input_error(const std::string& file, int line, int column,
                               const std::string& key, const std::string& what) {
  std::string location = file;
  if (line > 0) location += fmt::format(":{}:{}", line, column);
  std::string message = fmt::format("{}: error: {}", location, what);
  if (!key.empty()) message += fmt::format(" (key: {})", key);
  return message;
}
}  // namespace

InputError::InputError(std::string file, int line, int column, std::string key, std::string what)
    : std::runtime_error(format_input_error(file, line, column, key, what)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      bare_(std::move(what)) {}

NumericalError::NumericalError(long step, double time, long point, std::string cause)
    : std::runtime_error(fmt::format("numerical failure at step {} (t = {:.6g} s), point {}: {}",
                                     step, time, point, cause)),
      cause_(std::move(cause)),
      step_(step),
      time_(time),
      point_(point) {}

}  // namespace perifrac
