#include "perifrac/io/write_fault.hpp"

#include <cstdlib>

namespace perifrac {

// Read at each write, not once: a test process sets and clears it between runs, and one
// getenv per file written costs nothing beside the write.
bool write_fault_injected(const std::string& path) {
  const char* text = std::getenv("PERIFRAC_FAIL_WRITE");
  return text != nullptr && *text != '\0' && path.find(text) != std::string::npos;
}

}  // namespace perifrac
