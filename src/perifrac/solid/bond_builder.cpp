#include "perifrac/solid/bond_builder.hpp"

#include <cmath>
#include <algorithm>
#include <array>
#include <map>
#include <mutex>

#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

namespace {

// Length of the chord of a ball of radius R at distance^2 `rho2` from its centre
// line, clipped to [lo, hi].
double clipped_chord(double rho2, double radius, double lo, double hi) {
  const double h2 = radius * radius - rho2;
  if (h2 <= 0) return 0;
  const double h = std::sqrt(h2);
  return std::max(0.0, std::min(hi, h) - std::max(lo, -h));
}

double orient(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

}  // namespace

template <>
double partial_volume_share<2>(const Vec<2>& xi, double horizon, double spacing) {
  const double h = 0.5 * spacing;
  if (xi.norm() + h * std::sqrt(2.0) <= horizon) return 1.0;
  // Integrate the chord of the disc over strips of the cell in x.
  constexpr int strips = 400;
  double area = 0;
  for (int k = 0; k < strips; ++k) {
    const double x = xi[0] - h + (k + 0.5) * spacing / strips;
    area += clipped_chord(x * x, horizon, xi[1] - h, xi[1] + h);
  }
  return area / strips / spacing;
}

template <>
double partial_volume_share<3>(const Vec<3>& xi, double horizon, double spacing) {
  const double h = 0.5 * spacing;
  if (xi.norm() + h * std::sqrt(3.0) <= horizon) return 1.0;
  constexpr int samples = 80;
  double volume = 0;
  for (int a = 0; a < samples; ++a) {
    const double x = xi[0] - h + (a + 0.5) * spacing / samples;
    for (int b = 0; b < samples; ++b) {
      const double y = xi[1] - h + (b + 0.5) * spacing / samples;
      volume += clipped_chord(x * x + y * y, horizon, xi[2] - h, xi[2] + h);
    }
  }
  return volume / (samples * samples) / spacing;
}

// The share of a bond cut by a precrack (docs/models.md, "Precracks").
//
// A bond is cut when its end points lie strictly on opposite sides of the crack's line
// (plane) and the crossing point lies on the crack. The crossing point is located by its
// parameter along the crack (its coordinates in the edge frame in 3D), with a tolerance
// (kCrackEndTolerance, relative to the crack's extent), and a bond through an end of the
// crack (an edge in 3D) is cut by half (a quarter-like angle share at a corner):
//
// - Exactly through the end is common, not an accident: with a crack end on a cell face of
//   the cell-centred lattice, the lattice is symmetric about the end, and with mirror images
//   across the crack plane every bond from (l - a, y) to the image (l + a', -y') with
//   a / y = a' / y' passes through (l, 0). A sign test there (the orientation of the end
//   against the bond, as before) reads rounding noise: it cut 0-6 of the 10 such bonds of a
//   point pair class depending on the spacing, and differently for a bond and its mirror
//   partner (i to the image of k, k to the image of i: one bond of the whole body seen from
//   its two ends), so the families were not symmetric. The Sneddon crack opened 5 % too
//   much at dx = 0.025 m (docs/validation.md, "Crack under pressure").
// - Half, rather than all or none: the bond stands for the pairs of points of its two cells;
//   when the crack end is the bond's midpoint, the point reflection through the end swaps
//   the two cells and maps the pairs whose segment crosses the crack onto those that pass
//   beyond its end, so exactly half of them are cut (about half when the end is off the
//   midpoint). Cutting all of them lengthens the crack by a fraction of a spacing, keeping
//   all of them shortens it (measured: docs/validation.md).
namespace {
constexpr double kCrackEndTolerance = 1e-9;
constexpr double kPi = 3.14159265358979323846;
}

double precrack_cut_share(const Vec3& p, const Vec3& q, const PrecrackSpec& crack, int dimension) {
  constexpr double lo = -kCrackEndTolerance, hi = 1 + kCrackEndTolerance;
  auto on_end = [](double t) { return std::abs(t) <= kCrackEndTolerance || std::abs(t - 1) <= kCrackEndTolerance; };
  if (dimension == 2) {
    const double o1 = orient(crack.a, crack.b, p);
    const double o2 = orient(crack.a, crack.b, q);
    if (!(o1 * o2 < 0)) return 0.0;  // both on one side (or one on the crack line)
    const Vec3 hit = p + (q - p) * (o1 / (o1 - o2));
    const Vec3 edge = crack.b - crack.a;
    const double t = (hit - crack.a).dot(edge) / edge.squaredNorm();
    if (t < lo || t > hi) return 0.0;
    return on_end(t) ? 0.5 : 1.0;
  }
  if (crack.radius > 0) {  // a disk: cut inside the rim, by half on it
    const double sp = crack.edge1.dot(p - crack.a);
    const double sq = crack.edge1.dot(q - crack.a);
    if (!(sp * sq < 0)) return 0.0;
    const double r = (p + (q - p) * (sp / (sp - sq)) - crack.a).norm() / crack.radius;
    if (r > hi) return 0.0;
    return std::abs(r - 1) <= kCrackEndTolerance ? 0.5 : 1.0;
  }
  const Vec3 normal = crack.edge1.cross(crack.edge2);
  const double sp = normal.dot(p - crack.a);
  const double sq = normal.dot(q - crack.a);
  if (!(sp * sq < 0)) return 0.0;
  const Vec3 hit = p + (q - p) * (sp / (sp - sq));
  // Coordinates of the hit in the (edge1, edge2) frame.
  const Vec3 rel = hit - crack.a;
  const double e11 = crack.edge1.dot(crack.edge1), e12 = crack.edge1.dot(crack.edge2),
               e22 = crack.edge2.dot(crack.edge2);
  const double r1 = rel.dot(crack.edge1), r2 = rel.dot(crack.edge2);
  const double det = e11 * e22 - e12 * e12;
  const double s = (r1 * e22 - r2 * e12) / det;
  const double t = (r2 * e11 - r1 * e12) / det;
  if (s < lo || s > hi || t < lo || t > hi) return 0.0;
  const bool edge_s = on_end(s), edge_t = on_end(t);
  if (edge_s && edge_t) {
    // A corner: the share of the plane around it inside the parallelogram, angle / 2 pi
    // (1/4 for a rectangle); the angle at corners (0,0), (1,1) or the other two.
    const double cosine = e12 / std::sqrt(e11 * e22);
    const double angle = std::acos(std::clamp(cosine, -1.0, 1.0));
    const bool same = (std::abs(s) <= kCrackEndTolerance) == (std::abs(t) <= kCrackEndTolerance);
    return (same ? angle : kPi - angle) / (2 * kPi);
  }
  return edge_s || edge_t ? 0.5 : 1.0;
}

bool bond_crosses_precrack(const Vec3& p, const Vec3& q, const PrecrackSpec& crack, int dimension) {
  return precrack_cut_share(p, q, crack, dimension) > 0;
}

template <int D>
BondFamilies build_bonds(PointStore<D>& points, const std::vector<MaterialLaw>& laws,
                         const std::vector<PrecrackSpec>& precracks,
                         const std::vector<BondBuildOptions>& options_by_body,
                         BondFamilies* cut_by_precracks) {
  const long n = static_cast<long>(points.size());
  // With partial volumes the family holds every point whose cell overlaps the
  // horizon; without, the points whose centre lies within it.
  // (Lattice sums, docs/models.md: this reproduces the continuum deviatoric
  // response to about 1-2 % for omega = 1 and 1/r, where centres-only families
  // with shares are 4-12 % off.)
  auto reach_of = [](const BondBuildOptions& o) {
    return o.partial_volumes ? 0.5 * o.spacing * std::sqrt(double(D)) : 0.0;
  };
  double widest = 0;
  for (const BondBuildOptions& o : options_by_body) widest = std::max(widest, o.horizon + reach_of(o));
  CellGrid<D> grid(points.reference, widest * (1 + 1e-9));

  // Partial-volume shares depend only on the body and the offset in lattice units: cache them.
  std::vector<Mat<D>> to_lattice(options_by_body.size(), Mat<D>::Identity());
  if constexpr (D == 2)
    for (std::size_t b = 0; b < options_by_body.size(); ++b) {
      const double c = std::cos(options_by_body[b].lattice_angle_rad),
                   s = std::sin(options_by_body[b].lattice_angle_rad);
      to_lattice[b] << c, s, -s, c;
    }
  std::map<std::array<long, D + 1>, double> share_cache;
  std::mutex cache_mutex;
  auto share_of = [&](int body, const Vec<D>& xi) {
    const BondBuildOptions& options = options_by_body[body];
    if (!options.partial_volumes) return 1.0;
    if (xi.norm() + 0.5 * options.spacing * std::sqrt(double(D)) <= options.horizon) return 1.0;
    // The share is invariant under reflections and permutations of the lattice
    // axes: key the cache on the sorted absolute offsets so that every member of
    // a symmetry class gets the bit-identical share (lattice symmetry of the sums).
    Vec<D> local = (to_lattice[body] * xi).cwiseAbs();
    std::sort(local.data(), local.data() + D);
    std::array<long, D + 1> key;
    for (int d = 0; d < D; ++d) key[d] = std::lround(local[d] / options.spacing * 1e6);
    key[D] = body;
    {
      std::lock_guard lock(cache_mutex);
      auto it = share_cache.find(key);
      if (it != share_cache.end()) return it->second;
    }
    const double value = partial_volume_share<D>(local, options.horizon, options.spacing);
    std::lock_guard lock(cache_mutex);
    share_cache[key] = value;
    return value;
  };

  std::vector<std::vector<Index>> partners(n), cut_partners(cut_by_precracks ? n : 0);
  std::vector<std::vector<float>> weights(n), cut_weights(cut_by_precracks ? n : 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) {
    if (points.flags[i] & (kRigid | kFictitious)) continue;
    const Vec<D>& xi_pos = points.reference[i];
    const MaterialLaw& law = laws[points.material[i]];
    const int body = points.body[i];
    const BondBuildOptions& options = options_by_body[body];
    const double search = (options.horizon + reach_of(options)) * (1 + 1e-9);
    grid.for_each_within(xi_pos, search, [&](Index j) {
      if (j == i || points.body[j] != points.body[i] || (points.flags[j] & kRigid)) return;
      const Vec<D> xi = points.reference[j] - xi_pos;
      // The bond's share left by the precracks: 1, or 1/2 through a crack's end.
      double keep = 1.0;
      for (const auto& crack : precracks) {
        keep *= 1.0 - precrack_cut_share(to3(xi_pos), to3(points.reference[j]), crack, D);
        if (keep <= 0) break;
      }
      const double r = xi.norm();
      if (cut_by_precracks && keep < 1.0) {  // the share the precracks took
        const double full = share_of(body, xi);
        if (full > 0) {
          cut_partners[i].push_back(j);
          cut_weights[i].push_back(static_cast<float>(law.influence(r) * full * (1.0 - std::max(keep, 0.0))));
        }
      }
      if (keep <= 0) return;
      const double share = share_of(body, xi) * keep;
      if (share <= 0) return;
      partners[i].push_back(j);
      weights[i].push_back(static_cast<float>(law.influence(r) * share));
    });
  }

  BondFamilies bonds;
  bonds.offset.assign(n + 1, 0);
  for (long i = 0; i < n; ++i) bonds.offset[i + 1] = bonds.offset[i] + static_cast<long>(partners[i].size());
  const auto total = static_cast<std::size_t>(bonds.offset[n]);
  bonds.partner.resize(total);
  bonds.weight.resize(total);
  bonds.length.resize(total);
  bonds.intact.assign(total, 1);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::int64_t k = bonds.offset[i];
    double m = 0;
    for (std::size_t b = 0; b < partners[i].size(); ++b, ++k) {
      const Index j = partners[i][b];
      bonds.partner[k] = j;
      bonds.weight[k] = weights[i][b];
      const Vec<D> xi = points.reference[j] - points.reference[i];
      bonds.length[k] = xi.norm();
      m += weights[i][b] * xi.squaredNorm() * points.volume[j];
    }
    points.weighted_volume[i] = m;
  }
  if (cut_by_precracks) {
    BondFamilies& cut = *cut_by_precracks;
    cut.offset.assign(n + 1, 0);
    for (long i = 0; i < n; ++i) cut.offset[i + 1] = cut.offset[i] + static_cast<long>(cut_partners[i].size());
    for (long i = 0; i < n; ++i) {
      cut.partner.insert(cut.partner.end(), cut_partners[i].begin(), cut_partners[i].end());
      cut.weight.insert(cut.weight.end(), cut_weights[i].begin(), cut_weights[i].end());
    }
    cut.intact.assign(cut.partner.size(), 0);
  }
  return bonds;
}

template BondFamilies build_bonds<2>(PointStore<2>&, const std::vector<MaterialLaw>&,
                                     const std::vector<PrecrackSpec>&,
                                     const std::vector<BondBuildOptions>&, BondFamilies*);
template BondFamilies build_bonds<3>(PointStore<3>&, const std::vector<MaterialLaw>&,
                                     const std::vector<PrecrackSpec>&,
                                     const std::vector<BondBuildOptions>&, BondFamilies*);

}  // namespace perifrac
