#pragma once
// Point sets for the contact tests (test_contact.cpp, test_contact_spacings.cpp).
#include <vector>

#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"

namespace perifrac {

inline constexpr double kVolume = 1e-9;

template <int D>
PointStore<D> make_points(const std::vector<Vec<D>>& at, const std::vector<int>& body) {
  PointStore<D> p;
  p.resize(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    p.global_id[i] = static_cast<std::int64_t>(i);
    p.body[i] = body[i];
    p.material[i] = 0;
    p.reference[i] = at[i];
    p.position[i] = at[i];
    p.volume[i] = kVolume;
    p.density[i] = 1000;
  }
  return p;
}

inline BondFamilies no_bonds(std::size_t n) {
  BondFamilies b;
  b.offset.assign(n + 1, 0);
  return b;
}

}  // namespace perifrac
