// The exact sign of a polynomial with integer coefficients in finite doubles: the slow path of the
// predicates (ops/predicates.hpp), taken only when the floating-point filter cannot decide.
//
// Every finite double is m·2^e with an integer m < 2^53 and -1074 ≤ e ≤ 971, so a term
// c·x1·…·xD is an integer (c·m1·…·mD, at most 53·D + 8 bits) times 2^(e1 + … + eD). The terms are
// added exactly into one two's-complement integer of 64-bit words whose lowest bit weighs
// 2^(smallest term exponent): a long accumulator sized at run time to the spread of the terms'
// exponents, so integers and ordinary inputs use a few words, and 1e±300 or subnormal
// coordinates (an exponent spread of up to 8400 bits for degree 4) are exact too. Nothing
// overflows or underflows, and no rounding mode or Boost.Multiprecision is involved.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

#include "bits.hpp"
#include "config.hpp"

RGA_BEGIN_NAMESPACE namespace detail {

__extension__ typedef unsigned __int128 exact_uint128;  // g++ and clang; __extension__: no -Wpedantic

// x = (negative ? -1 : 1) · mantissa · 2^exponent, with the mantissa odd (or zero).
struct dyadic {  // no default member initializers: arrays of it are not zero-filled
  std::uint64_t mantissa;
  int exponent;
  bool negative;
};

// Precondition: x finite.
[[nodiscard]] inline dyadic to_dyadic(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
  int e = -1074;
  if (biased != 0) {
    m |= std::uint64_t{1} << 52;
    e = biased - 1075;
  }
  if (m == 0) return {0, 0, false};
  const int tz = detail::countr_zero(m);
  return {m >> tz, e + tz, (bits >> 63) != 0};
}

[[nodiscard]] inline bool is_finite_bits(double x) {
  return ((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff) != 0x7ff;
}

// Double-double numbers (hi + lo, |lo| ≤ ulp(hi)/2), the predicates' second filter: the engine
// evaluates a chain on them as on any scalar. Each operation's relative error is below 6u²
// (u = 2^-53) without underflow: Joldes, Muller, Popescu, "Tight and rigorous error bounds for
// basic building blocks of double-word arithmetic", ACM TOMS 44(2), 2017: AccurateDWPlusDW
// (3u² + 13u³), DWTimesDW with or without an FMA (at most 6u² over their variants). An FMA is
// used where the target has one; else Dekker's product (its partial products are exact, so no
// contraction can change them).
struct double_double {
  double hi = 0, lo = 0;
  constexpr double_double() = default;
  constexpr double_double(double x) : hi(x), lo(0) {}  // NOLINT: implicit, a widening
  constexpr double_double(int x) : hi(x), lo(0) {}     // NOLINT
  constexpr double_double(double h, double l) : hi(h), lo(l) {}
};

[[nodiscard]] inline double_double two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
[[nodiscard]] inline double_double fast_two_sum(double a, double b) {  // |a| ≥ |b|
  const double s = a + b;
  return {s, b - (s - a)};
}
[[nodiscard]] inline double_double two_product(double a, double b) {
  const double p = a * b;
#if defined(__FMA__) || defined(__FP_FAST_FMA)
  return {p, __builtin_fma(a, b, -p)};
#else
  constexpr double split = 134217729.0;  // 2^27 + 1
  const double ca = split * a, cb = split * b;
  const double ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
#endif
}
[[nodiscard]] inline double_double operator+(const double_double& x, const double_double& y) {
  const double_double s = two_sum(x.hi, y.hi), t = two_sum(x.lo, y.lo);
  const double_double v = fast_two_sum(s.hi, s.lo + t.hi);
  return fast_two_sum(v.hi, t.lo + v.lo);
}
[[nodiscard]] inline double_double operator-(const double_double& x) { return {-x.hi, -x.lo}; }
[[nodiscard]] inline double_double operator-(const double_double& x, const double_double& y) { return x + -y; }
[[nodiscard]] inline double_double operator*(const double_double& x, const double_double& y) {
  const double_double c = two_product(x.hi, y.hi);
  const double t = x.hi * y.lo + x.lo * y.hi;
  return fast_two_sum(c.hi, c.lo + t);
}

// The exact sign (-1, 0, +1) of sum over k < count of coef[k] · x[var[k][0]] · … · x[var[k][D-1]].
// x holds `variables` values (at most 256). Precondition: every x[i] finite, |coef[k]| < 2^31,
// count < 2^16.
template <std::size_t D>
[[nodiscard]] int exact_polynomial_sign(const int* coef, const std::uint8_t (*var)[D], std::size_t count,
                                        const double* x, std::size_t variables) {
  static_assert(D >= 1 && D <= 6, "exact_polynomial_sign: degree 1 to 6");
  dyadic dx[256];  // each variable decomposed once
  for (std::size_t i = 0; i < variables && i < 256; ++i) dx[i] = to_dyadic(x[i]);
  // Pass 1: the window. lo = the smallest exponent of a term's lowest bit, hi = the largest
  // exponent above a term's highest bit (exponents plus mantissa and coefficient bit lengths).
  bool any = false;
  int lo = 0, hi = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (coef[k] == 0) continue;
    int e = 0, top = 32;  // |coef| < 2^31
    bool zero = false;
    for (std::size_t f = 0; f < D; ++f) {
      const dyadic& d = dx[var[k][f]];
      if (d.mantissa == 0) {
        zero = true;
        break;
      }
      e += d.exponent;
      top += 64 - std::countl_zero(d.mantissa);
    }
    if (zero) continue;
    if (!any || e < lo) lo = e;
    if (!any || e + top > hi) hi = e + top;
    any = true;
  }
  if (!any) return 0;
  // Two's complement over `words` words, bit 0 weighing 2^lo: the terms' bits, 16 bits for the
  // sum of up to 2^16 terms, a sign bit, and a word for the shifted product's spill.
  constexpr std::size_t max_words = (D * (2098 + 53) + 32 + 16 + 1) / 64 + 3;
  const std::size_t words = static_cast<std::size_t>(hi - lo + 16 + 1) / 64 + 2;
  std::uint64_t acc[max_words];
  for (std::size_t i = 0; i < words; ++i) acc[i] = 0;

  // Pass 2: each term's integer magnitude in len words, added or subtracted at its shift.
  for (std::size_t k = 0; k < count; ++k) {
    if (coef[k] == 0) continue;
    std::uint64_t w[D + 1];
    std::size_t len = 1;
    w[0] = static_cast<std::uint64_t>(coef[k] < 0 ? -static_cast<std::int64_t>(coef[k]) : coef[k]);
    bool negative = coef[k] < 0, zero = false;
    int e = 0;
    for (std::size_t f = 0; f < D; ++f) {
      const dyadic& d = dx[var[k][f]];
      if (d.mantissa == 0) {
        zero = true;
        break;
      }
      e += d.exponent;
      negative ^= d.negative;
      exact_uint128 carry = 0;
      for (std::size_t i = 0; i < len; ++i) {
        carry += static_cast<exact_uint128>(w[i]) * d.mantissa;
        w[i] = static_cast<std::uint64_t>(carry);
        carry >>= 64;
      }
      if (carry != 0) w[len++] = static_cast<std::uint64_t>(carry);
    }
    if (zero) continue;
    const auto shift = static_cast<std::size_t>(e - lo);
    const std::size_t o = shift / 64, b = shift % 64;
    std::uint64_t carry = 0;  // carry (addition) or borrow (subtraction): 0 or 1
    std::size_t i = 0;
    for (; i <= len; ++i) {
      const std::uint64_t low = i < len ? w[i] : 0;
      const std::uint64_t high = i > 0 ? w[i - 1] : 0;
      const std::uint64_t part = b == 0 ? low : (low << b) | (high >> (64 - b));
      std::uint64_t& a = acc[o + i];
      if (!negative) {
        const std::uint64_t s = a + part;
        const std::uint64_t c1 = s < a;
        a = s + carry;
        carry = c1 | (a < s);
      } else {
        const std::uint64_t s = a - part;
        const std::uint64_t c1 = a < part;
        a = s - carry;
        carry = c1 | (s < carry);
      }
    }
    for (std::size_t j = o + i; carry != 0 && j < words; ++j) {
      if (!negative) {
        carry = ++acc[j] == 0;
      } else {
        carry = acc[j] == 0;
        --acc[j];
      }
    }
  }
  if (acc[words - 1] >> 63) return -1;
  for (std::size_t i = 0; i < words; ++i)
    if (acc[i] != 0) return 1;
  return 0;
}

}  // namespace detail
RGA_END_NAMESPACE
