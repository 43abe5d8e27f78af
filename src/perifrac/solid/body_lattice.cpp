#include "perifrac/solid/body_lattice.hpp"

#include <cmath>
#include <map>
#include <numbers>

namespace perifrac {

std::vector<BondBuildOptions> LatticePlan::bond_options(bool partial_volumes) const {
  std::vector<BondBuildOptions> out;
  for (const BodyLattice& body : bodies) {
    BondBuildOptions options;
    options.horizon = body.horizon;
    options.spacing = body.spacing;
    options.lattice_angle_rad = body.angle_deg * std::numbers::pi / 180.0;
    options.partial_volumes = partial_volumes && !body.irregular;  // no cells to cut
    out.push_back(options);
  }
  return out;
}

double LatticePlan::widest_reach(int dimension, bool partial_volumes) const {
  double reach = 0;
  for (const BodyLattice& body : bodies) {
    const bool cells = partial_volumes && !body.irregular;
    reach = std::max(reach, body.horizon + (cells ? 0.5 * body.spacing * std::sqrt(double(dimension)) : 0.0));
  }
  return reach;
}

LatticePlan plan_lattices(const CaseSpec& spec) {
  const int D = spec.dimension;
  LatticePlan plan;
  // The key of a law: the material and the lattice facts the law depends on.
  struct LawKey {
    int material;
    double horizon, factor, angle;
    bool operator==(const LawKey&) const = default;
  };
  std::vector<LawKey> keys;
  std::map<std::string, int> material_index;
  auto add_law = [&](const MaterialSpec& material, int index, double horizon, double factor,
                     double angle, const std::string& name) {
    keys.push_back({index, horizon, factor, angle});
    plan.laws.push_back(make_material_law(material, D, horizon, spec.thickness, factor, angle));
    plan.laws.back().name = name;
    plan.law_material.push_back(index);
    return static_cast<int>(plan.laws.size()) - 1;
  };
  for (const auto& [name, material] : spec.materials) {
    material_index[name] = static_cast<int>(keys.size());
    add_law(material, material_index[name], spec.horizon(), spec.horizon_factor,
            spec.lattice_angle_deg, name);
  }
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    BodyLattice lattice;
    lattice.spacing = spec.body_spacing(b);
    lattice.horizon_factor = spec.body_horizon_factor(b);
    lattice.horizon = spec.body_horizon(b);
    lattice.angle_deg = spec.body_lattice_angle(b);
    lattice.origin = spec.body_lattice_origin(b);
    lattice.cell_volume = D == 3 ? std::pow(lattice.spacing, 3)
                                 : lattice.spacing * lattice.spacing * spec.thickness;
    lattice.irregular = body.irregular();
    // Irregular points keep the regular lattice's toughness ratio at the same horizon
    // factor and angle (docs/case-file.md, "Irregular bodies").
    auto law_of = [&](const std::string& name) {
      const int material = material_index.at(name);
      const LawKey key{material, lattice.horizon, lattice.horizon_factor, lattice.angle_deg};
      for (std::size_t k = 0; k < keys.size(); ++k)
        if (keys[k] == key) return static_cast<int>(k);
      // The material at this body's lattice: a law of its own, named for the body.
      return add_law(spec.materials.at(name), material, lattice.horizon, lattice.horizon_factor,
                     lattice.angle_deg, name + " (body " + body.name + ")");
    };
    lattice.law = law_of(body.material);
    if (body.points)
      for (const std::string& name : body.points->material_names)
        lattice.point_laws[name] = law_of(name);
    plan.bodies.push_back(lattice);
  }
  return plan;
}

}  // namespace perifrac
