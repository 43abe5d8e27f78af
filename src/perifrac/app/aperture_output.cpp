#include "perifrac/app/aperture_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <iterator>
#include <tuple>

#include "perifrac/comm/communicator.hpp"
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
                                  const PointStore<D>& points, std::vector<long> serial_of)
    : spec_(aperture), face_{aperture.a, aperture.b, aperture.normal}, serial_of_(std::move(serial_of)) {
  plus_ = layer_by_s<D>(points, points.owned, face_, spec.body_spacings());
  if (!aperture.symmetric) {
    const FaceSegment other{aperture.a, aperture.b, -aperture.normal};
    minus_ = layer_by_s<D>(points, points.owned, other, spec.body_spacings());
  }
  const Communicator& comm = Communicator::world();
  const long plus = comm.sum(static_cast<long>(plus_.size()));
  const long minus = comm.sum(static_cast<long>(minus_.size()));
  if (plus < 2 || (!aperture.symmetric && minus < 2))
    throw InputError(spec.file, aperture.source.line, aperture.source.column, aperture.source.key,
                     fmt::format("aperture '{}': fewer than two points within one spacing of "
                                 "the face on {} (is the face on the body's surface?)",
                                 aperture.name, plus < 2 ? "the side of its normal" : "the other side"));
}

template <int D>
std::vector<std::tuple<double, long, double>> ApertureOutput<D>::gather(
    const std::vector<std::pair<double, Index>>& layer, const PointStore<D>& points) const {
  const Vec<D> n = from3<D>(face_.normal.normalized());
  using Record = std::tuple<double, long, double>;
  std::vector<Record> all;
  for (const auto& [s, i] : layer)
    all.emplace_back(s, serial_of_.empty() ? static_cast<long>(i) : serial_of_[i],
                     (points.position[i] - points.reference[i]).dot(n));
  const Communicator& comm = Communicator::world();
  if (comm.distributed()) {  // every rank's records to rank 0, as bytes
    std::vector<char> bytes(all.size() * sizeof(Record));
    if (!bytes.empty()) std::memcpy(bytes.data(), static_cast<const void*>(all.data()), bytes.size());
    all.clear();
    for (const std::vector<char>& part : comm.gather(bytes))
      for (std::size_t at = 0; at + sizeof(Record) <= part.size(); at += sizeof(Record)) {
        Record record;
        std::memcpy(static_cast<void*>(&record), part.data() + at, sizeof record);
        all.push_back(record);
      }
  }
  std::sort(all.begin(), all.end(), [](const Record& a, const Record& b) {
    return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) < std::get<0>(b) : std::get<1>(a) < std::get<1>(b);
  });
  return all;
}

template <int D>
double ApertureOutput<D>::interpolate(const std::vector<std::tuple<double, long, double>>& layer, double s) {
  // The bracketing pair [k, k+1], k + 1 the first point at s or beyond (the first or last
  // pair outside the layer's range).
  const auto upper = std::lower_bound(layer.begin(), layer.end(), s,
                                      [](const auto& entry, double value) { return std::get<0>(entry) < value; });
  std::size_t k = static_cast<std::size_t>(std::distance(layer.begin(), upper));
  k = std::clamp<std::size_t>(k, 1, layer.size() - 1) - 1;
  const double s0 = std::get<0>(layer[k]), s1 = std::get<0>(layer[k + 1]);
  const double w = s1 > s0 ? (s - s0) / (s1 - s0) : 0.0;
  return (1 - w) * std::get<2>(layer[k]) + w * std::get<2>(layer[k + 1]);
}

template <int D>
std::vector<ApertureSample> ApertureOutput<D>::sample(const PointStore<D>& points) const {
  const auto plus = gather(plus_, points);
  const auto minus = spec_.symmetric ? decltype(plus){} : gather(minus_, points);
  std::vector<ApertureSample> out;
  if (!Communicator::world().root()) return out;
  const double length = (face_.b - face_.a).norm();
  for (long k = 1; k <= spec_.samples; ++k) {
    ApertureSample sample;
    sample.s = length * static_cast<double>(k) / static_cast<double>(spec_.samples + 1);
    sample.at = face_.a + (face_.b - face_.a) * (sample.s / length);
    sample.u_plus = interpolate(plus, sample.s);
    // Displacements along +n on both sides: the opening is their difference.
    sample.u_minus = spec_.symmetric ? -sample.u_plus : interpolate(minus, sample.s);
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
