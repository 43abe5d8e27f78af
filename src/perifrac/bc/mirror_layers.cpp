#include "perifrac/bc/mirror_layers.hpp"

#include <stdexcept>

#include <cmath>

namespace perifrac {

template <int D>
long MirrorLayers<D>::build(const CaseSpec& spec, PointStore<D>& points, double reach) {
  const double tolerance = 1e-9 * spec.min_body_spacing();
  real_count_ = points.size();
  images_.clear();
  long added = 0;
  for (const SymmetryPlaneSpec& plane : spec.symmetry_planes) {
    const std::size_t existing = points.size();
    std::vector<Image> made;
    for (std::size_t k = 0; k < existing; ++k) {
      const double distance = points.reference[k][plane.axis] - plane.position;
      if (std::abs(distance) >= reach || std::abs(distance) < tolerance) continue;
      const Index root = (points.flags[k] & kFictitious) ? images_[k - real_count_].root
                                                         : static_cast<Index>(k);
      if (plane.region && !plane.region->contains(to3<D>(points.reference[root]), D, tolerance)) continue;
      made.push_back({static_cast<Index>(existing + made.size()), static_cast<Index>(k), root,
                      plane.axis, plane.position});
    }
    points.resize(existing + made.size());
    for (const Image& image : made) {
      const Index f = image.point, s = image.source;
      points.global_id[f] = -1 - static_cast<std::int64_t>(images_.size());
      points.body[f] = points.body[s];
      points.material[f] = points.material[s];
      points.flags[f] = static_cast<std::uint8_t>(kFictitious | (points.flags[s] & kNoFail));
      points.reference[f] = points.reference[s];
      points.reference[f][image.axis] = 2 * image.position - points.reference[s][image.axis];
      points.volume[f] = points.volume[s];
      points.density[f] = points.density[s];
      images_.push_back(image);
      ++added;
    }
    update_positions(points);
    update_velocities(points);
  }
  return added;
}

template <int D>
void MirrorLayers<D>::update_positions(PointStore<D>& points) const {
  for (const Image& image : images_) {
    points.position[image.point] = points.position[image.source];
    points.position[image.point][image.axis] = 2 * image.position - points.position[image.source][image.axis];
  }
}

template <int D>
void MirrorLayers<D>::update_velocities(PointStore<D>& points) const {
  for (const Image& image : images_) {
    points.velocity[image.point] = points.velocity[image.source];
    points.velocity[image.point][image.axis] = -points.velocity[image.source][image.axis];
  }
}

template <int D>
std::vector<std::pair<Index, Index>> MirrorLayers<D>::roots() const {
  std::vector<std::pair<Index, Index>> out;
  out.reserve(images_.size());
  for (const Image& image : images_) out.emplace_back(image.point, image.root);
  return out;
}

template <int D>
std::vector<Vec<D>> MirrorLayers<D>::reflection_signs() const {
  std::vector<Vec<D>> out;
  out.reserve(images_.size());
  for (const Image& image : images_) {
    // The source is real or an earlier image (created before this one).
    Vec<D> sign = image.source < static_cast<Index>(real_count_)
                      ? Vec<D>::Ones()
                      : out[static_cast<std::size_t>(image.source) - real_count_];
    sign[image.axis] = -sign[image.axis];
    out.push_back(sign);
  }
  return out;
}

template <int D>
std::vector<std::pair<Index, Index>> MirrorLayers<D>::sources() const {
  std::vector<std::pair<Index, Index>> out;
  for (const Image& image : images_) out.emplace_back(image.point, image.source);
  return out;
}

template <int D>
void MirrorLayers<D>::keep_share(const std::vector<Index>& local_of_whole, std::size_t owned) {
  std::vector<Image> kept;
  for (Image image : images_) {
    if (local_of_whole[image.point] < 0) continue;
    image.point = local_of_whole[image.point];
    image.source = local_of_whole[image.source];
    image.root = local_of_whole[image.root];
    if (image.source < 0 || image.root < 0)
      throw std::logic_error("a rank holds a mirror image without its source and root");
    kept.push_back(image);
  }
  images_ = std::move(kept);
  real_count_ = owned;
}

template class MirrorLayers<2>;
template class MirrorLayers<3>;

}  // namespace perifrac
