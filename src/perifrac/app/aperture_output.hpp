#pragma once
// Crack opening along a face segment (case key `apertures`, docs/case-file.md): the
// normal displacement of the layer of points next to the face, interpolated at evenly
// spaced samples and written as CSV.
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/bc/face_layer.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac {

struct ApertureSample {
  double s = 0;         // distance along the face from its first end [m]
  Vec3 at = Vec3::Zero();  // the sample's position on the face (reference configuration)
  double u_plus = 0;    // normal displacement of the layer on the normal's side [m]
  double u_minus = 0;   // ... on the other side (symmetric: -u_plus, the mirror image)
  double opening = 0;   // u_plus - u_minus [m]
};

template <int D>
class ApertureOutput {
 public:
  // Selects the layers (one spacing deep) on both sides, or on the normal's side only
  // when `symmetric`, among the owned points. Collective: throws InputError (on every rank)
  // if a needed layer holds fewer than two points over all ranks.
  // `serial_of(i)`: the whole-store index of local point i (the identity on one rank).
  ApertureOutput(const CaseSpec& spec, const ApertureSpec& aperture, const PointStore<D>& points,
                 std::vector<long> serial_of = {});

  // Collective: every rank's layer points are gathered to rank 0, which samples them in
  // the one-rank run's order (by s, then whole-store index); the other ranks get {}.
  std::vector<ApertureSample> sample(const PointStore<D>& points) const;
  // CSV: step,time,s,x,y,opening,u_plus,u_minus; one row per sample (rank 0; collective).
  std::string csv(const PointStore<D>& points, long step, double time) const;
  const std::string& name() const { return spec_.name; }

 private:
  // (s, whole index, u.n) of every rank's layer points on rank 0, sorted by (s, index).
  std::vector<std::tuple<double, long, double>> gather(const std::vector<std::pair<double, Index>>& layer,
                                                       const PointStore<D>& points) const;
  // u.n of a layer at s: linear in s between its points (sorted by s), extrapolated
  // linearly from the two end points outside them.
  static double interpolate(const std::vector<std::tuple<double, long, double>>& layer, double s);
  ApertureSpec spec_;
  FaceSegment face_;
  std::vector<std::pair<double, Index>> plus_, minus_;  // (s, owned point), sorted by s
  std::vector<long> serial_of_;
};

}  // namespace perifrac
