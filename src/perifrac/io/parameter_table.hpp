#pragma once
// Every key of the case file, declared once: its path, type, default, bounds and a
// one-line doc. The reader (bounds checks), the resolved-case writer (each line), the
// schema of allowed keys (generated from these paths), `perifrac keys` and the docs test
// (tests/unit/test_parameter_table.cpp against docs/case-file.md) all read this table, so
// a key cannot be accepted, written or documented in one place and not in the others.
// A default is the initialiser of its CaseSpec member (spec/case_spec.hpp): the table
// reads it from a default-constructed struct and never repeats the number.
// The typed rows (one section per file, parameter_table_*.cpp) are in
// parameter_fields.hpp; this header is the flat, printable view of them.
#include <string>
#include <vector>

namespace perifrac {

enum class ParamType {
  integer, number, boolean, string, choice, vector,
  matrix,          // dimension rows of dimension numbers
  segment,         // [[x, y], [x, y]]
  vertices,        // a list of points (polygon)
  components,      // a list of x, y, z
  strings,         // a list of strings
  region,          // an inline region or the name of an entry of `regions`
  region_list,     // a list of regions
  empty_map,       // {} (the region `everywhere`)
};

const char* param_type_name(ParamType type);

// A parameter as `perifrac keys` and the docs show it.
struct ParamInfo {
  // Placeholders: N is a list index (bodies.N.rigid), NAME a free name
  // (materials.NAME.density), REGION any region (REGION.box.min: the key `min` of a box
  // wherever a region is allowed).
  std::string path;
  std::string section;  // the heading of docs/case-file.md whose key table lists it
  std::string key;      // path below the section's entry: the key table's name for it
  ParamType type = ParamType::number;
  std::vector<std::string> choices;  // choice only
  std::string default_text;          // "required", "not set", "3 × spacing", a value
  std::string bounds_text;           // "> 0", "in (0, 1]", "" for none
  std::string doc;
};

// Every key the reader accepts, in the schema's order (the order of "allowed:" lists).
const std::vector<ParamInfo>& parameter_list();

// `perifrac keys`: one block per key; --json; --markdown (docs/case-file.md's key tables).
std::string parameters_text();
std::string parameters_json();
std::string parameters_markdown();

}  // namespace perifrac
