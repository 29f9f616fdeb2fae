// Two-stage transforms of points, planes and lines by a unit motor (issue 17): a first stage
// that depends on the motor alone, the columns of the motion's map on the operand, and a second,
// linear stage per item, one broadcast, one multiply and one add per column. A compiler hoists
// the first stage out of a caller's loop over items (the motor does not change there), so what
// runs per item is the second stage: for a point 4 broadcasts, 4 multiplies, 3 adds on four
// lanes, against the formula's 25 multiplies and 18 adds. Where nothing can be hoisted (the motor
// read through a pointer the results may alias) a call does both stages.
//
// One template, two renderings: V is a GCC/Clang vector of four lanes (run time) or quad<T>,
// four scalars with the same lane-wise operations (constant evaluation, and scalars that stand
// for float, as rga::shadow<float> does: its working values must be the float program's). Every
// lane of every step performs the same operation in both, so the renderings agree bit for bit
// wherever the compiler does not contract a + x · y into a multiply-add (tests/test_lanes.cpp).
//
// The map, for a unit motor Q = (v, vw, m, mw) (rigid3/transform.hpp's derivation, read as a
// matrix): with d = 2v,
//   p' = R p + pw t,     R = I + 2 vw [v]× + 2 [v]×²,   t = 2 (vw m + v×m − mw v);
//   R's diagonal 1 − (d_j v_j + d_k v_k), its off-diagonal cells (i, j) = o_k ± s_k with
//   o = (d_y v_z, d_z v_x, d_x v_y) and s = vw d (+ below the diagonal in the cyclic order);
//   plane: g' = R g, g'w = gw + u·g,   u = 2 (mw v + v×m − vw m);
//   line:  lv' = R lv, lm' = R lm + T lv,   T = 2 mw [v]× + 2 vw [m]× + 2 (m vᵀ + v mᵀ) − 4 (v·m) I
//          (the formula's 2 (mw a + vw (m×lv) + v×(m×lv) + m×(v×lv)), a = v×lv, as a matrix), whose
//          diagonal −2 (h + h), h_i = d_j m_j + d_k m_k, and off-diagonal sums and differences of
//          d.yzx m.zxy + (2m).yzx v.zxy and 2 (mw v + vw m).
// Exact for a unit motor like the formulas; the accuracy bounds are docs/accuracy.md's.
#pragma once

#include <type_traits>

#include "../core/config.hpp"
#include "../core/lanes.hpp"
#include "lane_formulas.hpp"
#include "types.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::motion {

// Four scalars with lane-wise operations: the scalar rendering.
template <class T>
struct quad {
  T l[4];
  [[nodiscard]] constexpr const T& operator[](int i) const { return l[i]; }
  friend constexpr quad operator+(const quad& a, const quad& b) {
    return {T(a.l[0] + b.l[0]), T(a.l[1] + b.l[1]), T(a.l[2] + b.l[2]), T(a.l[3] + b.l[3])};
  }
  friend constexpr quad operator-(const quad& a, const quad& b) {
    return {T(a.l[0] - b.l[0]), T(a.l[1] - b.l[1]), T(a.l[2] - b.l[2]), T(a.l[3] - b.l[3])};
  }
  friend constexpr quad operator*(const quad& a, const quad& b) {
    return {T(a.l[0] * b.l[0]), T(a.l[1] * b.l[1]), T(a.l[2] * b.l[2]), T(a.l[3] * b.l[3])};
  }
};
template <int I0, int I1, int I2, int I3, class T>
[[nodiscard]] constexpr quad<T> shuffle2(const quad<T>& a, const quad<T>& b) {
  const auto pick = [&](int i) -> const T& { return i < 4 ? a.l[i] : b.l[i - 4]; };
  return {pick(I0), pick(I1), pick(I2), pick(I3)};
}
template <class T>
[[nodiscard]] constexpr quad<T> xyz_only(const quad<T>& a) {  // lane 3 a zero (+0, as the mask gives)
  return {a.l[0], a.l[1], a.l[2], T(0)};
}
template <class T>
[[nodiscard]] constexpr quad<T> w_only(const quad<T>& a) {
  return {T(0), T(0), T(0), a.l[3]};
}

#if RGA_HAVE_LANES
// The vector rendering of the same three operations. Every two-source shuffle below has the form
// of SSE's shufps (lanes 0, 1 from the first source, 2, 3 from the second): one instruction.
template <class V>
concept lane_vector = !std::is_class_v<V> && requires(V v) { v[0]; };
template <int I0, int I1, int I2, int I3, lane_vector V>
[[nodiscard]] RGA_ALWAYS_INLINE V shuffle2(const V& a, const V& b) {
  V r = __builtin_shufflevector(a, b, I0, I1, I2, I3);
  lanes::keep_shuffle(r);
  return r;
}
template <lane_vector V>
[[nodiscard]] RGA_ALWAYS_INLINE V xyz_only(const V& a) {
  using T = std::remove_cvref_t<decltype(a[0])>;
  using M = typename lane4<T>::mask;
  return V(M(a) & M{-1, -1, -1, 0});
}
template <lane_vector V>
[[nodiscard]] RGA_ALWAYS_INLINE V w_only(const V& a) {
  using T = std::remove_cvref_t<decltype(a[0])>;
  using M = typename lane4<T>::mask;
  return V(M(a) & M{0, 0, 0, -1});
}
#endif

template <int I, class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr V lane_bcast(const V& a) {
  return shuffle2<I, I, I, I>(a, a);
}
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr V rot_yzx(const V& a) {
  return shuffle2<1, 2, 0, 3>(a, a);
}
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr V rot_zxy(const V& a) {
  return shuffle2<2, 0, 1, 3>(a, a);
}

// The columns of a 3×3 block from its diagonal g and the sums a and differences b of its
// off-diagonal cells (above): c0 = (g0, a2, b1), c1 = (b2, g1, a0), c2 = (a1, b0, g2); lane 3 of
// each from lane 3 of b, a, g (0 for the blocks below) or, where w is given, w0, w1, w2.
template <class V>
struct columns3 {
  V c0, c1, c2;
};
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr columns3<V> block_columns(const V& g, const V& a, const V& b) {
  return {shuffle2<0, 2, 5, 7>(shuffle2<0, 0, 6, 6>(g, a), b), shuffle2<0, 2, 4, 7>(shuffle2<2, 2, 5, 5>(b, g), a),
          shuffle2<0, 2, 6, 7>(shuffle2<1, 1, 4, 4>(a, b), g)};
}
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr columns3<V> block_columns(const V& g, const V& a, const V& b, const V& w) {
  return {shuffle2<0, 2, 4, 6>(shuffle2<0, 0, 6, 6>(g, a), shuffle2<1, 1, 4, 4>(b, w)),
          shuffle2<0, 2, 4, 6>(shuffle2<2, 2, 5, 5>(b, g), shuffle2<0, 0, 5, 5>(a, w)),
          shuffle2<0, 2, 4, 6>(shuffle2<1, 1, 4, 4>(a, b), shuffle2<2, 2, 6, 6>(g, w))};
}

// What every map needs from the motor's registers v = [vx vy vz vw], m = [mx my mz mw].
template <class V>
struct motor_stage {
  V vm, mm, vw, mw, d, dm, vzxy, dyzx;  // v, m with lane 3 zero; vw, mw broadcast; 2v, 2m
  V g, a, b;                            // R's diagonal, off-diagonal sums and differences
  V x;                                  // 2 v×m
};
template <class T, class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr motor_stage<V> motor_stage_of(const V& v, const V& m) {
  motor_stage<V> k;
  k.vm = xyz_only(v);
  k.mm = xyz_only(m);
  k.vw = lane_bcast<3>(v);
  k.mw = lane_bcast<3>(m);
  k.d = k.vm + k.vm;
  k.dm = k.mm + k.mm;
  k.vzxy = rot_zxy(k.vm);
  k.dyzx = rot_yzx(k.d);
  const V s = k.vw * k.d, sq = k.d * k.vm, o = k.dyzx * k.vzxy;
  k.g = V{T(1), T(1), T(1), T(0)} - (rot_yzx(sq) + rot_zxy(sq));
  k.a = o + s;
  k.b = o - s;
  k.x = rot_yzx(V(k.d * rot_yzx(k.mm) - k.dyzx * k.mm));
  return k;
}

// The point map's columns: R's, and [t, 1].
template <class V>
struct point_map {
  V c0, c1, c2, c3;
};
template <class T, class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr point_map<V> point_map_of(const V& v, const V& m) {
  const motor_stage<V> k = motor_stage_of<T>(v, m);
  const columns3<V> r = block_columns(k.g, k.a, k.b);
  return {r.c0, r.c1, r.c2, V((k.vw * k.dm + k.x) - k.mw * k.d) + V{T(0), T(0), T(0), T(1)}};
}
// The per-item stages take the operand's coordinates as broadcasts, made by the caller from the
// operand's register (one shuffle each) or from its members in memory (splat: one load each where
// the target broadcasts from memory, AVX's vbroadcastss, and no shuffle); both are exact, so the
// two give the same bits.
template <class V>
struct bcast4 {
  V x, y, z, w;
};
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr bcast4<V> bcast_lanes(const V& p) {
  return {lane_bcast<0>(p), lane_bcast<1>(p), lane_bcast<2>(p), lane_bcast<3>(p)};
}
template <class V, class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr V splat(const T& s) {
  return V{s, s, s, s};
}
// Lane 3: (0 x + 0 y) + (0 z + w), that is pw for a finite point with pw ≠ 0 (a zero for pw = 0).
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr V apply_point_map(const point_map<V>& k, const bcast4<V>& p) {
  return V(k.c0 * p.x + k.c1 * p.y) + V(k.c2 * p.z + k.c3 * p.w);
}

// The plane map's columns: R's with u in lane 3.
template <class T, class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr columns3<V> plane_map_of(const V& v, const V& m) {
  const motor_stage<V> k = motor_stage_of<T>(v, m);
  return block_columns(k.g, k.a, k.b, V((k.mw * k.d + k.x) - k.vw * k.dm));
}
// g: the plane's register (its lane 3 kept, the others zeroed); x, y, z its broadcasts.
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr V apply_plane_map(const columns3<V>& k, const V& g, const bcast4<V>& b) {
  return V(k.c0 * b.x + k.c1 * b.y) + V(k.c2 * b.z + w_only(g));
}

// The line map: R's columns and T's.
template <class V>
struct line_map {
  columns3<V> r, t;
};
template <class T, class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr line_map<V> line_map_of(const V& v, const V& m) {
  const motor_stage<V> k = motor_stage_of<T>(v, m);
  const V pm = k.d * k.mm;
  const V h = rot_yzx(pm) + rot_zxy(pm);
  const V o = k.dyzx * rot_zxy(k.mm) + rot_yzx(k.dm) * k.vzxy;
  const V s = k.mw * k.d + k.vw * k.dm;
  return {block_columns(k.g, k.a, k.b), block_columns(V(V{} - (h + h)), V(o + s), V(o - s))};
}
// lv' and lm' (lanes 0..2; lane 3 of lv, lm is not read into lanes 0..2).
template <class V>
struct line_lanes {
  V lv, lm;
};
// lv, lm: the broadcasts of lv's and lm's coordinates (their w lanes unused).
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr line_lanes<V> apply_line_map(const line_map<V>& k, const bcast4<V>& lv, const bcast4<V>& lm) {
  const V x = lv.x, y = lv.y, z = lv.z;
  const V rv = V(k.r.c0 * x + k.r.c1 * y) + k.r.c2 * z;
  const V rm = V(V(k.r.c0 * lm.x + k.r.c1 * lm.y) + k.r.c2 * lm.z) + V(V(k.t.c0 * x + k.t.c1 * y) + k.t.c2 * z);
  return {rv, rm};
}

// ---- the two renderings on rga's types -------------------------------------------------------

template <class T>
[[nodiscard]] constexpr quad<T> quad_v(const motor<T>& q) {
  return {q.vx, q.vy, q.vz, q.vw};
}
template <class T>
[[nodiscard]] constexpr quad<T> quad_m(const motor<T>& q) {
  return {q.mx, q.my, q.mz, q.mw};
}
template <class T>
[[nodiscard]] constexpr point<T> point_two_stage(const motor<T>& q, const point<T>& p) {
  const quad<T> r = apply_point_map(point_map_of<T>(quad_v(q), quad_m(q)), bcast_lanes(quad<T>{p.x, p.y, p.z, p.w}));
  return point<T>(r[0], r[1], r[2], r[3]);
}
template <class T>
[[nodiscard]] constexpr plane<T> plane_two_stage(const motor<T>& q, const plane<T>& g) {
  const quad<T> x{g.x, g.y, g.z, g.w};
  const quad<T> r = apply_plane_map(plane_map_of<T>(quad_v(q), quad_m(q)), x, bcast_lanes(x));
  return plane<T>(r[0], r[1], r[2], r[3]);
}
template <class T>
[[nodiscard]] constexpr line<T> line_two_stage(const motor<T>& q, const line<T>& l) {
  const line_lanes<quad<T>> r =
      apply_line_map(line_map_of<T>(quad_v(q), quad_m(q)), bcast_lanes(quad<T>{l.vx, l.vy, l.vz, l.mx}),
                     bcast_lanes(quad<T>{l.mx, l.my, l.mz, l.mz}));
  return line<T>(r.lv[0], r.lv[1], r.lv[2], r.lm[0], r.lm[1], r.lm[2]);
}

// ---- the scalar rendering transform() runs for every scalar ----------------------------------
// The operations of the lanes 0..2 that reach the result (and of lane 3 where it carries u), in
// the same order, without quad's idle lanes: 33 multiplies and 39 adds for a plane (3 of them
// adds of +0, the lanes' w_only, kept so that a zero keeps the lanes' sign), 51 multiplies and 60
// adds for a line; per item once the first stage is hoisted 12 and 12, 27 and 21.
template <class T>
struct rotation_cells {
  T r[3][3];  // R[row][column]
  T d[3], dm[3], vw, mw;
};
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr rotation_cells<T> rotation_cells_of(const motor<T>& q) {
  rotation_cells<T> c{};
  const T v[3] = {q.vx, q.vy, q.vz}, m[3] = {q.mx, q.my, q.mz};
  c.vw = q.vw;
  c.mw = q.mw;
  T s[3], sq[3], o[3], g[3], a[3], b[3];
  for (int i = 0; i < 3; ++i) {
    c.d[i] = T(v[i] + v[i]);
    c.dm[i] = T(m[i] + m[i]);
  }
  for (int i = 0; i < 3; ++i) {
    s[i] = T(c.vw * c.d[i]);
    sq[i] = T(c.d[i] * v[i]);
    o[i] = T(c.d[(i + 1) % 3] * v[(i + 2) % 3]);
  }
  for (int i = 0; i < 3; ++i) {
    g[i] = T(T(1) - T(sq[(i + 1) % 3] + sq[(i + 2) % 3]));
    a[i] = T(o[i] + s[i]);
    b[i] = T(o[i] - s[i]);
  }
  // block_columns: c0 = (g0, a2, b1), c1 = (b2, g1, a0), c2 = (a1, b0, g2)
  c.r[0][0] = g[0], c.r[1][0] = a[2], c.r[2][0] = b[1];
  c.r[0][1] = b[2], c.r[1][1] = g[1], c.r[2][1] = a[0];
  c.r[0][2] = a[1], c.r[1][2] = b[0], c.r[2][2] = g[2];
  return c;
}
template <class T>
[[nodiscard]] constexpr plane<T> plane_two_stage_scalar(const motor<T>& q, const plane<T>& h) {
  const rotation_cells<T> c = rotation_cells_of(q);
  const T m[3] = {q.mx, q.my, q.mz}, g[3] = {h.x, h.y, h.z};
  T u[3];
  for (int i = 0; i < 3; ++i) {
    const T x = T(T(c.d[(i + 1) % 3] * m[(i + 2) % 3]) - T(c.d[(i + 2) % 3] * m[(i + 1) % 3]));  // 2 v×m
    u[i] = T(T(T(c.mw * c.d[i]) + x) - T(c.vw * c.dm[i]));
  }
  T r[3];
  for (int i = 0; i < 3; ++i)
    r[i] = T(T(T(c.r[i][0] * g[0]) + T(c.r[i][1] * g[1])) + T(T(c.r[i][2] * g[2]) + T(0)));
  return plane<T>(r[0], r[1], r[2], T(T(T(u[0] * g[0]) + T(u[1] * g[1])) + T(T(u[2] * g[2]) + h.w)));
}
template <class T>
[[nodiscard]] constexpr line<T> line_two_stage_scalar(const motor<T>& q, const line<T>& l) {
  const rotation_cells<T> c = rotation_cells_of(q);
  const T v[3] = {q.vx, q.vy, q.vz}, m[3] = {q.mx, q.my, q.mz};
  T pm[3], h[3], o[3], s[3], t[3][3];
  for (int i = 0; i < 3; ++i) {
    pm[i] = T(c.d[i] * m[i]);
    s[i] = T(T(c.mw * c.d[i]) + T(c.vw * c.dm[i]));
    o[i] = T(T(c.d[(i + 1) % 3] * m[(i + 2) % 3]) + T(c.dm[(i + 1) % 3] * v[(i + 2) % 3]));
  }
  T g[3], a[3], b[3];
  for (int i = 0; i < 3; ++i) {
    h[i] = T(pm[(i + 1) % 3] + pm[(i + 2) % 3]);
    g[i] = T(T(0) - T(h[i] + h[i]));
    a[i] = T(o[i] + s[i]);
    b[i] = T(o[i] - s[i]);
  }
  t[0][0] = g[0], t[1][0] = a[2], t[2][0] = b[1];
  t[0][1] = b[2], t[1][1] = g[1], t[2][1] = a[0];
  t[0][2] = a[1], t[1][2] = b[0], t[2][2] = g[2];
  const T lv[3] = {l.vx, l.vy, l.vz}, lm[3] = {l.mx, l.my, l.mz};
  T rv[3], rm[3];
  for (int i = 0; i < 3; ++i) {
    rv[i] = T(T(T(c.r[i][0] * lv[0]) + T(c.r[i][1] * lv[1])) + T(c.r[i][2] * lv[2]));
    rm[i] = T(T(T(T(c.r[i][0] * lm[0]) + T(c.r[i][1] * lm[1])) + T(c.r[i][2] * lm[2])) +
              T(T(T(t[i][0] * lv[0]) + T(t[i][1] * lv[1])) + T(t[i][2] * lv[2])));
  }
  return line<T>(rv[0], rv[1], rv[2], rm[0], rm[1], rm[2]);
}

#if RGA_HAVE_LANES
// How a per-item stage takes its operand, every lane's operations and their order the same
// (so the same bits; bench/lanes.cpp times each, rows two_stage_reg, _mem, _pair):
//   from_register: one load, the broadcasts as shuffles of it;
//   from_memory:   each coordinate broadcast from memory (AVX's vbroadcastss: a load, no
//                  shuffle; with SSE2 a load and a shuffle), the operand never loaded whole (a
//                  plane read both ways measured 2.5 times slower in bench/lanes.cpp's large
//                  function);
//   paired:        (AVX, float) two columns in one 8-lane register, so that the products of two
//                  columns that the stage sums first are one multiply: c0 x + c1 y as the two
//                  halves of [c0 c1] ⊙ [x x x x y y y y], added (one extract, one add).
enum class item_stage { from_register, from_memory, paired };
#if defined(__AVX__)
inline constexpr bool pairs_columns = true, broadcast_loads = true;
#else
inline constexpr bool pairs_columns = false, broadcast_loads = false;
#endif
// The rule, one for the three kinds: the way whose per-item stage (what a caller's loop runs once
// the first stage is hoisted) issues the fewest vector operations, shuffles counted twice as in
// transform_cost (rigid3/lane_formulas.hpp), loads not counted (they issue on the load ports); a
// broadcast from memory is a shuffle without AVX. Ties go to the register form, then memory.
// Per stage as written (g++ 12 emits these): broadcasts, other shuffles, other operations.
//   register: point 4 + 0 / 7, plane 3 + 0 / 7 (w_only's and), line 6 + 2 / 16 (lm assembled);
//   memory:   point 4 / 7, plane 4 / 7 (gw broadcast for w_only), line 6 / 16;
//   paired:   point 3 shuffles / 4 (two 8-lane multiplies, two adds), plane 3 / 6, line 1 / 11
//             (three 8-lane multiplies for R lv and T lv together, broadcasts from memory).
// So with AVX: points and planes from memory (7 against 15 and 13; measured the same as the
// register form, bench/lanes.cpp), lines paired (13 against 16 from memory and 32 from the
// register; measured 0.8 times the time of the memory form in the plain loop, 1.04 times it per
// call: the pairing of T's and R's columns costs three inserts in the first stage). With SSE2:
// points and planes from the register (15 = 15 and 13 < 15), lines from memory (28 < 32).
struct item_stage_cost {
  std::size_t reg_bcasts, reg_shuffles, reg_other, mem_bcasts, mem_other, pair_shuffles, pair_other;
  [[nodiscard]] constexpr std::size_t weight(item_stage s) const {
    switch (s) {
      case item_stage::from_register:
        return 2 * (reg_bcasts + reg_shuffles) + reg_other;
      case item_stage::from_memory:
        return (broadcast_loads ? 0 : 2 * mem_bcasts) + mem_other;
      default:
        return 2 * pair_shuffles + pair_other;
    }
  }
};
inline constexpr item_stage_cost point_item_cost{4, 0, 7, 4, 7, 3, 4}, plane_item_cost{3, 0, 7, 4, 7, 3, 6},
    line_item_cost{6, 2, 16, 6, 16, 1, 11};
template <class T, const item_stage_cost& C>
[[nodiscard]] consteval item_stage item_stage_of() {
  item_stage best = item_stage::from_register;
  if (C.weight(item_stage::from_memory) < C.weight(best)) best = item_stage::from_memory;
  if (pairs_columns && sizeof(T) == 4 && C.weight(item_stage::paired) < C.weight(best)) best = item_stage::paired;
  return best;
}
#if defined(__AVX__)
template <class T>
struct lane8 {
  typedef T type __attribute__((vector_size(8 * sizeof(T))));
};
template <class W>
[[nodiscard]] RGA_ALWAYS_INLINE auto low_half(const W& w) {
  return __builtin_shufflevector(w, w, 0, 1, 2, 3);
}
template <class W>
[[nodiscard]] RGA_ALWAYS_INLINE auto high_half(const W& w) {
  return __builtin_shufflevector(w, w, 4, 5, 6, 7);
}
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE auto paired(const V& a, const V& b) {
  return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
}
#endif

template <class T, item_stage S = item_stage_of<T, point_item_cost>()>
[[nodiscard]] RGA_ALWAYS_INLINE point<T> point_two_stage_lanes(const motor<T>& q, const point<T>& p) {
  using V = typename lane4<T>::type;
  const point_map<V> k = point_map_of<T>(load_lanes<V>(q), load_lanes<V, sizeof(V)>(q));
  point<T> out;
  static_assert(S != item_stage::paired || (pairs_columns && sizeof(T) == 4), "paired: AVX and float");
  if constexpr (S == item_stage::paired) {
#if defined(__AVX__)
    // [c0 c2] ⊙ [x z] + [c1 c3] ⊙ [y w]: the halves c0 x + c1 y and c2 z + c3 w, then their sum
    const V x = load_lanes<V>(p);
    const auto s = paired(k.c0, k.c2) * __builtin_shufflevector(x, x, 0, 0, 0, 0, 2, 2, 2, 2) +
                   paired(k.c1, k.c3) * __builtin_shufflevector(x, x, 1, 1, 1, 1, 3, 3, 3, 3);
    store_lanes(out, V(low_half(s) + high_half(s)));
#endif
  } else if constexpr (S == item_stage::from_memory) {
    store_lanes(out, apply_point_map(k, bcast4<V>{splat<V>(p.x), splat<V>(p.y), splat<V>(p.z), splat<V>(p.w)}));
  } else {
    store_lanes(out, apply_point_map(k, bcast_lanes(load_lanes<V>(p))));
  }
  return out;
}
template <class T, item_stage S = item_stage_of<T, plane_item_cost>()>
[[nodiscard]] RGA_ALWAYS_INLINE plane<T> plane_two_stage_lanes(const motor<T>& q, const plane<T>& g) {
  using V = typename lane4<T>::type;
  const columns3<V> k = plane_map_of<T>(load_lanes<V>(q), load_lanes<V, sizeof(V)>(q));
  plane<T> out;
  static_assert(S != item_stage::paired || (pairs_columns && sizeof(T) == 4), "paired: AVX and float");
  if constexpr (S == item_stage::paired) {
#if defined(__AVX__)
    // (c0 x + c1 y) as the halves of [c0 c1] ⊙ [x y], + (c2 z + w_only(g))
    const V x = load_lanes<V>(g);
    const auto s = paired(k.c0, k.c1) * __builtin_shufflevector(x, x, 0, 0, 0, 0, 1, 1, 1, 1);
    store_lanes(out, V(V(low_half(s) + high_half(s)) + V(k.c2 * lane_bcast<2>(x) + w_only(x))));
#endif
  } else if constexpr (S == item_stage::from_memory) {
    store_lanes(out, apply_plane_map(k, splat<V>(g.w), bcast4<V>{splat<V>(g.x), splat<V>(g.y), splat<V>(g.z), V{}}));
  } else {
    const V x = load_lanes<V>(g);
    store_lanes(out, apply_plane_map(k, x, bcast_lanes(x)));
  }
  return out;
}
template <class T, item_stage S = item_stage_of<T, line_item_cost>()>
[[nodiscard]] RGA_ALWAYS_INLINE line<T> line_two_stage_lanes(const motor<T>& q, const line<T>& l) {
  using V = typename lane4<T>::type;
  typedef T pair __attribute__((vector_size(2 * sizeof(T))));
  const line_map<V> k = line_map_of<T>(load_lanes<V>(q), load_lanes<V, sizeof(V)>(q));
  line_lanes<V> r;
  static_assert(S != item_stage::paired || (pairs_columns && sizeof(T) == 4), "paired: AVX and float");
  if constexpr (S == item_stage::paired) {
#if defined(__AVX__)
    // [R T] lv: the halves of ([r.c0 t.c0] x + [r.c1 t.c1] y) + [r.c2 t.c2] z, rv and T lv
    using W = typename lane8<T>::type;
    const auto b = [](const T& c) { return W{c, c, c, c, c, c, c, c}; };
    const W rt = W(paired(k.r.c0, k.t.c0) * b(l.vx) + paired(k.r.c1, k.t.c1) * b(l.vy)) + paired(k.r.c2, k.t.c2) * b(l.vz);
    r.lv = low_half(rt);
    r.lm = V(V(k.r.c0 * splat<V>(l.mx) + k.r.c1 * splat<V>(l.my)) + k.r.c2 * splat<V>(l.mz)) + V(high_half(rt));
#endif
  } else if constexpr (S == item_stage::from_memory) {
    r = apply_line_map(k, bcast4<V>{splat<V>(l.vx), splat<V>(l.vy), splat<V>(l.vz), V{}},
                       bcast4<V>{splat<V>(l.mx), splat<V>(l.my), splat<V>(l.mz), V{}});
  } else {
    // the line's loads as line_motor_lanes's (rigid3/lane_formulas.hpp)
    const V lv = load_lanes<V>(l);                    // vx vy vz mx
    const pair tail = load_lanes<pair, sizeof(V)>(l);  // my mz
    const V lm = __builtin_shufflevector(lv, __builtin_shufflevector(tail, tail, 0, 1, 0, 1), 3, 4, 5, 5);
    r = apply_line_map(k, bcast_lanes(lv), bcast_lanes(lm));
  }
  line<T> out;
  store_lanes(out, V(__builtin_shufflevector(r.lv, r.lm, 0, 1, 2, 4)));
  store_lanes<sizeof(V)>(out, pair{r.lm[1], r.lm[2]});
  return out;
}
#endif

}  // namespace detail::motion

RGA_END_NAMESPACE
