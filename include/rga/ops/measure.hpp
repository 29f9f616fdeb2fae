// Euclidean distance and angle as homogeneous magnitudes (API.md), written once over shapes.
//
//   distance(a, b) = magnitude{ ‖att(a ∧ b)‖●, ‖a ∧ att(b)‖○ }
//   angle(a, b)    = magnitude{ a ∨ b☆ (signed) when that is scalar-shaped, else ‖a ∨ b☆‖●,
//                               ‖a‖○ ‖b‖○ }
//
// value() of the result is the distance, resp. the cosine. For every pair of finite points,
// lines and planes (non-zero weights) this gives (docs/geometry.md has the derivations):
//
//   distance   point   line   plane
//   point      |q pw − p qw| / |pw qw|, |l_v × p + pw l_m| / |pw||l_v|, |p·g| / |pw||g_n|
//   line       |l_v·k_m + l_m·k_v| / |l_v × k_v| (skew or intersecting); 0 / |l_v·g_n| (crossing)
//   plane      0 / |g_n × h_n| (crossing)
//
// The formula has a zero weight exactly when the two flats are parallel (parallel lines, a line
// parallel to a plane, two parallel planes) and, structurally, for every pair of planes (a ∧ att(b)
// is then a 5-vector: the empty shape). The talk gives its line-line formula for skew lines only;
// rga handles the rest in one generic rule, applied when the formula's weight is zero and both
// operands have non-zero weight:
//   1. if the meet a ∨ b has non-zero weight, a and b cross in a finite flat: the distance is
//      magnitude{0, ‖a ∨ b‖○} (two crossing planes);
//   2. else they are parallel: the formula is applied to the support point of the operand of
//      lower grade (the one whose directions lie in the other's: the line, for a line and a
//      plane) and the other operand: every point of that flat is equally far from the other.
// With an operand of zero weight (a point or line at infinity, the horizon) the formula's result
// is returned as it is: a magnitude of zero weight, i.e. an infinite or undefined distance.
//
//   cos φ      line                          plane
//   line       (l_v·k_v) / |l_v||k_v|, signed  |l_v × g_n| / |l_v||g_n| (unsigned)
//   plane      |g_n × l_v| / |g_n||l_v|        (g_n·h_n) / |g_n||h_n|, signed
//
// For a line and a plane, l ∨ g☆ is identically zero (the empty shape): angle then uses g ∨ l☆, so
// the angle is symmetric in its operands. The line-plane angle is the complement of the angle
// between the line and the plane's normal (cos φ = sin of that angle), as in the talk.
#pragma once

#include <limits>
#include <type_traits>

#include "../core/arithmetic.hpp"
#include "../core/math.hpp"
#include "../core/products.hpp"
#include "interior.hpp"
#include "norm.hpp"
#include "projection.hpp"

RGA_BEGIN_NAMESPACE

namespace detail {
// The highest grade among the blades of a shape (-1 for the empty shape).
template <algebra_descriptor Alg>
[[nodiscard]] constexpr int top_grade(shape_t s) {
  int g = -1;
  for (std::size_t b = 0; b < blade_count<Alg>; ++b)
    if (has_blade(s, b) && grade<Alg>(b) > g) g = grade<Alg>(b);
  return g;
}

// ‖x‖● and ‖x‖○ in the scalar type T: the plain roots of the squares (Scaled = false: the fast
// path, as before) or at every scale (core/scaling.hpp).
template <bool Scaled, class T, value X>
[[nodiscard]] constexpr T bulk_of(const X& x) {
  if constexpr (Scaled)
    return T(bulk_root(x));
  else
    return T(math::sqrt(T(bulk_norm_squared(x))));
}
template <bool Scaled, class T, value X>
[[nodiscard]] constexpr T weight_of(const X& x) {
  if constexpr (Scaled)
    return T(weight_root(x));
  else
    return T(math::sqrt(T(weight_norm_squared(x))));
}

// magnitude{ ‖att(a ∧ b)‖●, ‖a ∧ att(b)‖○ } in the scalar type T.
template <bool Scaled, class T, value A, value B>
[[nodiscard]] constexpr auto distance_formula(const A& a, const B& b) {
  return magnitude_value<algebra_of<A>>(bulk_of<Scaled, T>(attitude(wedge(a, b))),
                                        weight_of<Scaled, T>(wedge(a, attitude(b))));
}

// The numerator of the angle: a ∨ b☆ itself when it is scalar-shaped (signed), else its bulk norm.
template <bool Scaled, class T, value A, value B>
[[nodiscard]] constexpr T angle_numerator(const A& a, const B& b) {
  using Alg = algebra_of<A>;
  const auto c = weight_contraction(a, b);
  constexpr shape_t s = shape_of<decltype(c)>;
  if constexpr (s == (shape_t{1} << scalar_index<Alg>))
    return T(scalar_coefficient(c));
  else
    return bulk_of<Scaled, T>(c);
}

template <bool Scaled, class T, value A, value B>
[[nodiscard]] constexpr auto distance_of(const A& a, const B& b) {
  using Alg = algebra_of<A>;
  const auto m = detail::distance_formula<Scaled, T>(a, b);
  if (!(detail::antiscalar_coefficient(m) == T(0))) return m;
  // Zero weight: an operand at infinity (returned as is), or crossing or parallel flats.
  if (weight_of<Scaled, T>(a) == T(0) || weight_of<Scaled, T>(b) == T(0)) return m;
  const T meet = weight_of<Scaled, T>(antiwedge(a, b));
  if (!(meet == T(0))) return detail::magnitude_value<Alg>(T(0), meet);
  if constexpr (detail::top_grade<Alg>(shape_of<A>) <= detail::top_grade<Alg>(shape_of<B>))
    return detail::distance_formula<Scaled, T>(support(a), b);
  else
    return detail::distance_formula<Scaled, T>(a, support(b));
}

template <bool Scaled, class T, value A, value B>
[[nodiscard]] constexpr auto angle_of(const A& a, const B& b) {
  using Alg = algebra_of<A>;
  const T w = weight_of<Scaled, T>(a) * weight_of<Scaled, T>(b);
  // a ∨ b☆ is identically zero for some pairs (a line and a plane): then b ∨ a☆.
  constexpr bool swap = shape_of<decltype(weight_contraction(a, b))> == 0 &&
                        shape_of<decltype(weight_contraction(b, a))> != 0;
  if constexpr (swap)
    return detail::magnitude_value<Alg>(detail::angle_numerator<Scaled, T>(b, a), w);
  else
    return detail::magnitude_value<Alg>(detail::angle_numerator<Scaled, T>(a, b), w);
}

// A magnitude from the plain formulas is trusted when each part is in the range where no square
// or product before it over- or underflowed (core/scaling.hpp), or is 0 from operands whose
// products cannot underflow (an exact 0, not one lost to underflow). Else the formula is
// evaluated again on the operands times the powers of two 2^−ea, 2^−eb that bring their weights
// into [1, 2) (exact, so the answer does not depend on the operands' scales) with the scaled
// norms, and the magnitude is multiplied back by 2^(ea + eb) when both parts stay finite and
// normal (else it is returned at that scale: the same value()).
template <class T, class M, value A, value B>
[[nodiscard]] constexpr bool magnitude_trusted(const M& m, const A& a, const B& b) {
  const T s = math::abs(T(scalar_coefficient(m))), w = math::abs(T(antiscalar_coefficient(m)));
  if (roots_in_range(s) && roots_in_range(w)) return true;
  if (!((roots_in_range(s) || s == T(0)) && (roots_in_range(w) || w == T(0)))) return false;
  return components_moderate(a) && components_moderate(b);
}
template <class T, class M>
[[nodiscard]] constexpr M rescaled_magnitude(const M& m, long k) {
  const T s0 = T(scalar_coefficient(m)), w0 = T(antiscalar_coefficient(m));
  const T s = times_pow2(s0, k), w = times_pow2(w0, k);
  const auto kept = [](const T& before, const T& after) {  // 0 stays 0, else a normal number
    const T a = math::abs(after);
    return before == T(0) || (a >= T(std::numeric_limits<T>::min()) && a <= T(std::numeric_limits<T>::max()));
  };
  if (kept(s0, s) && kept(w0, w)) return magnitude_value<algebra_of<M>>(s, w);
  return m;
}
template <class T, value A, value B, class F>
[[nodiscard]] constexpr auto at_unit_weights(const A& a, const B& b, F formula) {
  const long ea = weight_exponent(a), eb = weight_exponent(b);
  const auto m = formula(times_pow2_each(a, -ea), times_pow2_each(b, -eb));
  return rescaled_magnitude<T>(m, ea + eb);
}
}  // namespace detail

// The distance at every scale of a and b: distance((1e200, 1e200, 1e200, 1e200), origin) is √3.
template <value A, value B>
[[nodiscard]] constexpr auto distance(const A& a, const B& b) {
  check_same_algebra<A, B>();
  using T = common_scalar_t<scalar_of<A>, scalar_of<B>>;
  if constexpr (detail::scaled_norms<T>) {
    const auto scaled = [](const auto& x, const auto& y) { return detail::distance_of<true, T>(x, y); };
    // In constant evaluation an overflowing square is a compile error, not ∞: the scaled path.
    if (RGA_CONSTANT_EVALUATED()) return detail::at_unit_weights<T>(a, b, scaled);
    const auto m = detail::distance_of<false, T>(a, b);
    if (!detail::magnitude_trusted<T>(m, a, b)) return detail::at_unit_weights<T>(a, b, scaled);
    return m;
  } else {
    return detail::distance_of<false, T>(a, b);
  }
}

// The angle at every scale of a and b (the cosine of lines of weights 1e-300 and 1e300 is that of
// the unit lines).
template <value A, value B>
[[nodiscard]] constexpr auto angle(const A& a, const B& b) {
  check_same_algebra<A, B>();
  using T = common_scalar_t<scalar_of<A>, scalar_of<B>>;
  if constexpr (detail::scaled_norms<T>) {
    const auto scaled = [](const auto& x, const auto& y) { return detail::angle_of<true, T>(x, y); };
    if (RGA_CONSTANT_EVALUATED()) return detail::at_unit_weights<T>(a, b, scaled);
    const auto m = detail::angle_of<false, T>(a, b);
    if (!detail::magnitude_trusted<T>(m, a, b)) return detail::at_unit_weights<T>(a, b, scaled);
    return m;
  } else {
    return detail::angle_of<false, T>(a, b);
  }
}

RGA_END_NAMESPACE
