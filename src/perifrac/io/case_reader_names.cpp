#include "perifrac/io/case_reader_names.hpp"

#include <fmt/format.h>

namespace perifrac::case_detail {

std::vector<Entry> present(const MapView& m, const std::vector<std::string>& names) {
  std::vector<Entry> found;
  if (!m.self().value.IsMap()) return found;
  for (const auto& pair : m.self().value)
    for (const auto& name : names)
      if (pair.first.Scalar() == name) found.push_back(*m.get(name));
  return found;
}

std::string key_list(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const auto& e : entries) names.push_back(leaf_name(e.path));
  return join(names, ", ");
}

void NameSet::add(const std::string& name, const YAML::Node& where, const std::string& path) {
  const auto [it, fresh] = first_.emplace(name, path);
  if (!fresh)
    ctx_.fail(where, path,
              fmt::format("duplicate {} name '{}' (also used by {})", what_, name, it->second));
}

std::vector<std::string> NameSet::names() const {
  std::vector<std::string> out;
  for (const auto& entry : first_) out.push_back(entry.first);
  return out;
}

std::string entry_name(const MapView& m, const std::string& prefix, std::size_t index,
                       NameSet& names) {
  if (auto e = m.get("name")) {
    const std::string name = get_string(m.ctx(), *e);
    names.add(name, e->value, e->path);
    return name;
  }
  const std::string name = fmt::format("{}{}", prefix, index);
  names.add(name, m.self().key, m.self().path);
  return name;
}

}  // namespace perifrac::case_detail
