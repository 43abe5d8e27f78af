// The parameter table (parameter_table.hpp): probes, apertures, fluids, coupling and
// contact, in the schema's order. Defaults live in spec/case_spec.hpp.
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {
using T = ParamType;
using B = ParamBounds::Kind;
}  // namespace

const Section<ProbeSpec>& probe_params() {
  using P = ProbeSpec;
  static const Section<P> s{
      "probes", "probes.N",
      {
          {.key = "name", .type = T::string, .access = {}, .bounds = {}, .doc = "unique",
           .default_text = "probe<N>"},
          {.key = "point", .type = T::vector, .access = {}, .bounds = {},
           .doc = "where the probe measures (damage_front: the crack mouth)",
           .default_text = "required (not for fluid_front)"},
          {.key = "field", .type = T::choice, .access = {}, .bounds = {},
           .doc = "what it measures (pressure and fluid_front need a fluid)",
           .choices = "displacement|velocity|damage|pressure|fluid_front|damage_front",
           .choice_noun = "probe field", .required = true},
          {.key = "axis", .type = T::choice, .access = {}, .bounds = {},
           .doc = "fluid_front only: the front's axis; -y: the smallest y",
           .choices = "x|y|z|-x|-y|-z", .choice_noun = "axis",
           .default_text = "required for fluid_front"},
          {.key = "min_neighbours", .type = T::integer, .access = &P::min_neighbours,
           .bounds = {B::non_negative},
           .doc = "fluid_front only: fluid neighbours within delta a front point needs"},
          {.key = "direction", .type = T::vector, .access = {}, .bounds = {},
           .doc = "damage_front only: non-zero, along the crack path",
           .default_text = "required for damage_front"},
          {.key = "threshold", .type = T::number, .access = &P::threshold,
           .bounds = {B::unit, "threshold must be in (0, 1] (a damage), got {}"},
           .doc = "damage_front only: the damage a point needs to count as cracked"},
      }};
  return s;
}

const Section<ApertureSpec>& aperture_params() {
  using A = ApertureSpec;
  static const Section<A> s{
      "apertures", "apertures.N",
      {
          {.key = "name", .type = T::string, .access = {}, .bounds = {},
           .doc = "unique; letters, digits, _ and - (names aperture_<name>.csv)",
           .default_text = "aperture<N>"},
          {.key = "face", .type = T::segment, .access = {}, .bounds = {},
           .doc = "2D: the face segment [[x, y], [x, y]], distinct ends", .required = true},
          {.key = "normal", .type = T::vector, .access = {}, .bounds = {},
           .doc = "non-zero, perpendicular to the face: the side whose layer is measured",
           .required = true},
          {.key = "symmetric", .type = T::boolean, .access = &A::symmetric, .bounds = {},
           .doc = "the other face is the mirror image (opening = 2 u.n)"},
          {.key = "samples", .type = T::integer, .access = &A::samples,
           .bounds = {B::at_least_one}, .doc = "samples at k/(samples + 1) of the face"},
      }};
  return s;
}

const Section<FluidSpec>& fluid_params() {
  using F = FluidSpec;
  static const Section<F> s{
      "fluids", "fluids.N",
      {
          {.key = "name", .type = T::string, .access = {}, .bounds = {},
           .doc = "unique among fluids and bodies", .default_text = "fluid<N>"},
          {.key = "region", .type = T::region, .access = {}, .bounds = {},
           .doc = "the points of the fluid (leave out for a fluid that only flows in cracks, "
                  "coupling.crack_flow: lubrication)",
           .default_text = "required, except for a fluid that flows only in cracks"},
          {.key = "spacing", .type = T::number, .access = &F::spacing, .bounds = {B::positive},
           .doc = "the fluid's own lattice spacing [m] (every fluid of a case shares one); its "
                  "horizon is discretization.horizon x this",
           .default_text = "discretization.spacing"},
          {.key = "lattice_angle", .type = T::number, .access = &F::lattice_angle_deg,
           .bounds = {}, .doc = "2D only: rotation of the fluid's lattice [degrees]",
           .default_text = "discretization.lattice_angle"},
          {.key = "lattice_origin", .type = T::vector, .access = &F::lattice_origin,
           .bounds = {}, .doc = "a node of the fluid's lattice [m]",
           .default_text = "discretization.lattice_origin"},
          {.key = "rho0", .type = T::number, .access = &F::rho0, .bounds = {B::positive},
           .doc = "reference density rho0 [kg/m^3]", .required = true},
          {.key = "sound_speed", .type = T::number, .access = &F::sound_speed,
           .bounds = {B::positive}, .doc = "numerical sound speed c0 [m/s]", .required = true},
          {.key = "tait_exponent", .type = T::number, .access = &F::tait_exponent,
           .bounds = {B::positive}, .doc = "n of the Tait EoS (Eq. 35)"},
          {.key = "background_pressure", .type = T::number, .access = &F::background_pressure,
           .bounds = {}, .doc = "p_b [Pa]"},
          {.key = "viscosity", .type = T::number, .access = &F::viscosity,
           .bounds = {B::non_negative}, .doc = "dynamic viscosity mu [Pa s]"},
          {.key = "hydrostatic_initial", .type = T::boolean, .access = &F::hydrostatic_initial,
           .bounds = {}, .doc = "start at the hydrostatic pressure below the region's top"},
          {.key = "C_PST", .type = T::number, .access = &F::shifting,
           .bounds = {B::non_negative},
           .doc = "particle shifting (Eq. 29), 0 = off; > 0 needs v_max > 0"},
          {.key = "v_max", .type = T::number, .access = &F::v_max, .bounds = {B::non_negative},
           .doc = "velocity scale of the shifting [m/s]"},
          {.key = "C_l", .type = T::number, .access = &F::linear_viscosity,
           .bounds = {B::non_negative}, .doc = "linear artificial viscosity (Eqs. 25-28)"},
          {.key = "C_q", .type = T::number, .access = &F::quadratic_viscosity,
           .bounds = {B::non_negative}, .doc = "quadratic artificial viscosity"},
          {.key = "C_RF", .type = T::number, .access = &F::repulsion,
           .bounds = {B::non_negative}, .doc = "fluid-solid repulsion (Eq. 33)"},
          {.key = "density_reinit_every", .type = T::integer,
           .access = &F::density_reinit_every, .bounds = {B::non_negative},
           .doc = "Shepard filter (Eq. 24) every N steps; 0 = off"},
          {.key = "surface_density_floor", .type = T::boolean,
           .access = &F::surface_density_floor, .bounds = {},
           .doc = "free-surface points keep rho >= rho(p = 0)"},
          {.key = "density_diffusion", .type = T::number, .access = &F::density_diffusion,
           .bounds = {B::non_negative}, .doc = "delta_D of the density diffusion term; 0 = off"},
          {.key = "hold_pressure", .type = T::number, .access = &F::hold_pressure,
           .bounds = {B::non_negative},
           .doc = "a held fluid at this pressure above p_b [Pa]; excludes hydrostatic_initial"},
      }};
  return s;
}

const Section<InflowSpec>& inflow_params() {
  static const Section<InflowSpec> s{
      "fluids", "fluids.N.inflow",
      {
          {.key = "region", .type = T::region, .access = {}, .bounds = {},
           .doc = "inflow buffer: the fluid's points that move at velocity", .required = true},
          {.key = "velocity", .type = T::vector, .access = &InflowSpec::velocity, .bounds = {},
           .doc = "inflow velocity [m/s], non-zero, along a lattice direction (with rate: its "
                  "direction only)",
           .required = true},
          {.key = "rate", .type = T::number, .access = &InflowSpec::rate, .bounds = {B::positive},
           .doc = "volume-rate source: injected volume per second [m^3/s; 2D: through the "
                  "thickness]; the piston moves along velocity at rate / (buffer cross-section)"},
          {.key = "pressure", .type = T::number, .access = &InflowSpec::pressure, .bounds = {B::positive},
           .doc = "pressure-controlled source: a reservoir at this pressure above p_b [Pa] behind "
                  "the buffer; the piston moves along velocity at (pressure - buffer pressure) / "
                  "(rho0 c0), retreating above it but never behind its start; excludes rate"},
          {.key = "ramp_time", .type = T::number, .access = &InflowSpec::ramp_time,
           .bounds = {B::non_negative},
           .doc = "with pressure: the reservoir's pressure rises linearly from 0 over this time [s]; "
                  "0 = at once"},
      }};
  return s;
}

const Section<CouplingSpec>& coupling_params() {
  using C = CouplingSpec;
  static const Section<C> s{
      "coupling", "coupling",
      {
          {.key = "wall_model", .type = T::choice,
           .access = enum_choice<&C::wall_model>(),
           .bounds = {},
           .doc = "adami (extrapolated wall pressure) or paper (the fluid point's own stress)",
           .choices = "adami|paper", .choice_noun = "wall model"},
          {.key = "slip", .type = T::choice,
           .access = ChoiceAccess<C>{[](const C& c) { return c.free_slip ? 1 : 0; },
                                     [](C& c, int i) { c.free_slip = i == 1; }},
           .bounds = {}, .doc = "the wall condition on the fluid's velocity",
           .choices = "no_slip|free_slip", .choice_noun = "slip"},
          {.key = "mirror_walls", .type = T::boolean, .access = &C::mirror_walls, .bounds = {},
           .doc = "mirror images of the solid (symmetry planes) are walls of the fluid"},
          {.key = "wall_sampling", .type = T::choice,
           .access = enum_choice<&C::wall_sampling>(),
           .bounds = {},
           .doc = "a solid at another spacing than the fluid: fluid_lattice (walls sampled on "
                  "the fluid's lattice over the body's region), fluid_lattice_cells (the same "
                  "samples in its points' cells only) or solid_points (its own points)",
           .choices = "fluid_lattice|solid_points|fluid_lattice_cells", .choice_noun = "wall sampling"},
          {.key = "crack_flow", .type = T::choice,
           .access = enum_choice<&C::crack_flow>(),
           .bounds = {},
           .doc = "none (the paper's fluid points only) or lubrication (cubic-law flow on the "
                  "broken bonds' crack cells)",
           .choices = "none|lubrication", .choice_noun = "crack flow"},
          {.key = "crack_inlet", .type = T::vector, .access = &C::crack_inlet, .bounds = {},
           .doc = "crack flow: the crack cell nearest this point is the inlet [m]"},
          {.key = "crack_inlet_pressure", .type = T::number, .access = &C::crack_inlet_pressure,
           .bounds = {}, .doc = "crack flow: the inlet cell is held at this pressure [Pa]"},
          {.key = "crack_injection_rate", .type = T::number, .access = &C::crack_injection_rate,
           .bounds = {B::positive},
           .doc = "crack flow (dynamic solver): fluid volume (at p = 0) fed into the inlet cell "
                  "per second [m^3/s; 2D: through the thickness]"},
          {.key = "crack_feed", .type = T::choice,
           .access = enum_choice<&C::crack_feed>(),
           .bounds = {},
           .doc = "crack flow: inlet (fed at crack_inlet by crack_inlet_pressure or "
                  "crack_injection_rate) or points (dynamic solver: the fluid's points feed the "
                  "crack cells they touch, at their pressure, and give up the mass; crack_inlet "
                  "is then only where crack_reach is measured from)",
           .choices = "inlet|points", .choice_noun = "crack feed"},
      }};
  return s;
}

const Section<ContactSpec>& contact_params() {
  using C = ContactSpec;
  static const Section<C> s{
      "contact", "contact",
      {
          {.key = "distance", .type = T::number, .access = &C::distance_factor,
           .bounds = {B::positive, "", fmt::format("in [{}, horizon]", kMinContactDistance)},
           .doc = "contact distance d as a multiple of spacing", .default_text = "{} × spacing"},
          {.key = "stiffness", .type = T::number, .access = &C::stiffness,
           .bounds = {B::positive}, .doc = "k as a multiple of the material's micromodulus"},
          {.key = "self_contact", .type = T::boolean, .access = &C::self_contact, .bounds = {},
           .doc = "also unbonded pairs of one body"},
          {.key = "skin", .type = T::number, .access = &C::skin_factor,
           .bounds = {B::positive, "", "in (0, horizon]"},
           .doc = "Verlet-list skin as a multiple of spacing", .default_text = "{} × spacing"},
      }};
  return s;
}

}  // namespace perifrac::case_detail
