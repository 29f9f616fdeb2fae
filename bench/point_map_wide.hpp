// Issue 17, candidates measured in bench/lanes.cpp (not shipped): the point map's first stage on
// 8 and 16 lanes, the motor as one register (AVX-512: two-source permutes of 8 lanes, one-source
// of 16). From rigid3/two_stage.hpp's map p' = R p + pw t, read column by column with each motor
// member v_k (k = x, y, z, w) as a broadcast factor (a load from the motor in memory, no shuffle):
//   R e_j = Σ_k v_k P_jk,   t = Σ_k v_k T_k,
// where P_jk and T_k are signed members of [vx vy vz vw 2mx 2my 2mz 2mw] (the quaternion form of R:
// (vw² − |v|²) I + 2 v vᵀ + 2 vw [v]×, each product v_a v_b of an off-diagonal cell taken once in
// round a and once in round b; t = 2 (vw m + v×m − mw v)):
//   c0: vx (vx, vy, vz)  + vy (−vy, vx, −vw) + vz (−vz, vw, vx)  + vw (vw, vz, −vy)
//   c1: vx (vy, −vx, vw) + vy (vx, vy, vz)   + vz (−vw, −vz, vy) + vw (−vz, vw, vx)
//   c2: vx (vz, −vw, −vx) + vy (vw, vz, −vy) + vz (vx, vy, vz)   + vw (vy, −vx, vw)
//   t:  vx (−2mw, −2mz, 2my) + vy (2mz, −2mw, −2mx) + vz (−2my, 2mx, −2mw) + vw (2mx, 2my, 2mz)
// Lane 3 of every column: four products with the source's zero lane, so ±0 with or without
// multiply-add contraction (a cancellation such as vx vy − vy vx is not exact once contracted), then
// 1 added for t's (pw's coefficient): p'w = pw exactly. So one register of 8 lanes per two
// columns: 4 permutes, 4 multiplies, 3 adds; or all four columns in one of 16 lanes, 4 permutes of
// [y, −y] for the whole map.
// Rows (bench/lanes.cpp lanes_point/…, small and _large): wide8_pair, wide8_mem (8 lanes, item
// stage paired or from memory), wide16 (16 lanes, the item stage in the register), wide16_mem,
// wide16_bcast and wide16_bcast_mem (the same with the motor and point duplications as broadcast
// loads: 17 and 19 vector instructions per call, against the SSE baseline's 18), wide16_bcast_pair
// (its item stage on 8 lanes from merge-masked broadcast loads, 16). docs/benchmarks.md has the
// counts and figures.
#pragma once

#include <cstring>
#include <utility>

#include <rga/rga.hpp>

#if defined(__AVX512VL__) && defined(__AVX512F__)
#include <immintrin.h>

#define RGA_BENCH_WIDE_POINT_MAP 1
namespace wide_map {

typedef float v4 __attribute__((vector_size(16)));
typedef float v8 __attribute__((vector_size(32)));
typedef float v16 __attribute__((vector_size(64)));

// s in every lane (not V{} + s: that adds +0 first, a scalar add, then broadcasts from a register)
template <class V>
RGA_ALWAYS_INLINE V splat(float s) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) { return V{((void)I, s)...}; }(std::make_index_sequence<sizeof(V) / 4>{});
}
// A motor member broadcast, read as bytes (as load_lanes reads): a float member read is typed, and
// g++ hoists it out of bench/lanes.cpp's large loop (its stores are of points, which by the
// aliasing rules cannot change a motor's members), which the row means to prevent.
template <class V>
RGA_ALWAYS_INLINE V splat_member(const float& m) {
  float s;
  std::memcpy(&s, &m, sizeof s);
  return splat<V>(s);
}
// Source lanes: 0..7 = [vx vy vz vw 2mx 2my 2mz 0], 8..15 = −[vx vy vz vw 2mx 2my 2mz 2mw] (+2mw is
// never a factor; its lane is the zero every column's lane 3 takes).
#define WM_C0X 0, 1, 2, 7
#define WM_C0Y 9, 0, 11, 7
#define WM_C0Z 10, 3, 0, 7
#define WM_C0W 3, 2, 9, 7
#define WM_C1X 1, 8, 3, 7
#define WM_C1Y 0, 1, 2, 7
#define WM_C1Z 11, 10, 1, 7
#define WM_C1W 10, 3, 0, 7
#define WM_C2X 2, 11, 8, 7
#define WM_C2Y 3, 2, 9, 7
#define WM_C2Z 0, 1, 2, 7
#define WM_C2W 1, 8, 3, 7
#define WM_TX 15, 14, 5, 7
#define WM_TY 6, 15, 12, 7
#define WM_TZ 13, 4, 15, 7
#define WM_TW 4, 5, 6, 7

template <class W, int... I, class V>
RGA_ALWAYS_INLINE W perm(const V& a, const V& b) {
  W r = __builtin_shufflevector(a, b, I...);
  rga::detail::lanes::keep_shuffle(r);
  return r;
}
using rga::detail::motion::load_lanes;
using rga::detail::motion::store_lanes;

struct map8 {
  v8 a, b;  // [c0 c2], [c1 t] (the pairing of two_stage.hpp's paired item stage)
};
RGA_ALWAYS_INLINE map8 point_map8(const rga::motor<float>& q) {
  const v8 m = load_lanes<v8>(q), y = m * v8{1, 1, 1, 1, 2, 2, 2, 0}, n = m * v8{-1, -1, -1, -1, -2, -2, -2, -2};
  const v8 bx = splat_member<v8>(q.vx), by = splat_member<v8>(q.vy), bz = splat_member<v8>(q.vz), bw = splat_member<v8>(q.vw);
  map8 k;
  k.a = v8(bx * perm<v8, WM_C0X, WM_C2X>(y, n) + by * perm<v8, WM_C0Y, WM_C2Y>(y, n)) +
        v8(bz * perm<v8, WM_C0Z, WM_C2Z>(y, n) + bw * perm<v8, WM_C0W, WM_C2W>(y, n));
  k.b = v8(v8(bx * perm<v8, WM_C1X, WM_TX>(y, n) + by * perm<v8, WM_C1Y, WM_TY>(y, n)) +
           v8(bz * perm<v8, WM_C1Z, WM_TZ>(y, n) + bw * perm<v8, WM_C1W, WM_TW>(y, n))) +
        v8{-0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, 1.0f};
  return k;
}
RGA_ALWAYS_INLINE v4 lo(const v8& w) { return __builtin_shufflevector(w, w, 0, 1, 2, 3); }
RGA_ALWAYS_INLINE v4 hi(const v8& w) { return __builtin_shufflevector(w, w, 4, 5, 6, 7); }

// The 8-lane map, then the paired item stage ([c0 c2] [x z] + [c1 t] [y w], halves added).
RGA_ALWAYS_INLINE rga::point<float> point8_paired(const rga::motor<float>& q, const rga::point<float>& p) {
  const map8 k = point_map8(q);
  const v4 x = load_lanes<v4>(p);
  const v8 s = k.a * __builtin_shufflevector(x, x, 0, 0, 0, 0, 2, 2, 2, 2) + k.b * __builtin_shufflevector(x, x, 1, 1, 1, 1, 3, 3, 3, 3);
  const v4 r = lo(s) + hi(s);
  rga::point<float> out;
  store_lanes(out, r);
  return out;
}
// The 8-lane map, then the item stage from memory (4 broadcast loads, 4 multiplies, 3 adds).
RGA_ALWAYS_INLINE rga::point<float> point8_memory(const rga::motor<float>& q, const rga::point<float>& p) {
  const map8 k = point_map8(q);
  const v4 r = v4(lo(k.a) * splat<v4>(p.x) + lo(k.b) * splat<v4>(p.y)) + v4(hi(k.a) * splat<v4>(p.z) + hi(k.b) * splat<v4>(p.w));
  rga::point<float> out;
  store_lanes(out, r);
  return out;
}

// The map's columns from s = [y, −y] (16 lanes): [c0 c2 c1 t] = Σ_k q_k · (signed members of s),
// lane 15 the 1 of t's w.
RGA_ALWAYS_INLINE v16 map16_from(const rga::motor<float>& q, const v16& s) {
  const v16 bx = splat_member<v16>(q.vx), by = splat_member<v16>(q.vy), bz = splat_member<v16>(q.vz), bw = splat_member<v16>(q.vw);
  return v16(v16(bx * perm<v16, WM_C0X, WM_C2X, WM_C1X, WM_TX>(s, s) + by * perm<v16, WM_C0Y, WM_C2Y, WM_C1Y, WM_TY>(s, s)) +
             v16(bz * perm<v16, WM_C0Z, WM_C2Z, WM_C1Z, WM_TZ>(s, s) + bw * perm<v16, WM_C0W, WM_C2W, WM_C1W, WM_TW>(s, s))) +
         v16{-0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, -0.0f, 1.0f};
}

// The item stage on 16 lanes: k ⊙ [x x x x z z z z y y y y w w w w] (one permute of the point
// duplicated to x16), the 256-bit halves added, then the 128-bit halves.
RGA_ALWAYS_INLINE rga::point<float> item16(const v16& k, const v16& x16) {
  const v16 u = k * perm<v16, 0, 0, 0, 0, 2, 2, 2, 2, 1, 1, 1, 1, 3, 3, 3, 3>(x16, x16);
  const v8 h = v8(__builtin_shufflevector(u, u, 0, 1, 2, 3, 4, 5, 6, 7)) + v8(__builtin_shufflevector(u, u, 8, 9, 10, 11, 12, 13, 14, 15));
  const v4 r = lo(h) + hi(h);
  rga::point<float> out;
  store_lanes(out, r);
  return out;
}
// The item stage from memory: the map's columns taken out (three extracts), then 4 broadcast
// loads of the point, 4 multiplies, 3 adds.
RGA_ALWAYS_INLINE rga::point<float> item16_memory(const v16& k, const rga::point<float>& p) {
  const v4 c0 = __builtin_shufflevector(k, k, 0, 1, 2, 3), c2 = __builtin_shufflevector(k, k, 4, 5, 6, 7),
           c1 = __builtin_shufflevector(k, k, 8, 9, 10, 11), t = __builtin_shufflevector(k, k, 12, 13, 14, 15);
  const v4 r = v4(c0 * splat<v4>(p.x) + c1 * splat<v4>(p.y)) + v4(c2 * splat<v4>(p.z) + t * splat<v4>(p.w));
  rga::point<float> out;
  store_lanes(out, r);
  return out;
}

// 16 lanes: [c0 c2 c1 t] in one register from one source [y, −y], then [c0 c2 c1 t] ⊙ [x z y w]
// (one permute of the point), the 256-bit halves added, then the 128-bit halves.
// [c0 c2 c1 t] in one register of 16 lanes, from one source [y, −y].
RGA_ALWAYS_INLINE v16 point_map16(const rga::motor<float>& q) {
  // [y, −y] as one multiply of the motor read twice (a 256-bit broadcast load)
  const v8 m = load_lanes<v8>(q);
  const v16 s = v16(__builtin_shufflevector(m, m, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7)) *
                v16{1, 1, 1, 1, 2, 2, 2, 0, -1, -1, -1, -1, -2, -2, -2, -2};
  return map16_from(q, s);
}
RGA_ALWAYS_INLINE rga::point<float> point16(const rga::motor<float>& q, const rga::point<float>& p) {
  const v16 k = point_map16(q);
  const v4 x = load_lanes<v4>(p);
  const v8 x8 = __builtin_shufflevector(x, x, 0, 1, 2, 3, 0, 1, 2, 3);  // two steps: one step from 4 lanes to 16
  const v16 x16 = __builtin_shufflevector(x8, x8, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7);  // went through memory
  return item16(k, x16);
}
// The same with both 128- and 256-bit duplications as broadcast loads (intrinsics, the zero-masked ones: the others
// trip g++ 12's -Wmaybe-uninitialized in its own header; g++ emits a
// load and a shuffle for the vector-extension forms above): the motor read as [q, q], the point as
// [p, p, p, p].
RGA_ALWAYS_INLINE v16 point_map16_bcast(const rga::motor<float>& q) {
  const v16 s = v16(_mm512_castpd_ps(_mm512_maskz_broadcast_f64x4(0xff, _mm256_loadu_pd(reinterpret_cast<const double*>(&q))))) *
                v16{1, 1, 1, 1, 2, 2, 2, 0, -1, -1, -1, -1, -2, -2, -2, -2};
  return map16_from(q, s);
}
RGA_ALWAYS_INLINE rga::point<float> point16_bcast(const rga::motor<float>& q, const rga::point<float>& p) {
  const v16 k = point_map16_bcast(q);
  const v16 x16 = v16(_mm512_maskz_broadcast_f32x4(0xffff, _mm_loadu_ps(&p.x)));
  return item16(k, x16);
}

// The broadcast-load map, then the item stage from memory (the columns taken out in the first stage).
RGA_ALWAYS_INLINE rga::point<float> point16_bcast_memory(const rga::motor<float>& q, const rga::point<float>& p) {
  const v16 k = point_map16_bcast(q);
  return item16_memory(k, p);
}

// The broadcast-load map, then a paired item stage whose operands are broadcast loads:
// [c0 c2] ⊙ [x x x x z z z z] + [c1 t] ⊙ [y y y y w w w w], each operand a broadcast load and a
// merge-masked one (AVX-512VL), the halves added; the map's halves taken apart once (one extract).
RGA_ALWAYS_INLINE rga::point<float> point16_bcast_paired(const rga::motor<float>& q, const rga::point<float>& p) {
  const v16 k = point_map16_bcast(q);
  const v8 a = __builtin_shufflevector(k, k, 0, 1, 2, 3, 4, 5, 6, 7), b = __builtin_shufflevector(k, k, 8, 9, 10, 11, 12, 13, 14, 15);
  const auto pair_of = [](const float& lo, const float& hi) {
    return v8(_mm256_mask_broadcastss_ps(_mm256_broadcastss_ps(_mm_load_ss(&lo)), 0xf0, _mm_load_ss(&hi)));
  };
  const v8 s8 = a * pair_of(p.x, p.z) + b * pair_of(p.y, p.w);
  const v4 r = lo(s8) + hi(s8);
  rga::point<float> out;
  store_lanes(out, r);
  return out;
}

// The 16-lane map, its columns taken out once (three extracts, in the first stage), then the item
// stage from memory (4 broadcast loads, 4 multiplies, 3 adds).
RGA_ALWAYS_INLINE rga::point<float> point16_memory(const rga::motor<float>& q, const rga::point<float>& p) {
  const v16 k = point_map16(q);
  return item16_memory(k, p);
}

}  // namespace wide_map
#endif
