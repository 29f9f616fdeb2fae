// Norms and unitization (API.md): bulk norm sqrt(a•a)·1, weight norm sqrt(a∘a)·antiscalar,
// the geometric norm as a magnitude (bulk + weight), and unitize(a) = a / weight norm.
#pragma once

#include "../core/arithmetic.hpp"
#include "../core/math.hpp"
#include "../core/precondition.hpp"
#include "../core/products.hpp"
#include "../core/scaling.hpp"

namespace rga {

namespace detail {
template <value A>
constexpr auto scalar_coefficient(const A& a) {
  return coefficient<scalar_index<algebra_of<A>>>(a);
}
template <value A>
constexpr auto antiscalar_coefficient(const A& a) {
  return coefficient<antiscalar_index<algebra_of<A>>>(a);
}
template <class Alg, class T>
constexpr auto scalar_value(const T& s) {
  return make_result<Alg, T, shape_t{1} << scalar_index<Alg>>(std::array<T, 1>{s});
}
template <class Alg, class T>
constexpr auto antiscalar_value(const T& s) {
  return make_result<Alg, T, shape_t{1} << antiscalar_index<Alg>>(std::array<T, 1>{s});
}
template <class Alg, class T>
constexpr auto magnitude_value(const T& bulk, const T& weight) {
  return make_result<Alg, T, (shape_t{1} << scalar_index<Alg>) | (shape_t{1} << antiscalar_index<Alg>)>(
      std::array<T, 2>{bulk, weight});
}
}  // namespace detail

// The squared norms as plain scalars (no root). Exact for integers and rationals; for floating
// point they over- and underflow as sums of squares do: right for components of magnitude in
// about [√(min/ε), √(max/16)] (double: 1e-146 .. 3e153, float: 3e-16 .. 4.6e18).
template <value A>
constexpr scalar_of<A> bulk_norm_squared(const A& a) {
  return detail::scalar_coefficient(dot(a, a));
}
template <value A>
constexpr scalar_of<A> weight_norm_squared(const A& a) {
  return detail::antiscalar_coefficient(antidot(a, a));
}

// The norms at every scale (core/scaling.hpp): a scaled sum of squares when the plain one is out
// of its safe range, so the result is right over the whole finite range of the components (∞ only
// when the norm itself exceeds max; NaN in, NaN out).
template <value A>
constexpr auto bulk_norm(const A& a) {
  return detail::scalar_value<algebra_of<A>>(detail::bulk_root(a));
}
template <value A>
constexpr auto weight_norm(const A& a) {
  return detail::antiscalar_value<algebra_of<A>>(detail::weight_root(a));
}
// magnitude{ bulk norm, weight norm }: its value() is the distance of a from the origin for a
// point, line or plane.
template <value A>
constexpr auto geometric_norm(const A& a) {
  return detail::magnitude_value<algebra_of<A>>(detail::bulk_root(a), detail::weight_root(a));
}

// a / ‖a‖○, at every scale (a line of weight 1e-300 or of direction (1e300, 0, 0) is unitized as
// the same line at scale 1). Precondition: a has non-zero weight (not a point at infinity, not
// the horizon). Components that are ±∞ give NaN; NaN in, NaN out.
template <value A>
constexpr auto unitize(const A& a) {
  return detail::unitized_by_weight<precondition::unitize_needs_nonzero_weight>(a);
}

}  // namespace rga
