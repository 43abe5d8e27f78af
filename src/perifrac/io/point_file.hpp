#pragma once
// Point files: a body's points given one by one instead of a region's lattice fill
// (docs/case-file.md, "Point files"). CSV only; VTU is refused by the reader.
#include <string>
#include <vector>

#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

// Reads the CSV file `resolved` (the case gives it as `given`): a header naming the columns
// x, y (z in 3D), volume and optionally material, then one point a line. `materials` are
// the case's material names. Bad content throws InputError naming the file, its line and
// column, and `key` (bodies.N.points).
PointFile read_point_csv(const std::string& resolved, const std::string& given, int dimension,
                         const std::vector<std::string>& materials, const std::string& key);

}  // namespace perifrac
