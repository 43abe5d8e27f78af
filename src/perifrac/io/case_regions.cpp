#include "perifrac/io/case_regions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace perifrac::case_detail {

namespace {

const std::vector<std::string> kRegionTypes = {"box",     "cylinder", "annulus",    "tube",
                                               "polygon", "union",    "difference", "everywhere"};

RegionPtr make(auto shape) {
  auto region = std::make_shared<Region>();
  region->shape = std::move(shape);
  return region;
}

// A key that only makes sense in the other dimension is an error, not ignored:
// silently dropping e.g. `axis` in 2D would hide a mistaken `dimension`.
void forbid(const MapView& m, std::string_view key, std::string_view why) {
  if (auto e = m.get(key)) m.ctx().fail(e->key, e->path, fmt::format("'{}' {}", key, why));
}

double radius_entry(const MapView& m, std::string_view key) {
  return get_positive(m.ctx(), m.require(key));
}

}  // namespace

RegionReader::RegionReader(const CaseContext& ctx, int dimension,
                           const std::optional<Entry>& named)
    : ctx_(ctx), dimension_(dimension) {
  if (!named || is_null(*named)) return;
  // That `regions` is a map with unique keys was checked by the schema walk.
  for (const auto& pair : named->value) {
    const std::string name = pair.first.Scalar();
    named_.emplace(name, Entry{pair.first, pair.second, fmt::format("regions.{}", name)});
  }
  for (const auto& [name, entry] : named_) {
    if (resolved_.count(name)) continue;
    resolving_.push_back(name);
    resolved_[name] = read(entry);
    resolving_.pop_back();
  }
}

RegionPtr RegionReader::read(const Entry& e) {
  if (is_null(e))
    ctx_.fail(e.key, e.path, "missing value: expected a region such as {box: {min: ..., max: ...}}");
  if (e.value.IsScalar()) return by_name(e);
  if (!e.value.IsMap())
    ctx_.fail(e.value, e.path, "expected a region: a map such as {box: {...}} or a region name");
  return inline_region(e);
}

RegionPtr RegionReader::by_name(const Entry& e) {
  const std::string name = get_string(ctx_, e);
  if (const auto done = resolved_.find(name); done != resolved_.end()) return done->second;
  const auto it = named_.find(name);
  if (it == named_.end()) {
    std::vector<std::string> names;
    for (const auto& entry : named_) names.push_back(entry.first);
    std::string hint = suggestion(name, names);
    if (hint.empty())
      hint = names.empty() ? " (the case defines no regions)"
                           : fmt::format(" (regions defines: {})", join(names, ", "));
    ctx_.fail(e.value, e.path, fmt::format("unknown region name '{}'{}", name, hint));
  }
  if (std::find(resolving_.begin(), resolving_.end(), name) != resolving_.end()) {
    std::vector<std::string> chain(
        std::find(resolving_.begin(), resolving_.end(), name), resolving_.end());
    chain.push_back(name);
    ctx_.fail(e.value, e.path,
              fmt::format("region '{}' refers to itself ({})", name, join(chain, " -> ")));
  }
  resolving_.push_back(name);
  RegionPtr region = read(it->second);
  resolving_.pop_back();
  resolved_[name] = region;
  return region;
}

RegionPtr RegionReader::inline_region(const Entry& e) {
  if (e.value.size() == 0)
    ctx_.fail(e.value, e.path,
              fmt::format("empty region: expected one of {}", join(kRegionTypes, ", ")));
  std::optional<Entry> type_entry;
  for (const auto& pair : e.value) {
    const std::string type = pair.first.Scalar();  // known types only: schema walk
    if (type_entry)
      ctx_.fail(pair.first, fmt::format("{}.{}", e.path, type),
                fmt::format("a region has exactly one type, got '{}' and '{}' (combine shapes "
                            "with union or difference)",
                            type_entry->key.Scalar(), type));
    type_entry = Entry{pair.first, pair.second, fmt::format("{}.{}", e.path, type)};
  }
  return shape(*type_entry, type_entry->key.Scalar());
}

RegionPtr RegionReader::shape(const Entry& e, const std::string& type) {
  const bool two_d = dimension_ == 2;
  if (type == "box") {
    MapView m(ctx_, e);
    BoxShape box;
    box.min = get_vector(ctx_, m.require("min"), dimension_);
    const Entry max_entry = m.require("max");
    box.max = get_vector(ctx_, max_entry, dimension_);
    for (int i = 0; i < dimension_; ++i)
      if (box.max[i] < box.min[i])
        ctx_.fail(max_entry.value, max_entry.path,
                  fmt::format("box max is below min in component {} ({} < {})", "xyz"[i],
                              box.max[i], box.min[i]));
    return make(box);
  }
  if (type == "cylinder") return cylinder(e, false);
  if (type == "annulus") {
    if (!two_d) ctx_.fail(e.key, e.path, "annulus is a 2D region; in 3D use tube");
    return cylinder(e, true);
  }
  if (type == "tube") {
    if (two_d) ctx_.fail(e.key, e.path, "tube is a 3D region; in 2D use annulus");
    return cylinder(e, true);
  }
  if (type == "polygon") return polygon(e);
  if (type == "union") {
    const std::vector<Entry> items = list_items(ctx_, e);
    if (items.empty()) ctx_.fail(e.key, e.path, "union needs at least one region");
    UnionShape u;
    for (const Entry& item : items) u.parts.push_back(read(item));
    return make(std::move(u));
  }
  if (type == "difference") {
    MapView m(ctx_, e);
    DifferenceShape d;
    d.base = read(m.require("base"));
    const Entry minus = m.require("minus");
    for (const Entry& item : list_items(ctx_, minus)) d.minus.push_back(read(item));
    return make(std::move(d));
  }
  // everywhere: takes no parameters; `everywhere: {}` or a bare `everywhere:`.
  if (!is_null(e) && !(e.value.IsMap() && e.value.size() == 0))
    ctx_.fail(e.value, e.path, "everywhere takes no parameters: write everywhere: {}");
  return make(EverywhereShape{});
}

RegionPtr RegionReader::cylinder(const Entry& e, bool hollow) {
  MapView m(ctx_, e);
  CylinderShape c;
  c.center = get_vector(ctx_, m.require("center"), dimension_);
  if (hollow) {
    c.inner_radius = get_non_negative(ctx_, m.require("inner_radius"));
    const Entry outer = m.require("outer_radius");
    c.radius = get_positive(ctx_, outer);
    if (c.radius <= c.inner_radius)
      ctx_.fail(outer.value, outer.path,
                fmt::format("outer_radius ({}) must exceed inner_radius ({})", c.radius,
                            c.inner_radius));
  } else {
    c.radius = radius_entry(m, "radius");
  }
  if (dimension_ == 2) {
    // A 2D cylinder is a disc: axis and length belong to 3D only.
    for (const char* key : {"axis", "length_min", "length_max"})
      forbid(m, key, "applies only to 3D cylinders (in 2D a cylinder is a disc)");
    return make(c);
  }
  if (auto axis = m.get("axis")) {
    c.axis = get_vector(ctx_, *axis, 3);
    const double norm = c.axis.norm();
    if (!(norm > 0)) ctx_.fail(axis->value, axis->path, "axis must not be zero");
    // Leave an already-unit axis untouched so that writing and re-reading the
    // case reproduces it bit for bit.
    if (std::abs(norm - 1) > 1e-14) c.axis /= norm;
  }
  c.axial_min = get_number(ctx_, m.require("length_min"));
  const Entry length_max = m.require("length_max");
  c.axial_max = get_number(ctx_, length_max);
  if (c.axial_max < c.axial_min)
    ctx_.fail(length_max.value, length_max.path,
              fmt::format("length_max ({}) is below length_min ({})", c.axial_max, c.axial_min));
  return make(c);
}

RegionPtr RegionReader::polygon(const Entry& e) {
  if (dimension_ != 2) ctx_.fail(e.key, e.path, "polygon is a 2D region");
  const std::vector<Entry> items = list_items(ctx_, e);
  if (items.size() < 3)
    ctx_.fail(e.value.IsDefined() && !e.value.IsNull() ? e.value : e.key, e.path,
              fmt::format("polygon needs at least 3 vertices [[x, y], ...], got {}", items.size()));
  PolygonShape poly;
  for (const Entry& item : items) poly.vertices.push_back(get_vector(ctx_, item, 2));
  double twice_area = 0;  // shoelace
  for (std::size_t i = 0, j = items.size() - 1; i < items.size(); j = i++)
    twice_area += poly.vertices[j].x() * poly.vertices[i].y() -
                  poly.vertices[i].x() * poly.vertices[j].y();
  if (twice_area == 0) ctx_.fail(e.value, e.path, "polygon has zero area");
  return make(std::move(poly));
}

std::string region_yaml(const Region& region, int dimension) {
  return std::visit(
      [&](const auto& s) -> std::string {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) {
          return fmt::format("{{box: {{min: {}, max: {}}}}}", yaml_vector(s.min, dimension),
                             yaml_vector(s.max, dimension));
        } else if constexpr (std::is_same_v<S, CylinderShape>) {
          const std::string center = yaml_vector(s.center, dimension);
          if (dimension == 2) {
            if (s.inner_radius > 0)
              return fmt::format("{{annulus: {{center: {}, inner_radius: {}, outer_radius: {}}}}}",
                                 center, yaml_number(s.inner_radius), yaml_number(s.radius));
            return fmt::format("{{cylinder: {{center: {}, radius: {}}}}}", center,
                               yaml_number(s.radius));
          }
          const std::string rest =
              fmt::format("axis: {}, length_min: {}, length_max: {}", yaml_vector(s.axis, 3),
                          yaml_number(s.axial_min), yaml_number(s.axial_max));
          if (s.inner_radius > 0)
            return fmt::format("{{tube: {{center: {}, inner_radius: {}, outer_radius: {}, {}}}}}",
                               center, yaml_number(s.inner_radius), yaml_number(s.radius), rest);
          return fmt::format("{{cylinder: {{center: {}, radius: {}, {}}}}}", center,
                             yaml_number(s.radius), rest);
        } else if constexpr (std::is_same_v<S, PolygonShape>) {
          std::vector<std::string> vertices;
          for (const Vec3& v : s.vertices) vertices.push_back(yaml_vector(v, 2));
          return fmt::format("{{polygon: [{}]}}", join(vertices, ", "));
        } else if constexpr (std::is_same_v<S, UnionShape>) {
          std::vector<std::string> parts;
          for (const RegionPtr& p : s.parts) parts.push_back(region_yaml(*p, dimension));
          return fmt::format("{{union: [{}]}}", join(parts, ", "));
        } else if constexpr (std::is_same_v<S, DifferenceShape>) {
          std::vector<std::string> parts;
          for (const RegionPtr& p : s.minus) parts.push_back(region_yaml(*p, dimension));
          return fmt::format("{{difference: {{base: {}, minus: [{}]}}}}",
                             region_yaml(*s.base, dimension), join(parts, ", "));
        } else {
          return "{everywhere: {}}";
        }
      },
      region.shape);
}

}  // namespace perifrac::case_detail
