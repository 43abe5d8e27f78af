#include "perifrac/app/fluid_overlap.hpp"

#include <fmt/format.h>

#include "perifrac/core/error.hpp"

namespace perifrac {

namespace {

// Strictly inside: more than eps inside every kept part and more than eps away from every
// removed one. A point on a shared face (a rotated lattice puts nodes there, and the fill
// gives them to both sides) or on the face of a notch cut from the body is not inside.
bool strictly_inside(const Region& region, const Vec3& p, int dimension, double eps) {
  if (const auto* d = std::get_if<DifferenceShape>(&region.shape)) {
    if (!d->base || !strictly_inside(*d->base, p, dimension, eps)) return false;
    for (const RegionPtr& part : d->minus)
      if (part && part->contains(p, dimension, eps)) return false;
    return true;
  }
  if (const auto* u = std::get_if<UnionShape>(&region.shape)) {
    for (const RegionPtr& part : u->parts)
      if (part && strictly_inside(*part, p, dimension, eps)) return true;
    return false;
  }
  return region.contains(p, dimension, -eps);
}

}  // namespace

template <int D>
void refuse_fluid_inside_bodies(const CaseSpec& spec, const FluidSystem<D>& fluid) {
  const FluidPoints<D>& points = fluid.points();
  const double eps = 1e-6 * spec.fluid_spacing();
  for (const BodySpec& body : spec.bodies) {
    long count = 0;
    Index first = -1;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (strictly_inside(*body.region, to3<D>(points.position[i]), D, eps)) {
        if (first < 0) first = static_cast<Index>(i);
        ++count;
      }
    if (count == 0) continue;
    const std::string name = fluid.fluid_name(first);
    const FluidSpec* f = nullptr;
    for (const FluidSpec& candidate : spec.fluids)
      if (candidate.name == name) f = &candidate;
    std::string at;
    for (int d = 0; d < D; ++d) at += fmt::format("{}{:.6g}", d ? ", " : "", points.position[first][d]);
    const SourceRef& where = f ? f->source : body.source;
    throw InputError(spec.file, where.line, where.column, where.key + ".region",
                     fmt::format("fluid '{}' overlaps body '{}': {} of its points lie inside the "
                                 "body's region (the first at [{}]); make the regions disjoint "
                                 "(a difference region cuts the fluid's room out of the body)",
                                 name, body.name, count, at));
  }
}

template void refuse_fluid_inside_bodies<2>(const CaseSpec&, const FluidSystem<2>&);
template void refuse_fluid_inside_bodies<3>(const CaseSpec&, const FluidSystem<3>&);

}  // namespace perifrac
