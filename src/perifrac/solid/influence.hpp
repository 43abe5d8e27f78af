#pragma once
// Influence functions omega(r) for r <= delta (paper Eq. 4 and the classical choices).
#include <cmath>

#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

struct Influence {
  InfluenceKind kind = InfluenceKind::gaussian;
  double alpha = 0.4;
  double horizon = 1.0;

  double operator()(double r) const {
    switch (kind) {
      case InfluenceKind::gaussian: {
        const double q = r / (alpha * horizon);
        return std::exp(-q * q);
      }
      case InfluenceKind::constant:
        return 1.0;
      case InfluenceKind::inverse_distance:
        return 1.0 / r;
    }
    return 1.0;
  }
};

}  // namespace perifrac
