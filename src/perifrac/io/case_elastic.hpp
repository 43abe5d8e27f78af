#pragma once
// Private to the case reader: isotropic elastic constants from any two of
// Young's modulus E, Poisson ratio nu, bulk modulus K and shear modulus G
// (3D relations; 2D plane strain uses K and G as they are).
namespace perifrac::case_detail {

enum class ElasticKey { youngs_modulus, poisson_ratio, bulk_modulus, shear_modulus };

struct ElasticConstants {
  double youngs_modulus = 0;
  double poisson_ratio = 0;
  double bulk_modulus = 0;
  double shear_modulus = 0;
};

// `a` and `b` must differ. No range checks: the caller validates the result
// (a pair such as E >= 9K gives a Poisson ratio >= 0.5 and so is caught there).
ElasticConstants elastic_from_pair(ElasticKey a, double value_a, ElasticKey b, double value_b);

}  // namespace perifrac::case_detail
