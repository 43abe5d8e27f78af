#pragma once
// The parallel frame of a distributed run: a VTK XML PUnstructuredGrid (.pvtu) that names
// each rank's piece (.vtu, io/vtu_writer.hpp) and declares their arrays, so that ParaView
// opens the pieces as one data set.
#include <string>
#include <vector>

#include "perifrac/model/field_registry.hpp"

namespace perifrac {

// `pieces` relative to the .pvtu's directory; `registry` the fields each piece holds.
void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const FieldRegistry& registry);

}  // namespace perifrac
