#pragma once
// The per-step half of a Verlet list: keeps the candidates j of each query point i with
// |y_j - y_i|^2 <= radius^2, and the Gaussian weight exp(-|Y|^2 inv_width2) of each kept
// bond, in CSR. Shared by FluidVerletList (fluid with fluid) and WallVerletList (fluid
// with solid). The weights come out of the same vector loop as the distance test, so no
// later pass gathers the partners' positions again for them.
//
// |Y|^2 is summed with explicit fma in one order, so the vector loop and its scalar
// remainder round alike and |Y_ij|^2 == |Y_ji|^2 bit for bit: j is kept in i's row iff i
// is kept in j's, and omega_ij == omega_ji exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <omp.h>

#include "perifrac/core/exp_nonpositive.hpp"
#include "perifrac/core/resize_with_slack.hpp"
#include "perifrac/core/types.hpp"
#include "perifrac/neighbors/cell_grid.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

// The rebuild half of a Verlet list: for each query point i, every grid point j within
// `radius` that partner_of(i, j) maps to an index >= 0 (that index is stored), in CSR.
// Two passes (count, then fill), so the rows come out in the grid's order.
template <int D, typename PartnerOf>
void find_candidates(const CellGrid<D>& grid, const std::vector<Vec<D>>& query, double radius,
                     PartnerOf partner_of, FluidFamily& candidates) {
  const long n = static_cast<long>(query.size());
  candidates.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  std::int64_t* offset = candidates.offset.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::int64_t c = 0;
    grid.for_each_within(query[i], radius, [&](Index j) { c += partner_of(i, j) >= 0; });
    offset[i + 1] = c;
  }
  for (long i = 0; i < n; ++i) offset[i + 1] += offset[i];
  resize_with_slack(candidates.partner, static_cast<std::size_t>(offset[n]));
  Index* partner = candidates.partner.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::int64_t k = offset[i];
    grid.for_each_within(query[i], radius, [&](Index j) {
      const Index p = partner_of(i, j);
      if (p >= 0) partner[k++] = p;
    });
  }
}

// True if some point of `now` moved more than `limit` from `then` (n points each): the
// rebuild test of the Verlet lists.
template <int D>
bool moved_beyond(const Vec<D>* now, const Vec<D>* then, long n, double limit) {
  const double limit2 = limit * limit;
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
  for (long i = 0; i < n; ++i)
    if ((now[i] - then[i]).squaredNorm() > limit2) moved = 1;
  return moved != 0;
}

// |y_j - y_i|^2 for candidate c of row i (explicit fma, one order: see above).
template <int D>
[[gnu::always_inline]] inline double candidate_distance2(const double* yt, const Vec<D>& yi, Index j) {
  double s = 0;
  for (int d = 0; d < D; ++d) {
    const double Y = yt[D * j + d] - yi[d];
    s = std::fma(Y, Y, s);
  }
  return s;
}

// Two passes over the candidates, no candidate-sized scratch: a vector pass that counts
// the kept partners of each row, a prefix sum, and a pass that evaluates |Y|^2 and omega
// again a row at a time (8 lanes, into a row buffer in L1) and compacts the kept ones
// straight into the family. The family's bytes are written once; the earlier version
// compacted into candidate-sized scratch and copied it over, three times the traffic.
template <int D>
void filter_candidates(const std::vector<Vec<D>>& query, const std::vector<Vec<D>>& target,
                       const FluidFamily& candidates, double radius, double inv_width2,
                       FluidFamily& family, std::vector<double>& weight, CandidateScratch& scratch,
                       std::pair<long, long> rows = {0, -1}) {
  const long n = static_cast<long>(candidates.points());
  // Only rows [first, last) are filtered (a rank's share of the sweeps, row_share.hpp);
  // the others stay empty.
  const long first = rows.first, last = rows.second < 0 ? n : rows.second;
  const double r2_max = radius * radius;
  static_assert(sizeof(Vec<D>) == D * sizeof(double));
  const double* yt = reinterpret_cast<const double*>(target.data());
  const Vec<D>* yq = query.data();
  const std::int64_t* coff = candidates.offset.data();
  const Index* cpart = candidates.partner.data();
  family.offset.resize(static_cast<std::size_t>(n) + 1);
  std::int64_t* offset = family.offset.data();
  offset[0] = 0;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (i < first || i >= last) {
      offset[i + 1] = 0;
      continue;
    }
    const Vec<D> yi = yq[i];
    std::int64_t kept = 0;
#pragma omp simd reduction(+ : kept)
    for (std::int64_t c = coff[i]; c < coff[i + 1]; ++c)
      kept += candidate_distance2<D>(yt, yi, cpart[c]) <= r2_max;
    offset[i + 1] = kept;
  }
  for (long i = 0; i < n; ++i) offset[i + 1] += offset[i];
  resize_with_slack(family.partner, static_cast<std::size_t>(offset[n]));
  resize_with_slack(weight, static_cast<std::size_t>(offset[n]));
  Index* partner = family.partner.data();
  double* omega = weight.data();
  std::int64_t widest = 0;
  for (long i = 0; i < n; ++i) widest = std::max(widest, coff[i + 1] - coff[i]);
  const int threads = omp_get_max_threads();
  scratch.row.resize(static_cast<std::size_t>(threads) * static_cast<std::size_t>(widest));
#pragma omp parallel num_threads(threads)
  {
    double* row = scratch.row.data() + static_cast<std::size_t>(omp_get_thread_num()) * widest;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (i < first || i >= last) continue;
      const Vec<D> yi = yq[i];
      const std::int64_t begin = coff[i], count = coff[i + 1] - begin;
#pragma omp simd
      for (std::int64_t c = 0; c < count; ++c) {
        const double s = candidate_distance2<D>(yt, yi, cpart[begin + c]);
        row[c] = s <= r2_max ? exp_nonpositive(-s * inv_width2) : -1.0;
      }
      // Branch-free compaction (about a quarter of the candidates fail, unpredictably):
      // every candidate is stored at k and a rejected one is overwritten by the next kept
      // one; the guard (taken until the row is full) keeps the stores of the rejected
      // candidates after the last kept one out of the next point's row.
      std::int64_t k = offset[i];
      const std::int64_t end = offset[i + 1];
      for (std::int64_t c = 0; c < count; ++c) {
        const double w = row[c];
        if (k < end) {
          partner[k] = cpart[begin + c];
          omega[k] = w;
        }
        k += w >= 0;
      }
    }
  }
}

// Fixed pairs: the weights exp(-|Y|^2 inv_width2) of the bonds already in `family`, at the
// current positions (same |Y|^2 as the filter's, so omega_ij == omega_ji stays exact). No
// bond is added or dropped, whatever the distance: the lists' fixed-pair mode.
template <int D>
void reweigh_family(const std::vector<Vec<D>>& query, const std::vector<Vec<D>>& target,
                    const FluidFamily& family, double inv_width2, std::vector<double>& weight) {
  const long n = static_cast<long>(family.points());
  static_assert(sizeof(Vec<D>) == D * sizeof(double));
  const double* yt = reinterpret_cast<const double*>(target.data());
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  weight.resize(family.partner.size());
  double* omega = weight.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec<D> yi = query[i];
#pragma omp simd
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k)
      omega[k] = exp_nonpositive(-candidate_distance2<D>(yt, yi, partner[k]) * inv_width2);
  }
}

}  // namespace perifrac
