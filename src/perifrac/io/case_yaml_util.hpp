#pragma once
// Private to the case reader: a thin layer over yaml-cpp that turns every
// conversion failure into an InputError pointing at the offending node, so the
// section readers can stay declarative. Nothing here is part of the public API.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/core/types.hpp"

namespace perifrac::case_detail {

// File name plus the values that came from --set, so that an error on one of
// those is reported against `--set` rather than a line of the file.
class CaseContext {
 public:
  explicit CaseContext(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  void add_override_value(const YAML::Node& value) { overrides_.push_back(value); }

  // Throws InputError at `where` (1-based line/column from its mark).
  [[noreturn]] void fail(const YAML::Node& where, const std::string& key,
                         const std::string& what) const;
  SourceRef ref(const YAML::Node& where, const std::string& key) const;

 private:
  bool from_override(const YAML::Node& node) const;
  std::string file_;
  std::vector<YAML::Node> overrides_;
};

// One value in the tree with the key it sits under. For list elements `key`
// is the element itself, so "point at the key" still lands on the right line.
struct Entry {
  YAML::Node key;
  YAML::Node value;
  std::string path;  // dotted, list indices numeric: bodies.0.region
};

// Keyed access to a map entry. Unknown and duplicate keys have already been
// rejected by the schema walk, so this only has to find and require keys.
class MapView {
 public:
  MapView(const CaseContext& ctx, Entry self);
  std::optional<Entry> get(std::string_view name) const;
  Entry require(std::string_view name) const;  // "missing required key" at self.key
  bool has(std::string_view name) const { return get(name).has_value(); }
  const Entry& self() const { return self_; }
  const CaseContext& ctx() const { return *ctx_; }

 private:
  const CaseContext* ctx_;
  Entry self_;
};

// Elements of a list entry (null counts as an empty list).
std::vector<Entry> list_items(const CaseContext& ctx, const Entry& list);
bool is_null(const Entry& e);
std::string describe(const YAML::Node& node);  // "a list", "'abc'", ...
std::string leaf_name(const std::string& path);  // last element of a dotted path

// Scalar conversions; each fails with a message naming what was expected.
double get_number(const CaseContext& ctx, const Entry& e);
double get_positive(const CaseContext& ctx, const Entry& e);      // > 0
double get_non_negative(const CaseContext& ctx, const Entry& e);  // >= 0
long get_integer(const CaseContext& ctx, const Entry& e);         // 1e3 accepted if integral
bool get_bool(const CaseContext& ctx, const Entry& e);
std::string get_string(const CaseContext& ctx, const Entry& e);  // non-empty
// Exactly `dimension` numbers; z = 0 in 2D.
Vec3 get_vector(const CaseContext& ctx, const Entry& e, int dimension);
// One of `choices`, with a did-you-mean hint otherwise; returns the index.
std::size_t get_choice(const CaseContext& ctx, const Entry& e,
                       const std::vector<std::string>& choices, std::string_view what);

// Optimal-string-alignment distance (Levenshtein plus adjacent transposition).
int edit_distance(std::string_view a, std::string_view b);
// "; did you mean 'x'?" for the closest candidate within distance 2, else "".
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& words, std::string_view separator);

// Writing: exact text for values that read back to the identical double/string.
std::string yaml_number(double value);               // shortest round-trip form
std::string yaml_vector(const Vec3& v, int dimension);  // [x, y] or [x, y, z]
std::string yaml_string(const std::string& value);   // plain if safe, else double-quoted

}  // namespace perifrac::case_detail
