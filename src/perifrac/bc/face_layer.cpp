#include "perifrac/bc/face_layer.hpp"

namespace perifrac {

template <int D>
void face_coordinates(const FaceSegment& face, const Vec<D>& x, double& s, double& d) {
  const Vec3 t = (face.b - face.a).normalized();
  const Vec3 n = face.normal.normalized();
  const Vec3 rel = to3<D>(x) - face.a;
  s = rel.dot(t);
  d = rel.dot(n);
}

template <int D>
std::vector<Index> face_layer(const PointStore<D>& points, std::size_t count,
                              const FaceSegment& face, const std::vector<double>& depth_by_body,
                              int body) {
  const double length = (face.b - face.a).norm();
  std::vector<Index> out;
  for (std::size_t i = 0; i < count; ++i) {
    if (points.flags[i] & (kRigid | kFictitious)) continue;
    if (body >= 0 && points.body[i] != body) continue;
    const double depth = depth_by_body[points.body[i]];
    const double tolerance = 1e-9 * depth;
    double s = 0, d = 0;
    face_coordinates<D>(face, points.reference[i], s, d);
    if (s < -tolerance || s > length + tolerance) continue;
    if (d > tolerance && d <= depth + tolerance) out.push_back(static_cast<Index>(i));
  }
  return out;
}

template std::vector<Index> face_layer<2>(const PointStore<2>&, std::size_t, const FaceSegment&,
                                          const std::vector<double>&, int);
template std::vector<Index> face_layer<3>(const PointStore<3>&, std::size_t, const FaceSegment&,
                                          const std::vector<double>&, int);
template void face_coordinates<2>(const FaceSegment&, const Vec<2>&, double&, double&);
template void face_coordinates<3>(const FaceSegment&, const Vec<3>&, double&, double&);

}  // namespace perifrac
