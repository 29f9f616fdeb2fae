// Motions as 3x3 matrices: to_matrix, to_inverse_matrix, motor_from_matrix, flector_from_matrix of the plane (rga::planar); the derivations are in
// rigid2/motion.hpp's header comment and docs/planar.md.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "../expr/linear_map.hpp"
#include "motion.hpp"

RGA_BEGIN_NAMESPACE namespace planar {

// ---- matrices ----------------------------------------------------------------------------

// The matrix of the point map of X, exact for every X (homogeneous: last row 0 0 ‖X‖○²): for a
// motor the matrix of p ↦ Q ⟇ p ⟇ Q̰, for a flector minus that of p ↦ F ⟇ p ⟇ F̰ (see above). For a
// unit X it is [R t; 0 0 1] with det R = ±1.
// Both are the cells of the fused sandwich's linear map on points (expr/linear_map.hpp).
template <class T>
[[nodiscard]] constexpr matrix3<T> to_matrix(const motor<T>& q) {
  return rga::detail::linear_map_matrix<shape_of<point<T>>>(q);
}
// Minus the matrix of p ↦ F ⟇ p ⟇ F̰.
template <class T>
[[nodiscard]] constexpr matrix3<T> to_matrix(const flector<T>& f) {
  return rga::detail::linear_map_matrix<shape_of<point<T>>, true>(f);
}
// to_matrix(Q̰): for a unit Q the inverse of to_matrix(Q).
template <class T>
[[nodiscard]] constexpr matrix3<T> to_inverse_matrix(const motor<T>& q) {
  return to_matrix(motor<T>(T(-q.x), T(-q.y), T(-q.z), q.w));
}
// to_matrix(F̰): for a unit F the inverse of to_matrix(F).
template <class T>
[[nodiscard]] constexpr matrix3<T> to_inverse_matrix(const flector<T>& f) {
  return to_matrix(flector<T>(f.x, f.y, f.z, T(-f.w)));
}

// The unit motor of a matrix [R t; 0 0 s] with s ≠ 0 and det(R/s) > 8 ε max|R/s|² (R / s a
// rotation, up to rounding; preconditions, NaN in release builds): w ≥ 0. The half angle comes
// from (1 + cos φ, −sin φ) or (sin φ, cos φ − 1), whichever is the longer, so half turns and
// rounding noise are fine. Preconditions: matrix_needs_nonzero_corner,
// motor_from_matrix_needs_positive_determinant.
template <class T>
[[nodiscard]] constexpr motor<T> motor_from_matrix(const matrix3<T>& m) {
  const T s = m[2][2];
  rga::expects<precondition::matrix_needs_nonzero_corner>(!(s == T(0)));
  const T r00 = m[0][0] / s, r01 = m[0][1] / s, r10 = m[1][0] / s, r11 = m[1][1] / s;
  // |det| beyond rounding: a singular 2×2 part has a computed det up to about 2 ε max|r|², so
  // below 8 ε max|r|² is refused (scale-invariant; a rotation has |det| / max|r|² ≥ 1). NaN goes on.
  const T det = (r00 * r11 - r01 * r10);
  const T big = math::max(math::abs(r11), math::max(math::abs(r10), math::max(math::abs(r00), math::abs(r01))));
  const T tol = T(T(8) * math::epsilon<T>() * big * big);
  rga::expects<precondition::motor_from_matrix_needs_positive_determinant>(!(det <= tol));
  if (det <= tol || s == T(0)) {  // refused (release builds)
    const T nan = math::quiet_nan<T>();
    return motor<T>(nan, nan, nan, nan);
  }
  const T c = (r00 + r11) / T(2), sn = (r10 - r01) / T(2);
  T w, z;
  if (c >= T(0)) {
    w = T(1) + c;
    z = -sn;
  } else {
    w = sn;
    z = c - T(1);
  }
  T n = math::sqrt(T(w * w + z * z));
  if (w < T(0)) n = -n;
  w = w / n;
  z = z / n;
  const T t0 = m[0][2] / s, t1 = m[1][2] / s;
  return motor<T>(T((z * t0 + w * t1) / T(2)), T((z * t1 - w * t0) / T(2)), z, w);
}

// The unit flector of a matrix [R t; 0 0 s] with s ≠ 0 and det(R/s) < −8 ε max|R/s|²
// (preconditions matrix_needs_nonzero_corner, flector_from_matrix_needs_negative_determinant;
// a reflection, or a glide reflection): x ≥ 0, or y > 0 when x = 0.
template <class T>
[[nodiscard]] constexpr flector<T> flector_from_matrix(const matrix3<T>& m) {
  const T s = m[2][2];
  rga::expects<precondition::matrix_needs_nonzero_corner>(!(s == T(0)));
  const T r00 = m[0][0] / s, r01 = m[0][1] / s, r10 = m[1][0] / s, r11 = m[1][1] / s;
  // |det| beyond rounding: a singular 2×2 part has a computed det up to about 2 ε max|r|², so
  // below 8 ε max|r|² is refused (scale-invariant; a rotation has |det| / max|r|² ≥ 1). NaN goes on.
  const T det = -(r00 * r11 - r01 * r10);
  const T big = math::max(math::abs(r11), math::max(math::abs(r10), math::max(math::abs(r00), math::abs(r01))));
  const T tol = T(T(8) * math::epsilon<T>() * big * big);
  rga::expects<precondition::flector_from_matrix_needs_negative_determinant>(!(det <= tol));
  if (det <= tol || s == T(0)) {  // refused (release builds)
    const T nan = math::quiet_nan<T>();
    return flector<T>(nan, nan, nan, nan);
  }
  // R = [−cos 2θ, −sin 2θ; −sin 2θ, cos 2θ] for the normal (cos θ, sin θ).
  const T a = (r00 - r11) / T(2), b = (r01 + r10) / T(2);
  T x, y;
  if (a <= T(0)) {
    x = T(1) - a;
    y = -b;
  } else {
    x = -b;
    y = T(1) + a;
  }
  T n = math::sqrt(T(x * x + y * y));
  if (x < T(0) || (x == T(0) && y < T(0))) n = -n;
  x = x / n;
  y = y / n;
  const T h0 = -(m[0][2] / s) / T(2), h1 = (m[1][2] / s) / T(2);
  return flector<T>(x, y, T(x * h0 - y * h1), T(y * h0 + x * h1));
}

}  // namespace planar
RGA_END_NAMESPACE
