// The per-item transforms' formulas (rigid3/transform.hpp) on vector lanes (issue 17): a motor's
// two registers [vx vy vz vw] and [mx my mz mw] as they lie in memory, the operand's [x y z w],
// and the same operations as the scalar formulas in the same order, lane by lane (a cross product
// u × w is (u ⊙ w.yzx − u.yzx ⊙ w).yzx, the lanes rotated y z x w). So the results are the scalar
// formulas' bit for bit wherever the compiler does not contract a + x · y into a multiply-add
// (tests/test_lanes.cpp), and they keep the formulas' accuracy bounds (docs/accuracy.md).
// Nothing here is hoisted by hand: what the motor alone determines (its masked registers, the
// shuffles of v and m, the broadcasts of vw and mw) the compiler may hoist out of a caller's loop,
// and where it cannot, a call still costs fewer operations than the scalar formula.
//
// transform() runs the point formula here for float (the cost rule at the end of this file);
// the plane and line formulas here are measured (bench/lanes.cpp) and tested, and transform() runs
// those kinds in two stages (rigid3/two_stage.hpp), whose lane rendering the same rule takes.
#pragma once

#include <type_traits>

#include "../core/config.hpp"
#include "../core/lanes.hpp"
#include "types.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::motion {

#if RGA_HAVE_LANES
// The scalars with a four-lane register: float, double where lanes are 32 bytes or wider.
template <class T>
inline constexpr bool lane_formula_scalar =
    std::is_same_v<T, float> || (std::is_same_v<T, double> && lanes::lane_bytes >= 32);

template <class T>
struct lane4 {
  typedef T type __attribute__((vector_size(4 * sizeof(T))));
  typedef std::conditional_t<sizeof(T) == 4, int, long long> mask_scalar;
  typedef mask_scalar mask __attribute__((vector_size(4 * sizeof(T))));
};

// The bytes of x from byte Offset on as one register V, and back: every load and store of the
// kernels below (a memcpy, which compilers turn into one unaligned vector load or store; the
// builtin, as in core/packed_kernel.hpp: <cstring> costs every TU 0.01 G instructions to parse).
template <class V, std::size_t Offset = 0, class X>
[[nodiscard]] RGA_ALWAYS_INLINE V load_lanes(const X& x) {
  static_assert(Offset + sizeof(V) <= sizeof(X) && std::is_standard_layout_v<X>);
  V v;
  __builtin_memcpy(&v, reinterpret_cast<const char*>(&x) + Offset, sizeof v);
  return v;
}
template <std::size_t Offset = 0, class X, class V>
RGA_ALWAYS_INLINE void store_lanes(X& x, const V& v) {
  static_assert(Offset + sizeof(V) <= sizeof(X) && std::is_standard_layout_v<X>);
  __builtin_memcpy(reinterpret_cast<char*>(static_cast<void*>(&x)) + Offset, &v, sizeof v);
}

// The lanes permuted; every shuffle here has one source and keeps lane 3 or broadcasts.
template <int I0, int I1, int I2, int I3, class V>
[[nodiscard]] RGA_ALWAYS_INLINE V lanes_of(const V& v) {
  V r = __builtin_shufflevector(v, v, I0, I1, I2, I3);
  lanes::keep_shuffle(r);
  return r;
}
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE V yzx(const V& v) {
  return lanes_of<1, 2, 0, 3>(v);
}
template <int I, class V>
[[nodiscard]] RGA_ALWAYS_INLINE V broadcast_lane(const V& v) {
  return lanes_of<I, I, I, I>(v);
}
// u × w in lanes 0..2 (the scalar cross's operations: a.y b.z − a.z b.y, ...); lane 3 is
// u3 w3 − u3 w3. uyzx: yzx(u), passed in so that a register's rotation is made once.
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE V cross_lanes(const V& u, const V& uyzx, const V& w) {
  return yzx(V(u * yzx(w) - uyzx * w));
}

// A motor's registers with lanes 3 of v and m zeroed (so that lane 3 of every vector the
// formulas form is 0 for finite operands) and the broadcasts of vw and mw.
template <class T>
struct motor_lanes {
  using V = typename lane4<T>::type;
  V v, vyzx, m, myzx, vw, mw;
};
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE motor_lanes<T> load_motor(const motor<T>& q) {
  using V = typename lane4<T>::type;
  using M = typename lane4<T>::mask;
  static_assert(sizeof(motor<T>) == 8 * sizeof(T) && std::is_standard_layout_v<motor<T>>);
  const V v = load_lanes<V>(q);                 // vx vy vz vw: the members' order (rigid3/types.hpp)
  const V m = load_lanes<V, sizeof(V)>(q);      // mx my mz mw
  const M xyz{-1, -1, -1, 0};
  motor_lanes<T> r;
  r.vw = broadcast_lane<3>(v);
  r.mw = broadcast_lane<3>(m);
  r.v = V(M(v) & xyz);
  r.m = V(M(m) & xyz);
  r.vyzx = yzx(r.v);
  r.myzx = yzx(r.m);
  return r;
}

// Q on a point: a = v×p + pw m, e = vw a + v×a − (mw pw) v, p' = p + 2 e (point_motor); lane 3 of
// e is 0, so p'w = pw. What transform() runs, so written out in one function: the operations of
// load_motor and cross_lanes in their order, without the helper templates (each function template
// instantiated costs g++ its lowering and early optimization even when inlined away: 0.01 G
// instructions for these, docs/compile_time.md); the same emitted instructions.
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE point<T> point_motor_lanes(const motor<T>& q, const point<T>& p) {
  using V = typename lane4<T>::type;
  using M = typename lane4<T>::mask;
  static_assert(sizeof(motor<T>) == 8 * sizeof(T) && std::is_standard_layout_v<motor<T>>);
  static_assert(sizeof(point<T>) == 4 * sizeof(T) && std::is_standard_layout_v<point<T>>);
  V qv, qm, x;
  __builtin_memcpy(&qv, &q, sizeof qv);                                         // vx vy vz vw
  __builtin_memcpy(&qm, reinterpret_cast<const char*>(&q) + sizeof qv, sizeof qm);  // mx my mz mw
  const M xyz{-1, -1, -1, 0};
  V vw = __builtin_shufflevector(qv, qv, 3, 3, 3, 3), mw = __builtin_shufflevector(qm, qm, 3, 3, 3, 3);
  lanes::keep_shuffle(vw);
  lanes::keep_shuffle(mw);
  const V v = V(M(qv) & xyz);
  V vyzx = __builtin_shufflevector(v, v, 1, 2, 0, 3);
  lanes::keep_shuffle(vyzx);
  const V m = V(M(qm) & xyz);
  __builtin_memcpy(&x, &p, sizeof x);
  V w = __builtin_shufflevector(x, x, 3, 3, 3, 3);
  lanes::keep_shuffle(w);
  // a = v×x + w m, each cross (u ⊙ w.yzx − u.yzx ⊙ w).yzx as cross_lanes
  V xyzx = __builtin_shufflevector(x, x, 1, 2, 0, 3);
  lanes::keep_shuffle(xyzx);
  V vx = V(v * xyzx - vyzx * x);
  V vxr = __builtin_shufflevector(vx, vx, 1, 2, 0, 3);
  lanes::keep_shuffle(vxr);
  const V a = vxr + w * m;
  V ayzx = __builtin_shufflevector(a, a, 1, 2, 0, 3);
  lanes::keep_shuffle(ayzx);
  V va = V(v * ayzx - vyzx * a);
  V var = __builtin_shufflevector(va, va, 1, 2, 0, 3);
  lanes::keep_shuffle(var);
  const V e = (vw * a + var) - (mw * w) * v;
  const V r = x + T(2) * e;
  point<T> out;
  __builtin_memcpy(static_cast<void*>(&out), &r, sizeof r);
  return out;
}

// Q on a plane (plane_motor<false>): g' = g + 2 (vw a + v×a), a = v×g;
// g'w = gw + 2 (mw (g·v) − m·(a + vw g)). The dot products as the scalar dot: (x x + y y) + z z.
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE plane<T> plane_motor_lanes(const motor<T>& q, const plane<T>& h) {
  using V = typename lane4<T>::type;
  static_assert(sizeof(plane<T>) == 4 * sizeof(T) && std::is_standard_layout_v<plane<T>>);
  const motor_lanes<T> k = load_motor(q);
  const V g = load_lanes<V>(h);
  const V a = cross_lanes(k.v, k.vyzx, g);
  const V e = k.vw * a + cross_lanes(k.v, k.vyzx, a);
  // both dot products at once: lanes 0..2 of s are m ⊙ (a + vw g), of t are g ⊙ v
  const V s = k.m * (a + k.vw * g), t = g * k.v;
  const V st01 = __builtin_shufflevector(s, t, 0, 4, 1, 5), st2 = __builtin_shufflevector(s, t, 2, 6, 2, 6);
  const V sum01 = st01 + lanes_of<2, 3, 2, 3>(st01);  // lanes 0, 1: sx + sy, tx + ty
  const V dots = sum01 + st2;                          // lanes 0, 1: s·, t·
  const T sd = dots[0], td = dots[1];
  const T gw = T(h.w + T(2) * T(T(k.mw[0] * td) - sd));
  V r = g + T(2) * e;
  r[3] = gw;
  plane<T> out;
  store_lanes(out, r);
  return out;
}

// Q on a line (line_motor<false>): a = v×lv, d = v×lm + m×lv, e = vw a + v×a,
// f = mw a + vw d + v×d + m×a; lv' = lv + 2 e, lm' = lm + 2 f.
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE line<T> line_motor_lanes(const motor<T>& q, const line<T>& l) {
  using V = typename lane4<T>::type;
  static_assert(sizeof(line<T>) == 6 * sizeof(T) && std::is_standard_layout_v<line<T>>);
  const motor_lanes<T> k = load_motor(q);
  // two loads that do not overlap (an overlapping one cannot take its bytes from the stores that
  // wrote a copy of the line just before: a store-forwarding stall per call); lane 3 of lm is a
  // copy of mz, which no other lane reads
  typedef T pair __attribute__((vector_size(2 * sizeof(T))));
  const V lv = load_lanes<V>(l);                    // vx vy vz mx
  const pair tail = load_lanes<pair, sizeof(V)>(l);  // my mz
  const V lm = __builtin_shufflevector(lv, __builtin_shufflevector(tail, tail, 0, 1, 0, 1), 3, 4, 5, 5);
  const V a = cross_lanes(k.v, k.vyzx, lv);
  const V d = cross_lanes(k.v, k.vyzx, lm) + cross_lanes(k.m, k.myzx, lv);
  const V e = k.vw * a + cross_lanes(k.v, k.vyzx, a);
  const V f = ((k.mw * a + k.vw * d) + cross_lanes(k.v, k.vyzx, d)) + cross_lanes(k.m, k.myzx, a);
  const V rv = lv + T(2) * e, rm = lm + T(2) * f;
  // [vx vy vz mx] and [my mz] of the result
  const V head = __builtin_shufflevector(rv, rm, 0, 1, 2, 4);
  line<T> out;
  store_lanes(out, head);
  store_lanes<sizeof(V)>(out, pair{rm[1], rm[2]});
  return out;
}
#else
template <class T>
inline constexpr bool lane_formula_scalar = false;
#endif

// The choice of form per kind (the header comment and rigid3/two_stage.hpp): the operations per
// call with nothing hoisted as g++ 12 emits them for SSE2 (a non-inlined call; shuffles, inserts
// and extracts; other vector operations), shuffles counted twice (half as many shuffle ports), and
// for the two-stage form also those of its per-item stage as written (broadcasts and the line's
// packing as shuffles).
//   one stage: point 8 + 17 (33), plane 12 + 21 (45), line 23 + 32 (78); formula 43, 50, 90;
//   two stages: point 18 + 25 (61), plane 20 + 25 (65), line 37 + 40 (114);
//   their per-item stage: point 4 + 7 (15), plane 3 + 7 (13), line 10 + 16 (36).
// Rule, for float (four lanes in 16-byte registers on every x86-64 target):
//   - two stages on lanes where a call costs at most 1.5 times the one-stage form and the per-item
//     stage at most half of it: planes and lines (bench/lanes.cpp, docs/benchmarks.md: per item
//     2-5 times faster than the one-stage form once the map is hoisted, per call 1.0-1.3 times its
//     cost); not points (per call 1.4-1.7 times the one-stage form, over the hand-SSE baseline);
//   - else one stage where a call costs fewer weighted operations than the formula's multiplies
//     and adds, with any lane width: points. (The products' rule asks for at most half with lanes
//     wider than 16 bytes, where the compiler vectorizes a loop of formulas across items; for the
//     point the one-stage form costs 0.9-1.15 times the formula in that loop, 0.3-0.6 times it per
//     call with nothing hoisted, under the hand-SSE baseline in both.)
//   - else the scalar rendering: the formula (points), the two-stage form (lines, planes).
// The counts above are of the per-item stage that takes its operand from the register; where two
// stages are taken, how the per-item stage takes its operand (from the register, from memory, or
// two columns paired in an 8-lane register with AVX) is a second rule of the same kind, by the
// per-item stage's weighted operations on the target (item_stage_of, rigid3/two_stage.hpp); every
// way gives the same bits, so it changes no result and no count of the scalar rendering.
// double's four lanes (32 bytes, where the target has them) keep the products' per-item rule
// (lanes::per_item_lanes_pay) for the point; every other scalar the scalar renderings.
enum class transform_form { formula, one_stage, two_stages };
struct transform_cost {
  std::size_t shuffles, other, formula;           // one stage per call; the formula's operations
  std::size_t two_shuffles, two_other;            // two stages per call
  std::size_t item_shuffles, item_other;          // their per-item stage
  [[nodiscard]] constexpr std::size_t one() const { return 2 * shuffles + other; }
  [[nodiscard]] constexpr std::size_t two() const { return 2 * two_shuffles + two_other; }
  [[nodiscard]] constexpr std::size_t item() const { return 2 * item_shuffles + item_other; }
  [[nodiscard]] constexpr bool two_stages_pay() const { return 2 * two() <= 3 * one() && 2 * item() <= one(); }
  [[nodiscard]] constexpr bool one_stage_pays() const { return one() < formula; }
};
inline constexpr transform_cost point_lane_cost{8, 17, 43, 18, 25, 4, 7}, plane_lane_cost{12, 21, 50, 20, 25, 3, 7},
    line_lane_cost{23, 32, 90, 37, 40, 10, 16};
// The form float takes, and double where it has four lanes; every other scalar the formulas.
template <class T, const transform_cost& Cost>
[[nodiscard]] consteval transform_form form_of() {
  if constexpr (std::is_same_v<T, float> && lane_formula_scalar<float>)
    return Cost.two_stages_pay() ? transform_form::two_stages
                                 : Cost.one_stage_pays() ? transform_form::one_stage : transform_form::formula;
  else if constexpr (lane_formula_scalar<T>)
    return lanes::per_item_lanes_pay(Cost.shuffles, Cost.other, Cost.formula) ? transform_form::one_stage
                                                                              : transform_form::formula;
  else
    return transform_form::formula;
}
// Whether transform(motor<A>, x<B>) runs the lanes (one or two stages) at run time: one scalar.
template <class A, class B, const transform_cost& Cost>
[[nodiscard]] consteval bool lanes_taken() {
  return std::is_same_v<A, B> && lane_formula_scalar<A> && form_of<A, Cost>() != transform_form::formula;
}

}  // namespace detail::motion

RGA_END_NAMESPACE
