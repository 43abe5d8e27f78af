#pragma once
// Private to the case reader: the `fluids` list and the `coupling` map.
#include <string>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/io/case_regions.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

// Reads `fluids` and `coupling` from the root map into spec.fluids / spec.coupling.
// Fluid names must differ from each other and from `body_names`.
void read_fluids(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                 int dimension, const std::vector<std::string>& body_names, CaseSpec& spec);

// The resolved `fluids:` and `coupling:` sections (every default explicit).
std::string fluids_yaml(const CaseSpec& spec);

}  // namespace perifrac::case_detail
