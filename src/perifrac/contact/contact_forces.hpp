#pragma once
// Contact between solid points: the short-range repulsive force of EMU / PDLAMMPS
// (Parks, Lehoucq, Plimpton & Silling 2008; the paper's ref. [62]); docs/models.md, "Contact".
//
// Two points i, j that may touch (different bodies; with self-contact also points of one
// body whose bond is broken or that were never bonded) and are closer than the contact
// distance d repel each other along their line of centres with the force density
//
//   f_i = -k_ij (d - r) / delta  V_j  (y_j - y_i) / r,     r = |y_j - y_i| < d,
//
// k_ij = (k_i + k_j) / 2, k = stiffness x c, c the micromodulus of an omega = 1 PMB
// material with the body's bulk modulus (contact_micromodulus). The pair force
// F_ij = f_i V_i = -F_ji derives from the potential U_ij = k_ij V_i V_j (d - r)^2 / (2 delta).
//
// Candidate pairs come from a Verlet list (ContactVerletList): every pair within d + skin
// at the last build, found with the cell grid, rebuilt only when some point has moved more
// than skin / 2 since (so no pair outside the list can be closer than d). The list is full
// (each pair in both rows), and every point gathers its own force over its row: no
// atomics, and both sides of a pair compute the same scalar with the same arithmetic, so
// the two pair contributions are exact negatives (bitwise, for equal volumes).
#include <cstdint>
#include <string>
#include <vector>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/contact/contact_ghosts.hpp"
#include "perifrac/core/types.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {

struct ContactParameters {
  double distance = 0;  // d [m]: the widest contact distance (the list's reach)
  double skin = 0;      // Verlet skin [m], > 0
  double horizon = 0;   // delta [m]: the length that scales the force law
  bool self_contact = false;
};

// The contact constants of one material law at its body's lattice. A pair of two laws
// takes the means: k_ij = (k_i + k_j)/2, d_ij = (d_i + d_j)/2, delta_ij = (delta_i +
// delta_j)/2, symmetric in i, j, so action equals reaction across spacings (issue 18).
struct ContactLaw {
  double stiffness = 0;  // k = stiffness x contact_micromodulus
  double distance = 0;   // d [m]
  double horizon = 0;    // delta [m]
};

// The micromodulus of an omega = 1 PMB material with the law's moduli: 18 K / (pi delta^4)
// in 3D, 12 kappa / (pi delta^3 t) in 2D plane strain (kappa = K + G/3, t the thickness).
double contact_micromodulus(const MaterialLaw& law, int dimension, double horizon,
                            double thickness);

// The scalar s of a pair at distance r < d: f_i = -s V_j (y_j - y_i). Symmetric in i, j.
// (k_ij, d and delta of the pair.)
inline double contact_pair_scalar(double k_ij, double distance, double horizon, double r) {
  return k_ij * (distance - r) / (horizon * r);
}

// Candidate pairs of the member points (CSR over members). A row's partners are
// candidates: the members [0, members) and then, in a distributed run, the ghosts other
// ranks sent at the last build (contact_ghosts.hpp); each row sorted by the partners'
// global ids, so that the forces sum the same pairs in the same order at any rank count.
template <int D>
class ContactVerletList {
 public:
  ContactVerletList(const ContactParameters& params, std::vector<Index> members);

  // True if never built or some member of this rank moved more than skin / 2 since the
  // last build (ContactForces asks every rank: one rebuilds, all do).
  bool needs_rebuild(const PointStore<D>& points) const;
  // Collective. All pairs of candidates within d + skin that may touch: different bodies,
  // or (self-contact) one body; never two rigid points. Same-body pairs record their bond
  // (the half in the member's family).
  void rebuild(const PointStore<D>& points, const BondFamilies& bonds, const Communicator& comm);
  // Collective. The candidates' current positions (members from the store, ghosts from
  // their owners).
  void refresh(const PointStore<D>& points, const Communicator& comm);
  // Collective. Rebuilds if some rank needs to (returns true), refreshes otherwise.
  bool update(const PointStore<D>& points, const BondFamilies& bonds,
              const Communicator& comm = Communicator::world());
  // The owned points [0, points.owned) become the members (after a distributed run's
  // set-up renumbered the store); the list is to be built.
  void use_owned_points(const PointStore<D>& points);

  const std::vector<Index>& members() const { return members_; }
  // Row m (member m) is [offset[m], offset[m+1]) of partner() and bond(); partners are
  // candidate indices (a member's index m, or members().size() + its ghost's index).
  const std::vector<std::int64_t>& offset() const { return offset_; }
  const std::vector<Index>& partner() const { return partner_; }
  // Index of the bond half of the pair in the member's own family, or -1 if the two points
  // were never bonded (different bodies, a precrack between them). A bond's two halves
  // break together, so the two rows of a pair see the same intact state, on one rank or
  // two.
  const std::vector<std::int64_t>& bond() const { return bond_; }
  // The candidates' data: current positions (of the last refresh or build), volumes,
  // laws, flags; and whether candidate a comes after b in the (global id, index) order,
  // which counts each pair once whichever rank holds its rows.
  const std::vector<Vec<D>>& position() const { return position_; }
  const std::vector<double>& volume() const { return volume_; }
  const std::vector<std::int32_t>& material() const { return material_; }
  bool after(Index a, Index b) const { return id_[a] != id_[b] ? id_[a] > id_[b] : a > b; }
  long builds() const { return builds_; }
  std::size_t pairs() const { return pairs_; }  // every rank's candidate pairs, each once
  std::size_t ghosts() const { return ghosts_.size(); }
  std::size_t bytes() const;

  // Checkpoints: the members' positions of the last build (an array of the owned points),
  // f(name, value); restored() finds the same pairs again from them.
  template <typename F>
  void for_each_state(F&& f) {
    f("built_at", built_at_);
    f("builds", builds_);
  }
  void restored(const PointStore<D>& points, const BondFamilies& bonds, const Communicator& comm);

 private:
  // The candidates (members, then ghosts) and the pairs within d + skin of their build
  // positions. Collective through the pair count.
  void find_pairs(const PointStore<D>& points, const BondFamilies& bonds, const Communicator& comm);
  ContactParameters params_;
  std::vector<Index> members_;
  std::vector<Vec<D>> built_at_;  // member positions at the last build
  ContactGhosts<D> ghosts_;
  std::vector<std::int64_t> id_;  // per candidate: global id
  std::vector<Vec<D>> position_;
  std::vector<double> volume_;
  std::vector<std::int32_t> material_;
  std::vector<std::int64_t> offset_;
  std::vector<Index> partner_;
  std::vector<std::int64_t> bond_;
  std::size_t pairs_ = 0;
  long builds_ = 0;
};

struct ContactReport {
  long pairs = 0;                // pairs within d (each counted once) at the last evaluation
  double min_distance = 0;       // min(d, smallest distance of a pair that may touch)
};

template <int D>
class ContactForces {
 public:
  // Members: the owned points (index < points.owned, not fictitious). laws[m]: the contact
  // constants of material law m (points.material). params.distance and horizon are set
  // here from the laws (the widest d; the list searches d + skin).
  ContactForces(ContactParameters params, std::vector<ContactLaw> laws, const PointStore<D>& points);

  // Collective. Brings the list up to date (rebuilt on every rank when some rank's member
  // moved too far) and adds the contact force density to points.internal_force.
  void add_forces(PointStore<D>& points, const BondFamilies& bonds);
  // Collective. Sum over pairs within d of U_ij [J] (at the positions of the last
  // add_forces, the current list; every rank's pairs, exactly: the same for any ranks).
  double energy(const PointStore<D>& points, const BondFamilies& bonds) const;
  // After a distributed run's set-up renumbered the store: the owned points are the members.
  void use_owned_points(const PointStore<D>& points) { list_.use_owned_points(points); }
  // Adds the stable-step bound of the contact stiffness to S_i = sum_j C_ij V_j: 2^D partners
  // (the most that fit within d < spacing of a point without interpenetration) of
  // stiffness k_ij / delta_ij, for every member that moves, with V the larger of the two
  // laws' point volumes (a coarse neighbour brings its larger volume; finer ones fit more
  // partners of smaller volume in the same room).
  void add_stiffness(const PointStore<D>& points, std::vector<double>& stiffness) const;

  const ContactParameters& parameters() const { return params_; }
  const ContactVerletList<D>& list() const { return list_; }
  long rebuilds() const { return list_.builds(); }
  const ContactReport& last() const { return last_; }
  double min_distance_seen() const { return min_seen_; }  // over every evaluation so far
  long max_pairs_seen() const { return max_pairs_; }
  std::size_t bytes() const { return list_.bytes() + laws_.capacity() * sizeof(ContactLaw); }

  // Checkpoints, f(name, value): the list and the figures reported so far.
  template <typename F>
  void for_each_state(F&& f) {
    list_.for_each_state([&f](const std::string& name, auto& value) { f("list/" + name, value); });
    f("last_pairs", last_.pairs);
    f("last_min_distance", last_.min_distance);
    f("min_distance_seen", min_seen_);
    f("max_pairs_seen", max_pairs_);
  }
  void restored(const PointStore<D>& points, const BondFamilies& bonds) {
    list_.restored(points, bonds, Communicator::world());
  }

 private:
  ContactParameters params_;
  std::vector<ContactLaw> laws_;  // per material law
  ContactVerletList<D> list_;
  ContactReport last_;
  double min_seen_;
  long max_pairs_ = 0;
};

}  // namespace perifrac
