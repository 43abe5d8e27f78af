#include "perifrac/io/case_reader_fluid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <map>

namespace perifrac::case_detail {

namespace {

long non_negative_long(const CaseContext& ctx, const Entry& e) {
  const long value = get_integer(ctx, e);
  if (value < 0)
    ctx.fail(e.value, e.path, fmt::format("{} must be >= 0, got {}", leaf_name(e.path), value));
  return value;
}

// inflow: {region: REGION, velocity: [vx, vy(, vz)]} (docs/case-file.md, fluids).
InflowSpec read_inflow(const CaseContext& ctx, const Entry& entry, RegionReader& regions,
                       int dimension) {
  const MapView m(ctx, entry);
  InflowSpec in;
  in.region = regions.read(m.require("region"));
  const Entry v = m.require("velocity");
  in.velocity = get_vector(ctx, v, dimension);
  if (!(in.velocity.norm() > 0))
    ctx.fail(v.value, v.path, "inflow velocity must be nonzero (it sets the injection direction)");
  in.source = ctx.ref(entry.key, entry.path);
  return in;
}

}  // namespace

void read_fluids(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                 int dimension, const std::vector<std::string>& body_names, CaseSpec& spec) {
  if (auto all = root.get("fluids")) {
    std::map<std::string, std::string> used;  // name -> path of its first use
    for (const std::string& b : body_names) used.emplace(b, "a body");
    const std::vector<Entry> items = list_items(ctx, *all);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const MapView m(ctx, items[i]);
      FluidSpec f;
      if (auto e = m.get("name")) {
        f.name = get_string(ctx, *e);
        const auto [it, fresh] = used.emplace(f.name, e->path);
        if (!fresh)
          ctx.fail(e->value, e->path,
                   fmt::format("duplicate fluid name '{}' (also used by {})", f.name, it->second));
      } else {
        f.name = fmt::format("fluid{}", i);
        const auto [it, fresh] = used.emplace(f.name, items[i].path);
        if (!fresh)
          ctx.fail(items[i].key, items[i].path,
                   fmt::format("duplicate fluid name '{}' (also used by {})", f.name, it->second));
      }
      f.region = regions.read(m.require("region"));
      f.rho0 = get_positive(ctx, m.require("rho0"));
      f.sound_speed = get_positive(ctx, m.require("sound_speed"));
      if (auto e = m.get("tait_exponent")) f.tait_exponent = get_positive(ctx, *e);
      if (auto e = m.get("background_pressure")) f.background_pressure = get_number(ctx, *e);
      if (auto e = m.get("viscosity")) f.viscosity = get_non_negative(ctx, *e);
      if (auto e = m.get("hydrostatic_initial")) f.hydrostatic_initial = get_bool(ctx, *e);
      if (auto e = m.get("hold_pressure")) {
        f.hold_pressure = get_non_negative(ctx, *e);
        if (f.hydrostatic_initial)
          ctx.fail(e->value, e->path,
                   "hold_pressure and hydrostatic_initial exclude each other: a held fluid has "
                   "one pressure everywhere");
      }
      if (auto e = m.get("C_PST")) f.shifting = get_non_negative(ctx, *e);
      if (auto e = m.get("v_max")) f.v_max = get_non_negative(ctx, *e);
      if (f.shifting > 0 && !(f.v_max > 0)) {
        const Entry e = *m.get("C_PST");
        ctx.fail(e.value, e.path, "C_PST > 0 needs v_max > 0 (the velocity scale of the shift)");
      }
      if (auto e = m.get("C_l")) f.linear_viscosity = get_non_negative(ctx, *e);
      if (auto e = m.get("C_q")) f.quadratic_viscosity = get_non_negative(ctx, *e);
      if (auto e = m.get("C_RF")) f.repulsion = get_non_negative(ctx, *e);
      if (auto e = m.get("density_reinit_every")) f.density_reinit_every = non_negative_long(ctx, *e);
      if (auto e = m.get("surface_density_floor")) f.surface_density_floor = get_bool(ctx, *e);
      if (auto e = m.get("density_diffusion")) f.density_diffusion = get_non_negative(ctx, *e);
      if (auto e = m.get("inflow")) {
        f.inflow = read_inflow(ctx, *e, regions, dimension);
        if (f.hold_pressure)
          ctx.fail(e->key, e->path,
                   "inflow and hold_pressure exclude each other: an injected fluid is not held");
      }
      f.source = ctx.ref(items[i].key, items[i].path);
      spec.fluids.push_back(std::move(f));
    }
  }
  if (auto section = root.get("coupling")) {
    const MapView m(ctx, *section);
    if (auto e = m.get("wall_model"))
      spec.coupling.wall_model = get_choice(ctx, *e, {"adami", "paper"}, "wall model") == 0
                                     ? CouplingSpec::WallModel::adami
                                     : CouplingSpec::WallModel::paper;
    if (auto e = m.get("slip"))
      spec.coupling.free_slip = get_choice(ctx, *e, {"no_slip", "free_slip"}, "slip") == 1;
    if (auto e = m.get("mirror_walls")) spec.coupling.mirror_walls = get_bool(ctx, *e);
  }
}

std::string fluids_yaml(const CaseSpec& spec) {
  const int dim = spec.dimension;
  const auto num = yaml_number;
  std::string out;
  auto put = [&out](const std::string& line) { out += line + '\n'; };
  put(spec.fluids.empty() ? "fluids: []" : "fluids:");
  for (const FluidSpec& f : spec.fluids) {
    put(fmt::format("  - name: {}", yaml_string(f.name)));
    put(fmt::format("    region: {}", region_yaml(*f.region, dim)));
    put(fmt::format("    rho0: {}", num(f.rho0)));
    put(fmt::format("    sound_speed: {}", num(f.sound_speed)));
    put(fmt::format("    tait_exponent: {}", num(f.tait_exponent)));
    put(fmt::format("    background_pressure: {}", num(f.background_pressure)));
    put(fmt::format("    viscosity: {}", num(f.viscosity)));
    put(fmt::format("    hydrostatic_initial: {}", f.hydrostatic_initial));
    if (f.hold_pressure) put(fmt::format("    hold_pressure: {}", num(*f.hold_pressure)));
    if (f.inflow)
      put(fmt::format("    inflow: {{region: {}, velocity: {}}}", region_yaml(*f.inflow->region, dim),
                      yaml_vector(f.inflow->velocity, dim)));
    put(fmt::format("    C_PST: {}", num(f.shifting)));
    put(fmt::format("    v_max: {}", num(f.v_max)));
    put(fmt::format("    C_l: {}", num(f.linear_viscosity)));
    put(fmt::format("    C_q: {}", num(f.quadratic_viscosity)));
    put(fmt::format("    C_RF: {}", num(f.repulsion)));
    put(fmt::format("    density_reinit_every: {}", f.density_reinit_every));
    put(fmt::format("    surface_density_floor: {}", f.surface_density_floor));
    put(fmt::format("    density_diffusion: {}", num(f.density_diffusion)));
  }
  put("coupling:");
  put(fmt::format("  wall_model: {}",
                  spec.coupling.wall_model == CouplingSpec::WallModel::adami ? "adami" : "paper"));
  put(fmt::format("  slip: {}", spec.coupling.free_slip ? "free_slip" : "no_slip"));
  put(fmt::format("  mirror_walls: {}", spec.coupling.mirror_walls));
  return out;
}

}  // namespace perifrac::case_detail
