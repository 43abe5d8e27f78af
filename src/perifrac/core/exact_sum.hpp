#pragma once
// A sum of doubles that is exact, so that its value does not depend on the order of the
// terms: the same total whether the points are summed in one loop, by several threads or
// on several ranks (comm/communicator.hpp reduces one across ranks). This is what lets a
// global total that feeds the dynamics (the external work, the relaxation's damping) be
// bit-identical for any decomposition.
//
// A long accumulator (after Kulisch): the binary fixed-point number covering every finite
// double, kept as 32-bit digits in 64-bit limbs so that a term's carries can wait; each
// term touches three limbs. Only the final conversion rounds, and it rounds the same
// digits the same way every time.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace perifrac {

class ExactSum {
 public:
  static constexpr int kLimbs = 68;  // (1074 + 971 + 53 + 32) / 32 bits, rounded up
  using Limbs = std::array<std::int64_t, kLimbs>;

  void add(double x) {
    if (x == 0) return;
    if (!std::isfinite(x)) {
      not_finite_ = 1;
      return;
    }
    int exponent = 0;
    const double fraction = std::frexp(x, &exponent);  // x = fraction 2^exponent, |fraction| in [0.5, 1)
    std::int64_t mantissa = static_cast<std::int64_t>(std::ldexp(fraction, 53));
    int shift = exponent - 53 + kBias;  // the bit position of the mantissa's lowest bit
    if (shift < 0) {  // a subnormal: its low bits are zeros, so nothing is lost
      mantissa /= (std::int64_t{1} << -shift);
      shift = 0;
    }
    const bool negative = mantissa < 0;
    const auto magnitude = static_cast<std::uint64_t>(negative ? -mantissa : mantissa);  // < 2^53
    const int bit = shift % 32, limb = shift / 32;
    // magnitude 2^bit in 32-bit digits, from its low 32 and high 21 bits (each shifted
    // piece fits 64 bits).
    const std::uint64_t low = (magnitude & 0xffffffffu) << bit, high = (magnitude >> 32) << bit;
    const std::int64_t sign = negative ? -1 : 1;
    limbs_[limb] += sign * static_cast<std::int64_t>(low & 0xffffffffu);
    limbs_[limb + 1] += sign * static_cast<std::int64_t>((low >> 32) + (high & 0xffffffffu));
    limbs_[limb + 2] += sign * static_cast<std::int64_t>(high >> 32);
    if (++pending_ == kCarryEvery) normalise();
  }
  void add(const ExactSum& other) {
    for (int k = 0; k < kLimbs; ++k) limbs_[k] += other.limbs_[k];
    not_finite_ |= other.not_finite_;
    normalise();
  }

  // Carries propagated: limbs [0, kLimbs - 1) in [0, 2^32), the top one signed.
  void normalise() {
    for (int k = 0; k + 1 < kLimbs; ++k) {
      const std::int64_t carry = limbs_[k] >> 32;  // arithmetic shift: the floor
      limbs_[k] -= carry * (std::int64_t{1} << 32);
      limbs_[k + 1] += carry;
    }
    pending_ = 0;
  }

  // The sum, rounded to a double (from the top digit down); NaN if a term was not finite.
  double value() const {
    if (not_finite_) return std::numeric_limits<double>::quiet_NaN();
    ExactSum copy = *this;
    copy.normalise();
    // A negative total has its sign in the top limb and positive digits below it, which
    // would cancel in double arithmetic: convert the magnitude instead.
    const bool negative = copy.limbs_[kLimbs - 1] < 0;
    if (negative) {
      for (std::int64_t& limb : copy.limbs_) limb = -limb;
      copy.normalise();
    }
    double result = 0;  // non-negative digits, largest first
    for (int k = kLimbs - 1; k >= 0; --k)
      if (copy.limbs_[k] != 0) result += std::ldexp(static_cast<double>(copy.limbs_[k]), 32 * k - kBias);
    return negative ? -result : result;
  }

  // The raw digits and flag, for a reduction across ranks (sum limb by limb, then normalise).
  Limbs& limbs() { return limbs_; }
  std::int64_t& not_finite() { return not_finite_; }

 private:
  static constexpr int kBias = 1074;  // 2^-1074, the smallest subnormal, is bit 0
  static constexpr long kCarryEvery = 1L << 28;  // each add moves a limb by < 2^33
  Limbs limbs_{};
  std::int64_t not_finite_ = 0;
  long pending_ = 0;
};

}  // namespace perifrac
