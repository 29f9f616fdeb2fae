// Shared by the bench/*.cpp files: random inputs, conversions to the hand types, naming.
//
// Benchmark names are "group/variant/type/N" (bench/run splits them on '/'); every per-item
// benchmark calls state.SetItemsProcessed(iterations × N), so items_per_second (from CPU time)
// gives the ns per item of the table.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include <rga/rga.hpp>

#include "hand_formulas.hpp"

namespace bench {

// Every array of the benchmarks starts RGA_BENCH_MISALIGN bytes (default 0, a multiple of 16)
// after a 64-byte boundary, so all variants see the same alignment whatever malloc returns (for
// large blocks glibc gives 16 mod 64, for small ones anything): 64-byte vector loads and stores
// are measurably slower across cache lines (bench/run passes MISALIGN through).
inline std::size_t misalign() {
  static const std::size_t m = [] {
    const char* e = std::getenv("RGA_BENCH_MISALIGN");
    const long v = e ? std::strtol(e, nullptr, 10) : 0;
    if (v < 0 || v >= 64 || v % 16 != 0) {
      std::fprintf(stderr, "rga_bench: RGA_BENCH_MISALIGN must be 0, 16, 32 or 48\n");
      std::exit(2);
    }
    return std::size_t(v);
  }();
  return m;
}

template <class X>
struct allocator {
  using value_type = X;
  allocator() = default;
  template <class Y>
  allocator(const allocator<Y>&) {}
  X* allocate(std::size_t n) {
    const std::size_t bytes = (n * sizeof(X) + 64 + 63) / 64 * 64;
    char* p = static_cast<char*>(std::aligned_alloc(64, bytes));
    if (!p) throw std::bad_alloc();
    return reinterpret_cast<X*>(p + misalign());
  }
  void deallocate(X* p, std::size_t) { std::free(reinterpret_cast<char*>(p) - misalign()); }
  template <class Y>
  bool operator==(const allocator<Y>&) const {
    return true;
  }
};
template <class X>
using vec = std::vector<X, allocator<X>>;

// splitmix64: fast enough to fill 8M-item arrays at start-up, and the same sequence everywhere.
struct rng {
  std::uint64_t s;
  explicit rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // uniform in [lo, hi)
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }
};

template <class T>
const char* type_name();
template <>
inline const char* type_name<float>() {
  return "float";
}
template <>
inline const char* type_name<double>() {
  return "double";
}

inline std::string name(const char* group, const char* variant, const char* type, std::size_t n) {
  return std::string(group) + "/" + variant + "/" + type + "/" + std::to_string(n);
}

// The two array sizes of the per-item transform benchmarks: in cache, and far beyond it.
inline constexpr std::size_t small_n = 4096;
inline constexpr std::size_t large_n = 8388608;
// The array size of the per-call benchmarks (composition, dense products, exp/log/...).
inline constexpr std::size_t call_n = 1024;

template <class T>
rga::point<T> random_point(rng& r, double radius = 10.0) {
  return rga::point<T>{T(r.uniform(-radius, radius)), T(r.uniform(-radius, radius)), T(r.uniform(-radius, radius))};
}

// A random unit motor: a screw about the line through two random points, built by rga's
// constructor (rigid3/motion.hpp), angle in (−π, π), displacement in (−3, 3).
template <class T>
rga::motor<T> random_motor(rng& r) {
  for (;;) {
    const rga::point<T> p = random_point<T>(r, 4.0), q = random_point<T>(r, 4.0);
    const rga::line<T> axis = rga::wedge(p, q);
    if (axis.vx * axis.vx + axis.vy * axis.vy + axis.vz * axis.vz < T(0.25)) continue;
    return rga::motor<T>::screw(axis, T(r.uniform(-3.1, 3.1)), T(r.uniform(-3.0, 3.0)));
  }
}

template <class T>
rga::line<T> random_line(rng& r) {
  return rga::wedge(random_point<T>(r), random_point<T>(r));
}

template <class T>
rga::plane<T> random_plane(rng& r) {
  return rga::plane<T>(T(r.uniform(-1, 1)), T(r.uniform(-1, 1)), T(r.uniform(-1, 1)), T(r.uniform(-10, 10)));
}

// rga value -> hand value (same numbers, unrelated type).
template <class T>
hand::motor<T> to_hand(const rga::motor<T>& q) {
  return {q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw};
}
template <class T>
hand::point<T> to_hand(const rga::point<T>& p) {
  return {p.x, p.y, p.z, p.w};
}
template <class T>
hand::line<T> to_hand(const rga::line<T>& l) {
  return {l.vx, l.vy, l.vz, l.mx, l.my, l.mz};
}
template <class T>
hand::plane<T> to_hand(const rga::plane<T>& g) {
  return {g.x, g.y, g.z, g.w};
}
template <class T>
hand::mat34<T> to_mat34(const rga::matrix4<T>& m) {
  hand::mat34<T> a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) a.m[i][j] = m[std::size_t(i)][std::size_t(j)];
  return a;
}
template <class T>
hand::mat44<T> to_mat44(const rga::matrix4<T>& m) {
  hand::mat44<T> a;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a.m[i][j] = m[std::size_t(i)][std::size_t(j)];
  return a;
}

// out[i] = f(in[i]) for i < n: the one loop every single-item variant (rga transform, rga
// sandwich, hand formula, 3×4 matrix on AoS points) is timed in, so they differ only in f.
template <class In, class Out, class F>
inline void each(const In* in, Out* out, std::size_t n, F f) {
  for (std::size_t i = 0; i < n; ++i) out[i] = f(in[i]);
}

// The timed loop of a per-item benchmark: body() processes n items.
template <class Body>
void run_items(benchmark::State& state, std::size_t n, std::size_t bytes_per_item, Body body) {
  for (auto _ : state) {
    body();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(n * bytes_per_item));
}

// ---- the self-check (bench/main.cpp runs it before any benchmark) ---------------------------

template <class T>
std::array<T, 8> comps(const hand::motor<T>& q) {
  return {q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw};
}
template <class T>
std::array<T, 4> comps(const hand::point<T>& p) {
  return {p.x, p.y, p.z, p.w};
}
template <class T>
std::array<T, 6> comps(const hand::line<T>& l) {
  return {l.vx, l.vy, l.vz, l.mx, l.my, l.mz};
}
template <class T>
std::array<T, 4> comps(const hand::plane<T>& g) {
  return {g.x, g.y, g.z, g.w};
}
template <class T>
std::array<T, 16> comps(const hand::mat44<T>& a) {
  std::array<T, 16> c{};
  for (int i = 0; i < 16; ++i) c[std::size_t(i)] = a.m[i / 4][i % 4];
  return c;
}

// 1e-4 relative for float (the brief's bound), 1e-10 for double; relative to the largest
// component of the reference (at least 1).
template <class T>
constexpr double tolerance() {
  return sizeof(T) == sizeof(float) ? 1e-4 : 1e-10;
}

template <class T, std::size_t N>
void expect_close(const char* what, const char* type, const std::array<T, N>& got, const std::array<T, N>& want) {
  double scale = 1, err = 0;
  for (std::size_t k = 0; k < N; ++k) {
    scale = std::max(scale, std::fabs(double(want[k])));
    err = std::max(err, std::fabs(double(got[k]) - double(want[k])));
  }
  if (!(err <= tolerance<T>() * scale)) {
    std::fprintf(stderr, "rga_bench self-check FAILED: %s (%s): error %g relative to %g\n  got: ", what, type,
                 err / scale, scale);
    for (const T& c : got) std::fprintf(stderr, " %.9g", double(c));
    std::fprintf(stderr, "\n want:");
    for (const T& c : want) std::fprintf(stderr, " %.9g", double(c));
    std::fprintf(stderr, "\n");
    std::abort();
  }
}

// Defined in transform.cpp, compose.cpp, dense.cpp, screw.cpp; run by main.cpp at start-up.
void self_check_transform();
void self_check_compose();
void self_check_dense();
void self_check_screw();
bool have_batch();

// Minimum time of the 8M-item cases: one pass is tens of milliseconds, so a few passes suffice.
inline constexpr double large_min_time = 0.25;

}  // namespace bench
