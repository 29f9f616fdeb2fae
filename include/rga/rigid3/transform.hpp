// Applying motions: transform(X, u) for a unit motor or flector X on points, lines, planes,
// motors and flectors by hand-derived formulas; constrain(X). Lean on purpose (no expr/): the
// sandwich for every other operator or operand and inverse(X) are ops/transform.hpp's (in
// rga.hpp), so a TU that only moves points by motors does not parse the tracer.
//
// transform(X, u) equals the sandwich X ⟇ u ⟇ X̰ (API.md) for every unit X: weight norm
// ‖X‖○ = 1 and the geometric constraint of X (below) — as the constructors of rigid3/motion.hpp,
// composition and constrain() deliver. The point and plane formulas need only ‖X‖○ = 1; the
// line (and motor) formulas also use the constraint, as the talk's do.
//
// ------------------------------------------------------------------------------------------
// Derivation (every product read off the computed ⟇ table; tests/test_motion.cpp checks each
// formula against the sandwich on random unit motors and flectors).
//
// A motor Q = vx e41 + vy e42 + vz e43 + vw 𝟙 + mx e23 + my e31 + mz e12 + mw 1, written v, vw,
// m, mw. Its weight W = v + vw 𝟙 multiplies like a quaternion (e41 ⟇ e42 = e43, e41 ⟇ e41 = −𝟙,
// 𝟙 the unit), bulk times bulk vanishes (e23 ⟇ e31 = e23 ⟇ 1 = 1 ⟇ 1 = 0), and
//   Q ⟇ Q̰ = (|v|² + vw²) 𝟙 + 2 (v·m + vw mw) 1,
// so a unit motor has |v|² + vw² = 1 and the constraint v·m + vw mw = 0.
//
// Point p = (p, pw). Expanding Q ⟇ p ⟇ Q̰ term by term gives, for any Q,
//   p'  = (vw² − |v|²) p + 2 (v·p) v + 2 vw v×p + 2 pw (vw m + v×m − mw v),
//   p'w = (vw² + |v|²) pw.
// With a = v×p + pw m one has v×a = (v·p) v − |v|² p + pw v×m, hence for |v|² + vw² = 1
//   p' = p + 2 (vw a + v×a − (mw pw) v),   p'w = pw                  (the talk's formula)
// a: 9 mul 6 add; vw a + v×a − (mw pw) v: 13 mul 9 add; p + 2(...): 3 mul 3 add.
// Total 25 multiplies, 18 adds, 0 negations.
//
// Line l = (lv on e41 e42 e43, lm on e23 e31 e12). For |v|² + vw² = 1 the sandwich is
//   lv' = lv + 2 (vw a + v×a),                                     a = v×lv
//   lm' = lm + 2 (mw a + vw d + v×d + m×a + (v·m + vw mw) lv),     d = v×lm + m×lv
// and the constraint drops the last term, leaving the talk's formula. Cost: a, v×lm, m×lv
// 18 mul 9 add; d 3 add; lv' 12 mul 9 add; lm' 21 mul 18 add. Total 51 multiplies, 39 adds
// (the talk counts 54).
//
// Plane g = (g on e423 e431 e412, gw on e321). For |v|² + vw² = 1
//   g'  = g + 2 (vw a + v×a),                                        a = v×g
//   g'w = gw + 2 g·(mw v − vw m + v×m).
// The triple product g·(v×m) = m·(g×v) = −m·a reuses a, so
//   g'w = gw + 2 (mw (g·v) − m·(a + vw g))
// where the talk writes gw + 2 ((m×g + mw g)·v − vw (m·g)) and spends a second cross product.
// Cost: g' 18 mul 12 add; g'w 11 mul 9 add. Total 29 multiplies, 21 adds (the talk: 35).
//
// Motor R: R's bivector part moves as a line; for a unit Q the sandwich gives
// R'vw = (|v|² + vw²) R vw and R'mw = (|v|² + vw²) R mw + 2 (v·m + vw mw) R vw, i.e. R vw and
// R mw unchanged. Flector u: its point part moves as a point and its plane part as a plane.
//
// A flector F = p + g (p = px e1 + py e2 + pz e3 + pw e4, g = gx e423 + gy e431 + gz e412 +
// gw e321). From the table (e41 ⟇ e4 = e423, 𝟙 ⟇ e4 = e4, e23 ⟇ e4 = e1, 1 ⟇ e4 = e321),
//   F = Q_F ⟇ e4   with Q_F = (v = gxyz, vw = pw, m = pxyz, mw = gw),
// a motor with the same numbers. F̰ = e4̰ ⟇ Q̰_F = −e4 ⟇ Q̰_F, so
//   F ⟇ u ⟇ F̰ = Q_F ⟇ J(u) ⟇ Q̰_F,   J(u) = e4 ⟇ u ⟇ e4̰ (the point reflection in the origin):
//   J(point) = (−p, pw), J(line) = (lv, −lm), J(plane) = (g, −gw), J(motor) = (v, vw, −m, −mw).
// ‖F‖○² = pw² + |gxyz|² = ‖Q_F‖○², and the constraint of F, g·p + pw gw = 0 (half the 1 part
// of F ⟇ F̰), is that of Q_F. So the flector formulas are the motor ones with J's signs folded
// in: v×(−p) = p×v, 2e − p instead of p + 2e, and so on. Same counts, and no negations except
// the one mw of a motor operand.
//
// Lines and planes under a motor run in two stages (rigid3/two_stage.hpp: the motion's map from
// the motor, then a linear stage per item that a caller's loop runs alone once the compiler has
// hoisted the first out of it), for every scalar; the formulas above stay those of flectors and of
// motors on motors (line_motor for the bivector part). Lanes: for float the two-stage forms run on
// vector lanes, and a motor on a point runs the point formula on lanes (rigid3/lane_formulas.hpp:
// the same operations lane by lane), where the cost rule of rigid3/lane_formulas.hpp takes them;
// constant evaluation and every other scalar run the scalar renderings, which are the lanes' bit
// for bit where the compiler does not contract. The sandwich's lane form (rigid3/lane_transform.hpp)
// is not used here.
//
// Under a flector the sandwich is (−1)^(grade + 1) times the exomorphism E of its point map
// (rigid3/matrix.hpp): points come back as their images, planes as the joins of the images of their
// points, lines with the opposite sign: transform(F, p ∧ q) = −(F p ∧ F q),
// transform(F, p ∧ q ∧ r) = F p ∧ F q ∧ F r, transform(F, R) = −E(R) for a motor R.
// ------------------------------------------------------------------------------------------
#pragma once

#include "../core/arithmetic.hpp"
#include "../core/config.hpp"
#include "../core/math.hpp"
#include "../core/precondition.hpp"
#include "../core/products.hpp"
#include "../core/scaling.hpp"
#include "unit.hpp"
#include "algebra.hpp"
#include "lane_formulas.hpp"
#include "two_stage.hpp"

RGA_BEGIN_NAMESPACE

namespace precondition {
struct constrain_needs_nonzero_weight {
  static constexpr const char* what = "rga::constrain: the motor or flector has zero weight";
};
}  // namespace precondition

namespace detail::motion {

// Three coordinates and the vector algebra the formulas above are written in; each operation
// costs what it says (cross: 6 mul 3 add, dot: 3 mul 2 add, scale: 3 mul, sum: 3 add).
template <class T>
struct vec3 {
  T x, y, z;
};
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) {
  return {T(a.y * b.z - a.z * b.y), T(a.z * b.x - a.x * b.z), T(a.x * b.y - a.y * b.x)};
}
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr T dot(const vec3<T>& a, const vec3<T>& b) {
  return T(a.x * b.x + a.y * b.y + a.z * b.z);
}
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) {
  return {T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)};
}
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) {
  return {T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)};
}
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr vec3<T> operator*(const T& s, const vec3<T>& a) {
  return {T(s * a.x), T(s * a.y), T(s * a.z)};
}

// The motor numbers (v, vw, m, mw) of a motor, or of Q_F for a flector (see above).
template <class T>
struct rigid_parts {
  vec3<T> v;
  T vw;
  vec3<T> m;
  T mw;
};
template <class T, class A>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr rigid_parts<T> parts(const motor<A>& q) {
  return {{T(q.vx), T(q.vy), T(q.vz)}, T(q.vw), {T(q.mx), T(q.my), T(q.mz)}, T(q.mw)};
}
template <class T, class A>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr rigid_parts<T> parts(const flector<A>& f) {
  return {{T(f.gx), T(f.gy), T(f.gz)}, T(f.pw), {T(f.px), T(f.py), T(f.pz)}, T(f.gw)};
}

// Q on a point (x, w), and the flector form (J folded in: x -> -x).
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr point<T> point_motor(const rigid_parts<T>& q, const vec3<T>& x, const T& w) {
  const T two(2);
  const vec3<T> a = cross(q.v, x) + w * q.m;
  const vec3<T> e = q.vw * a + cross(q.v, a) - T(q.mw * w) * q.v;
  return point<T>(T(x.x + two * e.x), T(x.y + two * e.y), T(x.z + two * e.z), w);
}
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr point<T> point_flector(const rigid_parts<T>& q, const vec3<T>& x, const T& w) {
  const T two(2);
  const vec3<T> a = cross(x, q.v) + w * q.m;
  const vec3<T> e = q.vw * a + cross(q.v, a) - T(q.mw * w) * q.v;
  return point<T>(T(two * e.x - x.x), T(two * e.y - x.y), T(two * e.z - x.z), w);
}

// Q on a line (lv, lm); Flip folds in J (lm -> -lm).
template <bool Flip, class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr line<T> line_motor(const rigid_parts<T>& q, const vec3<T>& lv, const vec3<T>& lm) {
  const T two(2);
  const vec3<T> a = cross(q.v, lv);
  const vec3<T> b = Flip ? cross(lm, q.v) : cross(q.v, lm);
  const vec3<T> d = b + cross(q.m, lv);
  const vec3<T> e = q.vw * a + cross(q.v, a);
  const vec3<T> f = q.mw * a + q.vw * d + cross(q.v, d) + cross(q.m, a);
  if constexpr (Flip)
    return line<T>(T(lv.x + two * e.x), T(lv.y + two * e.y), T(lv.z + two * e.z), T(two * f.x - lm.x),
                   T(two * f.y - lm.y), T(two * f.z - lm.z));
  else
    return line<T>(T(lv.x + two * e.x), T(lv.y + two * e.y), T(lv.z + two * e.z), T(lm.x + two * f.x),
                   T(lm.y + two * f.y), T(lm.z + two * f.z));
}

// Q on a plane (g, gw); Flip folds in J (gw -> -gw).
template <bool Flip, class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr plane<T> plane_motor(const rigid_parts<T>& q, const vec3<T>& g, const T& gw) {
  const T two(2);
  const vec3<T> a = cross(q.v, g);
  const vec3<T> e = q.vw * a + cross(q.v, a);
  const T s = dot(q.m, a + q.vw * g);
  const T t = q.mw * dot(g, q.v);
  const T h = two * T(t - s);
  return plane<T>(T(g.x + two * e.x), T(g.y + two * e.y), T(g.z + two * e.z), Flip ? T(h - gw) : T(gw + h));
}

template <class T, class A>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr motor<T> as_motor(const motor<A>& q) {
  return motor<T>(T(q.vx), T(q.vy), T(q.vz), T(q.vw), T(q.mx), T(q.my), T(q.mz), T(q.mw));
}

template <class X, class U>
using transform_scalar = common_scalar_t<scalar_of<X>, scalar_of<U>>;

}  // namespace detail::motion

// ---- motors ------------------------------------------------------------------------------
// Precondition of every transform(motor or flector, u) below: the operator is unit, ‖X‖○ = 1 and
// its constraint holds, within core/tolerance.hpp's tolerance (precondition
// transform_needs_unit_operator; checked where preconditions are, not counted, not in NDEBUG).
// Q ⟇ p ⟇ Q̰ (precondition: transform_needs_unit_operator): 25 multiplies, 18 adds.
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr point<common_scalar_t<A, B>> transform(const motor<A>& q, const point<B>& p) {
  using T = common_scalar_t<A, B>;
  using namespace detail::motion;
  detail::expects_unit_operator(q);
  // The scalar rendering under `if (RGA_CONSTANT_EVALUATED())`, the lanes in its else (not a
  // negated test, core/config.hpp): at run time g++ never lowers the scalar formula's helpers (the
  // same below).
  if constexpr (lanes_taken<A, B, point_lane_cost>()) {
    if (RGA_CONSTANT_EVALUATED())
      return point_motor(parts<T>(q), {T(p.x), T(p.y), T(p.z)}, T(p.w));
    else
      return point_motor_lanes(q, p);
  } else {
    return point_motor(parts<T>(q), {T(p.x), T(p.y), T(p.z)}, T(p.w));
  }
}
// Q ⟇ l ⟇ Q̰ (precondition: transform_needs_unit_operator): in two stages, 51 multiplies and 60
// adds, of which 27 and 21 per line once the first stage is hoisted out of a loop.
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr line<common_scalar_t<A, B>> transform(const motor<A>& q, const line<B>& l) {
  using T = common_scalar_t<A, B>;
  using namespace detail::motion;
  detail::expects_unit_operator(q);
  if constexpr (form_of<T, line_lane_cost>() == transform_form::two_stages && lanes_taken<A, B, line_lane_cost>()) {
    if (RGA_CONSTANT_EVALUATED())
      return line_two_stage_scalar(as_motor<T>(q), line<T>(T(l.vx), T(l.vy), T(l.vz), T(l.mx), T(l.my), T(l.mz)));
    else
      return line_two_stage_lanes(q, l);
  } else {
    return line_two_stage_scalar(as_motor<T>(q), line<T>(T(l.vx), T(l.vy), T(l.vz), T(l.mx), T(l.my), T(l.mz)));
  }
}
// Q ⟇ g ⟇ Q̰ (precondition: transform_needs_unit_operator): in two stages, 33 multiplies and 39
// adds, of which 12 and 12 per plane once the first stage is hoisted out of a loop.
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr plane<common_scalar_t<A, B>> transform(const motor<A>& q, const plane<B>& g) {
  using T = common_scalar_t<A, B>;
  using namespace detail::motion;
  detail::expects_unit_operator(q);
  if constexpr (form_of<T, plane_lane_cost>() == transform_form::two_stages && lanes_taken<A, B, plane_lane_cost>()) {
    if (RGA_CONSTANT_EVALUATED())
      return plane_two_stage_scalar(as_motor<T>(q), plane<T>(T(g.x), T(g.y), T(g.z), T(g.w)));
    else
      return plane_two_stage_lanes(q, g);
  } else {
    return plane_two_stage_scalar(as_motor<T>(q), plane<T>(T(g.x), T(g.y), T(g.z), T(g.w)));
  }
}
// Q ⟇ R ⟇ Q̰: the motion R seen in the frame moved by Q (transform_needs_unit_operator; 51 multiplies, 39 adds).
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr motor<common_scalar_t<A, B>> transform(const motor<A>& q, const motor<B>& r) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(q);
  const line<T> l = detail::motion::line_motor<false>(detail::motion::parts<T>(q), {T(r.vx), T(r.vy), T(r.vz)},
                                                      {T(r.mx), T(r.my), T(r.mz)});
  return motor<T>(l.vx, l.vy, l.vz, T(r.vw), l.mx, l.my, l.mz, T(r.mw));
}
// Q ⟇ F ⟇ Q̰: the point part as a point, the plane part as a plane (transform_needs_unit_operator;
// 54 multiplies, 39 adds).
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr flector<common_scalar_t<A, B>> transform(const motor<A>& q, const flector<B>& f) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(q);
  const auto k = detail::motion::parts<T>(q);
  const point<T> p = detail::motion::point_motor(k, {T(f.px), T(f.py), T(f.pz)}, T(f.pw));
  const plane<T> g = detail::motion::plane_motor<false>(k, {T(f.gx), T(f.gy), T(f.gz)}, T(f.gw));
  return flector<T>(p.x, p.y, p.z, p.w, g.x, g.y, g.z, g.w);
}

// ---- flectors ----------------------------------------------------------------------------
// F ⟇ p ⟇ F̰ (precondition: transform_needs_unit_operator); the same costs as for motors.
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr point<common_scalar_t<A, B>> transform(const flector<A>& f, const point<B>& p) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(f);
  return detail::motion::point_flector(detail::motion::parts<T>(f), {T(p.x), T(p.y), T(p.z)}, T(p.w));
}
// F ⟇ l ⟇ F̰ (precondition: transform_needs_unit_operator).
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr line<common_scalar_t<A, B>> transform(const flector<A>& f, const line<B>& l) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(f);
  return detail::motion::line_motor<true>(detail::motion::parts<T>(f), {T(l.vx), T(l.vy), T(l.vz)},
                                          {T(l.mx), T(l.my), T(l.mz)});
}
// F ⟇ g ⟇ F̰ (precondition: transform_needs_unit_operator).
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr plane<common_scalar_t<A, B>> transform(const flector<A>& f, const plane<B>& g) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(f);
  return detail::motion::plane_motor<true>(detail::motion::parts<T>(f), {T(g.x), T(g.y), T(g.z)}, T(g.w));
}
// F ⟇ R ⟇ F̰ (transform_needs_unit_operator): 51 multiplies, 39 adds, 1 negation (J negates R mw).
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr motor<common_scalar_t<A, B>> transform(const flector<A>& f, const motor<B>& r) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(f);
  const line<T> l = detail::motion::line_motor<true>(detail::motion::parts<T>(f), {T(r.vx), T(r.vy), T(r.vz)},
                                                     {T(r.mx), T(r.my), T(r.mz)});
  return motor<T>(l.vx, l.vy, l.vz, T(r.vw), l.mx, l.my, l.mz, T(-T(r.mw)));
}
// F ⟇ G ⟇ F̰ of a flector (precondition: transform_needs_unit_operator).
template <class A, class B>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr flector<common_scalar_t<A, B>> transform(const flector<A>& f, const flector<B>& u) {
  using T = common_scalar_t<A, B>;
  detail::expects_unit_operator(f);
  const auto k = detail::motion::parts<T>(f);
  const point<T> p = detail::motion::point_flector(k, {T(u.px), T(u.py), T(u.pz)}, T(u.pw));
  const plane<T> g = detail::motion::plane_motor<true>(k, {T(u.gx), T(u.gy), T(u.gz)}, T(u.gw));
  return flector<T>(p.x, p.y, p.z, p.w, g.x, g.y, g.z, g.w);
}

namespace detail {
// The formulas of constrain below for a weight |v|² + vw² = n.
template <class T>
[[nodiscard]] constexpr motor<T> constrain_formula(const motor<T>& q, const T& n) {
  expects<precondition::constrain_needs_nonzero_weight>(!(n == T(0)));
  const T k = (q.vx * q.mx + q.vy * q.my + q.vz * q.mz + q.vw * q.mw) / n;
  const T w = math::sqrt(n);
  return motor<T>(geometric_antiproduct(q / w, e1234 - k * scalar_one));
}
template <class T>
[[nodiscard]] constexpr flector<T> constrain_formula(const flector<T>& f, const T& n) {
  expects<precondition::constrain_needs_nonzero_weight>(!(n == T(0)));
  const T k = (f.gx * f.px + f.gy * f.py + f.gz * f.pz + f.pw * f.gw) / n;
  const T w = math::sqrt(n);
  return flector<T>(geometric_antiproduct(f / w, e1234 + k * scalar_one));
}
template <class T>
[[nodiscard]] constexpr T constrain_weight(const motor<T>& q) {
  return q.vx * q.vx + q.vy * q.vy + q.vz * q.vz + q.vw * q.vw;
}
template <class T>
[[nodiscard]] constexpr T constrain_weight(const flector<T>& f) {
  return f.gx * f.gx + f.gy * f.gy + f.gz * f.gz + f.pw * f.pw;
}
// At every scale: an X whose weight n is out of its safe range is first multiplied by the power
// of two that brings its weight norm into [1, 2) (exact; core/scaling.hpp), so that n and the
// constraint's dot products neither overflow nor underflow.
template <class X>
[[nodiscard]] constexpr X constrain_any_scale(const X& x) {
  using T = scalar_of<X>;
  const T n = constrain_weight(x);
  if constexpr (scaled_norms<T>) {
    if (!squares_in_range(n)) {
      const X y = weight_prescaled(x);
      return constrain_formula(y, constrain_weight(y));
    }
  }
  return constrain_formula(x, n);
}
}  // namespace detail

// The talk's "unitized and constrained": Q / ‖Q‖○ ⟇ (𝟙 − k 1) with k = (v·m + vw mw) / (|v|² + vw²).
// Q ⟇ 1 = vx e23 + vy e31 + vz e12 + vw 1, so this is (Q − k (vx e23 + vy e31 + vz e12 + vw)) / ‖Q‖○:
// m -= k v, mw -= k vw, after which v·m + vw mw = 0 and ‖Q‖○ = 1. At every scale of Q (a
// motor of weight 1e-300 or 1e300 is constrained as the same motor at scale 1). Precondition:
// non-zero weight (constrain_needs_nonzero_weight).
template <class T>
[[nodiscard]] constexpr motor<T> constrain(const motor<T>& q) {
  return detail::constrain_any_scale(q);
}

// The same for a flector, whose constraint is gxyz·pxyz + pw gw = 0 (half the 1 part of F ⟇ F̰).
// F ⟇ 1 = −(gx e1 + gy e2 + gz e3 + pw e321) (the other sign: 1 anticommutes with odd blades), so
// F / ‖F‖○ ⟇ (𝟙 + k 1) with k = (g·p + pw gw) / (pw² + |g|²): p -= k g, gw -= k pw. Any scale;
// precondition: non-zero weight (constrain_needs_nonzero_weight).
template <class T>
[[nodiscard]] constexpr flector<T> constrain(const flector<T>& f) {
  return detail::constrain_any_scale(f);
}

RGA_END_NAMESPACE
