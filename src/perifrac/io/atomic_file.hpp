#pragma once
// Writes a file whole or not at all: the content goes to a temporary file in the
// same directory, which is renamed over the target only once fully written.
#include <string>
#include <string_view>

namespace perifrac {

void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace perifrac
