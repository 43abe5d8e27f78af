#include "perifrac/io/case_reader_fluid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <map>

#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {

// inflow: {region: REGION, velocity: [vx, vy(, vz)], rate: Q | pressure: p} (docs/case-file.md, fluids).
InflowSpec read_inflow(const CaseContext& ctx, const Entry& entry, RegionReader& regions,
                       int dimension) {
  const MapView m(ctx, entry);
  InflowSpec in;
  in.region = regions.read(m.require("region"));
  const Entry v = *read_field(ctx, m, inflow_params(), "velocity", in, dimension);
  if (!(in.velocity.norm() > 0))
    ctx.fail(v.value, v.path, "inflow velocity must be nonzero (it sets the injection direction)");
  const auto rate = read_field(ctx, m, inflow_params(), "rate", in, dimension);
  const auto pressure = read_field(ctx, m, inflow_params(), "pressure", in, dimension);
  if (rate && pressure)
    ctx.fail(pressure->key, pressure->path,
             "inflow takes one of rate (a volume-rate source) and pressure (a pressure-controlled "
             "source), not both");
  const auto ramp = read_field(ctx, m, inflow_params(), "ramp_time", in, dimension);
  if (ramp && !pressure)
    ctx.fail(ramp->key, ramp->path, "inflow ramp_time ramps a pressure-controlled source: give pressure too");
  in.source = ctx.ref(entry.key, entry.path);
  return in;
}

// The fluid's own lattice. Every fluid of a case fills one lattice: the fluid kernels
// (families, Verlet list, reference sums) assume one spacing, and fluid-fluid families
// across spacings would need a dual-horizon treatment (Ren et al. 2016) not in place.
void read_fluid_lattice(const CaseContext& ctx, const MapView& m, int dimension,
                        const CaseSpec& spec, FluidSpec& f) {
  const Section<FluidSpec>& params = fluid_params();
  const auto spacing = read_field(ctx, m, params, "spacing", f, dimension);
  const auto angle = m.get("lattice_angle");
  if (angle && dimension != 2)
    ctx.fail(angle->key, angle->path, "'lattice_angle' applies only to 2D cases");
  read_field(ctx, m, params, "lattice_angle", f, dimension);
  const auto origin = read_field(ctx, m, params, "lattice_origin", f, dimension);
  if (spec.fluids.empty()) return;
  const FluidSpec& first = spec.fluids.front();
  const auto differs = [](const auto& a, const auto& b, const auto& fallback) {
    return a.value_or(fallback) != b.value_or(fallback);
  };
  const bool other_spacing = differs(f.spacing, first.spacing, spec.spacing);
  const bool other_angle = differs(f.lattice_angle_deg, first.lattice_angle_deg, spec.lattice_angle_deg);
  const bool other_origin = differs(f.lattice_origin, first.lattice_origin, spec.lattice_origin);
  if (!(other_spacing || other_angle || other_origin)) return;
  const std::optional<Entry>& given = other_spacing ? spacing : other_angle ? angle : origin;
  const Entry& at = given ? *given : m.self();
  ctx.fail(given ? at.value : at.key, at.path,
           fmt::format("fluid '{}' is on another lattice than fluid '{}': every fluid of a case "
                       "shares one spacing, lattice_angle and lattice_origin (fluids at several "
                       "spacings are not supported)",
                       f.name, first.name));
}

}  // namespace

void read_fluids(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                 int dimension, const std::vector<std::string>& body_names, CaseSpec& spec) {
  const Section<FluidSpec>& params = fluid_params();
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
      if (auto e = m.get("region")) f.region = regions.read(*e);
      read_fluid_lattice(ctx, m, dimension, spec, f);
      for (const char* key : {"rho0", "sound_speed", "tait_exponent", "background_pressure",
                              "viscosity", "hydrostatic_initial"})
        read_field(ctx, m, params, key, f, dimension);
      if (auto e = read_field(ctx, m, params, "hold_pressure", f, dimension)) {
        if (f.hydrostatic_initial)
          ctx.fail(e->value, e->path,
                   "hold_pressure and hydrostatic_initial exclude each other: a held fluid has "
                   "one pressure everywhere");
      }
      read_field(ctx, m, params, "C_PST", f, dimension);
      read_field(ctx, m, params, "v_max", f, dimension);
      if (f.shifting > 0 && !(f.v_max > 0)) {
        const Entry e = *m.get("C_PST");
        ctx.fail(e.value, e.path, "C_PST > 0 needs v_max > 0 (the velocity scale of the shift)");
      }
      for (const char* key : {"C_l", "C_q", "C_RF", "density_reinit_every",
                              "surface_density_floor", "density_diffusion"})
        read_field(ctx, m, params, key, f, dimension);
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
    for (const char* key : {"wall_model", "slip", "mirror_walls", "wall_sampling", "crack_flow",
                            "crack_inlet", "crack_inlet_pressure", "crack_injection_rate", "crack_feed"})
      read_field(ctx, m, coupling_params(), key, spec.coupling, dimension);
    if (auto e = m.get("crack_flow");
        e && spec.coupling.crack_flow == CouplingSpec::CrackFlow::lubrication) {
      if (spec.fluids.empty())
        ctx.fail(e->key, e->path,
                 "crack_flow: lubrication takes the first fluid's equation of state and viscosity: "
                 "give a fluid (without a region if it only flows in the cracks)");
      if (!m.get("crack_inlet"))
        ctx.fail(e->key, e->path, "crack_flow: lubrication needs crack_inlet (where the fluid enters)");
      const bool pressure = spec.coupling.crack_inlet_pressure.has_value();
      const bool rate = spec.coupling.crack_injection_rate.has_value();
      if (spec.coupling.crack_feed == CouplingSpec::CrackFeed::points) {
        const Entry feed = *m.get("crack_feed");
        if (pressure || rate)
          ctx.fail(feed.key, feed.path,
                   "crack_feed: points feeds the cracks from the fluid's points: give neither "
                   "crack_inlet_pressure nor crack_injection_rate");
        if (std::none_of(spec.fluids.begin(), spec.fluids.end(), [](const FluidSpec& f) { return f.region != nullptr; }))
          ctx.fail(feed.key, feed.path, "crack_feed: points needs a fluid with points (a region)");
      } else if (pressure == rate) {
        ctx.fail(e->key, e->path,
                 "crack_flow: lubrication needs one of crack_inlet_pressure (a held pressure) and "
                 "crack_injection_rate (a volume rate)");
      }
    }
  }
  // A fluid without a region has no points: only the crack flow can carry it.
  if (spec.coupling.crack_flow != CouplingSpec::CrackFlow::lubrication) {
    const std::vector<Entry> items = root.get("fluids") ? list_items(ctx, *root.get("fluids")) : std::vector<Entry>{};
    for (std::size_t i = 0; i < spec.fluids.size() && i < items.size(); ++i)
      if (!spec.fluids[i].region)
        ctx.fail(items[i].key, items[i].path,
                 "missing required key 'region' (a fluid without points needs coupling.crack_flow: lubrication)");
  }
}

std::string fluids_yaml(const CaseSpec& spec) {
  const int dim = spec.dimension;
  const Section<FluidSpec>& params = fluid_params();
  std::string out;
  auto put = [&out](const std::string& line) { out += line + '\n'; };
  put(spec.fluids.empty() ? "fluids: []" : "fluids:");
  for (const FluidSpec& f : spec.fluids) {
    put(fmt::format("  - name: {}", yaml_string(f.name)));
    if (f.region) put(fmt::format("    region: {}", region_yaml(*f.region, dim)));
    for (const char* key : {"spacing", "lattice_angle", "lattice_origin"})
      if (!field_value(params.field(key), f, dim).empty()) put("    " + field_line(params, key, f, dim));
    for (const char* key : {"rho0", "sound_speed", "tait_exponent", "background_pressure",
                            "viscosity", "hydrostatic_initial"})
      put("    " + field_line(params, key, f, dim));
    if (f.hold_pressure) put("    " + field_line(params, "hold_pressure", f, dim));
    if (f.inflow)
      put(fmt::format("    inflow: {{region: {}, {}{}}}", region_yaml(*f.inflow->region, dim),
                      field_line(inflow_params(), "velocity", *f.inflow, dim),
                      f.inflow->rate       ? ", " + field_line(inflow_params(), "rate", *f.inflow, dim)
                      : f.inflow->pressure ? ", " + field_line(inflow_params(), "pressure", *f.inflow, dim) + ", " +
                                 field_line(inflow_params(), "ramp_time", *f.inflow, dim)
                                           : std::string()));
    for (const char* key : {"C_PST", "v_max", "C_l", "C_q", "C_RF", "density_reinit_every",
                            "surface_density_floor", "density_diffusion"})
      put("    " + field_line(params, key, f, dim));
  }
  put("coupling:");
  for (const char* key :
       {"wall_model", "slip", "mirror_walls", "wall_sampling", "crack_flow", "crack_inlet", "crack_feed"})
    put("  " + field_line(coupling_params(), key, spec.coupling, dim));
  if (spec.coupling.crack_inlet_pressure)
    put("  " + field_line(coupling_params(), "crack_inlet_pressure", spec.coupling, dim));
  if (spec.coupling.crack_injection_rate)
    put("  " + field_line(coupling_params(), "crack_injection_rate", spec.coupling, dim));
  return out;
}

}  // namespace perifrac::case_detail
