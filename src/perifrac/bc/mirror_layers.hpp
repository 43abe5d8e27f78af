#pragma once
// Fictitious boundary layers at symmetry planes: mirror images of the points
// within reach of each plane, appended after the real points. They carry no bonds
// of their own; real points bond to them, so a point at a symmetry plane sees a
// complete family (no surface effect) and the plane acts as a symmetry boundary.
#include <utility>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac {

template <int D>
class MirrorLayers {
 public:
  // Appends the images of every point (real, and images made by earlier planes,
  // which fills the corners) within `reach` of each plane. Returns the number added.
  long build(const CaseSpec& spec, PointStore<D>& points, double reach);

  // Mirror positions / velocities of the sources, in creation order.
  void update_positions(PointStore<D>& points) const;
  void update_velocities(PointStore<D>& points) const;

  // (fictitious point, real point it ultimately images) pairs.
  std::vector<std::pair<Index, Index>> roots() const;
  // Per image (order of roots()): the diagonal of the reflection R that maps its root to
  // it (-1 on every axis reflected an odd number of times), for tensor states (R A R).
  std::vector<Vec<D>> reflection_signs() const;
  // (image, its immediate source) pairs, in creation order: what an image's state is made from.
  std::vector<std::pair<Index, Index>> sources() const;
  // A distributed run's share (sync/rank_share.hpp): keeps the images held on this rank,
  // renumbered (their sources and roots are held too); `owned` its real points. Call
  // reflection_signs() before: it numbers images by creation on the whole store.
  void keep_share(const std::vector<Index>& local_of_whole, std::size_t owned);
  bool empty() const { return images_.empty(); }
  std::size_t real_count() const { return real_count_; }

 private:
  struct Image {
    Index point;
    Index source;  // immediate source (may itself be an image)
    Index root;    // the real point
    int axis;
    double position;
  };
  std::vector<Image> images_;
  std::size_t real_count_ = 0;
};

}  // namespace perifrac
