// The tolerance of rga's "unit operator" preconditions, per scalar type, and where they are checked.
//
// transform(X, u) by the fast formulas (rigid3/transform.hpp, rigid2/transform.hpp, rigid3/batch.hpp) is
// the sandwich only for a unit X. A unit X built by rga from unit inputs is unit to rounding, and
// composing N of them drifts by about N·eps; a user's X that was never unitized (l ⟇ k for lines
// of weights 2 and 3 has weight 6) is off by far more. The check accepts |‖X‖○² − 1| ≤ tol with
//   tol = 2^−⌊digits/2⌋  (half the significand's bits: float 2.4e-4, double 1.5e-8,
//                         long double 2.3e-10, cpp_bin_float_100 ≈ 1e-50),
// about 2000·eps for float and 7e7·eps for double: room for thousands of float compositions
// between renormalizations (docs/motion.md, "Renormalization"), while an error of tol in the
// weight moves a transformed point by about tol times its distance from the origin. Exact
// scalars (integers, rationals) get tol = 0. Scalars without std::numeric_limits (the counting
// and symbolic scalars) are not checked, so op-count tests count only the formula; rga::interval
// and the derivative scalar have double's limits and are checked (an interval's check is decided
// unless its weight straddles the tolerance).
//
// The check runs in constant evaluation always (a compile error naming the precondition), and at
// run time only where preconditions are checked: with RGA_THROW_ON_PRECONDITION, or without
// NDEBUG. A release build (NDEBUG) does not evaluate it, so the fast paths keep their speed.
#pragma once

#include <limits>
#include <type_traits>

#include "precondition.hpp"

RGA_BEGIN_NAMESPACE namespace detail {

// Scalars whose unit preconditions are checked: those with numeric_limits.
template <class T>
inline constexpr bool unit_checked = std::numeric_limits<T>::is_specialized;

// 2^−⌊digits/2⌋ for inexact scalars, 0 for exact ones.
template <class T>
[[nodiscard]] constexpr T unit_tolerance() {
  using L = std::numeric_limits<T>;
  if constexpr (L::is_exact) {
    return T(0);
  } else {
    T t(1);
    for (int i = 0; i < L::digits / 2; ++i) t = T(t / T(2));
    return t;
  }
}

// Whether run-time code checks preconditions that cost arithmetic (constant evaluation always does).
#if defined(RGA_THROW_ON_PRECONDITION) || !defined(NDEBUG)
inline constexpr bool runtime_unit_checks = true;
#else
inline constexpr bool runtime_unit_checks = false;
#endif

// Whether the unit check of a T-valued operator runs here: T has numeric_limits, and this is
// constant evaluation or a build that checks preconditions. Callers test it before computing
// the norms, so a release build computes nothing.
// (Callers guard it with `if constexpr (unit_checked<T>)`: other scalars may lack `<=`.)
template <class T>
[[nodiscard]] constexpr bool unit_check_active() {
  return unit_checked<T> && (RGA_CONSTANT_EVALUATED() || runtime_unit_checks);
}

// The check of an operator with squared weight norm n2, constraint value c (0 for a motion that
// is one; pass 0 where there is no constraint) and squared bulk size b2: |n2 − 1| ≤ tol and
// c² ≤ tol² (1 + b2), the constraint relative to the bulk's size (a motor that moves far has a
// large bulk, and its constraint rounds in proportion). slack widens tol for inputs that carried
// fewer bits than T has (a motor of subnormal scale, unitized by log and the like). A NaN passes:
// NaN in gives NaN out, as everywhere in rga (docs/reference.md, "Preconditions").
template <class Reason, class T>
constexpr void expects_unit(const T& n2, const T& c, const T& b2, const T& slack = T(0)) {
  const T tol = unit_tolerance<T>() + slack;
  const T d = n2 - T(1);
  rga::expects<Reason>(!(d > tol) && !(-tol > d) && !(c * c > tol * tol * (T(1) + b2)));
}

}  // namespace detail
RGA_END_NAMESPACE
