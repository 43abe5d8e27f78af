#pragma once
// Private to the case reader: what several section readers share: unique entry names
// and the keys of a map that are among a set of alternatives.
#include <map>
#include <string>
#include <vector>

#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

// Entries of a map whose keys are among `names`, in file order; the order lets
// "too many" errors point at the one that came last.
std::vector<Entry> present(const MapView& m, const std::vector<std::string>& names);

// "a, b": the keys of `entries`.
std::string key_list(const std::vector<Entry>& entries);

// Unique names for bodies, boundary conditions and probes. An entry without an
// explicit name is reported at the entry itself.
class NameSet {
 public:
  NameSet(const CaseContext& ctx, std::string what) : ctx_(ctx), what_(std::move(what)) {}
  void add(const std::string& name, const YAML::Node& where, const std::string& path);
  bool has(const std::string& name) const { return first_.count(name) > 0; }
  std::vector<std::string> names() const;

 private:
  const CaseContext& ctx_;
  std::string what_;
  std::map<std::string, std::string> first_;  // name -> path of its first use
};

// An entry's name, or `prefix<index>` if it has none.
std::string entry_name(const MapView& m, const std::string& prefix, std::size_t index,
                       NameSet& names);

}  // namespace perifrac::case_detail
