#pragma once
// Private to the case reader: region entries (inline or by name) to Region.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perifrac/geometry/region.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

class RegionReader {
 public:
  // `named` is the top-level `regions` entry, if any; all of it is read (and so
  // validated) here, whether or not anything refers to it.
  RegionReader(const CaseContext& ctx, int dimension, const std::optional<Entry>& named);
  // An inline region map or the name of an entry of `regions`.
  RegionPtr read(const Entry& e);

 private:
  RegionPtr by_name(const Entry& e);
  RegionPtr inline_region(const Entry& e);
  RegionPtr shape(const Entry& type_entry, const std::string& type);
  RegionPtr cylinder(const Entry& e, bool hollow);
  RegionPtr polygon(const Entry& e);

  const CaseContext& ctx_;
  int dimension_;
  std::map<std::string, Entry> named_;
  std::map<std::string, RegionPtr> resolved_;
  std::vector<std::string> resolving_;  // names being read, to catch cycles
};

// The canonical inline form, one flow-style line: {box: {min: [0, 0], max: [1, 1]}}.
std::string region_yaml(const Region& region, int dimension);

}  // namespace perifrac::case_detail
