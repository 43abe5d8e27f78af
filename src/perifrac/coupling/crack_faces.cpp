#include "perifrac/coupling/crack_faces.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <stdexcept>

#include "perifrac/solid/crack_opening.hpp"

namespace perifrac {

namespace {

// Records travel as 64-bit words: integers as they are, doubles as their bits.
void put(std::vector<std::int64_t>& out, double value) { out.push_back(std::bit_cast<std::int64_t>(value)); }
double take(const std::int64_t*& at) { return std::bit_cast<double>(*at++); }

}  // namespace

template <int D>
void CrackFaces<D>::update(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
                           double spacing, std::int64_t broken_count, const std::vector<Index>& serial_of_local,
                           std::int64_t real_points, const Communicator& comm) {
  if (broken_count != built_for || broken_count < 0) {
    gather_static(points, bonds, precrack_cut, spacing, serial_of_local, real_points, comm);
    built_for = broken_count;
  }
  gather_motion(points, bonds, comm);
}

template <int D>
void CrackFaces<D>::gather_static(const PointStore<D>& points, const BondFamilies& bonds,
                                  const BondFamilies& precrack_cut, double spacing,
                                  const std::vector<Index>& serial_of_local, std::int64_t real_points,
                                  const Communicator& comm) {
  const auto whole = [&](Index i) -> std::int64_t {
    return serial_of_local.empty() ? i : serial_of_local[static_cast<std::size_t>(i)];
  };
  const CrackOpening<D> crack = measure_crack_opening(points, bonds, precrack_cut);  // the normals
  const double nearest = 1.01 * spacing;
  const bool has_cut = has_precrack_lists(precrack_cut, points.owned);
  owned_faces_.clear();
  std::vector<std::int64_t> pairs;  // (whole a, whole b), a < b, from a's owner
  for (std::size_t p = 0; p < points.owned; ++p) {
    const Index i = static_cast<Index>(p);
    bool face = false;
    const auto consider = [&](Index j) {
      if (whole(j) >= real_points) return;  // a mirror image is never a cell's end
      if ((points.reference[j] - points.reference[i]).norm() > nearest) return;
      face = true;
      if (whole(i) < whole(j)) {
        pairs.push_back(whole(i));
        pairs.push_back(whole(j));
      }
    };
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
      if (!bonds.intact[k]) consider(bonds.partner[k]);
    if (has_cut)
      for (std::int64_t k = precrack_cut.offset[i]; k < precrack_cut.offset[i + 1]; ++k)
        consider(precrack_cut.partner[k]);
    if (face) owned_faces_.push_back(i);
  }
  // This rank's faces: (rank, whole, global id, flags, X, n, V, rho, detached).
  constexpr std::size_t words = 7 + 2 * D;
  const auto has_intact_bond = [&bonds](Index i) {
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
      if (bonds.intact[k]) return true;
    return false;
  };
  std::vector<std::int64_t> mine;
  mine.reserve(owned_faces_.size() * words);
  for (const Index i : owned_faces_) {
    mine.push_back(comm.rank());
    mine.push_back(whole(i));
    mine.push_back(points.global_id[i]);
    mine.push_back(points.flags[i]);
    for (int d = 0; d < D; ++d) put(mine, points.reference[i][d]);
    for (int d = 0; d < D; ++d) put(mine, crack.normal[i][d]);
    put(mine, points.volume[i]);
    put(mine, points.density[i]);
    mine.push_back(has_intact_bond(i) ? 0 : 1);
  }
  const std::vector<std::int64_t> all = comm.all_gather(mine);
  const std::size_t count = all.size() / words;
  std::vector<std::int64_t> record_whole(count);
  for (std::size_t k = 0; k < count; ++k) record_whole[k] = all[k * words + 1];
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return record_whole[a] < record_whole[b]; });
  row_of_record_.assign(count, 0);
  serial.resize(count);
  local.assign(count, -1);
  global_id.resize(count);
  flags.resize(count);
  reference.resize(count);
  normal.resize(count);
  volume.resize(count);
  density.resize(count);
  detached.resize(count);
  std::vector<Index> local_of_record(count, -1);
  std::size_t own = 0;  // this rank's records come in owned_faces_ order
  for (std::size_t k = 0; k < count; ++k)
    if (all[k * words] == comm.rank()) local_of_record[k] = owned_faces_[own++];
  for (std::size_t row = 0; row < count; ++row) {
    const std::size_t k = order[row];
    row_of_record_[k] = row;
    const std::int64_t* at = &all[k * words + 1];
    serial[row] = *at++;
    global_id[row] = *at++;
    flags[row] = static_cast<std::uint8_t>(*at++);
    for (int d = 0; d < D; ++d) reference[row][d] = take(at);
    for (int d = 0; d < D; ++d) normal[row][d] = take(at);
    volume[row] = take(at);
    density[row] = take(at);
    detached[row] = static_cast<std::uint8_t>(*at++);
    local[row] = local_of_record[k];
  }
  // The cells' bonds, as rows.
  const std::vector<std::int64_t> all_pairs = comm.all_gather(pairs);
  const auto row_of = [&](std::int64_t w) {
    const auto it = std::lower_bound(serial.begin(), serial.end(), w);
    if (it == serial.end() || *it != w)
      throw std::logic_error("crack faces: a broken bond's end is no face of its owner (asymmetric breaking)");
    return static_cast<Index>(it - serial.begin());
  };
  cell_bonds.clear();
  for (std::size_t k = 0; k + 1 < all_pairs.size(); k += 2)
    cell_bonds.emplace_back(row_of(all_pairs[k]), row_of(all_pairs[k + 1]));
  std::sort(cell_bonds.begin(), cell_bonds.end());
  cell_bonds.erase(std::unique(cell_bonds.begin(), cell_bonds.end()), cell_bonds.end());
}

template <int D>
void CrackFaces<D>::gather_motion(const PointStore<D>& points, const BondFamilies& bonds, const Communicator& comm) {
  constexpr std::size_t words = 3 * D + D * D;
  const long n = static_cast<long>(owned_faces_.size());
  std::vector<std::int64_t> mine(owned_faces_.size() * words);
#pragma omp parallel for schedule(static)
  for (long f = 0; f < n; ++f) {
    const Index i = owned_faces_[f];
    std::int64_t* at = &mine[static_cast<std::size_t>(f) * words];
    const auto write = [&at](double v) { *at++ = std::bit_cast<std::int64_t>(v); };
    for (int d = 0; d < D; ++d) write(points.position[i][d]);
    for (int d = 0; d < D; ++d) write(points.velocity[i][d]);
    for (int d = 0; d < D; ++d) write(points.internal_force[i][d]);
    const Mat<D> F = intact_deformation_gradient(points, bonds, i);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) write(F(a, b));
  }
  const std::vector<std::int64_t> all = comm.all_gather(mine);
  const std::size_t count = size();
  if (all.size() != count * words) throw std::logic_error("crack faces: the faces changed without a rebuild");
  position.resize(count);
  velocity.resize(count);
  internal_force.resize(count);
  gradient.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t row = row_of_record_[k];
    const std::int64_t* at = &all[k * words];
    for (int d = 0; d < D; ++d) position[row][d] = take(at);
    for (int d = 0; d < D; ++d) velocity[row][d] = take(at);
    for (int d = 0; d < D; ++d) internal_force[row][d] = take(at);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) gradient[row](a, b) = take(at);
  }
}

template struct CrackFaces<2>;
template struct CrackFaces<3>;

}  // namespace perifrac
