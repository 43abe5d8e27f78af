// The parameter table (parameter_table.hpp): the solid's sections, from `dimension` to
// the symmetry planes, in the schema's order. Defaults live in spec/case_spec.hpp.
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {
using T = ParamType;
using B = ParamBounds::Kind;
}  // namespace

const Section<CaseSpec>& top_params() {
  static const Section<CaseSpec> s{
      "Top level", "",
      {
          {.key = "dimension", .type = T::integer, .access = {}, .bounds = {},
           .doc = "2 (plane strain) or 3", .required = true},
          {.key = "thickness", .type = T::number, .access = &CaseSpec::thickness,
           .bounds = {B::positive}, .doc = "2D only: out-of-plane thickness [m]"},
      }};
  return s;
}

const Section<CaseSpec>& discretization_params() {
  static const Section<CaseSpec> s{
      "discretization", "discretization",
      {
          {.key = "spacing", .type = T::number, .access = &CaseSpec::spacing,
           .bounds = {B::positive}, .doc = "lattice spacing dx [m]", .required = true},
          {.key = "horizon", .type = T::number, .access = &CaseSpec::horizon_factor,
           .bounds = {B::at_least_one,
                      "horizon below spacing: horizon is a multiple of spacing and must be >= 1, "
                      "got {}"},
           .doc = "horizon delta as a multiple of spacing", .default_text = "{} × spacing"},
          {.key = "lattice_angle", .type = T::number, .access = &CaseSpec::lattice_angle_deg,
           .bounds = {}, .doc = "2D only: rotation of the lattice [degrees]"},
          {.key = "lattice_origin", .type = T::vector, .access = &CaseSpec::lattice_origin,
           .bounds = {}, .doc = "a node of the lattice [m]"},
          {.key = "partial_volumes", .type = T::boolean, .access = &CaseSpec::partial_volumes,
           .bounds = {}, .doc = "weigh bonds at the horizon's edge by the covered volume"},
      }};
  return s;
}

const Section<MaterialSpec>& material_params() {
  using M = MaterialSpec;
  static const Section<M> s{
      "materials", "materials.NAME",
      {
          {.key = "model", .type = T::choice,
           .access = enum_choice<&M::model>(),
           .bounds = {}, .doc = "the solid law (docs/models.md)",
           .choices = "lps|pmb|correspondence", .choice_noun = "model"},
          {.key = "density", .type = T::number, .access = &M::density, .bounds = {B::positive},
           .doc = "mass density [kg/m^3]", .required = true},
          {.key = "youngs_modulus", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "E [Pa]; give exactly two of E, nu, K, G (pmb: one modulus is enough)",
           .default_text = "none"},
          {.key = "poisson_ratio", .type = T::number, .access = {},
           .bounds = {B::any, "", "in (-1, 0.5)"}, .doc = "nu, given or implied (pmb: 0.25)",
           .default_text = "none"},
          {.key = "bulk_modulus", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "K [Pa], 3D bulk modulus", .default_text = "none"},
          {.key = "shear_modulus", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "G [Pa]", .default_text = "none"},
          {.key = "influence", .type = T::choice,
           .access = ChoiceAccess<M>{
               [](const M& m) { return static_cast<int>(m.influence.kind); },
               [](M& m, int i) { m.influence.kind = static_cast<InfluenceKind>(i); }},
           .bounds = {}, .doc = "influence function omega of the bond length",
           .choices = "gaussian|constant|inverse_distance", .choice_noun = "influence"},
          {.key = "influence_alpha", .type = T::number,
           .access = NumberAccess<M>{[](const M& m) { return m.influence.alpha; },
                                     [](M& m, double a) { m.influence.alpha = a; }},
           .bounds = {B::positive},
           .doc = "gaussian only: the Gaussian's width as a fraction of the horizon"},
          {.key = "fracture_energy", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "G_c [J/m^2]; at most one fracture criterion (none: bonds never break)",
           .default_text = "none"},
          {.key = "fracture_toughness", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "K_IC [Pa m^0.5], plane strain", .default_text = "none"},
          {.key = "critical_stretch", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "s_c, used as given",
           .default_text = "derived from fracture_energy or fracture_toughness, else none"},
          {.key = "fracture_calibration", .type = T::choice,
           .access = ChoiceAccess<M>{
               [](const M& m) { return static_cast<int>(m.fracture.calibration); },
               [](M& m, int i) {
                 m.fracture.calibration = static_cast<FractureSpec::Calibration>(i);
               }},
           .bounds = {},
           .doc = "with fracture_energy or fracture_toughness: lattice (a crack grows at K_IC) "
                  "or none (the energy argument's s_c)",
           .choices = "lattice|none", .choice_noun = "fracture calibration"},
          {.key = "fracture_law", .type = T::choice,
           .access = ChoiceAccess<M>{
               [](const M& m) { return static_cast<int>(m.fracture.law); },
               [](M& m, int i) { m.fracture.law = static_cast<FractureSpec::Law>(i); }},
           .bounds = {},
           .doc = "lps, pmb: brittle (a bond breaks at s_c, the paper's) or bilinear (it softens "
                  "from s_0 = s_c / sqrt(r) to s_1 = s_c sqrt(r), the same work; r = "
                  "softening_ratio)",
           .choices = "brittle|bilinear", .choice_noun = "fracture law"},
          {.key = "softening_ratio", .type = T::number,
           .access = NumberAccess<M>{[](const M& m) { return m.fracture.softening_ratio; },
                                     [](M& m, double r) { m.fracture.softening_ratio = r; }},
           .bounds = {B::at_least_one, "", "> 1"},
           .doc = "fracture_law bilinear: s_1 / s_0, the length of the softening branch"},
          {.key = "stabilization", .type = T::number, .access = &M::stabilization,
           .bounds = {B::non_negative},
           .doc = "correspondence only: zero-energy-mode control G_s (0: off)"},
      }};
  return s;
}

const Section<BodySpec>& body_params() {
  static const Section<BodySpec> s{
      "bodies", "bodies.N",
      {
          {.key = "name", .type = T::string, .access = {}, .bounds = {},
           .doc = "unique among bodies and fluids", .default_text = "body<N>"},
          {.key = "material", .type = T::string, .access = {}, .bounds = {},
           .doc = "a key of materials", .required = true},
          {.key = "region", .type = T::region, .access = {}, .bounds = {},
           .doc = "the points of the body: the region's lattice fill",
           .default_text = "one of region, points"},
          {.key = "points", .type = T::string, .access = {}, .bounds = {},
           .doc = "the points of the body: a CSV point file (relative to the case file)",
           .default_text = "one of region, points"},
          {.key = "jitter.amplitude", .type = T::number, .access = &BodySpec::jitter_amplitude,
           .bounds = {B::non_negative, "", "in [0, 0.5)"},
           .doc = "lattice bodies: each point moves by up to amplitude x spacing per axis"},
          {.key = "jitter.seed", .type = T::integer, .access = &BodySpec::jitter_seed,
           .bounds = {B::non_negative}, .doc = "seed of the jitter's random offsets"},
          {.key = "rigid", .type = T::boolean, .access = &BodySpec::rigid, .bounds = {},
           .doc = "points never move (containers, tubes)"},
          {.key = "initial_velocity", .type = T::vector, .access = &BodySpec::initial_velocity,
           .bounds = {}, .doc = "[m/s]"},
          {.key = "initial_displacement_gradient", .type = T::matrix, .access = {}, .bounds = {},
           .doc = "pre-strain H: y = X + H (X - X0) at t = 0; not on a rigid body; "
                  "det(I + H) > 0"},
          {.key = "spacing", .type = T::number, .access = &BodySpec::spacing,
           .bounds = {B::positive},
           .doc = "the body's own lattice spacing [m]; a point file's nominal spacing",
           .default_text = "discretization.spacing; a point file: from its mean volume"},
          {.key = "horizon", .type = T::number, .access = &BodySpec::horizon_factor,
           .bounds = {B::at_least_one,
                      "horizon below spacing: horizon is a multiple of the body's spacing and "
                      "must be >= 1, got {}"},
           .doc = "the body's horizon as a multiple of its spacing",
           .default_text = "discretization.horizon"},
          {.key = "lattice_angle", .type = T::number, .access = &BodySpec::lattice_angle_deg,
           .bounds = {}, .doc = "2D only: rotation of the body's lattice [degrees]",
           .default_text = "discretization.lattice_angle"},
          {.key = "lattice_origin", .type = T::vector, .access = &BodySpec::lattice_origin,
           .bounds = {}, .doc = "a node of the body's lattice [m]",
           .default_text = "discretization.lattice_origin"},
          {.key = "initial_displacement_origin", .type = T::vector,
           .access = &BodySpec::initial_displacement_origin, .bounds = {},
           .doc = "X0; only with initial_displacement_gradient"},
      }};
  return s;
}

const Section<PrecrackSpec>& precrack_params() {
  static const Section<PrecrackSpec> s{
      "precracks", "precracks.N",
      {
          {.key = "segment", .type = T::segment, .access = {}, .bounds = {},
           .doc = "2D: a crack from one point to the other (distinct)",
           .default_text = "one of segment, rectangle, disk"},
          {.key = "rectangle.corner", .type = T::vector, .access = {}, .bounds = {},
           .doc = "3D: the parallelogram corner + s edge1 + t edge2, s, t in [0, 1]",
           .required = true},
          {.key = "rectangle.edge1", .type = T::vector, .access = {}, .bounds = {},
           .doc = "non-zero", .required = true},
          {.key = "rectangle.edge2", .type = T::vector, .access = {}, .bounds = {},
           .doc = "non-zero, not parallel to edge1", .required = true},
          {.key = "disk.center", .type = T::vector, .access = {}, .bounds = {},
           .doc = "3D: a penny-shaped crack", .required = true},
          {.key = "disk.normal", .type = T::vector, .access = {}, .bounds = {},
           .doc = "non-zero normal of the disk's plane", .required = true},
          {.key = "disk.radius", .type = T::number, .access = &PrecrackSpec::radius,
           .bounds = {B::positive}, .doc = "[m]", .required = true},
      }};
  return s;
}

const Section<BoundarySpec>& boundary_params() {
  using S = BoundarySpec;
  static const Section<S> s{
      "boundary_conditions", "boundary_conditions.N",
      {
          {.key = "name", .type = T::string, .access = {}, .bounds = {},
           .doc = "unique; names the reaction-force columns", .default_text = "bc<N>"},
          {.key = "region", .type = T::region, .access = {}, .bounds = {},
           .doc = "the points it acts on", .required = true,
           .default_text = "required (not with pressure)"},
          {.key = "body", .type = T::string, .access = {}, .bounds = {},
           .doc = "restrict to one body", .default_text = "every body"},
          {.key = "fixed", .type = T::components, .access = {}, .bounds = {},
           .doc = "components held at zero displacement, each at most once",
           .default_text = "none"},
          {.key = "velocity.x", .type = T::number, .access = {}, .bounds = {},
           .doc = "prescribed velocity [m/s] (not of a fixed component)"},
          {.key = "velocity.y", .type = T::number, .access = {}, .bounds = {},
           .doc = "prescribed velocity [m/s]"},
          {.key = "velocity.z", .type = T::number, .access = {}, .bounds = {},
           .doc = "prescribed velocity [m/s], 3D"},
          {.key = "body_force", .type = T::vector, .access = &S::body_force, .bounds = {},
           .doc = "body force density on the region's points [N/m^3]"},
          {.key = "pressure.value", .type = T::number, .access = {}, .bounds = {},
           .doc = "2D face pressure [Pa]: > 0 pushes along normal; replaces region",
           .required = true},
          {.key = "pressure.face", .type = T::segment, .access = {}, .bounds = {},
           .doc = "the face [[x, y], [x, y]], distinct ends", .required = true},
          {.key = "pressure.normal", .type = T::vector, .access = {}, .bounds = {},
           .doc = "into the loaded material, perpendicular to the face", .required = true},
          {.key = "cylinder_stress.xx", .type = T::number, .access = {}, .bounds = {},
           .doc = "3D: sigma_xx [Pa] (< 0 compresses) of the traction sigma . n on a vertical "
                  "cylinder's lateral surface, spread over the region's points",
           .default_text = "not set"},
          {.key = "cylinder_stress.yy", .type = T::number, .access = {}, .bounds = {},
           .doc = "3D: sigma_yy [Pa]", .default_text = "0 with cylinder_stress"},
          {.key = "cylinder_stress.center", .type = T::vector, .access = {}, .bounds = {},
           .doc = "a point on the cylinder's axis (along z)", .default_text = "required with cylinder_stress"},
          {.key = "cylinder_stress.radius", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "the cylinder's radius [m]", .default_text = "required with cylinder_stress"},
          {.key = "cylinder_stress.length", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "the loaded height of its lateral surface [m]",
           .default_text = "required with cylinder_stress"},
          {.key = "ramp_steps", .type = T::integer, .access = &S::ramp_steps,
           .bounds = {B::non_negative}, .doc = "linear ramp of the load over N steps (0: at once)"},
          {.key = "no_fail", .type = T::boolean, .access = &S::no_fail, .bounds = {},
           .doc = "bonds of these points never break"},
      }};
  return s;
}

const Section<SymmetryPlaneSpec>& symmetry_params() {
  static const Section<SymmetryPlaneSpec> s{
      "symmetry_planes", "symmetry_planes.N",
      {
          {.key = "axis", .type = T::choice, .access = {}, .bounds = {},
           .doc = "the plane's normal: x, y (z in 3D)", .choices = "x|y|z",
           .required = true},
          {.key = "position", .type = T::number, .access = &SymmetryPlaneSpec::position,
           .bounds = {}, .doc = "the plane is {axis = position} [m]", .required = true},
          {.key = "region", .type = T::region, .access = {}, .bounds = {},
           .doc = "only mirror points in here", .default_text = "every point"},
      }};
  return s;
}

const Section<CaseSpec>& load_params() {
  static const Section<CaseSpec> s{
      "Top level", "",
      {
          {.key = "gravity", .type = T::vector, .access = &CaseSpec::gravity, .bounds = {},
           .doc = "[m/s^2]"},
          {.key = "damping", .type = T::number, .access = &CaseSpec::damping,
           .bounds = {B::non_negative}, .doc = "velocity-proportional damping [1/s]"},
      }};
  return s;
}

}  // namespace perifrac::case_detail
