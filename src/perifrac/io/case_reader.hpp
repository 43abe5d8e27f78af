#pragma once
// Reads a YAML case file into a CaseSpec, filling every default and rejecting
// anything malformed with an InputError that names file, line, column and key.
#include <string>
#include <vector>

#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

// `overrides` are `a.b.c=value` strings from --set; they are applied to the YAML
// tree before validation (value parsed as YAML, so `--set time.steps=10` works).
// `unsets` are `a.b.c` keys from --unset, removed first (their defaults then apply).
CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides = {},
                   const std::vector<std::string>& unsets = {});

// Same, from text (for tests); `name` is used in error messages.
CaseSpec read_case_text(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides = {},
                        const std::vector<std::string>& unsets = {});

// Writes the fully resolved case (every default explicit) as YAML that
// read_case accepts again and that yields the same CaseSpec.
std::string resolved_case_yaml(const CaseSpec& spec);

}  // namespace perifrac
