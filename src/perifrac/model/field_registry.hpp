#pragma once
// Fields a simulation exposes for output. The physics registers a name, the
// number of components and a getter; the writers walk the registry and know
// nothing of the physics.
#include <functional>
#include <string>
#include <vector>

namespace perifrac {

struct OutputField {
  std::string name;
  int components = 1;  // 1 (scalar), 3 (vector; 2D cases fill z with 0) or 9 (3 x 3 tensor, row-major)
  // Fills `out[0..components)` for point i.
  std::function<void(long i, double* out)> get;
  bool integer = false;  // written as Int32 (ids, material, body)
};

struct FieldRegistry {
  std::vector<OutputField> fields;
  void add(OutputField field) { fields.push_back(std::move(field)); }
};

}  // namespace perifrac
