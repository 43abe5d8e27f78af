#include "perifrac/io/case_elastic.hpp"

#include <stdexcept>
#include <utility>

namespace perifrac::case_detail {

ElasticConstants elastic_from_pair(ElasticKey a, double value_a, ElasticKey b, double value_b) {
  if (a == b) throw std::logic_error("elastic_from_pair: the two constants must differ");
  // Order the pair as (E, nu, K, G) so each combination has one case below.
  if (static_cast<int>(a) > static_cast<int>(b)) {
    std::swap(a, b);
    std::swap(value_a, value_b);
  }
  using K = ElasticKey;
  double E = 0, nu = 0;
  if (a == K::youngs_modulus && b == K::poisson_ratio) {
    E = value_a;
    nu = value_b;
  } else if (a == K::youngs_modulus && b == K::bulk_modulus) {
    E = value_a;
    nu = (3 * value_b - E) / (6 * value_b);
  } else if (a == K::youngs_modulus && b == K::shear_modulus) {
    E = value_a;
    nu = E / (2 * value_b) - 1;
  } else if (a == K::poisson_ratio && b == K::bulk_modulus) {
    nu = value_a;
    E = 3 * value_b * (1 - 2 * nu);
  } else if (a == K::poisson_ratio && b == K::shear_modulus) {
    nu = value_a;
    E = 2 * value_b * (1 + nu);
  } else {  // bulk and shear
    const double bulk = value_a, shear = value_b;
    E = 9 * bulk * shear / (3 * bulk + shear);
    nu = (3 * bulk - 2 * shear) / (2 * (3 * bulk + shear));
  }
  // K and G always follow from (E, nu), whatever pair was given: the resolved
  // case file writes E and nu, and reading it back must give identical values.
  ElasticConstants c;
  c.youngs_modulus = E;
  c.poisson_ratio = nu;
  c.bulk_modulus = E / (3 * (1 - 2 * nu));
  c.shear_modulus = E / (2 * (1 + nu));
  return c;
}

}  // namespace perifrac::case_detail
