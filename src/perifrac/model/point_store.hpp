#pragma once
// All per-point state, as a structure of arrays. Points are stored sorted by
// cell of the neighbour grid so that a point's family lies close in memory.
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

// Bit flags per point.
enum PointFlag : std::uint8_t {
  kRigid = 1u << 0,   // never moves (containers, tubes)
  kNoFail = 1u << 1,  // its bonds never break
  kFixedX = 1u << 2,  // component held (fixed or prescribed velocity)
  kFixedY = 1u << 3,
  kFixedZ = 1u << 4,
  kFictitious = 1u << 5,  // mirror image across a symmetry plane: no bonds of its own, slaved motion
};
inline std::uint8_t fixed_flag(int component) {
  return static_cast<std::uint8_t>(kFixedX << component);
}

template <int D>
struct PointStore {
  // Identity. global_id survives reordering (and, later, migration between ranks).
  std::vector<std::int64_t> global_id;
  std::vector<std::int32_t> body;
  std::vector<std::int32_t> material;
  std::vector<std::uint8_t> flags;
  // Kinematics.
  std::vector<Vec<D>> reference;  // X
  std::vector<Vec<D>> position;   // y
  std::vector<Vec<D>> velocity;
  std::vector<Vec<D>> force;  // force density [N/m^3] of the last evaluation, all sources
  std::vector<Vec<D>> internal_force;  // force density from the bonds only
  // Per-point scalars.
  std::vector<double> volume;
  std::vector<double> density;
  std::vector<double> damage;
  std::vector<double> dilatation;
  std::vector<double> weighted_volume;  // m

  std::size_t size() const { return reference.size(); }

  void resize(std::size_t n) {
    global_id.resize(n);
    body.resize(n);
    material.resize(n);
    flags.resize(n, 0);
    reference.resize(n, Vec<D>::Zero());
    position.resize(n, Vec<D>::Zero());
    velocity.resize(n, Vec<D>::Zero());
    force.resize(n, Vec<D>::Zero());
    internal_force.resize(n, Vec<D>::Zero());
    volume.resize(n, 0.0);
    density.resize(n, 0.0);
    damage.resize(n, 0.0);
    dilatation.resize(n, 0.0);
    weighted_volume.resize(n, 0.0);
  }

  // Reorders every array by `order` (new index k holds old point order[k]).
  void permute(const std::vector<Index>& order);

  std::size_t bytes() const;
};

}  // namespace perifrac
