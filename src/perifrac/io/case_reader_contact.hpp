#pragma once
// Private to the case reader: the `contact` map (docs/case-file.md, contact).
#include <string>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

// Reads `contact` from the root map into spec.contact. A map (even empty, `{}`) turns
// contact on; an absent or null section leaves it off. Needs spec.horizon_factor.
void read_contact(const CaseContext& ctx, const MapView& root, CaseSpec& spec);

// The resolved `contact:` section (every default explicit), or a comment when off.
std::string contact_yaml(const CaseSpec& spec);

}  // namespace perifrac::case_detail
