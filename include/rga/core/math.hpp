// Scalar functions for any T: ADL first (Boost.Multiprecision's sqrt, sin, ...), std:: for the
// built-in types, and a constexpr series/Newton fallback taken during constant evaluation (so
// rotations, unitize, exp and log can be checked with static_assert) and at run time by a scalar
// that has no such function. sqrt and atan2 compare with < and == only.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "precondition.hpp"

RGA_BEGIN_NAMESPACE namespace precondition {
struct constexpr_angle_must_be_finite {
  static constexpr const char* what = "rga: sin / cos in a constant expression: the angle is Inf or NaN";
};
struct constexpr_angle_needs_magnitude_below_2_pow_1150 {
  static constexpr const char* what =
      "rga: sin / cos in a constant expression: a long double angle of magnitude 2^1150 or more "
      "(past rga's table of 2/pi; every float and double is reduced exactly)";
};
}  // namespace precondition
RGA_END_NAMESPACE

RGA_BEGIN_NAMESPACE namespace math {

namespace detail {
template <class T>
[[nodiscard]] constexpr T cabs(const T& x) {
  return x < T(0) ? T(-x) : x;
}

template <class T>
[[nodiscard]] constexpr T ce_sqrt(const T& x) {
  if (!(T(0) < x)) return T(0);
  // Newton from a power-of-two guess: converges in a few dozen steps for any double.
  T g = T(1);
  while (g * g < x) g = g * T(2);
  while (x * T(4) < g * g) g = g / T(2);
  for (int i = 0; i < 100; ++i) {
    const T n = (g + x / g) / T(2);
    if (n == g) break;
    g = n;
  }
  return g;
}

inline constexpr long double pi_ld = 3.141592653589793238462643383279502884L;

// ---- constant-evaluated sine and cosine ------------------------------------------------------
//
// The argument is reduced exactly, x = k π/2 + r with |r| ≤ π/4, whatever its size (Payne–Hanek):
// x = M 2^E with M a 64-bit integer, and x · 2/π = Σ b_i M 2^(E − i) over the bits b_i of 2/π.
// The bits with E − i ≥ 2 add multiples of 4 (k mod 4 is all that matters), so only the 256 bits
// from i = max(1, E − 1) on are multiplied by M, in 32-bit limbs: the product holds k mod 4 and
// the fraction of x · 2/π to 190 bits past the binary point for every x (the nearest a double
// comes to a multiple of π/2 leaves about 2^−62 of it, and long double's table range a few bits
// more), and its leading 64 bits, times π/2 in two parts, give r in long double. sin r and cos r
// are then Taylor series in long double (|r| ≤ π/4: terms to r^27), rounded once to T.
// The table holds 1344 bits of 2/π: enough for every float and double (E ≤ 960); a long double
// of 2^1150 or more (x = m 2^e with e > 1090) is refused by name, as are Inf and NaN (which in a
// constant expression would otherwise stop with "overflow in constant expression" or worse).
// Checked against std::sin / std::cos at run time over arguments from 1e-300 to 1e308
// (tests/test_bad_inputs.cpp), and the table's first limbs are the well-known A2F9836E 4E441529.
inline constexpr unsigned two_over_pi_limbs = 42;
inline constexpr std::uint32_t two_over_pi[two_over_pi_limbs] = {  // 2/π = Σ two_over_pi[k] 2^(−32 (k + 1))
    0xa2f9836e, 0x4e441529, 0xfc2757d1, 0xf534ddc0, 0xdb629599, 0x3c439041, 0xfe5163ab, 0xdebbc561,
    0xb7246e3a, 0x424dd2e0, 0x06492eea, 0x09d1921c, 0xfe1deb1c, 0xb129a73e, 0xe88235f5, 0x2ebb4484,
    0xe99c7026, 0xb45f7e41, 0x3991d639, 0x835339f4, 0x9c845f8b, 0xbdf9283b, 0x1ff897ff, 0xde05980f,
    0xef2f118b, 0x5a0a6d1f, 0x6d367ecf, 0x27cb09b7, 0x4f463f66, 0x9e5fea2d, 0x7527bac7, 0xebe5f17b,
    0x3d0739f7, 0x8a5292ea, 0x6bfb5fb1, 0x1f8d5d08, 0x56033046, 0xfc7b6bab, 0xf0cfbc20, 0x9af4361d,
    0xa9e39161, 0x5ee61b08};
inline constexpr long double pio2_hi = 0xc90fdaa22168c234p-63L, pio2_lo = 0xc4c6628b80dc1cd1p-127L;  // π/2 = hi + lo

// x · 2^k, exactly (powers of two only scale the exponent; no underflow for the values here).
[[nodiscard]] constexpr long double scaled(long double x, int k) {
  for (; k >= 32; k -= 32) x *= 4294967296.0L;
  for (; k <= -32; k += 32) x /= 4294967296.0L;
  for (; k > 0; --k) x *= 2;
  for (; k < 0; ++k) x /= 2;
  return x;
}

// The 32 bits of 2/π from bit i on (bit 1 is the first after the binary point).
[[nodiscard]] constexpr std::uint32_t two_over_pi_bits(int i) {
  const int p = i - 1, limb = p / 32, off = p % 32;
  const std::uint64_t hi = two_over_pi[limb], lo = limb + 1 < int(two_over_pi_limbs) ? two_over_pi[limb + 1] : 0;
  return std::uint32_t(off == 0 ? hi : (hi << off | lo >> (32 - off)));
}

struct reduced_angle {
  long double r;  // |r| ≤ π/4 (a hair more from rounding)
  int quadrant;   // k mod 4
};

// x = k π/2 + r for finite x ≥ 0.
[[nodiscard]] constexpr reduced_angle reduce_half_pi(long double x) {
  if (x <= pio2_hi / 2) return {x, 0};
  // x = m 2^e, 2^63 ≤ m < 2^64
  int e = 0;
  while (x >= 18446744073709551616.0L * 4294967296.0L) x /= 4294967296.0L, e += 32;
  while (x >= 18446744073709551616.0L) x /= 2, ++e;
  while (x < 9223372036854775808.0L) x *= 2, --e;
  const std::uint64_t m = static_cast<std::uint64_t>(x);
  constexpr int width = 256, limbs = width / 32;
  const int first = e - 1 > 1 ? e - 1 : 1;
  rga::expects<rga::precondition::constexpr_angle_needs_magnitude_below_2_pow_1150>(first + width - 1 <=
                                                                                   int(32 * two_over_pi_limbs));
  // p = m · (bits first .. first + width − 1 of 2/π), little-endian 32-bit limbs
  std::uint32_t b[limbs] = {};
  for (int j = 0; j < limbs; ++j) b[limbs - 1 - j] = two_over_pi_bits(first + 32 * j);
  std::uint32_t p[limbs + 2] = {};
  const std::uint64_t mm[2] = {m & 0xffffffffu, m >> 32};
  for (int j = 0; j < 2; ++j) {
    std::uint64_t carry = 0;
    for (int i = 0; i < limbs; ++i) {
      const std::uint64_t t = std::uint64_t(b[i]) * mm[j] + p[i + j] + carry;
      p[i + j] = std::uint32_t(t);
      carry = t >> 32;
    }
    for (int i = limbs + j; carry != 0 && i < limbs + 2; ++i) {
      const std::uint64_t t = std::uint64_t(p[i]) + carry;
      p[i] = std::uint32_t(t);
      carry = t >> 32;
    }
  }
  // x · 2/π (mod 4) = p / 2^f
  const int f = first + width - 1 - e;
  const auto bit = [&](int k) { return k < 32 * (limbs + 2) ? int(p[k / 32] >> (k % 32) & 1u) : 0; };
  int quadrant = bit(f) | bit(f + 1) << 1;
  bool negative = false;
  if (bit(f - 1) != 0) {  // fraction ≥ 1/2: r = (fraction − 1) π/2, k + 1
    negative = true;
    quadrant = (quadrant + 1) & 3;
    // the fraction field's two's complement: 2^f − fraction
    std::uint64_t borrow = 0;
    for (int i = 0; 32 * i < f; ++i) {
      const int top = f - 32 * i;  // bits of limb i inside the field
      const std::uint32_t mask = top >= 32 ? 0xffffffffu : std::uint32_t((1u << top) - 1u);
      const std::uint64_t t = std::uint64_t(0) - (p[i] & mask) - borrow;
      p[i] = std::uint32_t(t) & mask;
      borrow = (t >> 32) != 0 ? 1 : 0;
    }
  }
  int h = f - 1;
  while (h >= 0 && bit(h) == 0) --h;
  if (h < 0) return {0.0L, quadrant};
  // the leading 64 bits of the fraction, from bit h down
  std::uint64_t lead = 0;
  for (int k = h; k > h - 64; --k) lead = lead << 1 | std::uint64_t(k >= 0 ? bit(k) : 0);
  const long double v = scaled(static_cast<long double>(lead), h - 63 - f);
  const long double r = v * pio2_hi + v * pio2_lo;
  return {negative ? -r : r, quadrant};
}

[[nodiscard]] constexpr long double sin_series(long double x) {
  long double term = x, sum = x;
  for (int n = 1; n < 30; ++n) {
    term = -term * x * x / static_cast<long double>((2 * n) * (2 * n + 1));
    const long double next = sum + term;
    if (next == sum) break;
    sum = next;
  }
  return sum;
}
[[nodiscard]] constexpr long double cos_series(long double x) {
  long double term = 1, sum = 1;
  for (int n = 1; n < 30; ++n) {
    term = -term * x * x / static_cast<long double>((2 * n - 1) * (2 * n));
    const long double next = sum + term;
    if (next == sum) break;
    sum = next;
  }
  return sum;
}

// sin (Cosine = false) or cos of x in long double, x finite.
template <bool Cosine>
[[nodiscard]] constexpr long double ce_sin_cos(long double x) {
  const bool negative = x < 0;
  const reduced_angle a = reduce_half_pi(negative ? -x : x);
  const int q = (a.quadrant + (Cosine ? 1 : 0)) & 3;  // cos x = sin(x + π/2)
  long double y = (q & 1) != 0 ? cos_series(a.r) : sin_series(a.r);
  if ((q & 2) != 0) y = -y;
  return negative && !Cosine ? -y : y;
}

// Whether the constexpr sin and cos can reduce a T (a scalar with its own sin and cos and no
// conversion to an integer, e.g. an interval, is only ever given its own at run time).
template <class T>
concept ce_reducible = std::is_floating_point_v<T> || requires(const T& x) { static_cast<long long>(x); };

// Scalars other than float, double and long double (constexpr user types): the plain reduction
// by 2π in T, exact only while |x| is small.
template <class T>
[[nodiscard]] constexpr T reduce_angle(T x) {
  const T two_pi = T(2 * pi_ld);
  if (cabs(x) > T(pi_ld)) {
    const long long k = static_cast<long long>(x / two_pi);
    x = x - T(k) * two_pi;
    if (x > T(pi_ld)) x = x - two_pi;
    if (x < T(-pi_ld)) x = x + two_pi;
  }
  return x;
}

template <class T>
[[nodiscard]] constexpr T ce_sin(T x) {
  if constexpr (std::is_floating_point_v<T>) {
    rga::expects<rga::precondition::constexpr_angle_must_be_finite>(
        !(x != x) && x <= std::numeric_limits<T>::max() && x >= std::numeric_limits<T>::lowest());
    return T(ce_sin_cos<false>(static_cast<long double>(x)));
  } else {
    x = reduce_angle(x);
    T term = x, sum = x;
    for (int n = 1; n < 60; ++n) {
      term = -term * x * x / T((2 * n) * (2 * n + 1));
      const T next = sum + term;
      if (next == sum) break;
      sum = next;
    }
    return sum;
  }
}

template <class T>
[[nodiscard]] constexpr T ce_cos(T x) {
  if constexpr (std::is_floating_point_v<T>) {
    rga::expects<rga::precondition::constexpr_angle_must_be_finite>(
        !(x != x) && x <= std::numeric_limits<T>::max() && x >= std::numeric_limits<T>::lowest());
    return T(ce_sin_cos<true>(static_cast<long double>(x)));
  } else {
    x = reduce_angle(x);
    T term = T(1), sum = T(1);
    for (int n = 1; n < 60; ++n) {
      term = -term * x * x / T((2 * n - 1) * (2 * n));
      const T next = sum + term;
      if (next == sum) break;
      sum = next;
    }
    return sum;
  }
}

// atan for |x| <= 1 by argument halving and the series; atan2 by quadrant.
template <class T>
[[nodiscard]] constexpr T ce_atan_unit(T x) {
  // atan(x) = 2 atan(x / (1 + sqrt(1 + x^2))): two halvings bring |x| below 0.25.
  // (explicit <T> and T(...) throughout: with expression-template scalars, e.g. mpfr_float,
  // x * x is an expression node, not a T)
  x = x / (T(1) + ce_sqrt<T>(T(1) + x * x));
  x = x / (T(1) + ce_sqrt<T>(T(1) + x * x));
  T term = x, sum = x;
  const T x2 = x * x;
  for (int n = 1; n < 200; ++n) {
    term = -term * x2;
    const T next = sum + term / T(2 * n + 1);
    if (next == sum) break;
    sum = next;
  }
  return T(4) * sum;
}

template <class T>
[[nodiscard]] constexpr T ce_atan2(const T& y, const T& x) {
  const T pi = T(pi_ld);
  if (x == T(0) && y == T(0)) return T(0);
  if (cabs(y) < cabs(x) || cabs(y) == cabs(x)) {
    const T a = ce_atan_unit<T>(y / x);
    if (T(0) < x) return a;
    return y < T(0) ? T(a - pi) : T(a + pi);
  }
  const T a = ce_atan_unit<T>(x / y);
  return T(0) < y ? T(pi / T(2) - a) : T(-pi / T(2) - a);
}
}  // namespace detail

// The run-time branch calls the scalar's own function (ADL, or std:: for the built-in types)
// when it has one; a scalar without one (a constexpr-only number type defining + - * / == <) runs
// the constexpr fallback at run time too, so that merely instantiating a function that takes a
// root or a sine asks nothing more of the scalar.
namespace adl {
using std::atan2;
using std::cos;
using std::sin;
using std::sqrt;
template <class T>
concept has_sqrt = requires(const T& x) { sqrt(x); };
template <class T>
concept has_sin = requires(const T& x) { sin(x); };
template <class T>
concept has_cos = requires(const T& x) { cos(x); };
template <class T>
concept has_atan2 = requires(const T& x) { atan2(x, x); };
}  // namespace adl

// What rga's fallbacks need of a scalar beyond + - * ==: < and / (sqrt, atan2), and a conversion
// to an integer for the angle reduction of sin and cos.
namespace detail {
template <class T>
concept fallback_root = requires(const T& x) {
  x < x;
  x / x;
};
template <class T>
concept fallback_angle = fallback_root<T> && ce_reducible<T>;
}  // namespace detail

// A scalar with neither its own function nor what the fallback needs gets one static_assert that
// names the function (not a page of "no match for operator<" from inside the fallback).
// √x: T's own sqrt (argument-dependent or std::), else a constexpr iteration; constexpr.
template <class T>
[[nodiscard]] constexpr T sqrt(const T& x) {
  if constexpr (!adl::has_sqrt<T> && !detail::fallback_root<T>) {
    static_assert(adl::has_sqrt<T>,
                  "rga: this function takes a square root (rga::math::sqrt): the scalar type has no sqrt "
                  "(found by ADL or in std::), nor the < and / that rga's fallback root needs");
    return x;
  } else {
    if constexpr (detail::fallback_root<T>)
      if (RGA_CONSTANT_EVALUATED()) return detail::ce_sqrt(x);
    if constexpr (adl::has_sqrt<T>) {
      using std::sqrt;
      return T(sqrt(x));
    } else {
      return detail::ce_sqrt(x);
    }
  }
}
// sin x (radians): T's own sin (argument-dependent or std::), else a constexpr series.
template <class T>
[[nodiscard]] constexpr T sin(const T& x) {
  if constexpr (!adl::has_sin<T> && !detail::fallback_angle<T>) {
    static_assert(adl::has_sin<T>,
                  "rga: this function takes a sine (rga::math::sin): the scalar type has no sin (found by ADL or "
                  "in std::), nor the < and / and conversion to long long that rga's fallback needs");
    return x;
  } else {
    if constexpr (detail::fallback_angle<T>)
      if (RGA_CONSTANT_EVALUATED()) return detail::ce_sin(x);
    if constexpr (adl::has_sin<T>) {
      using std::sin;
      return T(sin(x));
    } else {
      return detail::ce_sin(x);
    }
  }
}
// cos x (radians): T's own cos (argument-dependent or std::), else a constexpr series.
template <class T>
[[nodiscard]] constexpr T cos(const T& x) {
  if constexpr (!adl::has_cos<T> && !detail::fallback_angle<T>) {
    static_assert(adl::has_cos<T>,
                  "rga: this function takes a cosine (rga::math::cos): the scalar type has no cos (found by ADL "
                  "or in std::), nor the < and / and conversion to long long that rga's fallback needs");
    return x;
  } else {
    if constexpr (detail::fallback_angle<T>)
      if (RGA_CONSTANT_EVALUATED()) return detail::ce_cos(x);
    if constexpr (adl::has_cos<T>) {
      using std::cos;
      return T(cos(x));
    } else {
      return detail::ce_cos(x);
    }
  }
}
// atan2(y, x) in [−π, π]: T's own (argument-dependent or std::), else a constexpr series.
template <class T>
[[nodiscard]] constexpr T atan2(const T& y, const T& x) {
  if constexpr (!adl::has_atan2<T> && !detail::fallback_root<T>) {
    static_assert(adl::has_atan2<T>,
                  "rga: this function takes an arc tangent (rga::math::atan2): the scalar type has no atan2 "
                  "(found by ADL or in std::), nor the < and / that rga's fallback needs");
    return y;
  } else {
    if constexpr (detail::fallback_root<T>)
      if (RGA_CONSTANT_EVALUATED()) return detail::ce_atan2(y, x);
    if constexpr (adl::has_atan2<T>) {
      using std::atan2;
      return T(atan2(y, x));
    } else {
      return detail::ce_atan2(y, x);
    }
  }
}
// A scalar whose comparisons cannot always decide (rga/interval.hpp) supplies abs and max here:
// a specialization with static T abs(const T&) and T max(const T&, const T&).
template <class T>
struct overrides {};

// |x| (a scalar's overrides<T> first: core/math.hpp's customization).
template <class T>
[[nodiscard]] constexpr T abs(const T& x) {
  if constexpr (requires { overrides<T>::abs(x); })
    return overrides<T>::abs(x);
  else
    return detail::cabs(x);
}
// a > b ? a : b (b when either is NaN).
template <class T>
[[nodiscard]] constexpr T max(const T& a, const T& b) {
  if constexpr (requires { overrides<T>::max(a, b); })
    return overrides<T>::max(a, b);
  else
    return a > b ? a : b;
}

// A quiet NaN (0 for a type without one): the documented result of a refused call in a release
// build. epsilon: numeric_limits' (0 for a type without limits, e.g. exact rationals).
template <class T>
[[nodiscard]] constexpr T quiet_nan() {
  if constexpr (std::numeric_limits<T>::has_quiet_NaN)
    return std::numeric_limits<T>::quiet_NaN();
  else
    return T(0);
}
// numeric_limits<T>::epsilon(), 0 for a type without limits (exact types).
template <class T>
[[nodiscard]] constexpr T epsilon() {
  if constexpr (std::numeric_limits<T>::is_specialized)
    return std::numeric_limits<T>::epsilon();
  else
    return T(0);
}
// Whether x is a NaN (x ≠ x): false for every type without one.
template <class T>
[[nodiscard]] constexpr bool isnan(const T& x) {
  return x != x;
}

}  // namespace math
RGA_END_NAMESPACE
