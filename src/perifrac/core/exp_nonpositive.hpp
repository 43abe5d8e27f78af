#pragma once
#include <bit>
#include <cmath>
#include <cstdint>

namespace perifrac {

// exp(x) for x <= 0 (0 below -708), to about 1 ulp, written without calls or branches so
// that the bond loops that evaluate it vectorise (glibc's exp is a scalar call: it was a
// tenth of a 3D fluid step). Explicit fma everywhere: the same rounding in the vector
// body and a scalar remainder, so omega(r_ij) == omega(r_ji) bit for bit.
inline double exp_nonpositive(double x) {
  constexpr double log2e = 0x1.71547652b82fep0;
  constexpr double ln2_hi = 0x1.62e42fefa39efp-1, ln2_lo = 0x1.abc9e3b39803fp-56;
  constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer
  const double xc = x < -708.0 ? -708.0 : x;
  const double k = std::fma(xc, log2e, shifter) - shifter;  // nearest integer to x / ln 2
  const double r = std::fma(-k, ln2_lo, std::fma(-k, ln2_hi, xc));  // |r| <= ln2 / 2
  // Taylor series to r^13 (remainder below 2e-17 relative on |r| <= ln2 / 2).
  double p = 1.0 / 6227020800.0;
  p = std::fma(p, r, 1.0 / 479001600.0);
  p = std::fma(p, r, 1.0 / 39916800.0);
  p = std::fma(p, r, 1.0 / 3628800.0);
  p = std::fma(p, r, 1.0 / 362880.0);
  p = std::fma(p, r, 1.0 / 40320.0);
  p = std::fma(p, r, 1.0 / 5040.0);
  p = std::fma(p, r, 1.0 / 720.0);
  p = std::fma(p, r, 1.0 / 120.0);
  p = std::fma(p, r, 1.0 / 24.0);
  p = std::fma(p, r, 1.0 / 6.0);
  p = std::fma(p, r, 0.5);
  p = std::fma(p, r, 1.0);
  p = std::fma(p, r, 1.0);
  const double scale = std::bit_cast<double>((static_cast<std::int64_t>(k) + 1023) << 52);
  return x < -708.0 ? 0.0 : p * scale;
}

}  // namespace perifrac
