#pragma once
// Private to the case reader: the `in_situ` map (docs/case-file.md, in_situ).
#include <string>

#include "perifrac/io/case_yaml_util.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac::case_detail {

// Reads `in_situ` into spec.in_situ (absent or null: no in-situ phase). Needs spec.time
// read: the phase belongs to the dynamic solver. (A run may end inside it, to be continued
// by a restart: the set-up warns.)
void read_in_situ(const CaseContext& ctx, const MapView& root, CaseSpec& spec);

// The resolved `in_situ:` section, or a comment when there is none.
std::string in_situ_yaml(const CaseSpec& spec);

}  // namespace perifrac::case_detail
