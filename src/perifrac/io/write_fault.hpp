#pragma once
// Fault injection for tests (docs/output.md, "Fault injection"): with the environment
// variable PERIFRAC_FAIL_WRITE=TEXT set, the write of every output file whose path contains
// TEXT fails as a full disk would, so that a test can show what a failed frame, series or
// checkpoint write leaves behind. The two writers every output file goes through (the
// atomic writer, atomic_file.cpp, and the checkpoint writer, checkpoint_file.cpp) ask here
// once the file's temporary is written and before the rename, and take their own error path
// for a failed write: the same exception, the temporary removed, the previous file kept.
#include <string>

namespace perifrac {

// Whether PERIFRAC_FAIL_WRITE is set, not empty, and `path` contains it.
bool write_fault_injected(const std::string& path);

}  // namespace perifrac
