// The `boundary_conditions`, `symmetry_planes` and `probes` lists (docs/case-file.md).
#include <fmt/format.h>

#include "perifrac/io/case_reader_sections.hpp"
#include "perifrac/io/case_reader_static.hpp"
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {

// Index 0..2 of a component name valid in this dimension.
int component(const CaseContext& ctx, const Entry& e, const std::string& name, int dim) {
  const std::string axes = dim == 2 ? "xy" : "xyz";
  const std::size_t i = axes.find(name);
  if (name.size() != 1 || i == std::string::npos)
    ctx.fail(e.value, e.path,
             fmt::format("unknown component '{}' (expected {} in {}D)", name,
                         dim == 2 ? "x or y" : "x, y or z", dim));
  return static_cast<int>(i);
}

// damage_front: the length from `point` along `direction` to the furthest solid point
// (reference position) with damage >= threshold (the fracture length of KGD).
void read_damage_front(const CaseContext& ctx, const MapView& m, int dim, ProbeSpec& probe) {
  probe.point = get_vector(ctx, m.require("point"), dim);
  const Entry dir = m.require("direction");
  probe.direction = get_vector(ctx, dir, dim);
  if (!(probe.direction.norm() > 0))
    ctx.fail(dir.value, dir.path, "damage_front direction must be nonzero");
  probe.direction.normalize();
  read_field(ctx, m, probe_params(), "threshold", probe, dim);
  for (const char* key : {"axis", "min_neighbours"})
    if (auto e = m.get(key))
      ctx.fail(e->key, e->path, fmt::format("'{}' applies only to fluid_front probes", key));
}

// cylinder_stress: {xx, yy, center, radius, length} (3D; boundary_params, docs/case-file.md).
void read_cylinder_stress(const CaseContext& ctx, const MapView& m, int dim, BoundarySpec& bc) {
  const auto e = m.get("cylinder_stress");
  if (!e) return;
  if (dim != 3) ctx.fail(e->key, e->path, "cylinder_stress is 3D only (the axis is z)");
  if (bc.pressure) ctx.fail(e->key, e->path, "cylinder_stress and pressure exclude each other");
  const MapView c(ctx, *e);
  const ParamBounds positive{ParamBounds::Kind::positive};
  const double xx = read_number(ctx, c.require("xx"), ParamBounds{});
  const auto yy_entry = c.get("yy");
  const double yy = yy_entry ? read_number(ctx, *yy_entry, ParamBounds{}) : 0.0;
  bc.cylinder_stress = Vec3(xx, yy, 0);
  bc.cylinder_center = get_vector(ctx, c.require("center"), 3);
  bc.cylinder_radius = read_number(ctx, c.require("radius"), positive);
  bc.cylinder_length = read_number(ctx, c.require("length"), positive);
}

}  // namespace

void read_boundaries(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                     const NameSet& body_names, CaseSpec& spec) {
  const Section<BoundarySpec>& params = boundary_params();
  const int dim = spec.dimension;
  const auto all = root.get("boundary_conditions");
  if (!all) return;
  NameSet names(ctx, "boundary condition");
  const std::vector<Entry> items = list_items(ctx, *all);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MapView m(ctx, items[i]);
    BoundarySpec bc;
    bc.name = entry_name(m, "bc", i, names);
    read_face_pressure(ctx, m, dim, bc);
    if (!bc.pressure) bc.region = regions.read(m.require("region"));
    if (auto e = m.get("body")) {
      bc.body = get_string(ctx, *e);
      if (!body_names.has(bc.body)) {
        std::string hint = suggestion(bc.body, body_names.names());
        if (hint.empty()) hint = fmt::format(" (bodies: {})", join(body_names.names(), ", "));
        ctx.fail(e->value, e->path, fmt::format("unknown body '{}'{}", bc.body, hint));
      }
    }
    if (auto e = m.get("fixed")) {
      for (const Entry& c : list_items(ctx, *e)) {
        const int axis = component(ctx, c, get_string(ctx, c), dim);
        if (bc.fixed[axis])
          ctx.fail(c.value, c.path, fmt::format("component {} is listed twice", "xyz"[axis]));
        bc.fixed[axis] = true;
      }
    }
    if (auto e = m.get("velocity")) {
      const MapView v(ctx, *e);
      if (e->value.IsMap()) {
        for (const auto& pair : e->value) {
          const Entry c = *v.get(pair.first.Scalar());
          const int axis = component(ctx, Entry{c.key, c.key, c.path}, pair.first.Scalar(), dim);
          if (bc.fixed[axis])
            ctx.fail(c.key, c.path,
                   fmt::format("component {} is both fixed and given a velocity", "xyz"[axis]));
          bc.velocity[axis] = get_number(ctx, c);
        }
      }
    }
    read_field(ctx, m, params, "body_force", bc, dim);
    read_cylinder_stress(ctx, m, dim, bc);
    read_field(ctx, m, params, "ramp_steps", bc, dim);
    read_field(ctx, m, params, "no_fail", bc, dim);
    bc.source = ctx.ref(items[i].key, items[i].path);
    spec.boundaries.push_back(std::move(bc));
  }
}

void read_symmetry_planes(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                          CaseSpec& spec) {
  const int dim = spec.dimension;
  const auto all = root.get("symmetry_planes");
  if (!all) return;
  const std::vector<Entry> items = list_items(ctx, *all);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MapView m(ctx, items[i]);
    SymmetryPlaneSpec plane;
    static const std::vector<std::string> axes3 = {"x", "y", "z"};
    static const std::vector<std::string> axes2 = {"x", "y"};
    plane.axis = static_cast<int>(get_choice(ctx, m.require("axis"), dim == 3 ? axes3 : axes2, "axis"));
    read_field(ctx, m, symmetry_params(), "position", plane, dim);
    if (auto e = m.get("region")) plane.region = regions.read(*e);
    plane.source = ctx.ref(items[i].key, items[i].path);
    spec.symmetry_planes.push_back(std::move(plane));
  }
}

void read_probes(const CaseContext& ctx, const MapView& root, CaseSpec& spec) {
  const Section<ProbeSpec>& params = probe_params();
  const int dim = spec.dimension;
  const auto all = root.get("probes");
  if (!all) return;
  NameSet names(ctx, "probe");
  const std::vector<Entry> items = list_items(ctx, *all);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MapView m(ctx, items[i]);
    ProbeSpec probe;
    probe.name = entry_name(m, "probe", i, names);
    const std::vector<std::string> fields = choice_words(params.field("field").choices);
    const Entry field = m.require("field");
    probe.field = fields[get_choice(ctx, field, fields, "probe field")];
    const bool fluid_probe = probe.field == "pressure" || probe.field == "fluid_front";
    if (fluid_probe && spec.fluids.empty())
      ctx.fail(field.value, field.path,
               fmt::format("probe field '{}' needs a fluid (the case has no fluids)", probe.field));
    if (probe.field == "fluid_front") {
      // A front has no point: it is the largest coordinate along `axis` of a fluid
      // point with at least `min_neighbours` fluid points within the horizon.
      if (auto e = m.get("point"))
        ctx.fail(e->key, e->path, "a fluid_front probe takes no point (give axis)");
      // "-y": the front is the smallest coordinate (a crack that grows downwards).
      static const std::vector<std::string> axes3 = {"x", "y", "z", "-x", "-y", "-z"};
      static const std::vector<std::string> axes2 = {"x", "y", "-x", "-y"};
      const auto choice = static_cast<int>(
          get_choice(ctx, m.require("axis"), dim == 3 ? axes3 : axes2, "axis"));
      probe.axis = choice % dim;
      probe.reversed = choice >= dim;
      read_field(ctx, m, params, "min_neighbours", probe, dim);
    } else if (probe.field == "damage_front") {
      read_damage_front(ctx, m, dim, probe);
    } else {
      probe.point = get_vector(ctx, m.require("point"), dim);
      for (const char* key : {"axis", "min_neighbours"})
        if (auto e = m.get(key))
          ctx.fail(e->key, e->path, fmt::format("'{}' applies only to fluid_front probes", key));
    }
    if (probe.field != "damage_front")
      for (const char* key : {"direction", "threshold"})
        if (auto e = m.get(key))
          ctx.fail(e->key, e->path, fmt::format("'{}' applies only to damage_front probes", key));
    probe.source = ctx.ref(items[i].key, items[i].path);
    spec.probes.push_back(std::move(probe));
  }
}

}  // namespace perifrac::case_detail
