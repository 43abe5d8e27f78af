#pragma once
// The fracture criterion every solid model shares (paper Eq. 11): a bond breaks when its
// extension e = |Y| - |xi| exceeds s_c |xi|, unless breaking is off (s_c <= 0) or either
// end is a no-fail point. And the bilinear softening law (fracture_law: bilinear, beyond the
// paper): a bond stretched past s_0 carries the force of the descending line from s_0 to s_1,
// unloads towards zero along its secant, and breaks at s_1; its state is its peak stretch.
#include <cstdint>

#include "perifrac/model/point_store.hpp"

namespace perifrac {

inline bool bond_breaks(double extension, double r0, double critical_stretch,
                        std::uint8_t flags_i, std::uint8_t flags_j) {
  return critical_stretch > 0 && extension > critical_stretch * r0 &&
         !((flags_i | flags_j) & kNoFail);
}

// The extension the criterion judges: from the bond's in-situ stretch where one was
// recorded (in_situ: fracture_reference: in_situ; `in_situ` null otherwise).
inline double criterion_extension(double extension, double r0, const float* in_situ, std::int64_t k) {
  return in_situ ? extension - in_situ[k] * r0 : extension;
}

// The factor g on the bond's elastic force at peak stretch `peak` (1 up to s_0, 0 at s_1):
// on loading g c s equals the line c s_0 (s_1 - s) / (s_1 - s_0); below the peak, the secant.
inline double softening_factor(double peak, double onset, double final_stretch) {
  if (peak <= onset) return 1.0;
  if (peak >= final_stretch) return 0.0;
  return onset / peak * (final_stretch - peak) / (final_stretch - onset);
}

}  // namespace perifrac
