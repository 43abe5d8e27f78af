#include "perifrac/solid/toughness_calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace perifrac {

namespace {

constexpr double kMeasuredGaussianAlpha = 0.4;
constexpr double kTolerance = 1e-9;

// Lattice angle folded onto [0, 45] degrees: a square lattice repeats every 90 degrees
// and is mirror-symmetric about its diagonal.
double folded_angle(double degrees) {
  double a = std::fmod(std::abs(degrees), 90.0);
  return a > 45.0 ? 90.0 - a : a;
}

// Linear interpolation of (x, y) pairs sorted by x; false outside [x_first, x_last].
bool interpolate(const std::map<double, double>& points, double x, double& y) {
  if (points.empty()) return false;
  const double lo = points.begin()->first, hi = points.rbegin()->first;
  if (x < lo - kTolerance || x > hi + kTolerance) return false;
  auto upper = points.lower_bound(x - kTolerance);
  if (upper == points.end()) upper = std::prev(points.end());
  if (std::abs(upper->first - x) <= kTolerance || upper == points.begin()) {
    y = upper->second;
    return true;
  }
  const auto lower = std::prev(upper);
  const double s = (x - lower->first) / (upper->first - lower->first);
  y = lower->second + s * (upper->second - lower->second);
  return true;
}

std::string range_text(const std::map<double, double>& points) {
  std::string text;
  for (const auto& [x, y] : points) text += fmt::format("{}{:g}", text.empty() ? "" : ", ", x);
  return text;
}

}  // namespace

ToughnessQuery toughness_query(const MaterialSpec& spec, int dimension, double horizon_factor,
                               double lattice_angle_deg) {
  ToughnessQuery q;
  q.model = spec.model;
  q.dimension = dimension;
  q.influence = spec.influence.kind;
  q.influence_alpha = spec.influence.alpha;
  q.horizon_factor = horizon_factor;
  q.lattice_angle_deg = dimension == 2 ? lattice_angle_deg : 0.0;
  q.law = spec.fracture.law;
  q.softening_ratio = spec.fracture.law == FractureSpec::Law::bilinear ? spec.fracture.softening_ratio : 0.0;
  return q;
}

ToughnessRatio lattice_toughness_ratio(const ToughnessQuery& q) {
  ToughnessRatio result;
  const bool bilinear = q.law == FractureSpec::Law::bilinear;
  const std::string combination =
      fmt::format("{}model {}, {}D, influence {}",
                  bilinear ? fmt::format("fracture_law bilinear (softening_ratio {:g}), ", q.softening_ratio) : "",
                  model_name(q.model), q.dimension, influence_name(q.influence));
  if (q.influence == InfluenceKind::gaussian &&
      std::abs(q.influence_alpha - kMeasuredGaussianAlpha) > kTolerance) {
    result.error = fmt::format(
        "the lattice calibration was measured for influence_alpha {} only (got {})",
        kMeasuredGaussianAlpha, q.influence_alpha);
    return result;
  }
  // beta(m) for each measured lattice angle of this model, dimension and influence.
  std::map<double, std::map<double, double>> by_angle;
  std::map<double, double> ratios_measured;  // bilinear: the softening ratios of this law's rows
  for (const ToughnessTableRow& row : toughness_table()) {
    if (row.law != q.law || row.model != q.model || row.dimension != q.dimension || row.influence != q.influence)
      continue;
    ratios_measured[row.softening_ratio] = 0;
    if (!bilinear || std::abs(row.softening_ratio - q.softening_ratio) <= kTolerance * q.softening_ratio)
      by_angle[q.dimension == 2 ? row.lattice_angle_deg : 0.0][row.horizon_factor] = row.ratio;
  }
  if (by_angle.empty()) {
    result.error = ratios_measured.empty()
                       ? fmt::format("no lattice calibration measured for {}", combination)
                       : fmt::format("no lattice calibration measured for {} (measured softening_ratio: {})",
                                     combination, range_text(ratios_measured));
    return result;
  }
  std::map<double, double> at_angle;
  for (const auto& [angle, by_m] : by_angle) {
    double beta = 0;
    if (!interpolate(by_m, q.horizon_factor, beta)) {
      result.error = fmt::format(
          "horizon {} x spacing is outside the lattice calibration for {} (measured m: {})",
          q.horizon_factor, combination, range_text(by_m));
      return result;
    }
    at_angle[angle] = beta;
  }
  const double angle = q.dimension == 2 ? folded_angle(q.lattice_angle_deg) : 0.0;
  if (!interpolate(at_angle, angle, result.ratio)) {
    result.error = fmt::format(
        "lattice angle {:g} degrees is outside the lattice calibration for {} (measured: {})",
        q.lattice_angle_deg, combination, range_text(at_angle));
    result.ratio = 1;
  }
  return result;
}

}  // namespace perifrac
