#pragma once
// Private to the case reader: the tree of allowed keys. One description serves
// two purposes, so they cannot drift apart: checking every key of the file
// (unknown keys, duplicates, map-vs-list) and checking --set paths.
// Values themselves (types, ranges, cross-field rules) are the section readers' job.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

struct SchemaNode {
  enum class Kind { leaf, map, dict, list };
  Kind kind = Kind::leaf;
  std::vector<std::pair<std::string, const SchemaNode*>> keys;  // map: allowed keys, in order
  const SchemaNode* element = nullptr;  // dict: every value; list: every element
  std::string noun = "key";             // what an unknown map key is called
  std::string expected = "a map";       // said when the node has the wrong kind
  bool allow_scalar = false;            // a map that may also be a plain name (regions)

  const SchemaNode* child(std::string_view key) const;
  std::vector<std::string> key_names() const;
};

const SchemaNode& case_schema();

// Rejects unknown and duplicate keys, non-string keys, and maps/lists where the
// other is needed, everywhere in the tree.
void check_tree(const CaseContext& ctx, const Entry& root);

// Applies one `a.b.c=value` override to `root` (value parsed as YAML). The path
// must exist in the schema; list elements are indexed by number (bodies.0.rigid),
// and an index equal to the list's length appends an element. Setting time.steps removes
// time.end_time and the reverse (a case takes exactly one of them).
void apply_override(CaseContext& ctx, YAML::Node& root, const std::string& assignment);

// `--unset key.path`: removes a key of a map from the tree (the reader's default applies);
// the path must be a known key that the case file sets.
void apply_unset(YAML::Node& root, const std::string& path);

}  // namespace perifrac::case_detail
