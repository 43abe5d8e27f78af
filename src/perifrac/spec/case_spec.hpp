#pragma once
// The validated content of a case file. The reader (io/case_reader) fills it,
// applying every default, so that code downstream never sees a missing value.
// Everything is SI. `source_line` fields let later stages report errors that
// point back into the file.
#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/geometry/region.hpp"
#include "perifrac/spec/in_situ_spec.hpp"
#include "perifrac/spec/source_ref.hpp"

namespace perifrac {

enum class SolidModel { lps, pmb, correspondence };
enum class InfluenceKind { gaussian, constant, inverse_distance };

// The case-file names of the model and influence choices (writer and messages).
inline const char* model_name(SolidModel m) {
  switch (m) {
    case SolidModel::lps: return "lps";
    case SolidModel::pmb: return "pmb";
    case SolidModel::correspondence: return "correspondence";
  }
  return "lps";
}

inline const char* influence_name(InfluenceKind k) {
  switch (k) {
    case InfluenceKind::gaussian: return "gaussian";
    case InfluenceKind::constant: return "constant";
    case InfluenceKind::inverse_distance: return "inverse_distance";
  }
  return "gaussian";
}

struct InfluenceSpec {
  InfluenceKind kind = InfluenceKind::gaussian;
  double alpha = 0.4;  // Gaussian width as a fraction of the horizon
};

struct FractureSpec {
  enum class Kind { none, energy, toughness, critical_stretch };
  Kind kind = Kind::none;
  double value = 0;  // G_c [J/m^2], K_IC [Pa sqrt(m)], or s_c [-]
  // s_c from G_c or K_IC: divided by the lattice ratio beta (crack growth at K_IC) or as
  // the energy argument gives it (the paper's criterion). No effect on a given s_c.
  enum class Calibration { lattice, none };
  Calibration calibration = Calibration::lattice;
  // How a bond fails once stretched past its strength: at once (brittle, the paper's
  // Eq. 11) or along a bilinear softening branch from s_0 to s_1 = softening_ratio s_0 whose
  // work equals the brittle bond's (s_0 s_1 = s_c^2), so G_c is unchanged (docs/models.md).
  enum class Law { brittle, bilinear };
  Law law = Law::brittle;
  double softening_ratio = 4;  // s_1 / s_0 of the bilinear law (the calibration's measured one)
  bool derived_from_energy() const { return kind == Kind::energy || kind == Kind::toughness; }
};

struct MaterialSpec {
  std::string name;
  SolidModel model = SolidModel::lps;
  double density = 0;
  // Elastic constants: the reader accepts any two of E, nu, K, G and fills all four
  // (K, G are 3D bulk and shear moduli; 2D plane strain uses them as such).
  double youngs_modulus = 0;
  double poisson_ratio = 0;
  double bulk_modulus = 0;
  double shear_modulus = 0;
  InfluenceSpec influence;
  FractureSpec fracture;
  // correspondence only: coefficient G_s >= 0 of the zero-energy-mode control
  // (docs/models.md, "Correspondence"); 0 switches it off.
  double stabilization = 0.1;
  SourceRef source;
};

// The points of a body read from a point file (docs/case-file.md, "Point files"): each
// point's reference position, volume and material, in the file's order.
struct PointFile {
  std::string path;      // as the case gives it (relative to the case file's directory)
  std::string resolved;  // the file that was read
  std::vector<Vec3> position;
  std::vector<double> volume;  // [m^3]; in 2D the thickness included
  // Per point: an index into material_names, or -1 for the body's material. Empty when
  // the file has no material column.
  std::vector<int> material;
  std::vector<std::string> material_names;
};

struct BodySpec {
  std::string name;
  std::string material;  // key into CaseSpec::materials
  RegionPtr region;
  bool rigid = false;  // points never move (containers, tubes)
  Vec3 initial_velocity = Vec3::Zero();
  // Homogeneous pre-strain at t = 0: y = X + H (X - X0). Only the leading
  // dimension x dimension block is used (zero elsewhere in 2D); absent: y = X.
  std::optional<Mat<3>> initial_displacement_gradient;
  Vec3 initial_displacement_origin = Vec3::Zero();  // X0; given only with the gradient
  // The body's own lattice (issue 18): absent, the case's discretization. The horizon is
  // horizon_factor x spacing, the case's factor unless given here.
  std::optional<double> spacing;
  std::optional<double> horizon_factor;
  std::optional<double> lattice_angle_deg;
  std::optional<Vec3> lattice_origin;
  // Irregular discretisations (issue 18, part 5): the points of a file instead of a
  // region's lattice fill (shared: a spec is copied, the points are not), or the lattice
  // fill with each point moved by a seeded uniform offset of up to jitter_amplitude x
  // spacing per axis (0: none).
  std::shared_ptr<const PointFile> points;
  double jitter_amplitude = 0;
  long jitter_seed = 0;
  // Points not on a lattice: no partial volumes, no wall samples (docs/case-file.md).
  bool irregular() const { return points != nullptr || jitter_amplitude > 0; }
  SourceRef source;
};

struct PrecrackSpec {
  // 2D: a segment from a to b. 3D: a rectangle with corner a and edges edge1, edge2
  // (the parallelogram a + s e1 + t e2, s,t in [0,1]), or a disk (below). No bond crosses it.
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
  Vec3 edge1 = Vec3::Zero();
  Vec3 edge2 = Vec3::Zero();
  // 3D disk (penny) when radius > 0: centre a, unit normal edge1.
  double radius = 0;
  SourceRef source;
};

struct BoundarySpec {
  std::string name;  // used for reaction-force columns
  RegionPtr region;
  std::string body;  // empty: every body
  // Per component: fixed (displacement held at zero, velocity zero) or prescribed velocity.
  bool fixed[3] = {false, false, false};
  std::optional<double> velocity[3];
  // Body force density [N/m^3] applied to the region's points, ramped linearly
  // from 0 to full over ramp_steps steps (0 = at once).
  Vec3 body_force = Vec3::Zero();
  long ramp_steps = 0;
  bool no_fail = false;  // bonds of points in this region never break
  // Pressure on a face (2D: a segment): the traction `pressure` on the layer of points
  // next to the face on the side `normal` points to, as a body force density of total
  // p x length x thickness (docs/models.md, "Face pressure"). Replaces `region`.
  std::optional<double> pressure;  // Pa; > 0 pushes the material along `normal`
  Vec3 face_a = Vec3::Zero(), face_b = Vec3::Zero();
  Vec3 face_normal = Vec3::Zero();  // from the face into the loaded material (any length)
  // 3D: the traction sigma . n of a horizontal stress (sigma_xx, sigma_yy; < 0 compresses) on
  // the lateral surface of a vertical cylinder (axis along z through `cylinder_center`, radius
  // `cylinder_radius`, height `cylinder_length`), spread over the region's points (the outer
  // layers) in proportion to volume, n the radial unit vector at each point (a confined
  // laboratory specimen, validation/sandstone_injection).
  std::optional<Vec3> cylinder_stress;  // (sigma_xx, sigma_yy, unused) [Pa]
  Vec3 cylinder_center = Vec3::Zero();
  double cylinder_radius = 0;
  double cylinder_length = 0;
  SourceRef source;
};

// A mirror plane normal to a coordinate axis: points of every body within reach
// of the plane are reflected across it as fictitious points that move as the
// mirror image of their source (the paper's fictitious boundary layers, which
// remove the surface effect at a symmetry plane). `region`, when set, limits the
// source points (e.g. a symmetry line that stops where a crack begins).
struct SymmetryPlaneSpec {
  int axis = 0;  // 0 = x, 1 = y, 2 = z
  double position = 0;
  RegionPtr region;  // null: every point near the plane
  SourceRef source;
};

struct ProbeSpec {
  std::string name;
  Vec3 point = Vec3::Zero();
  std::string field;  // displacement | velocity | damage (vector fields write every component)
                      // | pressure (fluid, kernel-averaged at point) | fluid_front (no point)
                      // | damage_front (length from point along direction)
  int axis = 0;            // fluid_front: the axis along which the front is measured
  bool reversed = false;   // fluid_front: axis given as -x/-y/-z (the front is the smallest coordinate)
  Vec3 direction = Vec3::Zero();  // damage_front: unit vector from `point` along the crack path
  double threshold = 0.4;         // damage_front: damage a point needs to count as cracked
  long min_neighbours = 3; // fluid_front: fluid neighbours within delta a front point needs
  SourceRef source;
};

// An inflow boundary of a fluid (docs/coupling.md, "Inflow"): the fluid points inside
// `region` (the buffer) move at the prescribed `velocity`, and a new row of points is
// created at the buffer's upstream end each time it has advanced one spacing, so that
// the injection lasts as long as the run.
struct InflowSpec {
  RegionPtr region;
  Vec3 velocity = Vec3::Zero();  // [m/s], nonzero
  // Volume-rate source: Q [m^3/s; 2D: through the thickness]. The piston then moves along
  // `velocity`'s direction at Q / A (A the buffer's cross-section, known once the buffer is
  // filled), so the injected volume is Q t; `velocity`'s magnitude is not used.
  std::optional<double> rate;
  // Pressure-controlled source: a reservoir held at this pressure [Pa, above p_b] behind the
  // buffer, fed through the fluid's acoustic impedance rho0 c0 (the characteristic inflow
  // condition, docs/coupling.md "Inflow"); the piston moves along `velocity`'s direction at
  // (p - p_buffer) / (rho0 c0), so it stops when what it fills reaches p and retreats above
  // it, never behind its start. Excludes rate.
  std::optional<double> pressure;
  // With pressure: the reservoir's pressure rises linearly from 0 to `pressure` over this
  // time [s] (a pressurisation rate, as in a laboratory breakdown test); 0: at once.
  double ramp_time = 0;
  SourceRef source;
};

// A fluid body (semi-Lagrangian peridynamics, paper §2.3; docs/fluid.md). Its points
// sit on the solids' lattice (same spacing). Names share one namespace with bodies.
struct FluidSpec {
  std::string name;
  RegionPtr region;  // null: no points (a fluid that flows only in cracks, coupling.crack_flow)
  double rho0 = 0;                  // reference density [kg/m^3]
  double sound_speed = 0;           // numerical sound speed c0 [m/s]
  double tait_exponent = 7;         // n of the Tait EoS (Eq. 35)
  double background_pressure = 0;   // p_b [Pa]
  double viscosity = 0;             // dynamic viscosity mu [Pa s]
  bool hydrostatic_initial = false; // p = rho0 |g| (H - height) at t = 0, H the region's top
  // Held fluid: every point keeps rho = rho(p) of this pressure [Pa, above p_b], zero
  // velocity and its position; it loads the solids through the coupling (the paper's fluid
  // compressed against a crack, solved with the static solver). Not set: a free fluid.
  std::optional<double> hold_pressure;
  double shifting = 0;              // C_PST (Eq. 29); 0 = off
  double v_max = 0;                 // velocity scale of the shifting [m/s]
  double linear_viscosity = 0;      // C_l (Eqs. 25-28)
  double quadratic_viscosity = 0;   // C_q
  double repulsion = 0.01;          // C_RF (Eq. 33)
  long density_reinit_every = 0;    // Shepard filter (Eq. 24) every N steps; 0 = off
  double density_diffusion = 0;     // delta_D of the density diffusion term (docs/fluid.md); 0 = off
  // Free-surface points (support ratio below the surface threshold) never drop below
  // the density of p = 0: a free surface cannot hold tension, so a density below it there
  // is the truncated continuity sum, not physics (docs/fluid.md). Off by default.
  bool surface_density_floor = false;
  std::optional<InflowSpec> inflow;  // absent: no injection
  // The fluid's own lattice (issue 18): absent, the case's discretization. Every fluid of a
  // case shares one lattice (the reader refuses others); its horizon is the case's
  // horizon factor x its spacing.
  std::optional<double> spacing;
  std::optional<double> lattice_angle_deg;
  std::optional<Vec3> lattice_origin;
  SourceRef source;
};

// Fluid-solid coupling (paper §3, NOTES §3).
struct CouplingSpec {
  enum class WallModel { adami, paper };
  WallModel wall_model = WallModel::adami;
  bool free_slip = false;  // false: no slip
  // Mirror images of the solid (symmetry planes) act as walls of the fluid where no fluid
  // point lies within dx/2 of them (docs/coupling.md, "Symmetry planes").
  bool mirror_walls = true;
  // A solid body on another lattice than the fluid's (issue 18): seen through wall samples
  // on the fluid's lattice filling its region (coupling/wall_sampling.hpp), the same
  // samples of its points' cells only (the staircase of a curved surface), or its points.
  enum class WallSampling { fluid_lattice, solid_points, fluid_lattice_cells };
  WallSampling wall_sampling = WallSampling::fluid_lattice;
  // Crack flow (docs/coupling.md, "Crack flow"): none keeps the paper's method (the fluid's
  // points are the only fluid); lubrication carries fluid in the cracks on the crack cells of
  // the broken bonds with the cubic law (the first fluid's equation of state and viscosity).
  // The cell nearest crack_inlet is the inlet: held at crack_inlet_pressure [Pa], or (dynamic
  // solver) fed crack_injection_rate [m^3/s at p = 0; 2D: through the thickness].
  enum class CrackFlow { none, lubrication };
  CrackFlow crack_flow = CrackFlow::none;
  Vec3 crack_inlet = Vec3::Zero();
  std::optional<double> crack_inlet_pressure;
  std::optional<double> crack_injection_rate;
  // Where the crack flow's fluid comes from: inlet (crack_inlet_pressure or
  // crack_injection_rate at the cell nearest crack_inlet) or points: the fluid's points
  // feed every crack cell they touch (a mouth), held at their pressure, and give up the
  // mass it takes (docs/coupling.md, "Crack flow fed by the fluid's points").
  enum class CrackFeed { inlet, points };
  CrackFeed crack_feed = CrackFeed::inlet;
};

// The opening of a crack along a face segment (2D), written to CSV (docs/case-file.md).
struct ApertureSpec {
  std::string name;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // the face segment
  Vec3 normal = Vec3::Zero();  // any length; the layer of points on this side is measured
  bool symmetric = true;  // true: the other face is the mirror image (opening = 2 u.n)
  long samples = 9;       // evenly spaced interior samples, at k/(samples+1) of the segment
  SourceRef source;
};

// Contact between solid points (short-range repulsive force, docs/models.md "Contact").
// Present in the case: `enabled`. Distances are multiples of the spacing, like the horizon.
struct ContactSpec {
  bool enabled = false;
  double distance_factor = 0.9;  // contact distance d / spacing
  double stiffness = 15;         // k = stiffness x the micromodulus c of the material (omega = 1 PMB)
  bool self_contact = false;     // also unbonded (broken or never bonded) pairs of one body
  double skin_factor = 0.5;      // Verlet skin / spacing
  SourceRef source;
};

enum class SolverKind { dynamic, static_relaxation };

struct TimeSpec {
  // dynamic: velocity Verlet; static_relaxation: adaptive dynamic relaxation
  // (Kilic & Madenci 2010) until the residual is below `tolerance`.
  SolverKind solver = SolverKind::dynamic;
  double tolerance = 1e-6;       // static: ||f_int + f_ext|| / ||f_ext|| to stop at
  long max_iterations = 100000;  // static: give up (exit 4) after this many
  std::optional<double> dt;  // if absent, safety_factor * stable dt
  double safety_factor = 0.8;
  std::optional<double> end_time;
  std::optional<long> steps;  // dynamic: exactly one of end_time / steps is set after
                              // reading; 0: evaluate the initial state only. static: neither.
  SourceRef end_time_source, dt_source;  // where they are, for the set-up's messages
};

struct OutputSpec {
  long frame_every = 0;   // steps between VTU frames (0: only first and last)
  long series_every = 0;  // steps between CSV rows (0: same as frame_every)
  long checkpoint_every = 0;           // steps between checkpoints (0: none by the step count)
  double checkpoint_wall_seconds = 0;  // wall-clock seconds between checkpoints (0: none by the clock)
  std::vector<std::string> fields;  // empty: all
  std::vector<SourceRef> field_sources;  // where each of `fields` is, for the set-up's messages
};

struct CaseSpec {
  std::string file;  // path of the case file as given
  int dimension = 2;
  double thickness = 1.0;  // 2D only [m]
  double spacing = 0;      // lattice spacing dx [m]
  double lattice_angle_deg = 0;  // 2D lattice rotation
  Vec3 lattice_origin = Vec3::Zero();
  double horizon_factor = 3.0;  // delta = horizon_factor * spacing
  bool partial_volumes = true;
  std::map<std::string, MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::vector<PrecrackSpec> precracks;
  std::vector<BoundarySpec> boundaries;
  std::vector<SymmetryPlaneSpec> symmetry_planes;
  std::vector<ProbeSpec> probes;
  std::vector<ApertureSpec> apertures;
  std::vector<FluidSpec> fluids;
  CouplingSpec coupling;
  ContactSpec contact;
  Vec3 gravity = Vec3::Zero();
  double damping = 0;  // velocity-proportional damping coefficient [1/s]
  InSituSpec in_situ;
  TimeSpec time;
  OutputSpec output;
  double horizon() const { return horizon_factor * spacing; }

  // Each body's and fluid's own lattice, the case's where the entry gives none.
  double body_spacing(std::size_t b) const { return bodies[b].spacing.value_or(spacing); }
  double body_horizon_factor(std::size_t b) const {
    return bodies[b].horizon_factor.value_or(horizon_factor);
  }
  double body_horizon(std::size_t b) const { return body_horizon_factor(b) * body_spacing(b); }
  double body_lattice_angle(std::size_t b) const {
    return bodies[b].lattice_angle_deg.value_or(lattice_angle_deg);
  }
  Vec3 body_lattice_origin(std::size_t b) const {
    return bodies[b].lattice_origin.value_or(lattice_origin);
  }
  double fluid_spacing() const {  // the fluids' one lattice
    return fluids.empty() ? spacing : fluids[0].spacing.value_or(spacing);
  }
  double fluid_horizon() const { return horizon_factor * fluid_spacing(); }
  double fluid_lattice_angle() const {
    return fluids.empty() ? lattice_angle_deg : fluids[0].lattice_angle_deg.value_or(lattice_angle_deg);
  }
  Vec3 fluid_lattice_origin() const {
    return fluids.empty() ? lattice_origin : fluids[0].lattice_origin.value_or(lattice_origin);
  }
  std::vector<double> body_spacings() const {
    std::vector<double> out;
    for (std::size_t b = 0; b < bodies.size(); ++b) out.push_back(body_spacing(b));
    return out;
  }
  // The widest horizon and the finest spacing over every body (and the fluids with points).
  double max_body_horizon() const {
    double h = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) h = std::max(h, body_horizon(b));
    return h;
  }
  double min_body_spacing() const {
    double h = bodies.empty() ? spacing : body_spacing(0);
    for (std::size_t b = 0; b < bodies.size(); ++b) h = std::min(h, body_spacing(b));
    return h;
  }
};

}  // namespace perifrac
