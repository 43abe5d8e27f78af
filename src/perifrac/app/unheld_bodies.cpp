#include "perifrac/app/unheld_bodies.hpp"

#include <fmt/format.h>

namespace perifrac {

template <int D>
std::vector<std::string> unheld_body_warnings(const CaseSpec& spec, const PointStore<D>& points,
                                              const BoundarySet<D>& boundaries,
                                              const std::vector<std::pair<Index, Index>>& mirror_roots) {
  std::vector<std::string> inflows;
  for (const FluidSpec& fluid : spec.fluids)
    if (fluid.inflow) inflows.push_back(fluid.name);
  if (inflows.empty()) return {};
  std::vector<bool> held(spec.bodies.size(), false);
  for (const ResolvedBoundary<D>& boundary : boundaries.boundaries())
    if (boundary.has_constraint())
      for (const Index i : boundary.points) held[static_cast<std::size_t>(points.body[i])] = true;
  // A symmetry plane holds its bodies along its normal, the component a piston along
  // the plane's axis would push.
  for (const auto& [image, root] : mirror_roots) held[static_cast<std::size_t>(points.body[root])] = true;
  std::string names;
  for (const std::string& name : inflows) names += (names.empty() ? "'" : ", '") + name + "'";
  std::vector<std::string> out;
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    if (body.rigid || held[b]) continue;
    out.push_back(fmt::format(
        "body '{}' has no fixed or velocity boundary condition, but the inflow of fluid {} moves "
        "at a prescribed velocity whatever resists it: if its fluid reaches the body, it pushes "
        "the body at the piston's speed (face pressures and body forces do not hold it; fix an "
        "edge, unless contact with a rigid body holds it)",
        body.name, names));
  }
  return out;
}

template std::vector<std::string> unheld_body_warnings<2>(const CaseSpec&, const PointStore<2>&,
                                                          const BoundarySet<2>&,
                                                          const std::vector<std::pair<Index, Index>>&);
template std::vector<std::string> unheld_body_warnings<3>(const CaseSpec&, const PointStore<3>&,
                                                          const BoundarySet<3>&,
                                                          const std::vector<std::pair<Index, Index>>&);

}  // namespace perifrac
