// Issue 17: rga's per-item kernels (core/lane_kernel.hpp) against the talk's scalar formulas
// (bench/hand_formulas.hpp) and a hand-written SSE baseline (bench/hand_sse.hpp), float, one unit
// screw motor, 4096 items in cache; built as rga_bench_lanes (the build's flags) and
// rga_bench_lanes_o2 (-O2 for plain x86-64), see bench/CMakeLists.txt.
//
// Rows are group/variant/float/n:
//   small: the loop alone (bench::each), every kernel inlined into it;
//   large: a function doing other work per item (a running sum of the results) that reads the
//          motor through a pointer the result stores may alias, so nothing computed from the
//          motor alone can be hoisted out of the loop: each call does all its work;
//   columns: rga's batch over point columns, the arrays at a 64-byte boundary (aligned) and 16
//          bytes past one (offset16).
//   lanes_point/wide8_pair, wide8_mem, wide16 (AVX-512 builds only): the point in two stages with
//          the first stage on 8 or 16 lanes (bench/point_map_wide.hpp), candidates not shipped.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <rga/rga.hpp>

#include "hand_formulas.hpp"
#include "hand_sse.hpp"
#include "point_map_wide.hpp"

namespace {

constexpr std::size_t n_items = 4096;

struct rng {
  std::uint64_t s;
  explicit rng(std::uint64_t seed) : s(seed) {}
  double uniform(double lo, double hi) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * double(z >> 11) * 0x1.0p-53;
  }
};

// A 64-byte aligned float array starting Offset bytes past the boundary.
struct buffer {
  char* raw;
  float* p;
  buffer(std::size_t n, std::size_t offset) {
    raw = static_cast<char*>(std::aligned_alloc(64, (n * sizeof(float) + 128) / 64 * 64));
    p = reinterpret_cast<float*>(raw + offset);
    std::memset(p, 0, n * sizeof(float));
  }
  ~buffer() { std::free(raw); }
  buffer(const buffer&) = delete;
  buffer& operator=(const buffer&) = delete;
};

template <class X>
X* items(buffer& b) {
  return reinterpret_cast<X*>(b.p);
}

rga::point<float> random_point(rng& r) {
  return rga::point<float>(float(r.uniform(-10, 10)), float(r.uniform(-10, 10)), float(r.uniform(-10, 10)), 1.0f);
}
rga::motor<float> random_motor(rng& r) {
  for (;;) {
    const rga::line<float> axis = rga::wedge(random_point(r), random_point(r));
    if (axis.vx * axis.vx + axis.vy * axis.vy + axis.vz * axis.vz < 0.25f) continue;
    return rga::motor<float>::screw(axis, float(r.uniform(-3.1, 3.1)), float(r.uniform(-3.0, 3.0)));
  }
}

// The operator of a sandwich as the large function's first operand (large reads q[i] when Q is
// the item type).
template <class X>
struct boxed {
  X q;
};

struct data {
  rga::motor<float> q;
  boxed<rga::motor<float>> qbox;
  boxed<rga::flector<float>> fbox;  // a flector of the motor's numbers (the sandwich is exact for any)
  hand::motor<float> hq;
  buffer pin{4 * n_items, 0}, pout{4 * n_items, 0}, lin{6 * n_items, 0}, lout{6 * n_items, 0}, gin{4 * n_items, 0},
      gout{4 * n_items, 0}, ma{8 * n_items, 0}, mb{8 * n_items, 0}, mc{8 * n_items, 0};
  std::vector<buffer*> cols;  // x y z in, x y z out: aligned then offset by 16 bytes
  data() {
    rng r(1717);
    q = random_motor(r);
    hq = {q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw};
    qbox.q = q;
    fbox.q = rga::flector<float>(q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw);
    for (std::size_t k = 0; k < 12; ++k) cols.push_back(new buffer(n_items, k < 6 ? 0 : 16));
    for (std::size_t i = 0; i < n_items; ++i) {
      const rga::point<float> p = random_point(r);
      items<rga::point<float>>(pin)[i] = p;
      for (std::size_t k = 0; k < 3; ++k) cols[k]->p[i] = cols[6 + k]->p[i] = (&p.x)[k];
      items<rga::line<float>>(lin)[i] = rga::wedge(p, random_point(r));
      items<rga::plane<float>>(gin)[i] = rga::plane<float>(float(r.uniform(-1, 1)), float(r.uniform(-1, 1)),
                                                           float(r.uniform(-1, 1)), float(r.uniform(-10, 10)));
      items<rga::motor<float>>(ma)[i] = random_motor(r);
      items<rga::motor<float>>(mb)[i] = random_motor(r);
    }
  }
};
data& the_data() {
  static data d;
  return d;
}

template <class Body>
void timed(benchmark::State& st, Body body) {
  for (auto _ : st) {
    body();
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n_items));
}

template <class In, class Out, class F>
RGA_ALWAYS_INLINE void each(const In* in, Out* out, std::size_t n, F f) {
  for (std::size_t i = 0; i < n; ++i) out[i] = f(in[i]);
}

// The large function: other work around each call, and the motor re-read every item (for the
// motor product, q is the array of first operands, read at i).
template <class Q, class In, class Out, class F>
[[gnu::noinline]] float large(const Q* q, const In* in, Out* out, std::size_t n, F f) {
  float sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const In x = in[i];
    if constexpr (std::is_same_v<Q, In>)
      out[i] = f(q[i], x);
    else
      out[i] = f(*q, x);
    float s[sizeof(Out) / sizeof(float)];
    std::memcpy(s, &out[i], sizeof s);
    sum += s[0] * 0.5f - s[1];
  }
  return sum;
}

void reg(const std::string& name, void (*f)(benchmark::State&)) {
  benchmark::RegisterBenchmark(name.c_str(), f)
      ->Repetitions(25)
      ->ReportAggregatesOnly(true)
      ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

float sink;

// The motor product ⟇ by one of its forms (bench rows lanes_motor/packed16, packed32, scalar).
using motor_plan = rga::detail::binary_plan<rga::rigid3, rga::ops::geometric_antiproduct, rga::shape_of<rga::motor<float>>,
                                            rga::shape_of<rga::motor<float>>>;
using motor_pos = rga::detail::memory_positions<rga::motor<float>>;
template <std::size_t W>
struct motor_packed {
  using K = rga::detail::lanes::packed_kernel<float, motor_plan, motor_plan::term_count, 8, 8, 8, motor_pos, motor_pos,
                                              motor_pos, W>;
  RGA_ALWAYS_INLINE rga::motor<float> operator()(const rga::motor<float>& a, const rga::motor<float>& b) const {
    rga::motor<float> r;
    rga::detail::lanes::packed_emit<K, motor_pos, motor_pos, 8, 8, 8>(static_cast<void*>(&r), rga::detail::slot_pointers(a),
                                                                     rga::detail::slot_pointers(b));
    return r;
  }
};
struct motor_scalar {
  RGA_ALWAYS_INLINE rga::motor<float> operator()(const rga::motor<float>& a, const rga::motor<float>& b) const {
    std::array<float, 8> r;
    rga::detail::emit<float, motor_plan>(r.data(), rga::detail::slot_pointers(a), rga::detail::slot_pointers(b),
                                         std::make_index_sequence<motor_plan::term_count>{});
    return rga::motor<float>(rga::make_result<rga::rigid3, float, motor_plan::shape>(r));
  }
};
template <class F>
void register_motor_form(const char* name) {
  using M = rga::motor<float>;
  const std::string t = "/float/" + std::to_string(n_items);
  reg(std::string("lanes_motor/") + name + t, [](benchmark::State& st) {
    auto& d = the_data();
    const M *a = items<M>(d.ma), *b = items<M>(d.mb);
    M* c = items<M>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = F{}(a[i], b[i]);
    });
  });
  reg(std::string("lanes_motor/") + name + "_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] { sink = large(items<M>(d.ma), items<M>(d.mb), items<M>(d.mc), n_items, F{}); });
  });
}

template <class U, class H>
void register_kind(const char* kind, buffer data::*in, buffer data::*out) {
  const std::string g = std::string("lanes_") + kind + "/";
  const std::string t = "/float/" + std::to_string(n_items);
  static buffer data::*s_in = in;
  static buffer data::*s_out = out;
  reg(g + "formula" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const hand::motor<float> q = d.hq;
    timed(st, [&] { each(items<H>(d.*s_in), items<H>(d.*s_out), n_items, [q](const H& x) { return hand::transform(q, x); }); });
  });
  reg(g + "rga_transform" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const rga::motor<float> q = d.q;
    timed(st, [&] { each(items<U>(d.*s_in), items<U>(d.*s_out), n_items, [q](const U& x) { return rga::transform(q, x); }); });
  });
  reg(g + "rga_sandwich" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const rga::motor<float> q = d.q;
    timed(st, [&] { each(items<U>(d.*s_in), items<U>(d.*s_out), n_items, [q](const U& x) { return U(rga::sandwich(q, x)); }); });
  });
  reg(g + "formula_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(&d.hq, items<H>(d.*s_in), items<H>(d.*s_out), n_items,
                   [](const hand::motor<float>& q, const H& x) { return hand::transform(q, x); });
    });
  });
  reg(g + "rga_transform_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(&d.q, items<U>(d.*s_in), items<U>(d.*s_out), n_items,
                   [](const rga::motor<float>& q, const U& x) { return rga::transform(q, x); });
    });
  });
  reg(g + "rga_sandwich_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(&d.q, items<U>(d.*s_in), items<U>(d.*s_out), n_items,
                   [](const rga::motor<float>& q, const U& x) { return U(rga::sandwich(q, x)); });
    });
  });
}

// A per-item kernel f(q, x) of rga's internals (the forms transform may take), small and large.
template <class U, class F>
void register_form(const char* kind, const char* variant, buffer data::*in, buffer data::*out) {
  const std::string g = std::string("lanes_") + kind + "/" + variant;
  const std::string t = "/float/" + std::to_string(n_items);
  static buffer data::*s_in = in;
  static buffer data::*s_out = out;
  reg(g + t, [](benchmark::State& st) {
    auto& d = the_data();
    const rga::motor<float> q = d.q;
    timed(st, [&] { each(items<U>(d.*s_in), items<U>(d.*s_out), n_items, [q](const U& x) { return F{}(q, x); }); });
  });
  reg(g + "_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] { sink = large(&d.q, items<U>(d.*s_in), items<U>(d.*s_out), n_items, F{}); });
  });
}
struct point_formula_lanes {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const {
    return rga::detail::motion::point_motor_lanes(q, p);
  }
};
struct point_two_stage {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const {
    return rga::detail::motion::point_two_stage_lanes(q, p);
  }
};
struct plane_formula_lanes {
  rga::plane<float> operator()(const rga::motor<float>& q, const rga::plane<float>& p) const {
    return rga::detail::motion::plane_motor_lanes(q, p);
  }
};
struct plane_two_stage {
  rga::plane<float> operator()(const rga::motor<float>& q, const rga::plane<float>& p) const {
    return rga::detail::motion::plane_two_stage_lanes(q, p);
  }
};
struct line_formula_lanes {
  rga::line<float> operator()(const rga::motor<float>& q, const rga::line<float>& p) const {
    return rga::detail::motion::line_motor_lanes(q, p);
  }
};
struct line_two_stage {
  rga::line<float> operator()(const rga::motor<float>& q, const rga::line<float>& p) const {
    return rga::detail::motion::line_two_stage_lanes(q, p);
  }
};

// rga::sandwich's two forms for a float motor, timed directly whatever sandwich itself runs: the
// quadratic lane form (expr/quadratic_lanes.hpp) and the scalar fused kernel (sandwich_operator).
template <class U, class X = rga::motor<float>>
struct sandwich_quadratic {
  RGA_ALWAYS_INLINE U operator()(const X& q, const U& x) const {
    using plan = rga::detail::sandwich_plan<rga::rigid3, rga::shape_of<X>, rga::shape_of<U>>;
    return U(plan::template eval_quadratic_lanes<float, float, rga::detail::memory_positions<X>>(q, x));
  }
};
template <class U, class X = rga::motor<float>>
struct sandwich_fused {
  RGA_ALWAYS_INLINE U operator()(const X& q, const U& x) const {
    return U(rga::sandwich_operator<rga::rigid3, float, rga::shape_of<X>, rga::shape_of<U>>(q)(x));
  }
};

template <class U, class X>
struct sandwich_chosen {
  RGA_ALWAYS_INLINE U operator()(const X& q, const U& x) const { return U(rga::sandwich(q, x)); }
};
// X ⟇ u ⟇ X̰ of 8-float items (motors, or flectors of motors' numbers) by F, small and large.
template <class X, class U, class F>
void register_sandwich_of_8(const char* group, const char* variant, boxed<X> data::*box) {
  static_assert(sizeof(U) == 8 * sizeof(float));
  static boxed<X> data::*s_box = box;
  const std::string g = std::string(group) + "/" + variant, t = "/float/" + std::to_string(n_items);
  reg(g + t, [](benchmark::State& st) {
    auto& d = the_data();
    const X q = (d.*s_box).q;
    timed(st, [&] { each(items<U>(d.ma), items<U>(d.mc), n_items, [q](const U& x) { return F{}(q, x); }); });
  });
  reg(g + "_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(&(d.*s_box), items<U>(d.ma), items<U>(d.mc), n_items, [](const boxed<X>& b, const U& x) { return F{}(b.q, x); });
    });
  });
}
template <class X, class U>
void register_sandwich_forms(const char* group, boxed<X> data::*box) {
  register_sandwich_of_8<X, U, sandwich_chosen<U, X>>(group, "rga_sandwich", box);
  register_sandwich_of_8<X, U, sandwich_quadratic<U, X>>(group, "sandwich_quadratic", box);
  register_sandwich_of_8<X, U, sandwich_fused<U, X>>(group, "sandwich_fused", box);
}

// The two-stage forms with each way of taking the operand in the per-item stage
// (rigid3/two_stage.hpp's item_stage; the rule picks one per kind and target for transform()).
using rga::detail::motion::item_stage;
template <item_stage Memory>
struct point_two_stage_at {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const {
    return rga::detail::motion::point_two_stage_lanes<float, Memory>(q, p);
  }
};
template <item_stage Memory>
struct plane_two_stage_at {
  rga::plane<float> operator()(const rga::motor<float>& q, const rga::plane<float>& p) const {
    return rga::detail::motion::plane_two_stage_lanes<float, Memory>(q, p);
  }
};
template <item_stage Memory>
struct line_two_stage_at {
  rga::line<float> operator()(const rga::motor<float>& q, const rga::line<float>& p) const {
    return rga::detail::motion::line_two_stage_lanes<float, Memory>(q, p);
  }
};

#if RGA_BENCH_WIDE_POINT_MAP
struct point_wide8_paired {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const { return wide_map::point8_paired(q, p); }
};
struct point_wide8_memory {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const { return wide_map::point8_memory(q, p); }
};
struct point_wide16 {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const { return wide_map::point16(q, p); }
};
struct point_wide16_bcast {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const { return wide_map::point16_bcast(q, p); }
};
struct point_wide16_bcast_memory {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const {
    return wide_map::point16_bcast_memory(q, p);
  }
};
struct point_wide16_bcast_paired {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const {
    return wide_map::point16_bcast_paired(q, p);
  }
};
struct point_wide16_memory {
  rga::point<float> operator()(const rga::motor<float>& q, const rga::point<float>& p) const { return wide_map::point16_memory(q, p); }
};
#endif

const bool registered = [] {
  register_kind<rga::point<float>, hand::point<float>>("point", &data::pin, &data::pout);
  register_kind<rga::line<float>, hand::line<float>>("line", &data::lin, &data::lout);
  register_kind<rga::plane<float>, hand::plane<float>>("plane", &data::gin, &data::gout);
  register_form<rga::point<float>, point_formula_lanes>("point", "lane_formula", &data::pin, &data::pout);
  register_form<rga::point<float>, point_two_stage>("point", "two_stage", &data::pin, &data::pout);
  register_form<rga::plane<float>, plane_formula_lanes>("plane", "lane_formula", &data::gin, &data::gout);
  register_form<rga::plane<float>, plane_two_stage>("plane", "two_stage", &data::gin, &data::gout);
  register_form<rga::line<float>, line_formula_lanes>("line", "lane_formula", &data::lin, &data::lout);
  register_form<rga::line<float>, line_two_stage>("line", "two_stage", &data::lin, &data::lout);
  register_form<rga::point<float>, point_two_stage_at<item_stage::from_register>>("point", "two_stage_reg", &data::pin, &data::pout);
  register_form<rga::point<float>, point_two_stage_at<item_stage::from_memory>>("point", "two_stage_mem", &data::pin, &data::pout);
#if defined(__AVX__)
    register_form<rga::point<float>, point_two_stage_at<item_stage::paired>>("point", "two_stage_pair", &data::pin, &data::pout);
#endif
  register_form<rga::plane<float>, plane_two_stage_at<item_stage::from_register>>("plane", "two_stage_reg", &data::gin, &data::gout);
  register_form<rga::plane<float>, plane_two_stage_at<item_stage::from_memory>>("plane", "two_stage_mem", &data::gin, &data::gout);
#if defined(__AVX__)
    register_form<rga::plane<float>, plane_two_stage_at<item_stage::paired>>("plane", "two_stage_pair", &data::gin, &data::gout);
#endif
  register_form<rga::line<float>, line_two_stage_at<item_stage::from_register>>("line", "two_stage_reg", &data::lin, &data::lout);
  register_form<rga::line<float>, line_two_stage_at<item_stage::from_memory>>("line", "two_stage_mem", &data::lin, &data::lout);
#if defined(__AVX__)
    register_form<rga::line<float>, line_two_stage_at<item_stage::paired>>("line", "two_stage_pair", &data::lin, &data::lout);
#endif
#if RGA_BENCH_WIDE_POINT_MAP
  register_form<rga::point<float>, point_wide8_paired>("point", "wide8_pair", &data::pin, &data::pout);
  register_form<rga::point<float>, point_wide8_memory>("point", "wide8_mem", &data::pin, &data::pout);
  register_form<rga::point<float>, point_wide16>("point", "wide16", &data::pin, &data::pout);
  register_form<rga::point<float>, point_wide16_memory>("point", "wide16_mem", &data::pin, &data::pout);
  register_form<rga::point<float>, point_wide16_bcast>("point", "wide16_bcast", &data::pin, &data::pout);
  register_form<rga::point<float>, point_wide16_bcast_memory>("point", "wide16_bcast_mem", &data::pin, &data::pout);
  register_form<rga::point<float>, point_wide16_bcast_paired>("point", "wide16_bcast_pair", &data::pin, &data::pout);
#endif
  register_form<rga::point<float>, sandwich_quadratic<rga::point<float>>>("point", "sandwich_quadratic", &data::pin, &data::pout);
  register_form<rga::point<float>, sandwich_fused<rga::point<float>>>("point", "sandwich_fused", &data::pin, &data::pout);
  register_form<rga::line<float>, sandwich_quadratic<rga::line<float>>>("line", "sandwich_quadratic", &data::lin, &data::lout);
  register_form<rga::line<float>, sandwich_fused<rga::line<float>>>("line", "sandwich_fused", &data::lin, &data::lout);
  register_form<rga::plane<float>, sandwich_quadratic<rga::plane<float>>>("plane", "sandwich_quadratic", &data::gin, &data::gout);
  register_form<rga::plane<float>, sandwich_fused<rga::plane<float>>>("plane", "sandwich_fused", &data::gin, &data::gout);
  const std::string t = "/float/" + std::to_string(n_items);
  // sandwiches of 8-float items: what rga::sandwich runs, and its two forms
  register_sandwich_forms<rga::motor<float>, rga::motor<float>>("lanes_motor_sandwich", &data::qbox);
  register_sandwich_forms<rga::motor<float>, rga::flector<float>>("lanes_motor_flector_sandwich", &data::qbox);
  register_sandwich_forms<rga::flector<float>, rga::motor<float>>("lanes_flector_motor_sandwich", &data::fbox);
  using HP = hand::point<float>;
  // the floor of every per-item row: the items copied (the loop's loads and stores alone)
  reg("lanes_point/copy" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] { each(items<rga::point<float>>(d.pin), items<rga::point<float>>(d.pout), n_items, [](const rga::point<float>& x) { return x; }); });
  });
  reg("lanes_line/copy" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] { each(items<rga::line<float>>(d.lin), items<rga::line<float>>(d.lout), n_items, [](const rga::line<float>& x) { return x; }); });
  });
  reg("lanes_point/sse" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const hand::motor<float> q = d.hq;
    timed(st, [&] { each(items<HP>(d.pin), items<HP>(d.pout), n_items, [q](const HP& x) { return hand_sse::transform(q, x); }); });
  });
  reg("lanes_point/sse_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(&d.hq, items<HP>(d.pin), items<HP>(d.pout), n_items,
                   [](const hand::motor<float>& q, const HP& x) { return hand_sse::transform(q, x); });
    });
  });
  for (const int off : {0, 16}) {
    const std::string v = off == 0 ? "columns_aligned" : "columns_offset16";
    reg("lanes_point/" + v + t, off == 0 ? +[](benchmark::State& st) {
      auto& d = the_data();
      timed(st, [&] {
        rga::transform(d.q, rga::point_columns<const float>{std::span<const float>(d.cols[0]->p, n_items),
                                                            std::span<const float>(d.cols[1]->p, n_items),
                                                            std::span<const float>(d.cols[2]->p, n_items), {}},
                       rga::point_columns<float>{std::span<float>(d.cols[3]->p, n_items), std::span<float>(d.cols[4]->p, n_items),
                                                 std::span<float>(d.cols[5]->p, n_items), {}});
      });
    } : +[](benchmark::State& st) {
      auto& d = the_data();
      timed(st, [&] {
        rga::transform(d.q, rga::point_columns<const float>{std::span<const float>(d.cols[6]->p, n_items),
                                                            std::span<const float>(d.cols[7]->p, n_items),
                                                            std::span<const float>(d.cols[8]->p, n_items), {}},
                       rga::point_columns<float>{std::span<float>(d.cols[9]->p, n_items), std::span<float>(d.cols[10]->p, n_items),
                                                 std::span<float>(d.cols[11]->p, n_items), {}});
      });
    });
  }
  using M = rga::motor<float>;
  using HM = hand::motor<float>;
  reg("lanes_motor/formula" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const HM *a = items<HM>(d.ma), *b = items<HM>(d.mb);
    HM* c = items<HM>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = hand::compose(a[i], b[i]);
    });
  });
  reg("lanes_motor/rga" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const M *a = items<M>(d.ma), *b = items<M>(d.mb);
    M* c = items<M>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = M(rga::geometric_antiproduct(a[i], b[i]));
    });
  });
  reg("lanes_motor/formula_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(items<HM>(d.ma), items<HM>(d.mb), items<HM>(d.mc), n_items,
                   [](const HM& a, const HM& b) { return hand::compose(a, b); });
    });
  });
  reg("lanes_motor/rga_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(items<M>(d.ma), items<M>(d.mb), items<M>(d.mc), n_items,
                   [](const M& a, const M& b) { return M(rga::geometric_antiproduct(a, b)); });
    });
  });
  reg("lanes_motor/sse_large" + t, [](benchmark::State& st) {
    auto& d = the_data();
    timed(st, [&] {
      sink = large(items<HM>(d.ma), items<HM>(d.mb), items<HM>(d.mc), n_items,
                   [](const HM& a, const HM& b) { return hand_sse::compose(a, b); });
    });
  });
  reg("lanes_motor/sse" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const HM *a = items<HM>(d.ma), *b = items<HM>(d.mb);
    HM* c = items<HM>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = hand_sse::compose(a[i], b[i]);
    });
  });
  // chained products, the intermediate in registers: (a b) c, where the product's broadcast
  // operand c comes from memory, and a (b c), where it is the intermediate (c: the array a read
  // backwards); the same loop for the formula and the SSE baseline
  reg("lanes_motor/formula_chain" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const HM *a = items<HM>(d.ma), *b = items<HM>(d.mb);
    HM* c = items<HM>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = hand::compose(hand::compose(a[i], b[i]), a[n_items - 1 - i]);
    });
  });
  reg("lanes_motor/sse_chain" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const HM *a = items<HM>(d.ma), *b = items<HM>(d.mb);
    HM* c = items<HM>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = hand_sse::compose(hand_sse::compose(a[i], b[i]), a[n_items - 1 - i]);
    });
  });
  reg("lanes_motor/rga_chain" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const M *a = items<M>(d.ma), *b = items<M>(d.mb);
    M* c = items<M>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i)
        c[i] = M(rga::geometric_antiproduct(M(rga::geometric_antiproduct(a[i], b[i])), a[n_items - 1 - i]));
    });
  });
  reg("lanes_motor/formula_chain_right" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const HM *a = items<HM>(d.ma), *b = items<HM>(d.mb);
    HM* c = items<HM>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = hand::compose(a[i], hand::compose(b[i], a[n_items - 1 - i]));
    });
  });
  reg("lanes_motor/sse_chain_right" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const HM *a = items<HM>(d.ma), *b = items<HM>(d.mb);
    HM* c = items<HM>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i) c[i] = hand_sse::compose(a[i], hand_sse::compose(b[i], a[n_items - 1 - i]));
    });
  });
  reg("lanes_motor/rga_chain_right" + t, [](benchmark::State& st) {
    auto& d = the_data();
    const M *a = items<M>(d.ma), *b = items<M>(d.mb);
    M* c = items<M>(d.mc);
    timed(st, [&] {
      for (std::size_t i = 0; i < n_items; ++i)
        c[i] = M(rga::geometric_antiproduct(a[i], M(rga::geometric_antiproduct(b[i], a[n_items - 1 - i]))));
    });
  });
  // the forms the motor product may take, whatever the rule picks: the packed kernel in 16-byte
  // lanes (and in 32-byte ones where the target has them), the scalar kernel
  register_motor_form<motor_packed<4>>("packed16");
  if constexpr (rga::detail::lanes::lane_bytes >= 32) register_motor_form<motor_packed<8>>("packed32");
  register_motor_form<motor_scalar>("scalar");
  return true;
}();

template <std::size_t N>
void expect_close(const char* what, const float* got, const float* want) {
  double scale = 1, err = 0;
  for (std::size_t k = 0; k < N; ++k) {
    scale = std::max(scale, double(std::abs(want[k])));
    err = std::max(err, double(std::abs(got[k] - want[k])));
  }
  if (!(err <= 1e-4 * scale)) {
    std::fprintf(stderr, "rga_bench_lanes self-check FAILED: %s: error %g\n", what, err / scale);
    std::abort();
  }
}

}  // namespace

// Every baseline and every rga row against rga's sandwich evaluated at compile-time precision
// (the scalar back end, in double), before any benchmark.
void lanes_self_check() {
  auto& d = the_data();
  const rga::motor<double> qd(d.q.vx, d.q.vy, d.q.vz, d.q.vw, d.q.mx, d.q.my, d.q.mz, d.q.mw);
  for (std::size_t i = 0; i < 64; ++i) {
    const rga::point<float> p = items<rga::point<float>>(d.pin)[i];
    const rga::point<double> want_d(rga::sandwich(qd, rga::point<double>(p.x, p.y, p.z, p.w)));
    const float want[4] = {float(want_d.x), float(want_d.y), float(want_d.z), float(want_d.w)};
    const hand::point<float> hp{p.x, p.y, p.z, p.w};
    const hand::point<float> f = hand::transform(d.hq, hp), s = hand_sse::transform(d.hq, hp);
    const rga::point<float> t = rga::transform(d.q, p), w(rga::sandwich(d.q, p));
    expect_close<4>("formula (point)", &f.x, want);
    expect_close<4>("SSE baseline (point)", &s.x, want);
    expect_close<4>("rga::transform (point)", &t.x, want);
    expect_close<4>("rga::sandwich (point)", &w.x, want);
    const rga::line<float> l = items<rga::line<float>>(d.lin)[i];
    const rga::line<double> lw(rga::sandwich(qd, rga::line<double>(l.vx, l.vy, l.vz, l.mx, l.my, l.mz)));
    const float lwant[6] = {float(lw.vx), float(lw.vy), float(lw.vz), float(lw.mx), float(lw.my), float(lw.mz)};
    const rga::line<float> lt = rga::transform(d.q, l), ls(rga::sandwich(d.q, l));
    const hand::line<float> lf = hand::transform(d.hq, hand::line<float>{l.vx, l.vy, l.vz, l.mx, l.my, l.mz});
    expect_close<6>("formula (line)", &lf.vx, lwant);
    expect_close<6>("rga::transform (line)", &lt.vx, lwant);
    expect_close<6>("rga::sandwich (line)", &ls.vx, lwant);
    const rga::plane<float> g = items<rga::plane<float>>(d.gin)[i];
    const rga::plane<double> gw(rga::sandwich(qd, rga::plane<double>(g.x, g.y, g.z, g.w)));
    const float gwant[4] = {float(gw.x), float(gw.y), float(gw.z), float(gw.w)};
    const rga::plane<float> gt = rga::transform(d.q, g), gs(rga::sandwich(d.q, g));
    const hand::plane<float> gf = hand::transform(d.hq, hand::plane<float>{g.x, g.y, g.z, g.w});
    expect_close<4>("formula (plane)", &gf.x, gwant);
    expect_close<4>("rga::transform (plane)", &gt.x, gwant);
    expect_close<4>("rga::sandwich (plane)", &gs.x, gwant);
    const rga::plane<float> g2 = rga::detail::motion::plane_two_stage_lanes(d.q, g);
    expect_close<4>("two-stage (plane)", &g2.x, gwant);
    const rga::line<float> l2 = rga::detail::motion::line_two_stage_lanes(d.q, l);
    expect_close<6>("two-stage (line)", &l2.vx, lwant);
    const rga::point<float> p2 = rga::detail::motion::point_two_stage_lanes(d.q, p);
    expect_close<4>("two-stage (point)", &p2.x, want);
    const auto each_stage = [&](auto s) {
      constexpr item_stage S = decltype(s)::value;
      const rga::point<float> pa = point_two_stage_at<S>{}(d.q, p);
      const rga::plane<float> ga = plane_two_stage_at<S>{}(d.q, g);
      const rga::line<float> la = line_two_stage_at<S>{}(d.q, l);
      expect_close<4>("two-stage item stages (point)", &pa.x, want);
      expect_close<4>("two-stage item stages (plane)", &ga.x, gwant);
      expect_close<6>("two-stage item stages (line)", &la.vx, lwant);
    };
#if RGA_BENCH_WIDE_POINT_MAP
    const rga::point<float> w8 = point_wide8_paired{}(d.q, p), w8m = point_wide8_memory{}(d.q, p), w16 = point_wide16{}(d.q, p),
                            w16m = point_wide16_memory{}(d.q, p);
    expect_close<4>("16-lane map, from memory (point)", &w16m.x, want);
    const rga::point<float> w16b = point_wide16_bcast{}(d.q, p);
    expect_close<4>("16-lane map, broadcast loads (point)", &w16b.x, want);
    const rga::point<float> w16bm = point_wide16_bcast_memory{}(d.q, p);
    expect_close<4>("16-lane map, broadcast loads, from memory (point)", &w16bm.x, want);
    const rga::point<float> w16bp = point_wide16_bcast_paired{}(d.q, p);
    expect_close<4>("16-lane map, broadcast loads, paired (point)", &w16bp.x, want);
    for (const rga::point<float>* w : {&w8, &w8m, &w16, &w16m, &w16b, &w16bm, &w16bp})
      if (!(w->w == p.w)) {  // the map's lane 3 is exact (bench/point_map_wide.hpp)
        std::fprintf(stderr, "rga_bench_lanes self-check FAILED: a wide point map changed pw\n");
        std::abort();
      }
    expect_close<4>("8-lane map, paired (point)", &w8.x, want);
    expect_close<4>("8-lane map, from memory (point)", &w8m.x, want);
    expect_close<4>("16-lane map (point)", &w16.x, want);
#endif
    each_stage(std::integral_constant<item_stage, item_stage::from_register>{});
    each_stage(std::integral_constant<item_stage, item_stage::from_memory>{});
#if defined(__AVX__)
    each_stage(std::integral_constant<item_stage, item_stage::paired>{});
#endif
    const rga::motor<float> a = items<rga::motor<float>>(d.ma)[i], b = items<rga::motor<float>>(d.mb)[i];
    const rga::motor<double> cd(rga::geometric_antiproduct(rga::motor<double>(a.vx, a.vy, a.vz, a.vw, a.mx, a.my, a.mz, a.mw),
                                                           rga::motor<double>(b.vx, b.vy, b.vz, b.vw, b.mx, b.my, b.mz, b.mw)));
    const float mwant[8] = {float(cd.vx), float(cd.vy), float(cd.vz), float(cd.vw),
                            float(cd.mx), float(cd.my), float(cd.mz), float(cd.mw)};
    const hand::motor<float> ha{a.vx, a.vy, a.vz, a.vw, a.mx, a.my, a.mz, a.mw}, hb{b.vx, b.vy, b.vz, b.vw, b.mx, b.my, b.mz, b.mw};
    const hand::motor<float> cf = hand::compose(ha, hb), cs = hand_sse::compose(ha, hb);
    const rga::motor<float> cr(rga::geometric_antiproduct(a, b));
    expect_close<8>("formula (motor product)", &cf.vx, mwant);
    expect_close<8>("SSE baseline (motor product)", &cs.vx, mwant);
    expect_close<8>("rga::geometric_antiproduct (motor product)", &cr.vx, mwant);
    const rga::motor<float> c16 = motor_packed<4>{}(a, b), cscalar = motor_scalar{}(a, b);
    expect_close<8>("packed kernel, 16-byte lanes (motor product)", &c16.vx, mwant);
    expect_close<8>("scalar kernel (motor product)", &cscalar.vx, mwant);
    if constexpr (rga::detail::lanes::lane_bytes >= 32) {
      const rga::motor<float> c32 = motor_packed<8>{}(a, b);
      expect_close<8>("packed kernel, 32-byte lanes (motor product)", &c32.vx, mwant);
    }
  }
  // the column batch on both alignments
  rga::transform(d.q, rga::point_columns<const float>{std::span<const float>(d.cols[6]->p, 64), std::span<const float>(d.cols[7]->p, 64),
                                                      std::span<const float>(d.cols[8]->p, 64), {}},
                 rga::point_columns<float>{std::span<float>(d.cols[9]->p, 64), std::span<float>(d.cols[10]->p, 64),
                                           std::span<float>(d.cols[11]->p, 64), {}});
  for (std::size_t i = 0; i < 64; ++i) {
    const rga::point<float> p = items<rga::point<float>>(d.pin)[i];
    const rga::point<double> w(rga::sandwich(qd, rga::point<double>(p.x, p.y, p.z, p.w)));
    const float want[3] = {float(w.x), float(w.y), float(w.z)};
    const float got[3] = {d.cols[9]->p[i], d.cols[10]->p[i], d.cols[11]->p[i]};
    expect_close<3>("rga batch over point columns (offset 16)", got, want);
  }
  std::fprintf(stderr, "rga_bench_lanes: self-check passed (formula, SSE baseline, rga against the sandwich in double)\n");
}

int main(int argc, char** argv) {
  lanes_self_check();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
