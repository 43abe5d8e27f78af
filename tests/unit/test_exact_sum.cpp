// ExactSum must give one value for any order of its terms (the property that makes a
// distributed run's totals identical to one rank's) and that value must be the exact sum,
// rounded once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "perifrac/core/exact_sum.hpp"

namespace perifrac {
namespace {

double exact_total(const std::vector<double>& terms) {
  ExactSum sum;
  for (const double t : terms) sum.add(t);
  return sum.value();
}

TEST(ExactSum, SameValueInAnyOrderWhereDoublesDiffer) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40);
  std::vector<double> terms(20000);
  for (double& t : terms) t = std::ldexp(mantissa(rng), exponent(rng));
  const double first = exact_total(terms);
  double plain_first = 0;
  for (const double t : terms) plain_first += t;
  bool plain_changed = false;
  for (int shuffle = 0; shuffle < 5; ++shuffle) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(exact_total(terms), first);
    double plain = 0;
    for (const double t : terms) plain += t;
    plain_changed |= plain != plain_first;
  }
  EXPECT_TRUE(plain_changed) << "the terms are too tame to show the order dependence of double sums";
}

TEST(ExactSum, CancellationKeepsTheSmallTerm) {
  // 1e300 + 1e-300 - 1e300: doubles give 0, the exact sum gives 1e-300.
  ExactSum sum;
  sum.add(1e300);
  sum.add(1e-300);
  sum.add(-1e300);
  EXPECT_EQ(sum.value(), 1e-300);
}

TEST(ExactSum, NegativeTotalsAndSubnormals) {
  ExactSum sum;
  sum.add(-1.0);
  sum.add(std::ldexp(1.0, -60));
  EXPECT_EQ(sum.value(), -1.0 + std::ldexp(1.0, -60));  // representable: exact
  ExactSum tiny;
  const double smallest = std::numeric_limits<double>::denorm_min();
  for (int k = 0; k < 3; ++k) tiny.add(smallest);
  EXPECT_EQ(tiny.value(), 3 * smallest);
  tiny.add(-3 * smallest);
  EXPECT_EQ(tiny.value(), 0.0);
}

TEST(ExactSum, PartialSumsCombineToTheWhole) {
  // As ranks do: each sums a share, the shares' digits are added.
  std::vector<double> terms;
  for (int k = 1; k <= 3000; ++k) terms.push_back(1.0 / k - 0.3 * std::sin(k));
  ExactSum a, b, c;
  for (std::size_t k = 0; k < terms.size(); ++k) (k % 3 == 0 ? a : k % 3 == 1 ? b : c).add(terms[k]);
  a.add(b);
  a.add(c);
  EXPECT_EQ(a.value(), exact_total(terms));
}

TEST(ExactSum, ManyLargeTermsCarry) {
  // 2^32 - 1 in every digit it touches: each add carries into the next limb.
  ExactSum sum;
  const long n = 1L << 21;
  for (long k = 0; k < n; ++k) sum.add(4294967295.0 * 4294967296.0);
  EXPECT_EQ(sum.value(), 4294967295.0 * 4294967296.0 * static_cast<double>(n));
}

TEST(ExactSum, NotFiniteTermMakesNaN) {
  ExactSum sum;
  sum.add(1.0);
  sum.add(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(sum.value()));
}

}  // namespace
}  // namespace perifrac
