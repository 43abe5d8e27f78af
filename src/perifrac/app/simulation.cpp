#include "perifrac/app/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

#include "perifrac/app/fluid_overlap.hpp"
#include "perifrac/app/memory_estimate.hpp"
#include "perifrac/app/step_count.hpp"
#include "perifrac/app/unheld_bodies.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/exact_sum.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/geometry/lattice.hpp"
#include "perifrac/solid/body_lattice.hpp"
#include "perifrac/solid/body_points.hpp"
#include "perifrac/solid/bond_builder.hpp"
#include "perifrac/neighbors/cell_grid.hpp"
#include "perifrac/solid/crack_opening.hpp"
#include "perifrac/sync/mirror_sync.hpp"

namespace perifrac {

namespace {

// The crack flow's cells are one lattice's (their areas and reach are in spacings): the
// spacing of the bodies that can break.
double crack_flow_spacing(const CaseSpec& spec) {
  std::optional<double> found;
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    if (body.rigid || spec.materials.at(body.material).fracture.kind == FractureSpec::Kind::none)
      continue;
    if (found && *found != spec.body_spacing(b))
      throw InputError(spec.file, body.source.line, body.source.column, body.source.key + ".spacing",
                       fmt::format("coupling.crack_flow needs every body that can break at one "
                                   "spacing: body '{}' has {:.6g} m, another {:.6g} m",
                                   body.name, spec.body_spacing(b), *found));
    found = spec.body_spacing(b);
  }
  return found.value_or(spec.spacing);
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const CaseSpec& spec, std::size_t memory_limit)
    : spec_(spec), solid_(laws_, D) {
  lattice_plan_ = plan_lattices(spec_);
  refuse_oversized_case(spec_, lattice_plan_, memory_limit);  // before anything large is allocated
  laws_ = std::move(lattice_plan_.laws);  // solid_ holds laws_; the plan keeps the rest
  lattice_plan_.laws.clear();
  build_points();
  boundaries_.resolve(spec_, body_names_, points_);
  points_.owned = points_.size();  // the mirror images appended next are ghosts
  const LatticePlan& lattices = lattice_plan();
  mirrors_.build(spec_, points_, lattices.widest_reach(D, spec_.partial_volumes));
  setup_warnings_ = unheld_body_warnings<D>(spec_, points_, boundaries_, mirrors_.roots());
  sync_ = std::make_unique<MirrorSync<D>>(mirrors_);
  bonds_ = build_bonds<D>(points_, laws_, spec_.precracks, lattices.bond_options(spec_.partial_volumes),
                          &precrack_cut_);
  solid_.prepare_bonds(bonds_);
  solid_.set_mirrors(mirrors_.roots(), mirrors_.reflection_signs());
  for (const auto& [image, root] : mirrors_.roots())
    points_.weighted_volume[image] = points_.weighted_volume[root];

  for (std::size_t i = 0; i < points_.owned; ++i) {
    auto& summary = body_summaries_[points_.body[i]];
    summary.bonds += bonds_.offset[i + 1] - bonds_.offset[i];
  }
  for (auto& summary : body_summaries_) summary.bonds /= 2;

  if (spec_.contact.enabled) {  // before the stable step, which includes its stiffness
    ContactParameters contact;
    contact.skin = spec_.contact.skin_factor * spec_.min_body_spacing();
    contact.self_contact = spec_.contact.self_contact;
    // Each law at its body's lattice: d and delta scale with that body's spacing.
    std::vector<ContactLaw> contact_laws(laws_.size());
    for (const BodyLattice& lattice : lattice_plan_.bodies) {
      ContactLaw& law = contact_laws[lattice.law];
      law.distance = spec_.contact.distance_factor * lattice.spacing;
      law.horizon = lattice.horizon;
      law.stiffness = spec_.contact.stiffness *
                      contact_micromodulus(laws_[lattice.law], D, lattice.horizon, spec_.thickness);
    }
    contact_ = std::make_unique<ContactForces<D>>(contact, std::move(contact_laws), points_);
  }
  stable_dt_ = estimate_stable_dt();  // on the whole store: the same on every rank
  const bool fluid_points = std::any_of(spec_.fluids.begin(), spec_.fluids.end(),
                                        [](const FluidSpec& f) { return f.region != nullptr; });
  // On the whole store, before a distributed run keeps its share: the walls are sampled from
  // every solid point, and the fluid (not divided among the ranks) reads them all.
  if (fluid_points) build_fluid();
  if (Communicator::world().distributed()) distribute();
  double auto_dt = spec_.time.safety_factor * stable_dt_;
  if (fluid_points) {
    const double fluid_dt = fluid_->time_step();  // has its own CFL factor
    stable_dt_ = std::min(stable_dt_, fluid_dt);
    auto_dt = std::min(auto_dt, fluid_dt);
  }
  if (spec_.coupling.crack_flow == CouplingSpec::CrackFlow::lubrication) {
    CrackFlowOptions crack_options;
    crack_options.material = fluid_material(spec_.fluids.at(0), spec_.horizon_factor);
    crack_options.inlet = spec_.coupling.crack_inlet;
    crack_options.inlet_pressure = spec_.coupling.crack_inlet_pressure;
    crack_options.injection_rate = spec_.coupling.crack_injection_rate;
    crack_options.spacing = crack_flow_spacing(spec_);
    crack_options.thickness = D == 2 ? spec_.thickness : 1.0;
    crack_flow_ = std::make_unique<CrackFlowCoupling<D>>(crack_options);
    if (distributed()) crack_flow_->distribute(serial_index_, total_points());  // faces from every rank
    if (spec_.coupling.crack_feed == CouplingSpec::CrackFeed::points)
      crack_mouth_radius_ = 1.5 * std::max(crack_options.spacing, spec_.fluid_spacing());
  }
  dt_ = spec_.time.dt ? *spec_.time.dt : auto_dt;
  if (spec_.time.solver == SolverKind::static_relaxation) {
    // Fictitious dynamics with a unit step; the physical stable step is still reported.
    relaxation_ = std::make_unique<DynamicRelaxation<D>>(point_stiffness(), spec_.time.safety_factor);
    dt_ = 1.0;
    total_steps_ = spec_.time.max_iterations;
  } else if (spec_.time.steps)
    total_steps_ = *spec_.time.steps;
  else
    total_steps_ = steps_to_end_time(spec_, dt_, stable_dt_);  // refuses 0, overflow, non-finite
  if (spec_.in_situ.enabled() && spec_.in_situ.steps >= total_steps_)
    setup_warnings_.push_back(fmt::format("the in-situ phase ({} steps) lasts the whole run ({} steps): no bond "
                                          "breaks in it (a restart with a later end goes on)",
                                          spec_.in_situ.steps, total_steps_));
}

template <int D>
void Simulation<D>::build_fluid() {
  // Fluid ids follow the solid ids.
  fluid_ = std::make_unique<FluidSystem<D>>(FluidSetup::from_case(spec_),
                                            static_cast<std::int64_t>(points_.owned));
  refuse_fluid_inside_bodies<D>(spec_, *fluid_);
  WallCouplingOptions options;
  options.adami = spec_.coupling.wall_model == CouplingSpec::WallModel::adami;
  options.free_slip = spec_.coupling.free_slip;
  options.mirror_walls = spec_.coupling.mirror_walls;
  options.walls_at_rest = spec_.time.solver == SolverKind::static_relaxation;
  walls_ = std::make_unique<WallCoupling<D>>(*fluid_, options);
  walls_->set_mirror_roots(mirrors_.roots(), mirrors_.reflection_signs());
  const LatticeFrame fluid_frame{spec_.fluid_spacing(), spec_.fluid_lattice_angle(),
                                 spec_.fluid_lattice_origin()};
  std::vector<RegionPtr> body_regions;
  for (const BodySpec& body : spec_.bodies) body_regions.push_back(body.region);
  using Sampling = CouplingSpec::WallSampling;
  const Sampling sampling = spec_.coupling.wall_sampling;
  walls_->set_walls(sample_walls<D>(points_, lattice_plan_.bodies, body_regions, fluid_frame,
                                    spec_.thickness,
                                    sampling == Sampling::fluid_lattice         ? WallResampling::region
                                    : sampling == Sampling::fluid_lattice_cells ? WallResampling::cells
                                                                                : WallResampling::none));
  held_ = std::make_unique<HeldFluidFollower<D>>(*fluid_);
  // A fluid that is all held moves with the solid it loads, so its pairs (with itself and
  // with the walls) are those of the start: lattice pairs lie exactly on the horizon, and
  // a list filtered anew dropped and took them back as the points moved by a fraction of a
  // millimetre, a jumping force that stalled the static solver (docs/coupling.md).
  if (fluid_->all_held()) {
    fluid_->fix_pairs();
    walls_->fix_pairs();
  }
  for (const BodySpec& body : spec_.bodies)
    if (body.rigid && body.region) rigid_regions_.push_back(body.region);  // a point file has none
}

template <int D>
FluidReport Simulation<D>::fluid_report() const {
  if (!fluid_) return {};
  FluidReport report = fluid_->report();
  report.penetrations = walls_->penetrations(*fluid_, wall_solid(), rigid_regions_);
  return report;
}

template <int D>
void Simulation<D>::build_points() {
  std::vector<Vec3> nodes;
  std::vector<double> volumes;
  std::vector<int> node_body, node_law;
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b) {
    const BodyLattice& own = lattice_plan_.bodies[b];
    const BodyPoints filled = make_body_points(spec_, b, own);
    nodes.insert(nodes.end(), filled.position.begin(), filled.position.end());
    volumes.insert(volumes.end(), filled.volume.begin(), filled.volume.end());
    node_law.insert(node_law.end(), filled.law.begin(), filled.law.end());
    node_body.insert(node_body.end(), filled.position.size(), static_cast<int>(b));
    body_names_.push_back(spec_.bodies[b].name);
    body_summaries_.push_back(
        {spec_.bodies[b].name, static_cast<long>(filled.position.size()), 0, own.spacing, own.horizon});
  }

  const std::size_t n = nodes.size();
  points_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const BodySpec& body = spec_.bodies[node_body[i]];
    const int law = node_law[i];
    points_.global_id[i] = static_cast<std::int64_t>(i);
    points_.body[i] = node_body[i];
    points_.material[i] = law;
    points_.flags[i] = body.rigid ? kRigid : 0;
    points_.reference[i] = from3<D>(nodes[i]);
    points_.position[i] = points_.reference[i];
    if (body.initial_displacement_gradient) {  // pre-strain: y = X + H (X - X0)
      const Mat<D> h = body.initial_displacement_gradient->template topLeftCorner<D, D>();
      points_.position[i] += h * (points_.reference[i] - from3<D>(body.initial_displacement_origin));
    }
    points_.velocity[i] = body.rigid ? Vec<D>::Zero() : from3<D>(body.initial_velocity);
    points_.volume[i] = volumes[i];
    points_.density[i] = laws_[law].density;
  }
  // Sort by cell so that families are close in memory.
  CellGrid<D> grid(points_.reference, spec_.max_body_horizon());
  points_.permute(grid.sorted_order());
}

template <int D>
double Simulation<D>::estimate_stable_dt() const {
  // Silling & Askari (2005): dt_i = sqrt(2 rho / sum_j V_j C_ij).
  const std::vector<double> stiffness = point_stiffness();
  double dt_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < stiffness.size(); ++i)
    if (stiffness[i] > 0) dt_min = std::min(dt_min, std::sqrt(2.0 * points_.density[i] / stiffness[i]));
  return dt_min;
}

template <int D>
std::vector<double> Simulation<D>::point_stiffness() const {
  std::vector<double> out = solid_.point_stiffness(points_, bonds_);
  if (contact_) contact_->add_stiffness(points_, out);
  return out;
}

template <int D>
void Simulation<D>::check_state() const {
  // A point that is not finite, or that moved more than a spacing in one step,
  // means the explicit scheme has gone unstable. (Distributed: the owned points; an image
  // or a ghost fails only with the point it copies.)
  const long n = static_cast<long>(distributed() ? points_.owned : points_.size());
  const std::vector<BodyLattice>& lattices = lattice_plan_.bodies;
  long bad = -1;
  int cause = 0;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double speed2 = points_.velocity[i].squaredNorm();
    const bool nan = !std::isfinite(speed2) || !std::isfinite(points_.position[i].squaredNorm());
    const double limit = lattices[points_.body[i]].spacing / dt_;
    if (nan || speed2 > limit * limit) {
#pragma omp critical
      if (bad < 0 || i < bad) {
        bad = i;
        cause = nan ? 1 : 2;
      }
    }
  }
  std::optional<NumericalError> problem;
  if (bad >= 0) {
    const std::string where = fmt::format(" (point id {}, body '{}', at [{}])",
                                          points_.global_id[bad],
                                          body_names_[points_.body[bad]], [&] {
                                            std::string s;
                                            for (int d = 0; d < D; ++d)
                                              s += fmt::format("{}{:.6g}", d ? ", " : "",
                                                               points_.reference[bad][d]);
                                            return s;
                                          }());
    // What drove it: a point thrown by its own bonds (the step too large for them) reads
    // otherwise than one thrown by a load (fluid, crack pressure, contact, a boundary).
    const std::string state = fmt::format(
        "; damage {:.2f}, speed {:.3g} m/s, force density from its bonds {:.3g} N/m^3, from the other loads "
        "(fluid, crack pressure, contact, boundaries) {:.3g} N/m^3 (the last evaluation's)",
        points_.damage[bad], points_.velocity[bad].norm(), points_.internal_force[bad].norm(),
        (points_.force[bad] - points_.internal_force[bad]).norm()) +
        (crack_flow_ ? fmt::format(", its crack cells' largest pressure {:.3g} Pa",
                                   crack_flow_->point_pressure(points_.size())[static_cast<std::size_t>(bad)])
                     : std::string());
    problem.emplace(step_, time_, points_.global_id[bad],
                    (cause == 1 ? "position or velocity is not finite"
                                : "moved more than one spacing in a step (time step too "
                                  "large or the model blew up)") +
                        where + state);
  }
  agree_on_failure(problem ? &*problem : nullptr, bad >= 0 ? serial_index(static_cast<std::size_t>(bad)) : 0);
}

template <int D>
std::vector<double> Simulation<D>::strain_energy_density() const {
  std::vector<double> w;
  solid_.energy_density(points_, bonds_, w);
  return w;
}

template <int D>
FieldRegistry Simulation<D>::output_fields() const {
  FieldRegistry registry;
  const auto& p = points_;
  auto vector_field = [&registry](std::string name, const std::vector<Vec<D>>& values) {
    registry.add({std::move(name), 3, [&values](long i, double* out) {
                    for (int d = 0; d < 3; ++d) out[d] = d < D ? values[i][d] : 0.0;
                  }});
  };
  registry.add({"displacement", 3, [&p](long i, double* out) {
                  for (int d = 0; d < 3; ++d)
                    out[d] = d < D ? p.position[i][d] - p.reference[i][d] : 0.0;
                }});
  vector_field("velocity", p.velocity);
  vector_field("force_density", p.internal_force);
  registry.add({"damage", 1, [&p](long i, double* out) { out[0] = p.damage[i]; }});
  registry.add({"dilatation", 1, [&p](long i, double* out) { out[0] = p.dilatation[i]; }});
  if (solid_.has_correspondence()) {  // correspondence materials: F and P, 3 x 3 row-major
    const CorrespondenceForces<D>& corr = solid_.correspondence();
    registry.add({"deformation_gradient", 9, [&corr, &p](long i, double* out) {
                    double stress[9];
                    corr.output_tensors(static_cast<Index>(i), p, out, stress);
                  }});
    registry.add({"stress", 9, [&corr, &p](long i, double* out) {
                    double gradient[9];
                    corr.output_tensors(static_cast<Index>(i), p, gradient, out);
                  }});
  }
  // The crack's opening from the broken bonds (solid/crack_opening.hpp), at this frame.
  auto crack = std::make_shared<CrackOpening<D>>(measure_crack_opening(points_, bonds_, precrack_cut_));
  registry.add({"crack_opening", 1, [crack](long i, double* out) { out[0] = crack->opening[i]; }});
  registry.add({"crack_normal", 3, [crack](long i, double* out) {
                  for (int d = 0; d < 3; ++d) out[d] = d < D ? crack->normal[i][d] : 0.0;
                }});
  if (crack_flow_) {
    auto p_crack = std::make_shared<std::vector<double>>(crack_flow_->point_pressure(points_.size()));
    registry.add({"crack_pressure", 1, [p_crack](long i, double* out) { out[0] = (*p_crack)[i]; }});
  }
  auto energy = std::make_shared<std::vector<double>>(strain_energy_density());
  registry.add({"strain_energy_density", 1,
                [energy](long i, double* out) { out[0] = (*energy)[i]; }});
  registry.add({"volume", 1, [&p](long i, double* out) { out[0] = p.volume[i]; }});
  registry.add({"density", 1, [&p](long i, double* out) { out[0] = p.density[i]; }});
  registry.add({"material", 1,
                [&p, this](long i, double* out) { out[0] = lattice_plan_.law_material[p.material[i]]; }, true});
  registry.add({"body", 1, [&p](long i, double* out) { out[0] = p.body[i]; }, true});
  registry.add({"id", 1, [&p](long i, double* out) { out[0] = static_cast<double>(p.global_id[i]); },
                true});
  registry.add({"constrained", 1,
                [&p](long i, double* out) {
                  out[0] = ((p.flags[i] & (kFixedX | kFixedY | kFixedZ)) ? 1 : 0) +
                           ((p.flags[i] & kRigid) ? 2 : 0);
                },
                true});
  return registry;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace perifrac
