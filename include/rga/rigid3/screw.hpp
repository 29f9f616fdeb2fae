// The screw parameterization of rigid3 motors (API.md, "Isometries"): exp of a line-shaped
// bivector, log, screw_parameters, sqrt, exact interpolation, the talk's linear blend and the
// motor that carries one line onto another. docs/motion.md ("Screws: exp, log, sqrt,
// interpolation") has the same derivations with the conventions and the choices.
//
// ------------------------------------------------------------------------------------------
// Notation (Lengyel's): ⟇ geometric antiproduct, X̰ antireverse, 𝟙 = e1234, 1 the scalar, â a
// unit line (|v̂| = 1, v̂·m̂ = 0), â☆ its weight dual. A motor is Q = (v, vw, m, mw) as in
// rigid3/transform.hpp; for a unit motor |v|² + vw² = 1 and v·m + vw mw = 0.
//
// The generator. From the computed table, 1 ⟇ e41 = e23 (and so on) and 1 ⟇ e23 = 0, so
// 1 ⟇ â = v̂x e23 + v̂y e31 + v̂z e12 = −â☆ and
//   (δ 1 + φ 𝟙) ⟇ â = φ â − δ â☆ = the line-shaped B with Bv = φ v̂, Bm = φ m̂ + δ v̂.
// Conversely every line-shaped B with Bv ≠ 0 is that for exactly one φ > 0, unit line â and δ:
//   φ = |Bv|,  v̂ = Bv / φ,  δ = v̂·Bm,  m̂ = (Bm − δ v̂) / φ.
// (B need not satisfy Bv·Bm = 0: its component along v̂ is the displacement.) A B with Bv = 0 is a
// line at infinity, the generator of a translation.
//
// exp. The table gives B ⟇ B = −(φ² 𝟙 + 2 φδ 1) = −z ⟇ z with the dual number z = φ 𝟙 + δ 1
// (𝟙 the unit, 1 ⟇ 1 = 0), so the series of exp⟇ sums like cos and sin:
//   exp(B) = cos z + (sin z / z) ⟇ B,  cos z = cos φ 𝟙 − δ sin φ 1,
//   sin z / z = (sin φ/φ) 𝟙 + δ (cos φ − sin φ/φ)/φ 1,
// and 1 ⟇ B moves Bv to the moment slots. In components, with s = sin φ, c = cos φ:
//   v = s v̂,  vw = c,  m = (s/φ)(Bm − δ v̂) + δ c v̂,  mw = −δ s
// = â sin φ − â☆ δ cos φ − δ sin φ 1 + 𝟙 cos φ: the talk's formula, motor<T>::screw(â, 2φ, 2δ).
// So exp((θ/2) â − (d/2) â☆) = screw(â, θ, d). Bv = 0 gives 𝟙 + Bm (translation(2 Bm)).
// Nothing is divided by anything small: v̂ = Bv/φ and s/φ are ratios of quantities known to full
// relative precision, and cos φ − sin φ/φ (≈ −φ²/3) never appears on its own; the moment is
// split into Bm − δ v̂ (⊥ v̂, scaled by s/φ) and δ v̂ (scaled by c).
//
// log and screw_parameters read the same numbers back from a unit Q, taken with vw ≥ 0 (−Q is the
// same motion; this is the principal branch, rotation angle θ = 2φ in [0, π]):
//   s = |v|,  φ = atan2(s, vw),  v̂ = v / s,  p = v̂·m,
//   δ = vw p − s mw,   m̂ = (m − p v̂) / s.
// δ: m = s m̂ + δ c v̂ and mw = −δ s give v̂·m = δ c, so vw p − s mw = δ (c² + s²) = δ. The talk
// writes δ = −mw/s, equal by the constraint v·m = −vw mw; but a motor from products is off its
// constraint by rounding, and for a (nearly) pure translation −mw/s is then rounding noise over
// rounding noise, while vw p − s mw divides nothing. The talk's s = √(1 − vw²) loses everything
// near φ = 0 (vw rounds to 1 for φ < 1e-8): rga takes s = |v|, accurate to full relative
// precision, and φ = atan2(s, vw) (not atan(s/vw): right for vw = 0, the half turn, too). The
// talk's l_m = (m + (vw mw / s²) v)/s is (m − p v̂)/s by the constraint; rga's form keeps
// m̂ ⊥ v̂ even for a motor slightly off its constraint. (For a small angle and a real shift the
// axis itself is ill-conditioned: a change ε of m moves it by ε/s. That is the motion's
// geometry, not the formula; log and the moved points are not affected.)
//   log(Q) = φ â − δ â☆:  Bv = φ v̂,  Bm = (φ/s)(m − p v̂) + δ v̂.
// s = 0 (no rotation): log(Q) = (0, m), the half translation; the identity gives the zero line.
//
// sqrt. For a unit Q (𝟙 + Q) ⟇ (𝟙 + Q) = Q ⟇ (Q + Q̰ + 2 𝟙) = Q ⟇ z with the dual number
// z = 2 (1 + vw) 𝟙 + 2 mw 1, which commutes with every motor. So R = (𝟙 + Q) ⟇ z^(−1/2) squares to Q
// exactly, and z^(−1/2) = (𝟙 − mw/(2 + 2vw) 1) / √(2 + 2vw): the talk's general form
//   √Q = (Q + 𝟙)/√(2 + 2 vw) ⟇ (𝟙 − mw/(2 + 2 vw) 1),
// in components (N = √(2 + 2vw), k = mw / N²; (𝟙 + Q) ⟇ 1 moves the weight (v, 1 + vw) to the bulk):
//   v' = v/N,  vw' = (1 + vw)/N,  m' = (m − k v)/N,  mw' = mw/(2N).
// It is valid wherever 1 + vw > 0; with Q taken with vw ≥ 0 (principal root: half the shorter of
// the two rotations, so √(−𝟙) = 𝟙 and a half turn gives a quarter turn about v̂) N ≥ √2, so it is
// valid for every unit motor. The simple form (Q + 𝟙)/‖Q + 𝟙‖○ is the general one when mw = 0,
// i.e. for a pure rotation (δ = 0) or a pure translation (φ = 0); rga uses it exactly then, and
// the general form otherwise (the simple form alone is not constrained for a screw with δ sin φ
// ≠ 0: its square is not Q).
// ------------------------------------------------------------------------------------------
#pragma once

#include <limits>
#include <type_traits>

#include "../core/arithmetic.hpp"
#include "../core/math.hpp"
#include "../core/precondition.hpp"
#include "../core/products.hpp"
#include "motion.hpp"
#include "algebra.hpp"
#include "../core/tolerance.hpp"
#include "../ops/mixed_scalars.hpp"
#include "../ops/norm.hpp"
#include "transform.hpp"

RGA_BEGIN_NAMESPACE

namespace precondition {
struct screw_needs_nonzero_weight {
  static constexpr const char* what =
      "rga::log / sqrt / screw_parameters / interpolate / blend: the motor has zero weight";
};
struct screw_needs_constrained_motor {
  static constexpr const char* what =
      "rga::log / sqrt / screw_parameters / interpolate: the motor is off its constraint (v.m + vw mw != 0 "
      "beyond rounding): constrain it first";
};
struct line_to_line_needs_nonzero_weight {
  static constexpr const char* what = "rga::line_to_line: a line has zero weight (a line at infinity)";
};
struct line_to_line_needs_lines_not_opposite {
  static constexpr const char* what =
      "rga::line_to_line: the lines have opposite directions (antiparallel, or one is the other reversed): "
      "the half motion is not unique";
};
}  // namespace precondition

// What motor<T>::screw takes: the unitized axis, the full angle and the full displacement along
// the axis direction. Canonical form (screw_parameters): angle in [0, π]; for angle 0 (a pure
// translation) the axis runs through the origin along the shift and displacement ≥ 0; the
// identity gives the z axis through the origin (e43) with angle and displacement 0.
template <class T>
struct screw_params {
  line<T> axis{};
  T angle{};
  T displacement{};
};

namespace detail::screw {

// vec3 and its dot, cross, +, −, scalar · (rigid3/transform.hpp), found by ADL.
using motion::vec3;

// |(x, y, z)| scaled by the largest component: no overflow or underflow in the squares.
template <class T>
[[nodiscard]] constexpr T norm3(const vec3<T>& a) {
  const T ax = math::abs(a.x), ay = math::abs(a.y), az = math::abs(a.z);
  const T big = math::max(math::max(ax, ay), az);
  if (big == T(0)) return T(0);
  const T x = a.x / big, y = a.y / big, z = a.z / big;
  return T(big * math::sqrt(T(x * x + y * y + z * z)));
}

// NaN in any component (x != x only for NaN). norm3's comparisons skip a NaN beside zeros, so the
// functions that branch on a zero norm test for it first: NaN in, NaN out.
template <class T>
[[nodiscard]] constexpr bool has_nan(const vec3<T>& a) {
  return a.x != a.x || a.y != a.y || a.z != a.z;
}
template <class T>
[[nodiscard]] constexpr T nan_value() {
  return math::quiet_nan<T>();
}

template <class T>
[[nodiscard]] constexpr vec3<T> divided(const vec3<T>& a, const T& s) {
  return {T(a.x / s), T(a.y / s), T(a.z / s)};
}

// a / ‖a‖○ for a line of any finite scale: divided by its largest direction component first, so
// the squares of the norm neither overflow nor underflow. zero: the direction is 0 (not NaN).
// scaled and norm are the steps: a / big, and its weight norm in [1, √3] (value = scaled / norm).
template <class T>
struct unit_line_result {
  line<T> value;
  bool zero;
  line<T> scaled;
  T norm;
};
template <class T>
[[nodiscard]] constexpr unit_line_result<T> unit_line(const line<T>& a) {
  const vec3<T> v{a.vx, a.vy, a.vz};
  T big = math::max(math::abs(a.vz), math::max(math::abs(a.vx), math::abs(a.vy)));
  if (has_nan(v)) big = nan_value<T>();
  if (big == T(0)) return {a, true, a, T(0)};
  const line<T> b(T(a.vx / big), T(a.vy / big), T(a.vz / big), T(a.mx / big), T(a.my / big), T(a.mz / big));
  const T n = math::sqrt(T(b.vx * b.vx + b.vy * b.vy + b.vz * b.vz));  // in [1, √3]
  return {line<T>(T(b.vx / n), T(b.vy / n), T(b.vz / n), T(b.mx / n), T(b.my / n), T(b.mz / n)), false, b, n};
}

// The parts of Q / ‖Q‖○, negated when its vw is negative (Principal): the representative of the
// motion with vw ≥ 0.
template <bool Principal, class T>
[[nodiscard]] constexpr motion::rigid_parts<T> unit_parts(const motor<T>& q) {
  const T w2 = q.vx * q.vx + q.vy * q.vy + q.vz * q.vz + q.vw * q.vw;
  if constexpr (rga::detail::scaled_norms<T>) {
    if (!rga::detail::squares_in_range(w2)) {  // a weight of extreme scale (core/scaling.hpp)
      motor<T> u = rga::detail::unitized_by_weight<precondition::screw_needs_nonzero_weight>(q);
      if (Principal && u.vw < T(0)) u = motor<T>(-u);
      return motion::parts<T>(u);
    }
  }
  expects<precondition::screw_needs_nonzero_weight>(!(w2 == T(0)));
  T w = math::sqrt(w2);
  if (Principal && q.vw < T(0)) w = -w;
  return {{T(q.vx / w), T(q.vy / w), T(q.vz / w)}, T(q.vw / w), {T(q.mx / w), T(q.my / w), T(q.mz / w)},
          T(q.mw / w)};
}

// unit_parts<Principal>(q) of a motor that must satisfy its constraint (log, sqrt,
// screw_parameters, interpolate): v·m + vw mw = 0 within core/tolerance.hpp's tolerance relative
// to the bulk (checked where preconditions are, as transform's unit check).
template <bool Principal, class T>
[[nodiscard]] constexpr motion::rigid_parts<T> constrained_parts(const motor<T>& q) {
  const motion::rigid_parts<T> u = unit_parts<Principal>(q);
  if constexpr (detail::unit_checked<T>)
    if (detail::unit_check_active<T>()) {
      // A motor of subnormal scale holds fewer bits than T: its constraint rounds in proportion.
      T slack(0);
      if constexpr (std::numeric_limits<T>::has_denorm == std::denorm_present) {
        const T big = rga::detail::max_abs(q);
        if (big > T(0) && big < std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon())
          slack = T(64) * std::numeric_limits<T>::denorm_min() / big;
      }
      detail::expects_unit<precondition::screw_needs_constrained_motor>(
          T(1), T(dot(u.v, u.m) + u.vw * u.mw), T(dot(u.m, u.m) + u.mw * u.mw), slack);
    }
  return u;
}

// The screw of unit parts with s = |v| > 0: φ, v̂, the moment part m − (v̂·m) v̂ = s m̂, δ.
template <class T>
struct screw_numbers {
  T phi, s;
  vec3<T> n, m_perp;
  T delta;
};
template <class T>
[[nodiscard]] constexpr screw_numbers<T> numbers(const motion::rigid_parts<T>& u, const T& s) {
  const vec3<T> n = divided(u.v, s);
  const T p = dot(n, u.m);
  return {math::atan2(s, u.vw), s, n, u.m - p * n, T(u.vw * p - s * u.mw)};
}

// (𝟙 + Q) ⟇ z^(−1/2) for unit parts with 1 + vw > 0: the root R with R ⟇ R = Q, vw' > 0.
template <class T>
[[nodiscard]] constexpr motor<T> root(const motion::rigid_parts<T>& u) {
  const T one_vw = T(T(1) + u.vw);
  if (u.mw == T(0)) {
    // Simple form (pure rotation or translation): (Q + 𝟙) / ‖Q + 𝟙‖○.
    const T n = norm3(vec3<T>{norm3(u.v), one_vw, T(0)});
    return motor<T>(T(u.v.x / n), T(u.v.y / n), T(u.v.z / n), T(one_vw / n), T(u.m.x / n), T(u.m.y / n),
                    T(u.m.z / n), T(0));
  }
  // General form: (Q + 𝟙)/√(2 + 2 vw) ⟇ (𝟙 − mw/(2 + 2 vw) 1).
  const T n2 = T(T(2) * one_vw);
  const T n = math::sqrt(n2);
  const T k = T(u.mw / n2);
  const vec3<T> m = u.m - k * u.v;
  return motor<T>(T(u.v.x / n), T(u.v.y / n), T(u.v.z / n), T(one_vw / n), T(m.x / n), T(m.y / n), T(m.z / n),
                  T(u.mw / T(T(2) * n)));
}

}  // namespace detail::screw

// exp⟇(B) for a line-shaped bivector B = (δ 1 + φ 𝟙) ⟇ â = φ â − δ â☆ (see the top of this file):
// the unit motor â sin φ − â☆ δ cos φ − δ sin φ 1 + 𝟙 cos φ = motor<T>::screw(â, 2φ, 2δ), with
// φ = |Bv|, â = (Bv, Bm − δ v̂)/φ, δ = v̂·Bm. A B at infinity (Bv = 0) gives 𝟙 + Bm, the translation
// by 2 Bm; the zero line gives the identity.
template <class T>
[[nodiscard]] constexpr motor<T> exp(const line<T>& b) {
  using namespace detail::screw;
  const vec3<T> bv{b.vx, b.vy, b.vz}, bm{b.mx, b.my, b.mz};
  const T phi = norm3(bv);
  if (phi == T(0) && !has_nan(bv)) return motor<T>(T(0), T(0), T(0), T(1), b.mx, b.my, b.mz, T(0));
  if (phi == T(0)) return motor<T>(nan_value<T>(), T(0), T(0), nan_value<T>(), b.mx, b.my, b.mz, T(0));
  const vec3<T> n = divided(bv, phi);
  const T delta = dot(n, bm);
  const T s = math::sin(phi), c = math::cos(phi);
  const T sinc = T(s / phi);
  const vec3<T> v = s * n;
  const vec3<T> m = sinc * (bm - delta * n) + T(delta * c) * n;
  return motor<T>(v.x, v.y, v.z, c, m.x, m.y, m.z, T(-(delta * s)));
}

namespace detail::screw {
// log of unit parts (log below; interpolate, whose inputs were checked already).
template <class T>
[[nodiscard]] constexpr line<T> log_of_parts(const motion::rigid_parts<T>& u) {
  const T s = norm3(u.v);
  if (s == T(0)) {
    // A translation: mw is not read, so a NaN there must be passed on by hand (NaN in, NaN out).
    if (u.mw != u.mw || has_nan(u.v)) return line<T>(nan_value<T>(), T(0), T(0), u.m.x, u.m.y, u.m.z);
    return line<T>(T(0), T(0), T(0), u.m.x, u.m.y, u.m.z);
  }
  const auto k = numbers(u, s);
  const vec3<T> bv = k.phi * k.n;
  const vec3<T> bm = T(k.phi / s) * k.m_perp + k.delta * k.n;
  return line<T>(bv.x, bv.y, bv.z, bm.x, bm.y, bm.z);
}
}  // namespace detail::screw

// The principal logarithm: the line-shaped B = φ â − δ â☆ with exp(B) = ±Q / ‖Q‖○ (+ when vw ≥ 0:
// −Q is the same motion) and φ in [0, π/2], i.e. rotation angle 2φ in [0, π]; the identity gives
// the zero line, a translation by t the line at infinity t/2. For a half turn (vw = 0) the sign of
// Q decides the axis direction, and exp(log(Q)) = Q. Preconditions: Q has non-zero weight
// (screw_needs_nonzero_weight), and satisfies its constraint (as every product of constructors
// does; screw_needs_constrained_motor).
template <class T>
[[nodiscard]] constexpr line<T> log(const motor<T>& q) {
  return detail::screw::log_of_parts(detail::screw::constrained_parts<true>(q));
}

// {axis, angle, displacement} with motor<T>::screw(axis, angle, displacement) = ±Q / ‖Q‖○ (+ when
// vw ≥ 0), in the canonical form of screw_params: angle = 2φ in [0, π], axis = (v̂, m̂) unitized,
// displacement = 2δ signed along v̂. Preconditions: Q has non-zero weight
// (screw_needs_nonzero_weight) and satisfies its constraint (screw_needs_constrained_motor).
template <class T>
[[nodiscard]] constexpr screw_params<T> screw_parameters(const motor<T>& q) {
  using namespace detail::screw;
  const auto u = constrained_parts<true>(q);
  const T s = norm3(u.v);
  if (s == T(0)) {
    if (has_nan(u.v) || has_nan(u.m) || u.mw != u.mw)
      return {line<T>(nan_value<T>(), T(0), T(0), T(0), T(0), T(0)), nan_value<T>(), nan_value<T>()};
    const T t = norm3(u.m);
    if (t == T(0)) return {line<T>(T(0), T(0), T(1), T(0), T(0), T(0)), T(0), T(0)};
    const vec3<T> d = divided(u.m, t);
    return {line<T>(d.x, d.y, d.z, T(0), T(0), T(0)), T(0), T(T(2) * t)};
  }
  const auto k = numbers(u, s);
  const vec3<T> mh = divided(k.m_perp, s);
  return {line<T>(k.n.x, k.n.y, k.n.z, mh.x, mh.y, mh.z), T(T(2) * k.phi), T(T(2) * k.delta)};
}

// The principal square root: half the motion of Q (of the shorter of its two rotations), as the
// unit motor R with vw ≥ 0 and R ⟇ R = ±Q / ‖Q‖○ (+ when Q's vw ≥ 0). The simple form (Q + 𝟙) /
// ‖Q + 𝟙‖○ when mw = 0 (pure rotations and translations), the talk's general form otherwise (see
// the top of this file). √𝟙 = √(−𝟙) = 𝟙; a half turn gives the quarter turn about its v.
// Preconditions: Q has non-zero weight (screw_needs_nonzero_weight) and satisfies its constraint
// (screw_needs_constrained_motor).
template <class T>
[[nodiscard]] constexpr motor<T> sqrt(const motor<T>& q) {
  return detail::screw::root(detail::screw::constrained_parts<true>(q));
}

// Exact screw interpolation: Q(t) = exp(t log(Q0)) ⟇ Q1 with Q0 = Q2 ⟇ Q̰1 (Q1, Q2 unitized first):
// exp(t B) = exp(t (δ 1 + φ 𝟙) ⟇ â) is the talk's screw by t times Q0's screw parameters, at
// constant speed about Q0's fixed axis, the short way (log takes Q0 with vw ≥ 0, so Q and −Q
// interpolate as constants). Q(0) = Q1, Q(1) = ±Q2 (+ unless Q2 is on the far side of Q1, i.e.
// v1·v2 + vw1 vw2 < 0). Preconditions: Q1 and Q2 have non-zero weight (screw_needs_nonzero_weight)
// and satisfy their constraints (screw_needs_constrained_motor).
template <class T>
[[nodiscard]] constexpr motor<T> interpolate(const motor<T>& q1, const motor<T>& q2, std::type_identity_t<T> t) {
  using namespace detail::screw;
  const auto a = constrained_parts<false>(q1), b = constrained_parts<false>(q2);
  const motor<T> qa(a.v.x, a.v.y, a.v.z, a.vw, a.m.x, a.m.y, a.m.z, a.mw);
  const motor<T> qb(b.v.x, b.v.y, b.v.z, b.vw, b.m.x, b.m.y, b.m.z, b.mw);
  // Q2 ⟇ Q̰1 of two checked motors is constrained to their rounding: its log is not checked again.
  const line<T> l = log_of_parts(unit_parts<true>(motor<T>(geometric_antiproduct(qb, antireverse(qa)))));
  return motor<T>(geometric_antiproduct(exp(line<T>(t * l)), qa));
}

// The talk's approximate interpolation: ((1 − t) Q1 + t Q2) unitized and constrained
// (constrain(), rigid3/transform.hpp), with Q1, Q2 unitized first and Q2 negated when
// v1·v2 + vw1 vw2 < 0 (the short way, as interpolate: blend(Q, −Q, t) = Q, and blend agrees with
// interpolate at t = 0 and t = 1, sign included). Precondition: non-zero weights
// (screw_needs_nonzero_weight), and for t outside [0, 1] a non-zero weight of the blend
// (constrain_needs_nonzero_weight).
template <class T>
[[nodiscard]] constexpr motor<T> blend(const motor<T>& q1, const motor<T>& q2, std::type_identity_t<T> t) {
  using namespace detail::screw;
  const auto a = unit_parts<false>(q1), b = unit_parts<false>(q2);
  const T side = dot(a.v, b.v) + a.vw * b.vw;
  const T wb = side < T(0) ? T(-t) : t, wa = T(T(1) - t);
  const vec3<T> v = wa * a.v + wb * b.v, m = wa * a.m + wb * b.m;
  return constrain(motor<T>(v.x, v.y, v.z, T(wa * a.vw + wb * b.vw), m.x, m.y, m.z, T(wa * a.mw + wb * b.mw)));
}

// The unit motor that carries the line k onto the line l, orientation included: transform(R, k̂) = l̂.
// It is the square root of Q = l̂ ⟇ k̰̂ = −(l̂ ⟇ k̂) (the talk's l ⟇ k, the same motion: the half turn
// about k, then about l, i.e. the screw about their common perpendicular through twice their angle
// α and twice their distance) that has vw ≥ 0 and squares to it exactly: (𝟙 + Q) ⟇ z^(−1/2) as in
// sqrt, with 1 + vw = 1 + cos α > 0. For α ≤ π/2 it is sqrt(l ⟇ k); for α > π/2 the principal root
// would carry k onto l reversed, and this one turns through α > π/2. Intersecting lines give a
// rotation about the normal through the crossing point, parallel lines a translation, equal lines
// the identity.
//
// 𝟙 + Q is not formed as 𝟙 + (l̂ ⟇ k̰̂): for nearly opposite lines 1 + vw = 1 + cos α cancels
// (at α = π − 1e-6, 5e-13 from two numbers of size 1, so rounding leaves 2e-4 of it in double and
// nothing in float). Since k̂ ⟇ k̰̂ = 𝟙 for a unit line (v·m = 0), 𝟙 + Q = (l̂ + k̂) ⟇ k̰̂: the
// bisector's sum l̂ + k̂, whose small direction 2 cos(α/2) is a difference of rounded unit
// components (no cancellation against 1), times k̰̂. Its weight norm is |v̂_k + v̂_l| = √(2 + 2 vw),
// so R = (𝟙 + Q)/N ⟇ (𝟙 − mw/N² 1) with N that norm, as in sqrt's general form.
//
// Only the weight scalar 1 + cos α needs the bisector. k̂ ⟇ k̰̂ = |v̂|² 𝟙 + (a multiple of v̂·m̂) 1
// has no vector parts for any k̂, so the vector parts of 𝟙 + Q are exactly those of l̂ ⟇ k̰̂, and
// its bulk scalar is l̂ ⟇ k̰̂'s plus k̂ ⟇ k̰̂'s (v̂·m̂: zero for an exact line, rounding noise for a
// rounded one). Those are taken from the lines as scaled by their largest direction components,
// divided once by both norms (the product is bilinear): the sum of the moments m̂_k + m̂_l rounded
// terms of the size of the lines' distances from the origin, which cancel in the result's moment
// when the common perpendicular passes near the origin, and the unit lines' moments carry two
// roundings each. (Same values in exact arithmetic; double's worst error over the accuracy corpus
// went from 23.5 to 9.8 ulps on regular inputs and from 31 to 9.1 on nearly parallel lines.)
//
// Preconditions: both lines have non-zero weight (at any scale: each is divided by its largest
// direction component before its norm is taken), and their directions are not opposite: the
// unit directions carry up to 3 roundings each (≤ 1.5 ε in the sum's length), so a sum shorter
// than 4 ε may be an exact zero, with no rotation axis; that is refused. NaN in, NaN out.
namespace detail::screw {
template <class T>
[[nodiscard]] constexpr motor<T> line_to_line(const line<T>& k, const line<T>& l) {
  const auto kh = unit_line(k), lh = unit_line(l);
  expects<precondition::line_to_line_needs_nonzero_weight>(!(kh.zero || lh.zero));
  // the bisector's direction v̂_k + v̂_l (its moment is not needed: see above)
  const line<T> h(kh.value.vx + lh.value.vx, kh.value.vy + lh.value.vy, kh.value.vz + lh.value.vz, T(0), T(0), T(0));
  const T sum = norm3(vec3<T>{h.vx, h.vy, h.vz});  // 2 cos(α/2)
  const bool opposite = sum <= T(T(4) * math::epsilon<T>());
  expects<precondition::line_to_line_needs_lines_not_opposite>(!opposite);
  if (kh.zero || lh.zero || opposite)  // refused (release builds)
    return motor<T>(nan_value<T>(), T(0), T(0), nan_value<T>(), T(0), T(0), T(0), T(0));
  // 𝟙 + Q = l̂ ⟇ k̰̂ + k̂ ⟇ k̰̂: the vector parts and l̂'s part of mw from the scaled lines (bilinear:
  // divided once by both norms), k̂'s part of mw (its v̂·m̂, ~0) by k's norm squared, and the weight
  // scalar 1 + cos α from the bisector's direction
  const motor<T> q = geometric_antiproduct(lh.scaled, antireverse(kh.scaled));
  const motor<T> kk = geometric_antiproduct(kh.scaled, antireverse(kh.scaled));
  const motor<T> w = geometric_antiproduct(h, antireverse(kh.value));
  const T d = T(kh.norm * lh.norm);
  const motor<T> p(T(q.vx / d), T(q.vy / d), T(q.vz / d), w.vw, T(q.mx / d), T(q.my / d), T(q.mz / d),
                   T(T(q.mw / d) + T(kk.mw / kh.norm / kh.norm)));
  const T n = norm3(vec3<T>{norm3(vec3<T>{p.vx, p.vy, p.vz}), p.vw, T(0)});
  const T c = T(p.mw / n / n);
  return motor<T>(T(p.vx / n), T(p.vy / n), T(p.vz / n), T(p.vw / n), T((p.mx - c * p.vx) / n),
                  T((p.my - c * p.vy) / n), T((p.mz - c * p.vz) / n), T(p.mw / T(T(2) * n)));
}
}  // namespace detail::screw

// The unit motor taking line k to line l. Preconditions (above): non-zero weights
// (line_to_line_needs_nonzero_weight), directions not opposite within 4 ε
// (line_to_line_needs_lines_not_opposite; release: NaN).
template <class T>
[[nodiscard]] constexpr motor<T> line_to_line(const line<T>& k, const line<T>& l) {
  if constexpr (!std::is_same_v<detail::line_to_line_scalar<T>, T>) {
    // float in double: the unit directions' roundings (≈ ε/2 each) would otherwise be all that is
    // left of a bisector sum of size 2 cos(α/2), e.g. 6 % of it for lines π − 1e-6 apart; the
    // float inputs are exact in double, so the result is the float geometry's, rounded once
    using W = detail::line_to_line_scalar<T>;
    const auto wide = [](const line<T>& a) { return line<W>(W(a.vx), W(a.vy), W(a.vz), W(a.mx), W(a.my), W(a.mz)); };
    const motor<W> r = detail::screw::line_to_line(wide(k), wide(l));
    return motor<T>(T(r.vx), T(r.vy), T(r.vz), T(r.vw), T(r.mx), T(r.my), T(r.mz), T(r.mw));
  } else {
    return detail::screw::line_to_line(k, l);
  }
}

// Mixed scalars (interpolate, blend, line_to_line of a float and a double value): ops/mixed_scalars.hpp.

RGA_END_NAMESPACE
