#pragma once
// The fluid-solid wall coupling (paper §3, NOTES §3, docs/coupling.md): every solid point
// within a horizon of a fluid point is a wall neighbour of it, weighted by its intact share
// 1 - damage (Eq. 32), so fluid enters where bonds break. It adds the walls' terms to the
// fluid's shape tensor, velocity gradient, Shepard filter and forces, and gives the solid
// the reaction. Configured by options, not by the case: which wall model, slip, whether
// walls are at rest (a static solve), whether mirror images are walls.
#include <string>
#include <utility>
#include <vector>

#include "perifrac/fluid/fluid_system.hpp"
#include "perifrac/geometry/region.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/csr_transpose.hpp"
#include "perifrac/coupling/wall_sampling.hpp"
#include "perifrac/neighbors/wall_neighbors.hpp"

namespace perifrac {

struct WallCouplingOptions {
  bool adami = true;          // Adami et al. (2012) wall pressure; false: the paper's walls
  bool free_slip = false;     // false: no slip
  bool mirror_walls = true;   // images of the solid at symmetry planes are walls where uncovered
  // The solid's force is a residual of fictitious relaxation (static solver), not an
  // acceleration: the walls count as at rest in the wall pressure.
  bool walls_at_rest = false;
};

template <int D>
class WallCoupling {
 public:
  WallCoupling(const FluidSystem<D>& fluid, WallCouplingOptions options);

  // The symmetry planes' images (image index, real root) and, in the same order, the
  // diagonal of each one's reflection (MirrorLayers::reflection_signs): an image's intact
  // share is its root's, its acceleration the root's reflected.
  void set_mirror_roots(const std::vector<std::pair<Index, Index>>& roots, const std::vector<Vec<D>>& signs);
  // The wall points (wall_sampling.hpp), from the solid's points and their lattices; to be
  // given before the first phase and again whenever the solid store changes.
  void set_walls(WallSamples<D> samples) {
    samples_ = std::move(samples);
    walls_.invalidate();
  }
  const WallSamples<D>& walls() const { return samples_; }
  // The wall families keep the pairs of their first build (WallVerletList::fix_pairs).
  void fix_pairs() { walls_.fix_pairs(); }

  // --- Phases, in the order the step plan calls them ---
  // Wall families at the current configuration (a Verlet list filtered anew), their
  // weights omega (1 - damage) V_w, and the transpose per solid point. Solid points
  // [0, solid.owned) take part, and with mirror_walls the uncovered images beyond.
  void build_families(const FluidSystem<D>& fluid, const PointStore<D>& solid);
  // Adami: p_w, rho_w, vbar_w extrapolated from the fluid (uses solid.force of the last
  // evaluation as the wall's acceleration).
  void wall_pressures(const FluidSystem<D>& fluid, const PointStore<D>& solid);
  // Shepard filter's wall terms of fluid point i (FluidSystem::shepard_filter).
  void add_shepard_sums(Index i, double& sum_mass, double& sum_volume) const {
    for (std::int64_t k = offset()[i]; k < offset()[i + 1]; ++k) {
      sum_mass += wall_weight_[k] * wall_rho_[partner()[k]];
      sum_volume += wall_weight_[k];
    }
  }
  void add_shape(FluidSystem<D>& fluid, const PointStore<D>& solid) const;
  void add_velocity_gradient(FluidSystem<D>& fluid, const PointStore<D>& solid,
                             bool density_gradient = false) const;
  // The wall forces on the fluid points and the reaction on the solid points.
  void forces(FluidSystem<D>& fluid, const PointStore<D>& solid);
  // solid.force += the reaction force density of the last forces().
  void add_reaction(PointStore<D>& solid) const;
  // The same for a rank's owned points when the walls read the whole solid (a distributed
  // run, sync/whole_solid_view.hpp): point i takes the reaction of whole point whole_of_local[i].
  void add_reaction(PointStore<D>& solid, const std::vector<Index>& whole_of_local) const;
  // The wall families of the last build_families(): partners index walls().
  const FluidFamily& families() const { return walls_.family(); }
  // A fluid point with a wall neighbour (of the last build_families()).
  bool has_wall(Index i) const {
    return static_cast<std::size_t>(i + 1) < offset().size() && offset()[i + 1] > offset()[i];
  }
  // Fluid points within half the rest distance (dx/2 on one lattice) of an intact wall
  // point or inside one of `rigid_regions`
  // (a leak through a wall).
  long penetrations(const FluidSystem<D>& fluid, const PointStore<D>& solid,
                    const std::vector<RegionPtr>& rigid_regions) const;

  std::size_t bytes() const { return walls_.bytes(); }

  // Checkpoints, f(name, value): the wall families and what the advance of the next step
  // reads from this evaluation (weights, Adami's wall velocity and density, the reaction).
  template <typename F>
  void for_each_state(F&& f) {
    walls_.for_each_state([&f](const std::string& name, auto& value) { f("list/" + name, value); });
    f("solid_count", solid_count_);
    f("wall_y", wall_y_);
    f("wall_intact", wall_intact_);
    f("wall_weight", wall_weight_);
    f("wall_pair_force", wall_pair_force_);
    f("wall_p", wall_p_);
    f("wall_rho", wall_rho_);
    f("wall_den", wall_den_);
    f("wall_vbar", wall_vbar_);
    f("reaction", reaction_);
    f("transpose_offset", wall_t_.offset);
    f("transpose_entry", wall_t_.entry);
    f("transpose_row", wall_t_.row);
  }

 private:
  const std::vector<std::int64_t>& offset() const { return walls_.family().offset; }
  const std::vector<Index>& partner() const { return walls_.family().partner; }
  // The wall points' positions and intact shares 1 - damage (an image: its root's) from
  // the solid's current state.
  void gather_walls(const PointStore<D>& solid);
  Index parent(std::size_t w) const { return samples_.parent[w]; }
  // Whether solid point p is a mirror image, and the real point it images (p itself if not).
  bool is_image(Index p) const { return static_cast<std::size_t>(p) < root_of_.size() && root_of_[p] >= 0; }
  Index root(Index p) const { return is_image(p) ? root_of_[p] : p; }

  WallCouplingOptions options_;
  FluidMaterial material_;
  double dx_ = 0;
  WallSamples<D> samples_;
  std::vector<Vec<D>> wall_y_;       // wall point positions at the last gather
  std::vector<double> wall_intact_;  // their intact shares at the last gather
  Vec<D> gravity_ = Vec<D>::Zero();
  WallVerletList<D> walls_;
  std::vector<double> wall_weight_;      // omega (1 - damage) V_w: the weight in M, L and forces
  std::vector<Vec<D>> wall_pair_force_;  // force on the fluid point from this wall pair [N]
  // The wall families per wall point: bond k and fluid point i, ascending i.
  CsrTranspose wall_t_;
  // Per wall point, valid where touched.
  std::vector<double> wall_p_, wall_rho_, wall_den_;
  std::vector<Vec<D>> wall_vbar_;
  std::vector<Vec<D>> wall_reaction_;  // per wall point, before it goes to its solid point
  std::vector<Vec<D>> reaction_;  // force density on solid points [N/m^3]
  std::size_t solid_count_ = 0;
  std::vector<Index> root_of_;  // per solid index: the root of an image, else -1
  std::vector<Vec<D>> sign_of_;  // per solid index: an image's reflection diagonal
};

}  // namespace perifrac
