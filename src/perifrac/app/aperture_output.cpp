#include "perifrac/app/aperture_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "perifrac/core/error.hpp"

namespace perifrac {

namespace {

template <int D>
std::vector<std::pair<double, Index>> layer_by_s(const PointStore<D>& points, std::size_t count,
                                                 const FaceSegment& face,
                                                 const std::vector<double>& depth) {
  std::vector<std::pair<double, Index>> out;
  for (Index i : face_layer<D>(points, count, face, depth)) {
    double s = 0, d = 0;
    face_coordinates<D>(face, points.reference[i], s, d);
    out.emplace_back(s, i);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

template <int D>
ApertureOutput<D>::ApertureOutput(const CaseSpec& spec, const ApertureSpec& aperture,
                                  const PointStore<D>& points)
    : spec_(aperture), face_{aperture.a, aperture.b, aperture.normal} {
  plus_ = layer_by_s<D>(points, points.owned, face_, spec.body_spacings());
  if (!aperture.symmetric) {
    const FaceSegment other{aperture.a, aperture.b, -aperture.normal};
    minus_ = layer_by_s<D>(points, points.owned, other, spec.body_spacings());
  }
  if (plus_.size() < 2 || (!aperture.symmetric && minus_.size() < 2))
    throw InputError(spec.file, aperture.source.line, aperture.source.column, aperture.source.key,
                     fmt::format("aperture '{}': fewer than two points within one spacing of "
                                 "the face on {} (is the face on the body's surface?)",
                                 aperture.name,
                                 plus_.size() < 2 ? "the side of its normal" : "the other side"));
}

template <int D>
double ApertureOutput<D>::interpolate(const std::vector<std::pair<double, Index>>& layer,
                                      const PointStore<D>& points, double s) const {
  const Vec<D> n = from3<D>(face_.normal.normalized());
  auto value = [&](std::size_t k) {
    const Index i = layer[k].second;
    return (points.position[i] - points.reference[i]).dot(n);
  };
  // The bracketing pair [k, k+1] (the first or last pair outside the layer's range).
  const auto upper = std::upper_bound(layer.begin(), layer.end(), std::make_pair(s, Index(-1)));
  std::size_t k = static_cast<std::size_t>(std::distance(layer.begin(), upper));
  k = std::clamp<std::size_t>(k, 1, layer.size() - 1) - 1;
  const double s0 = layer[k].first, s1 = layer[k + 1].first;
  const double w = s1 > s0 ? (s - s0) / (s1 - s0) : 0.0;
  return (1 - w) * value(k) + w * value(k + 1);
}

template <int D>
std::vector<ApertureSample> ApertureOutput<D>::sample(const PointStore<D>& points) const {
  const double length = (face_.b - face_.a).norm();
  std::vector<ApertureSample> out;
  for (long k = 1; k <= spec_.samples; ++k) {
    ApertureSample sample;
    sample.s = length * static_cast<double>(k) / static_cast<double>(spec_.samples + 1);
    sample.at = face_.a + (face_.b - face_.a) * (sample.s / length);
    sample.u_plus = interpolate(plus_, points, sample.s);
    // Displacements along +n on both sides: the opening is their difference.
    sample.u_minus = spec_.symmetric ? -sample.u_plus : interpolate(minus_, points, sample.s);
    sample.opening = sample.u_plus - sample.u_minus;
    out.push_back(sample);
  }
  return out;
}

template <int D>
std::string ApertureOutput<D>::csv(const PointStore<D>& points, long step, double time) const {
  std::string out = "step,time,s,x,y,opening,u_plus,u_minus\n";
  auto sink = std::back_inserter(out);
  for (const ApertureSample& a : sample(points))
    fmt::format_to(sink, "{},{},{},{},{},{},{},{}\n", step, time, a.s, a.at[0], a.at[1], a.opening,
                   a.u_plus, a.u_minus);
  return out;
}

template class ApertureOutput<2>;
template class ApertureOutput<3>;

}  // namespace perifrac
