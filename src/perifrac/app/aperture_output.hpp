#pragma once
// Crack opening along a face segment (case key `apertures`, docs/case-file.md): the
// normal displacement of the layer of points next to the face, interpolated at evenly
// spaced samples and written as CSV.
#include <string>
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
  // when `symmetric`, among the owned points. Throws InputError if a needed layer holds
  // fewer than two points.
  ApertureOutput(const CaseSpec& spec, const ApertureSpec& aperture, const PointStore<D>& points);

  std::vector<ApertureSample> sample(const PointStore<D>& points) const;
  // CSV: step,time,s,x,y,opening,u_plus,u_minus; one row per sample.
  std::string csv(const PointStore<D>& points, long step, double time) const;
  const std::string& name() const { return spec_.name; }

 private:
  // u.n of a layer at s: linear in s between its points (sorted by s), extrapolated
  // linearly from the two end points outside them.
  double interpolate(const std::vector<std::pair<double, Index>>& layer,
                     const PointStore<D>& points, double s) const;

  ApertureSpec spec_;
  FaceSegment face_;
  std::vector<std::pair<double, Index>> plus_, minus_;  // (s, point), sorted by s
};

}  // namespace perifrac
