// Rigid motions of the plane (rga::planar): the constructors declared in types.hpp, motors from
// geometry, transform by 2×3 formulas, 3×3 matrices, exp/log, sqrt, interpolation.
//
// Every formula here was produced by the engine (the fused sandwich and the antiproduct run on
// rga::symbolic scalars) and is checked against the engine and against elementary geometry in
// tests/test_planar*.cpp; docs/planar.md has the derivations. Notation: ⟇ geometric antiproduct,
// X̰ antireverse (negates 1, e1, e2, e3 in 2D), 𝟙 = e123.
//
// ------------------------------------------------------------------------------------------
// A motor Q = x e1 + y e2 + z e3 + w e123. The sandwich Q ⟇ p ⟇ Q̰ of a point p = (px, py, pw) is
//   [ w²−z²   2wz     2(xz − wy) ] [px]
//   [ −2wz    w²−z²   2(yz + wx) ] [py]
//   [ 0       0       w²+z²      ] [pw]
// a rotation through φ with cos φ = (w² − z²)/(w² + z²), sin φ = −2wz/(w² + z²), then a shift.
// So the counterclockwise rotation through φ about the unit point c is 𝟙 cos(φ/2) − c sin(φ/2)
// and the translation by (tx, ty) is (ty/2) e1 − (tx/2) e2 + 𝟙. (Lengyel's 2D pages write the
// rotation c sin(φ/2) + 𝟙 cos(φ/2) with 𝟙 = e321 = −e123: the same motion, as −Q moves as Q.)
// Q ⟇ Q̰ = (z² + w²) 𝟙 exactly, so a motor is unit when z² + w² = 1; there is no further
// constraint in 2D.
//
// A flector F = x e23 + y e31 + z e12 + w 1. Its sandwich of a point is
//   [ x²−y²   2xy     2(xz + wy) ]
//   [ 2xy     y²−x²   2(yz − wx) ]
//   [ 0       0       −(x²+y²)   ]
// i.e. minus the matrix of the reflection in the line (x, y, z) followed by the shift −2w (y, −x)
// / (x²+y²) along it: the sandwich of a flector reverses orientation, and in 2D that makes the
// weight of a point negative (the same point, homogeneously; read points as (x/w, y/w), and note
// that unitize keeps the sign). Lines come back as the oriented images, F(p ∧ q) = F(p) ∧ F(q):
// the two signs cancel, so a line's direction maps as a vector does (in one rule, as in 3D: the
// sandwich is (−1)^(antigrade + 1) times the exomorphism of the point map). to_matrix(F) is the matrix
// of the point map itself (last row 0 0 x²+y²), so sandwich(F, p) = −to_matrix(F) p.
//
// transform(X, u) for a unit X: the sandwich written as the 2×3 matrix above with the unit weight
// folded in (w² − z² = 1 − 2z², third row (0, 0, 1) resp. (0, 0, −1)):
//   conversion of a motor: w2 = 2w, z2 = 2z; a = 1 − z z2, b = w2 z, tx = x z2 − y w2,
//     ty = y z2 + x w2                                            6 multiplies, 5 adds
//   on a point: (a px + b py + tx pw, a py − b px + ty pw, pw)    6 multiplies, 4 adds
//   on a line (n, d): n' = (a nx + b ny, a ny − b nx), d' = d − n'·(tx, ty)
//                                                                6 multiplies, 4 adds
//   flector: a = x x2 − 1, b = x2 y, tx = x2 z + y2 w, ty = y2 z − x2 w (6 mul, 5 adds);
//   on a point (a px + b py + tx pw, b px − a py + ty pw, −pw)    6 mul, 4 adds, 1 negation
//   on a line n' = (a nx + b ny, b nx − a ny), d' = n'·(tx, ty) − d   6 mul, 4 adds
// make_transform_operator(X) keeps the converted form, to apply one X to many points.
// ------------------------------------------------------------------------------------------
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "../core/arithmetic.hpp"
#include "../core/math.hpp"
#include "../core/precondition.hpp"
#include "../core/products.hpp"
#include "../core/tolerance.hpp"
#include "../expr/linear_map.hpp"
#include "../expr/sandwich.hpp"
#include "../ops/transform.hpp"
#include "../ops/mixed_scalars.hpp"
#include "../ops/norm.hpp"
#include "algebra.hpp"

RGA_BEGIN_NAMESPACE namespace planar {

namespace precondition {
struct rotation_needs_finite_center {
  static constexpr const char* what =
      "rga::planar::motor::rotation: the center has zero weight (a point at infinity)";
};
struct reflection_needs_nonzero_weight {
  static constexpr const char* what =
      "rga::planar::flector::reflection / transflection: the mirror has zero weight (the horizon)";
};
struct line_to_line_needs_lines_not_opposite {
  static constexpr const char* what =
      "rga::planar::line_to_line: the lines are antiparallel (or a line at infinity): the half motion "
      "is not unique";
};
struct transform_needs_unit_operator {
  static constexpr const char* what =
      "rga::planar::transform / make_transform_operator: the motor or flector is not unit (z^2 + w^2 resp. "
      "x^2 + y^2 is not 1): unitize it first";
};
struct matrix_needs_nonzero_corner {
  static constexpr const char* what = "rga::planar::motor_from_matrix / flector_from_matrix: m[2][2] is zero";
};
struct motor_from_matrix_needs_positive_determinant {
  static constexpr const char* what =
      "rga::planar::motor_from_matrix: the 2x2 part has a determinant <= 0 (a reflection: use "
      "flector_from_matrix)";
};
struct flector_from_matrix_needs_negative_determinant {
  static constexpr const char* what =
      "rga::planar::flector_from_matrix: the 2x2 part has a determinant >= 0 (a proper motion: use "
      "motor_from_matrix)";
};
}  // namespace precondition

// m[row][col], acting on column points (x, y, w).
template <class T>
using matrix3 = std::array<std::array<T, 3>, 3>;

namespace detail {
// x / ‖x‖○ with a named precondition.
template <class Reason, value X>
[[nodiscard]] constexpr auto unitized(const X& x) {
  return rga::detail::unitized_by_weight<Reason>(x);  // at every scale (core/scaling.hpp)
}
}  // namespace detail

// ---- constructors ------------------------------------------------------------------------

// 𝟙 cos(φ/2) − ĉ sin(φ/2), ĉ = c / c_w: the counterclockwise rotation through angle about c.
// Any center of non-zero weight is accepted (of either sign: ĉ divides by c_w, not |c_w|;
// precondition rotation_needs_finite_center).
template <class T>
constexpr motor<T> motor<T>::rotation(const point<T>& center, T angle) {
  rga::expects<precondition::rotation_needs_finite_center>(!(center.w == T(0)));
  const T phi = angle / T(2);
  const T s = math::sin(phi), c = math::cos(phi);
  const T k = s / center.w;
  if constexpr (rga::detail::scaled_norms<T>) {
    // A center of extreme weight (|c_w| below about sin(φ/2)/max, or so large that k is lost to
    // underflow): divide the coordinates first, x/c_w and y/c_w being the center itself.
    const T ak = math::abs(k);
    if (!(ak <= std::numeric_limits<T>::max()) || (ak < std::numeric_limits<T>::min() && !(s == T(0))))
      return motor<T>(T(-(s * T(center.x / center.w))), T(-(s * T(center.y / center.w))), T(-s), c);
  }
  return motor<T>(T(-(k * center.x)), T(-(k * center.y)), T(-s), c);
}

// (y/2) e1 − (x/2) e2 + 𝟙: moves every point by (x, y).
template <class T>
constexpr motor<T> motor<T>::translation(T x, T y) {
  return motor<T>(T(y / T(2)), T(-(x / T(2))), T(0), T(1));
}

// m̂: the reflection in the line m (any line of non-zero weight, reflection_needs_nonzero_weight;
// unitized here).
template <class T>
constexpr flector<T> flector<T>::reflection(const line<T>& mirror) {
  const line<T> g = detail::unitized<precondition::reflection_needs_nonzero_weight>(mirror);
  return flector<T>(g.x, g.y, g.z, T(0));
}

// m̂ − (distance/2) 1: the reflection in m and the shift by distance along m's direction (y, −x)
// (a glide reflection; the two parts commute). Precondition: reflection_needs_nonzero_weight.
template <class T>
constexpr flector<T> flector<T>::transflection(const line<T>& mirror, T distance) {
  const line<T> g = detail::unitized<precondition::reflection_needs_nonzero_weight>(mirror);
  return flector<T>(g.x, g.y, g.z, T(-(distance / T(2))));
}

// Motors from geometry: the plain products (not unitized; unit operands give a unit motor).
//
// l ⟇ k: the reflection in k, then in l. For lines crossing at the angle α from k's normal to
// l's, the counterclockwise rotation through 2α about k ∨ l; for parallel lines the translation by
// twice their distance, across them from k to l.
template <class A, class B>
[[nodiscard]] constexpr motor<common_scalar_t<A, B>> motor_from_lines(const line<A>& l, const line<B>& k) {
  return geometric_antiproduct(l, k);
}

// q ⟇ p: a unit point is the half turn about itself (rotation(p, π) = −p̂), so this is the half
// turn about p, then about q: the translation by 2 (q − p) for unit points (its e123 coefficient
// is −q_w p_w; −Q moves as Q does).
template <class A, class B>
[[nodiscard]] constexpr motor<common_scalar_t<A, B>> motor_from_points(const point<A>& q, const point<B>& p) {
  return geometric_antiproduct(q, p);
}

// The unit motor that carries the oriented line k onto the oriented line l: the rotation about
// k ∨ l through the angle from k's normal to l's (a translation across them for parallel lines),
// 𝟙 + l̂ ⟇ k̂ unitized (the half of l̂ ⟇ k̂ that keeps orientations). Formed as (l̂ + k̂) ⟇ k̂, equal
// since k̂ ⟇ k̂ = 𝟙 for a unit line: for nearly opposite lines 𝟙 + l̂ ⟇ k̂ would cancel 1 + cos α,
// while the bisector sum l̂ + k̂ only subtracts rounded unit components (3D's line_to_line, top of
// its comment). Only that weight scalar 1 + cos α needs the bisector: k̂ ⟇ k̂ = |n̂|² 𝟙 has no
// point part (each of its components is a product minus the same product, 0 in floating point
// too), so the point part (x, y, z) of 𝟙 + l̂ ⟇ k̂ is exactly l̂ ⟇ k̂'s, taken from the lines as
// scaled by their largest normal components and divided once by both norms (the product is
// bilinear). The sum l̂ + k̂ rounded the lines' offsets (of the size of their distances from the
// origin) and the unit lines carried two roundings each: for far lines those terms cancel in x
// and y (tests/test_bad_inputs.cpp). Each line is divided by its largest normal component before
// its norm is taken (any finite scale). Precondition: l is not k reversed nor antiparallel to it (then every half
// turn about a point midway carries k onto l): a normal sum shorter than 4 ε, which rounding
// cannot tell from zero, is refused (NaN in release builds). NaN in, NaN out.
namespace detail {
template <class T>
[[nodiscard]] constexpr motor<T> line_to_line(const line<T>& k, const line<T>& l) {
  struct scaled {
    line<T> unit, big;  // a / ‖a‖○, and a divided by its largest normal component
    T norm;             // big's weight norm, in [1, √2]
  };
  const auto unit = [](const line<T>& a) {
    const T big = math::max(math::abs(a.x), math::abs(a.y));
    const bool nan = a.x != a.x || a.y != a.y;
    rga::expects<precondition::reflection_needs_nonzero_weight>(!(big == T(0)) || nan);
    const T d = nan ? math::quiet_nan<T>() : big;
    const line<T> b(T(a.x / d), T(a.y / d), T(a.z / d));
    const T n = math::sqrt(T(b.x * b.x + b.y * b.y));
    return scaled{line<T>(T(b.x / n), T(b.y / n), T(b.z / n)), b, n};
  };
  const scaled kh = unit(k), lh = unit(l);
  // the bisector's normal n̂_k + n̂_l (its offset is not needed: see above)
  const line<T> h(T(kh.unit.x + lh.unit.x), T(kh.unit.y + lh.unit.y), T(0));
  const T sum = math::sqrt(T(h.x * h.x + h.y * h.y));  // 2 cos(α/2) ≤ 2: no overflow
  const bool opposite = sum <= T(T(4) * math::epsilon<T>());
  rga::expects<precondition::line_to_line_needs_lines_not_opposite>(!opposite);
  if (opposite) return motor<T>(math::quiet_nan<T>(), math::quiet_nan<T>(), math::quiet_nan<T>(), math::quiet_nan<T>());
  // 𝟙 + Q: the point part from l ⟇ k of the scaled lines over both norms, the weight scalar
  // 1 + cos α = h · n̂_k from the bisector
  const motor<T> q(geometric_antiproduct(lh.big, kh.big));
  const motor<T> w(geometric_antiproduct(h, kh.unit));
  const T d = T(kh.norm * lh.norm);
  const motor<T> p(T(q.x / d), T(q.y / d), T(q.z / d), w.w);
  return detail::unitized<precondition::line_to_line_needs_lines_not_opposite>(p);
}
}  // namespace detail
// The unit motor taking line k to line l. Preconditions (above): reflection_needs_nonzero_weight,
// line_to_line_needs_lines_not_opposite (release: NaN).
template <class T>
[[nodiscard]] constexpr motor<T> line_to_line(const line<T>& k, const line<T>& l) {
  if constexpr (!std::is_same_v<rga::detail::line_to_line_scalar<T>, T>) {
    // float in double, as 3D's: the float inputs are exact there, the result is rounded once
    using W = rga::detail::line_to_line_scalar<T>;
    const motor<W> r = detail::line_to_line(line<W>(W(k.x), W(k.y), W(k.z)), line<W>(W(l.x), W(l.y), W(l.z)));
    return motor<T>(T(r.x), T(r.y), T(r.z), T(r.w));
  } else {
    return detail::line_to_line(k, l);
  }
}

// The motions' operations are in transform.hpp, matrix.hpp and screw.hpp (as in rigid3/).

}  // namespace planar
RGA_END_NAMESPACE
