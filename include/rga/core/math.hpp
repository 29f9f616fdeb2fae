// Scalar functions for any T: ADL first (Boost.Multiprecision's sqrt, sin, ...), std:: for the
// built-in types, and a constexpr series/Newton fallback taken during constant evaluation (so
// rotations, unitize, exp and log can be checked with static_assert) and at run time by a scalar
// that has no such function. sqrt and atan2 compare with < and == only.
#pragma once

#include <cmath>
#include <type_traits>

namespace rga::math {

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

// Reduces to [-pi, pi], then Taylor series to convergence.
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

template <class T>
[[nodiscard]] constexpr T ce_cos(T x) {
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

template <class T>
[[nodiscard]] constexpr T sqrt(const T& x) {
  if (std::is_constant_evaluated()) return detail::ce_sqrt(x);
  if constexpr (adl::has_sqrt<T>) {
    using std::sqrt;
    return T(sqrt(x));
  } else {
    return detail::ce_sqrt(x);
  }
}
template <class T>
[[nodiscard]] constexpr T sin(const T& x) {
  if (std::is_constant_evaluated()) return detail::ce_sin(x);
  if constexpr (adl::has_sin<T>) {
    using std::sin;
    return T(sin(x));
  } else {
    return detail::ce_sin(x);
  }
}
template <class T>
[[nodiscard]] constexpr T cos(const T& x) {
  if (std::is_constant_evaluated()) return detail::ce_cos(x);
  if constexpr (adl::has_cos<T>) {
    using std::cos;
    return T(cos(x));
  } else {
    return detail::ce_cos(x);
  }
}
template <class T>
[[nodiscard]] constexpr T atan2(const T& y, const T& x) {
  if (std::is_constant_evaluated()) return detail::ce_atan2(y, x);
  if constexpr (adl::has_atan2<T>) {
    using std::atan2;
    return T(atan2(y, x));
  } else {
    return detail::ce_atan2(y, x);
  }
}
template <class T>
[[nodiscard]] constexpr T abs(const T& x) {
  return detail::cabs(x);
}

}  // namespace rga::math
