// The case reader: elastic constants (any two of E, nu, K, G; PMB).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "case_reader_support.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_elastic.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using namespace case_test;

// kMinimal with material `m` given by the two named elastic constants.
std::string material_case(const std::string& k1, double v1, const std::string& k2, double v2,
                          const std::string& model = "lps") {
  std::ostringstream text;
  text.precision(17);
  text << "dimension: 2\ndiscretization: {spacing: 0.5}\nmaterials:\n  m:\n    model: " << model
       << "\n    density: 1\n    " << k1 << ": " << v1 << "\n";
  if (!k2.empty()) text << "    " << k2 << ": " << v2 << "\n";
  text << "bodies: [{material: m, region: {box: {min: [0, 0], max: [1, 1]}}}]\ntime: {steps: 1}\n";
  return text.str();
}

TEST(ElasticConstants, AllPairs) {
  using case_detail::ElasticKey;
  const double E = 10e9, nu = 0.2, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const std::pair<ElasticKey, double> all[] = {{ElasticKey::youngs_modulus, E},
                                               {ElasticKey::poisson_ratio, nu},
                                               {ElasticKey::bulk_modulus, K},
                                               {ElasticKey::shear_modulus, G}};
  int pairs = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i == j) continue;
      const auto c = case_detail::elastic_from_pair(all[i].first, all[i].second, all[j].first,
                                                    all[j].second);
      SCOPED_TRACE(testing::Message() << "pair " << i << ", " << j);
      EXPECT_NEAR(c.youngs_modulus, E, 1e-12 * E);
      EXPECT_NEAR(c.poisson_ratio, nu, 1e-12);
      EXPECT_NEAR(c.bulk_modulus, K, 1e-12 * K);
      EXPECT_NEAR(c.shear_modulus, G, 1e-12 * G);
      ++pairs;
    }
  }
  EXPECT_EQ(pairs, 12);  // 6 pairs, both orders
}

TEST(ElasticConstants, ThroughTheReader) {
  const char* names[] = {"youngs_modulus", "poisson_ratio", "bulk_modulus", "shear_modulus"};
  const double values[] = {72e9, 0.22, 72e9 / (3 * (1 - 0.44)), 72e9 / (2 * 1.22)};
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const std::string text = material_case(names[i], values[i], names[j], values[j]);
      const MaterialSpec& m = read(text).materials.at("m");
      EXPECT_NEAR(m.youngs_modulus, values[0], 1e-9 * values[0]) << names[i] << " " << names[j];
      EXPECT_NEAR(m.poisson_ratio, values[1], 1e-12);
      EXPECT_NEAR(m.bulk_modulus, values[2], 1e-9 * values[2]);
      EXPECT_NEAR(m.shear_modulus, values[3], 1e-9 * values[3]);
    }
  }
}

TEST(ElasticConstants, PmbTakesOneModulusOrAConsistentPair) {
  const MaterialSpec one = read(material_case("bulk_modulus", 3e9, "", 0, "pmb")).materials.at("m");
  EXPECT_DOUBLE_EQ(one.poisson_ratio, 0.25);
  EXPECT_DOUBLE_EQ(one.bulk_modulus, 3e9);
  EXPECT_DOUBLE_EQ(one.youngs_modulus, 4.5e9);
  const MaterialSpec pair =
      read(material_case("youngs_modulus", 3e9, "shear_modulus", 1.2e9, "pmb")).materials.at("m");
  EXPECT_EQ(pair.poisson_ratio, 0.25);
  EXPECT_EQ(pair.youngs_modulus, 3e9);  // the modulus given first is kept
  const InputError e = read_error(material_case("youngs_modulus", 3e9, "shear_modulus", 1.25e9, "pmb"));
  EXPECT_NE(std::string(e.what()).find("fixed Poisson ratio of 0.25"), std::string::npos) << e.what();
  EXPECT_EQ(e.key(), "materials.m.shear_modulus");
  // A single constant is not enough for lps, nor a lone Poisson ratio for pmb.
  EXPECT_EQ(read_error(material_case("youngs_modulus", 3e9, "", 0)).key(), "materials.m");
  EXPECT_EQ(read_error(material_case("poisson_ratio", 0.25, "", 0, "pmb")).key(), "materials.m");
}

}  // namespace
}  // namespace perifrac
