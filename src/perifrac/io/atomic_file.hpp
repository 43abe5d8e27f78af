#pragma once
// Writes a file whole or not at all: the content goes to a temporary file in the
// same directory, which is renamed over the target only once fully written. A failed
// write throws std::runtime_error naming the target and leaves the previous file as it was
// (PERIFRAC_FAIL_WRITE fakes one for tests: write_fault.hpp).
#include <string>
#include <string_view>

namespace perifrac {

void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace perifrac
