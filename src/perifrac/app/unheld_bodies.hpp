#pragma once
// The piston inflow (fluid/fluid_inflow.hpp) moves its buffer at a prescribed velocity
// whatever force resists it, so a solid body in the fluid's way is pushed at the piston's
// speed unless something holds it: a face pressure or a body force only adds a finite
// force, which the piston overcomes. This finds, at set-up, the bodies a case with an
// inflow leaves free to be pushed, so that the user hears of it before the run.
#include <string>
#include <utility>
#include <vector>

#include "perifrac/bc/boundary_set.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

// One warning line per non-rigid body that no fixed or velocity condition (in any
// component) touches and that no symmetry plane mirrors, when some fluid of the case has
// an inflow; empty otherwise. Every such body counts, wherever it lies: the fluid may reach
// it later. Contact with a rigid body can also hold a body; that is not seen here, so the
// line says so. `points` is the whole store (before a distributed run keeps its share),
// `mirror_roots` the (image, root) pairs of the symmetry planes.
template <int D>
std::vector<std::string> unheld_body_warnings(const CaseSpec& spec, const PointStore<D>& points,
                                              const BoundarySet<D>& boundaries,
                                              const std::vector<std::pair<Index, Index>>& mirror_roots);

}  // namespace perifrac
