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

// Points [0, owned) are this process's own; [owned, size()) are ghosts, copies whose
// state a GhostSync (model/ghost_sync.hpp) brings up to date at the step plan's sync
// points: today the mirror images at symmetry planes, under MPI also other ranks' points.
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

  std::size_t owned = 0;

  std::size_t size() const { return reference.size(); }
  std::size_t ghosts() const { return size() - owned; }

  // Every per-point array, listed once: f(name, array). Resizing, reordering, the memory
  // count (and checkpoints, packing and migration) walk this list.
  template <typename F>
  void for_each_field(F&& f) {
    f("global_id", global_id);
    f("body", body);
    f("material", material);
    f("flags", flags);
    f("reference", reference);
    f("position", position);
    f("velocity", velocity);
    f("force", force);
    f("internal_force", internal_force);
    f("volume", volume);
    f("density", density);
    f("damage", damage);
    f("dilatation", dilatation);
    f("weighted_volume", weighted_volume);
  }
  template <typename F>
  void for_each_field(F&& f) const {
    const_cast<PointStore&>(*this).for_each_field(
        [&f](const char* name, const auto& values) { f(name, values); });
  }

  // New entries are zero.
  void resize(std::size_t n);
  // Reorders every array by `order` (new index k holds old point order[k]; a subset of the
  // points when `order` is shorter).
  void permute(const std::vector<Index>& order);

  std::size_t bytes() const;
};

}  // namespace perifrac
