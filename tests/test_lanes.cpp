// The vector-lane back end (core/lane_kernel.hpp) against the scalar one (core/kernel.hpp) on the
// same term lists: every product of two named types, the sandwich's lane form (the cells in the
// result stage's registers) and transform() in float, which takes it. Without contraction into
// multiply-adds (GCC in ISO C++ mode, as the tests build) a lane kernel performs per slot the same
// operations in the same order as the scalar kernel, and a sign or a coefficient 2 is an exact
// product, so the results are bit for bit the same; where a compiler contracts (Clang's default)
// they agree to a few ulps. Also: inf and NaN stay in their own slots (padding lanes read zeros or
// are masked), constant evaluation takes the scalar path (for the packed products: their plan in
// scalar code, the lanes' bits), and the column batch gives the same bits wherever its arrays start. Built twice: for the default target (16-byte lanes: float only) and
// with -march=native (test_lanes_native: 64-byte lanes on AVX-512, and double).
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <rga/rga.hpp>

#include "support/counting.hpp"

using namespace rga;

namespace {

#if defined(__clang__)
constexpr bool bit_exact = false;  // Clang contracts a + x * y into a multiply-add by default
#else
constexpr bool bit_exact = true;
#endif

template <class T>
std::int64_t ulps(T a, T b) {
  using I = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  I x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  if (x < 0) x = std::numeric_limits<I>::min() - x;
  if (y < 0) y = std::numeric_limits<I>::min() - y;
  return x > y ? std::int64_t(x) - std::int64_t(y) : std::int64_t(y) - std::int64_t(x);
}

// Same value, or both NaN; bit for bit where the compiler does not contract, else a few ulps
// relative to the largest magnitude of the result (cancellation can leave a small slot).
template <class T, std::size_t N>
void expect_same(const T (&lane)[N], const T (&scalar)[N], std::size_t n, const char* what) {
  T scale = 0;
  for (std::size_t s = 0; s < n; ++s)
    if (std::isfinite(scalar[s])) scale = std::max(scale, std::abs(scalar[s]));
  for (std::size_t s = 0; s < n; ++s) {
    INFO(what << ", slot " << s << ": lanes " << lane[s] << ", scalar " << scalar[s]);
    if (std::isnan(scalar[s])) {
      CHECK(std::isnan(lane[s]));
    } else if (bit_exact || !std::isfinite(scalar[s])) {
      CHECK(std::memcmp(&lane[s], &scalar[s], sizeof(T)) == 0);
    } else {
      CHECK(std::abs(lane[s] - scalar[s]) <= T(8) * std::numeric_limits<T>::epsilon() * std::max(scale, T(1)));
    }
  }
}

template <class X>
X random_value(std::mt19937& g, double special = 0) {
  using T = scalar_of<X>;
  X x{};
  std::uniform_real_distribution<double> d(-2, 2);
  auto p = detail::slot_pointers(x);
  for (std::size_t k = 0; k < shape_size(shape_of<X>); ++k) *p.p[k] = T(d(g));
  if (special != 0) *p.p[g() % shape_size(shape_of<X>)] = T(special);
  return x;
}

// The packed lane kernel of a product (the one binary_product runs where its cost rule picks it)
// against the scalar kernel: the same terms summed in another order, so per slot within the
// rounding of either sum, n ulps of the sum of the terms' magnitudes (computed here in long
// double from the term list); non-finite exactly where the scalar result is.
template <class Op, class A, class B, class T, std::size_t N>
bool check_packed(const A& a, const B& b, const T (&scalar)[N], const char* name) {
  using Plan = detail::binary_plan<algebra_of<A>, Op, shape_of<A>, shape_of<B>>;
  constexpr std::size_t na = shape_size(shape_of<A>), nb = shape_size(shape_of<B>);
  using R = result_type_t<algebra_of<A>, T, Plan::shape>;
  using PA = detail::memory_positions<A>;
  using PB = detail::memory_positions<B>;
  using PR = detail::memory_positions<R>;
  using K = detail::lanes::packed_kernel<T, Plan, Plan::term_count, Plan::size, na, nb, PA, PB, PR>;
  if constexpr (K::lp.ok) {
    // the plan's scalar cost, counted in its pass over the terms: the scalar kernel's
    static_assert(K::lp.scalar_cost == detail::cost_of_terms(Plan::terms, Plan::term_count).total());
    T out[Plan::size], lane[Plan::size], direct[Plan::size];
    detail::lanes::packed_emit<K, PA, PB, Plan::size, na, nb>(out, detail::slot_pointers(a), detail::slot_pointers(b));
    // the operands themselves (each register one load where a type's members are its positions)
    detail::lanes::packed_emit<K, PA, PB, Plan::size, na, nb>(direct, a, b);
    CHECK(std::memcmp(out, direct, sizeof out) == 0);
    for (std::size_t s = 0; s < Plan::size; ++s) lane[s] = out[PR::pos[s]];
    long double mag[Plan::size] = {};
    std::size_t count[Plan::size] = {};
    const auto pa = detail::slot_pointers(a);
    const auto pb = detail::slot_pointers(b);
    for (std::size_t k = 0; k < Plan::term_count; ++k) {
      const auto& t = Plan::terms[k];
      mag[t.slot] += std::abs((long double)t.coef * (long double)*pa.p[t.sa] * (long double)*pb.p[t.sb]);
      ++count[t.slot];
    }
    for (std::size_t s = 0; s < Plan::size; ++s) {
      INFO(name << " (packed), slot " << s << ": lanes " << lane[s] << ", scalar " << scalar[s]);
      if (!std::isfinite(scalar[s])) {
        CHECK(std::isnan(lane[s]) == std::isnan(scalar[s]));
        CHECK((std::isnan(scalar[s]) || lane[s] == scalar[s]));
      } else {
        CHECK(std::abs((long double)lane[s] - (long double)scalar[s]) <=
              2 * (long double)count[s] * std::numeric_limits<T>::epsilon() * mag[s]);
      }
    }
  }
  return K::lp.ok;
}

// One product Op of A and B on both back ends, the lane kernel run whether or not the cost rule
// picks it (it is the back end under test).
template <class Op, class A, class B>
void check_product(std::mt19937& g, const char* name, int& kernels, int& packed) {
  using T = scalar_of<A>;
  using Plan = detail::binary_plan<algebra_of<A>, Op, shape_of<A>, shape_of<B>>;
  if constexpr (Plan::term_count > 0) {
    constexpr std::size_t na = shape_size(shape_of<A>), nb = shape_size(shape_of<B>);
    using K = detail::lanes::lane_kernel<T, Plan, Plan::term_count, Plan::size, na, nb>;
    if constexpr (K::lp.ok) {
      ++kernels;
      for (int trial = 0; trial < 40; ++trial) {
        const double special = trial < 30 ? 0 : trial % 3 == 0 ? std::numeric_limits<double>::infinity()
                                              : trial % 3 == 1 ? -std::numeric_limits<double>::infinity()
                                                               : std::numeric_limits<double>::quiet_NaN();
        const A a = random_value<A>(g, trial % 2 == 0 ? special : 0);
        const B b = random_value<B>(g, trial % 2 == 1 ? special : 0);
        T lane[Plan::size], scalar[Plan::size];
        detail::lanes::lane_emit<K, Plan::size, na, nb>(lane, detail::slot_pointers(a), detail::slot_pointers(b));
        detail::emit<T, Plan>(scalar, detail::slot_pointers(a), detail::slot_pointers(b),
                              std::make_index_sequence<Plan::term_count>{});
        expect_same(lane, scalar, Plan::size, name);
        // the packed kernels of the antiproducts, every shape pair (compile time: not every
        // product; the geometric products of motors are checked below)
        if constexpr (std::is_same_v<Op, ops::geometric_antiproduct>)
          if (check_packed<Op>(a, b, scalar, name) && trial == 0) ++packed;
      }
    }
  }
}

template <class Op, class T>
void check_op(std::mt19937& g, const char* op, int& kernels, int& packed) {
  // every pair of the named 3D types
  const auto row = [&]<class A>(A*) {
    check_product<Op, A, motor<T>>(g, op, kernels, packed);
    check_product<Op, A, flector<T>>(g, op, kernels, packed);
    check_product<Op, A, point<T>>(g, op, kernels, packed);
    check_product<Op, A, line<T>>(g, op, kernels, packed);
    check_product<Op, A, plane<T>>(g, op, kernels, packed);
  };
  row(static_cast<motor<T>*>(nullptr));
  row(static_cast<flector<T>*>(nullptr));
  row(static_cast<point<T>*>(nullptr));
  row(static_cast<line<T>*>(nullptr));
  row(static_cast<plane<T>*>(nullptr));
}

template <class T>
void check_all_products() {
  std::mt19937 g(1234);
  int kernels = 0, packed = 0;
  check_op<ops::wedge, T>(g, "wedge", kernels, packed);
  check_op<ops::antiwedge, T>(g, "antiwedge", kernels, packed);
  check_op<ops::geometric_product, T>(g, "geometric product", kernels, packed);
  check_op<ops::geometric_antiproduct, T>(g, "geometric antiproduct", kernels, packed);
  check_op<ops::dot, T>(g, "dot", kernels, packed);
  check_op<ops::antidot, T>(g, "antidot", kernels, packed);
  // Most kernels fit the lane form (each column from at most two registers per operand).
  CHECK(kernels >= 100);
  CHECK(packed >= 20);  // of the 25 geometric antiproducts
}

motor<double> unit_motor(std::mt19937& g) {
  std::uniform_real_distribution<double> d(-3, 3);
  const line<double> axis = wedge(point<double>(d(g), d(g), d(g)), point<double>(d(g), d(g), d(g) + 7));
  return motor<double>::screw(axis, d(g), d(g));
}

// The sandwich's lane form (used by transform) against its scalar stages, for any X and u.
template <class X, class U>
void check_sandwich_lanes(std::mt19937& g, const char* name) {
  using T = scalar_of<X>;
  using plan = detail::sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>;
  using form = typename plan::template lane_form<T>;
  REQUIRE(form::natural::lp.ok);
  for (int trial = 0; trial < 60; ++trial) {
    const X x = random_value<X>(g);
    const U u = random_value<U>(g, trial >= 50 ? std::numeric_limits<double>::infinity() : 0);
    const auto lanes = plan::template eval_lanes<T, T>(std::tie(x), u);
    const auto scalar = sandwich_operator<algebra_of<X>, T, shape_of<X>, shape_of<U>>(x)(u);
    T l[plan::size], s[plan::size];
    const auto lp = detail::slot_pointers(lanes);
    const auto sp = detail::slot_pointers(scalar);
    for (std::size_t k = 0; k < plan::size; ++k) l[k] = *lp.p[k], s[k] = *sp.p[k];
    expect_same(l, s, plan::size, name);
  }
}

template <class T>
T rel_error(const auto& got, const auto& want) {
  const auto g = to_dense(got);
  const auto w = to_dense(want);
  double scale = 1, err = 0;
  for (std::size_t k = 0; k < g.size(); ++k) scale = std::max(scale, std::abs(double(w[k])));
  for (std::size_t k = 0; k < g.size(); ++k) err = std::max(err, std::abs(double(g[k]) - double(w[k])));
  return T(err / scale);
}

}  // namespace

TEST_CASE("lane kernels of every product of two named types equal the scalar kernels", "[lanes]") {
  check_all_products<float>();
  if constexpr (detail::lanes::lane_kernel_scalar<double>) check_all_products<double>();
}

TEST_CASE("the sandwich's lane form equals its scalar stages", "[lanes]") {
  std::mt19937 g(99);
  check_sandwich_lanes<motor<float>, point<float>>(g, "motor on point");
  check_sandwich_lanes<motor<float>, line<float>>(g, "motor on line");
  check_sandwich_lanes<motor<float>, plane<float>>(g, "motor on plane");
  check_sandwich_lanes<flector<float>, point<float>>(g, "flector on point");
  if constexpr (detail::lanes::lane_kernel_scalar<double>) {
    check_sandwich_lanes<motor<double>, point<double>>(g, "motor on point (double)");
    check_sandwich_lanes<motor<double>, line<double>>(g, "motor on line (double)");
  }
}

// rga::sandwich's quadratic lane form (expr/quadratic_lanes.hpp: the cells from X's registers,
// then the result stage) against the scalar fused kernel (sandwich_operator's two stages): the
// same sums term by term, so bit for bit where the compiler does not contract; inf in u stays in
// the slots it reaches in the scalar kernel.
template <class X, class U>
void check_quadratic_lanes(std::mt19937& g, const char* name) {
  using T = scalar_of<X>;
  using plan = detail::sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>;
  using form = typename plan::template quadratic_form<T, detail::memory_positions<X>>;
  STATIC_REQUIRE(form::ok);
  for (int trial = 0; trial < 60; ++trial) {
    const X x = random_value<X>(g);
    const U u = random_value<U>(g, trial >= 50 ? std::numeric_limits<double>::infinity() : 0);
    const auto lanes = plan::template eval_quadratic_lanes<T, T, detail::memory_positions<X>>(x, u);
    const auto scalar = sandwich_operator<algebra_of<X>, T, shape_of<X>, shape_of<U>>(x)(u);
    const auto chosen = sandwich(x, u);
    T l[plan::size], s[plan::size], c[plan::size];
    const auto lp = detail::slot_pointers(lanes);
    const auto sp = detail::slot_pointers(scalar);
    const auto cp = detail::slot_pointers(chosen);
    for (std::size_t k = 0; k < plan::size; ++k) l[k] = *lp.p[k], s[k] = *sp.p[k], c[k] = *cp.p[k];
    expect_same(l, s, plan::size, name);
    expect_same(c, s, plan::size, name);
  }
  // small integers: every product and sum exact in float, so the lanes give the exact value (the
  // eager chain in long double, from the tables)
  std::uniform_int_distribution<int> d(-6, 6);
  for (int trial = 0; trial < 40; ++trial) {
    X x{};
    U u{};
    auto xp = detail::slot_pointers(x);
    auto up = detail::slot_pointers(u);
    for (std::size_t k = 0; k < shape_size(shape_of<X>); ++k) *xp.p[k] = T(d(g));
    for (std::size_t k = 0; k < shape_size(shape_of<U>); ++k) *up.p[k] = T(d(g));
    const auto lanes = plan::template eval_quadratic_lanes<T, T, detail::memory_positions<X>>(x, u);
    basic_multivector<algebra_of<X>, long double, shape_of<X>> lx;
    basic_multivector<algebra_of<X>, long double, shape_of<U>> lu;
    auto lxp = detail::slot_pointers(lx);
    auto lup = detail::slot_pointers(lu);
    for (std::size_t k = 0; k < shape_size(shape_of<X>); ++k) *lxp.p[k] = *xp.p[k];
    for (std::size_t k = 0; k < shape_size(shape_of<U>); ++k) *lup.p[k] = *up.p[k];
    // (the blades that cancel are exactly 0 there, as the sandwich leaves them out)
    const auto want = to_dense(geometric_antiproduct(geometric_antiproduct(lx, lu), antireverse(lx)));
    const auto got = to_dense(lanes);
    for (std::size_t k = 0; k < got.size(); ++k) {
      INFO(name << " on integers, trial " << trial << ", blade " << k);
      CHECK((long double)got[k] == want[k]);
    }
  }
}

TEST_CASE("rga::sandwich on lanes equals the scalar fused kernel", "[lanes][sandwich]") {
  std::mt19937 g(1717);
  check_quadratic_lanes<motor<float>, point<float>>(g, "motor on point");
  check_quadratic_lanes<motor<float>, line<float>>(g, "motor on line");
  check_quadratic_lanes<motor<float>, plane<float>>(g, "motor on plane");
  check_quadratic_lanes<motor<float>, motor<float>>(g, "motor on motor");
  check_quadratic_lanes<motor<float>, flector<float>>(g, "motor on flector");
  check_quadratic_lanes<flector<float>, point<float>>(g, "flector on point");
  check_quadratic_lanes<flector<float>, motor<float>>(g, "flector on motor");
  if constexpr (detail::lanes::lane_kernel_scalar<double>) {
    check_quadratic_lanes<motor<double>, point<double>>(g, "motor on point (double)");
    check_quadratic_lanes<motor<double>, line<double>>(g, "motor on line (double)");
    check_quadratic_lanes<flector<double>, line<double>>(g, "flector on line (double)");
  }
  // what runs: the lanes for a motor on a point whatever the width; with SSE the motor on a line
  // stays scalar (18 registers live: it would spill), and the flector on a plane has no lane form
  // (its cells' terms differ in magnitude), so it keeps the form of fewer operations
  STATIC_REQUIRE(detail::sandwich_runs_lanes<motor<float>, point<float>>());
  STATIC_REQUIRE(detail::sandwich_runs_lanes<flector<float>, point<float>>());
  // the plane on every target (with SSE2 since its two-source shuffles are counted as the one or
  // two shufps they are: 83 weighted operations against the fused kernel's 95)
  STATIC_REQUIRE(detail::sandwich_runs_lanes<motor<float>, plane<float>>());
  // 8-float operands on every target: the motor on a motor (53 shuffles + 128 others with SSE2
  // against the fused kernel's 208), on a flector (41 + 114 against 168), the flector on a motor
  // (68 + 126 against 208)
  STATIC_REQUIRE(detail::sandwich_runs_lanes<motor<float>, motor<float>>());
  STATIC_REQUIRE(detail::sandwich_runs_lanes<motor<float>, flector<float>>());
  STATIC_REQUIRE(detail::sandwich_runs_lanes<flector<float>, motor<float>>());
  STATIC_REQUIRE((detail::lanes::lane_bytes != 16 || !detail::sandwich_runs_lanes<motor<float>, line<float>>()));
  STATIC_REQUIRE((detail::lanes::lane_bytes == 16 || detail::sandwich_runs_lanes<motor<float>, line<float>>()));
  STATIC_REQUIRE(detail::sandwich_form_of<flector<float>, plane<float>>() == detail::sandwich_form::by_count);
  // every inexact floating scalar sums as float does (shadow<float>'s references are the program in
  // its reference type); counting scalars keep the form of fewer operations (op-count tests)
  STATIC_REQUIRE(detail::sandwich_form_of<motor<double>, line<double>>() == detail::sandwich_form::fused);
  STATIC_REQUIRE(detail::sandwich_form_of<motor<long double>, point<long double>>() == detail::sandwich_form::fused);
  STATIC_REQUIRE(detail::sandwich_form_of<motor<rga_test::counted>, point<rga_test::counted>>() ==
                 detail::sandwich_form::by_count);
  STATIC_REQUIRE(!detail::sandwich_runs_lanes<motor<long double>, point<long double>>());
}

// The SSE2 form of a two-source shuffle of 4 floats (expr/quadratic_lanes.hpp's split_two_source):
// for every pattern and every set of live lanes, the one or two shufps it describes give the
// pattern's members in the live lanes. Checked twice: with the shufps rule written out here
// (lanes 0-1 from the first operand, 2-3 from the second) on member numbers, and, for the patterns
// the sandwiches use, with the emitted vectors.
TEST_CASE("two-source shuffles of 4 floats as one or two shufps", "[lanes][sandwich]") {
  using detail::lanes::split_two_source;
  std::size_t checked = 0, one = 0;
  for (int code = 0; code < 4096; ++code)
    for (unsigned live = 1; live < 16; ++live) {
      int idx[4];
      bool from[2] = {};
      for (int l = 0; l < 4; ++l) {
        idx[l] = (code >> (3 * l)) & 7;
        if (live >> l & 1u) from[idx[l] / 4] = true;
      }
      if (!from[0] || !from[1]) continue;
      const auto st = split_two_source(idx, live);
      // shufps(a, b, i) = [a_i0 a_i1 b_i2 b_i3] on member numbers (source · 4 + member)
      const auto shufps = [](const int* a, const int* b, const int* i, int* out) {
        out[0] = a[i[0]], out[1] = a[i[1]], out[2] = b[i[2]], out[3] = b[i[3]];
      };
      const int x[4] = {0, 1, 2, 3}, y[4] = {4, 5, 6, 7};
      int t[4], r[4];
      shufps(st.s0 == 0 ? x : y, st.s1 == 0 ? x : y, st.first, t);
      if (st.one) {
        for (int l = 0; l < 4; ++l) r[l] = t[l];
      } else {
        const int* p = st.src == 1 ? y : x;
        if (st.src < 0)
          shufps(t, t, st.second, r);
        else if (st.second_t_first)
          shufps(t, p, st.second, r);
        else
          shufps(p, t, st.second, r);
      }
      bool shaped = true;  // lanes 0-1 from one source, 2-3 from one
      for (int h = 0; h < 2; ++h) {
        int src = -1;
        for (int l = 2 * h; l < 2 * h + 2; ++l)
          if (live >> l & 1u) shaped = shaped && (src < 0 || src == idx[l] / 4), src = idx[l] / 4;
      }
      CHECK(st.one == shaped);
      for (int l = 0; l < 4; ++l)
        if (live >> l & 1u) {
          INFO("pattern " << idx[0] << idx[1] << idx[2] << idx[3] << ", live " << live << ", lane " << l);
          CHECK(r[l] == idx[l]);
        }
      ++checked, one += st.one ? 1 : 0;
    }
  CHECK(checked == 28160);  // the (pattern, live lanes) pairs whose live lanes read both sources
  CHECK(one > 0);
#if RGA_HAVE_LANES
  // the emitted form (sse_shuffle) on vectors, for the patterns of the plane's cells
  using V = detail::lanes::vector_of<float, 4>::type;
  const V a = {1, 2, 3, 4}, b = {5, 6, 7, 8};
  constexpr int p1[4] = {0, 1, 2, 7}, p2[4] = {3, 1, 2, 4}, p3[4] = {6, 1, 4, 2};
  const V r1 = detail::lanes::sse_shuffle<V, split_two_source(p1, 15u)>(a, b);
  const V r2 = detail::lanes::sse_shuffle<V, split_two_source(p2, 15u)>(a, b);
  const V r3 = detail::lanes::sse_shuffle<V, split_two_source(p3, 13u)>(a, b);
  for (int l = 0; l < 4; ++l) {
    CHECK(r1[l] == float(p1[l] + 1));
    CHECK(r2[l] == float(p2[l] + 1));
    if (l != 1) CHECK(r3[l] == float(p3[l] + 1));
  }
#endif
}

TEST_CASE("rga::sandwich in float on lanes agrees with the sandwich in double", "[lanes][sandwich]") {
  std::mt19937 g(17);
  std::uniform_real_distribution<double> d(-10, 10);
  for (int trial = 0; trial < 100; ++trial) {
    const motor<double> qd = unit_motor(g);
    const motor<float> q(float(qd.vx), float(qd.vy), float(qd.vz), float(qd.vw), float(qd.mx), float(qd.my), float(qd.mz),
                         float(qd.mw));
    const motor<double> qr(q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw);  // the float motor, exactly
    const point<float> p(float(d(g)), float(d(g)), float(d(g)), 1.0f);
    const line<float> l = wedge(p, point<float>(float(d(g)), float(d(g)), float(d(g))));
    const plane<float> h(float(d(g) / 10), float(d(g) / 10), float(d(g) / 10), float(d(g)));
    // the reference: the plain products in double (core/products.hpp), not the fused kernel
    const auto ref = [&](const auto& u) { return geometric_antiproduct(geometric_antiproduct(qr, u), antireverse(qr)); };
    // (compared on all 16 blades: those the sandwich leaves out are rounding residues there)
    CHECK(rel_error<float>(sandwich(q, p), ref(point<double>(p.x, p.y, p.z, p.w))) < 4e-6f);
    CHECK(rel_error<float>(sandwich(q, l), ref(line<double>(l.vx, l.vy, l.vz, l.mx, l.my, l.mz))) < 4e-6f);
    CHECK(rel_error<float>(sandwich(q, h), ref(plane<double>(h.x, h.y, h.z, h.w))) < 4e-6f);
  }
  // constant evaluation takes the scalar fused kernel: the same bits
  constexpr motor<float> cq(0, 0, 0.6f, 0.8f, 0.3f, -0.4f, 0, 0);
  constexpr point<float> cp(1, 2, 3, 1);
  constexpr point<float> at_compile_time(sandwich(cq, cp));
  const point<float> at_run_time(sandwich(cq, cp));
  if constexpr (bit_exact) CHECK(std::memcmp(&at_compile_time, &at_run_time, sizeof at_run_time) == 0);
}

TEST_CASE("transform in float on lanes agrees with the formula in double", "[lanes]") {
  // transform runs its formulas on lanes (rigid3/lane_formulas.hpp), not the sandwich's lane form
  // (rigid3/lane_transform.hpp says why); the lane form the cost rule chooses for points and planes
  // is checked directly
  STATIC_REQUIRE(detail::motion::lane_form_chosen<motor<float>, point<float>>());
  STATIC_REQUIRE(detail::sandwich_plan<rigid3, shape_of<motor<float>>, shape_of<point<float>>>::lane_form<float>::chosen);
  STATIC_REQUIRE(detail::sandwich_plan<rigid3, shape_of<motor<float>>, shape_of<plane<float>>>::lane_form<float>::chosen);
  std::mt19937 g(7);
  std::uniform_real_distribution<double> d(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const motor<double> qd = unit_motor(g);
    const motor<float> q = constrain(motor<float>(float(qd.vx), float(qd.vy), float(qd.vz), float(qd.vw), float(qd.mx),
                                                  float(qd.my), float(qd.mz), float(qd.mw)));
    const motor<double> qr(q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw);  // the float motor, exactly
    const point<float> p(float(d(g)), float(d(g)), float(d(g)), 1.0f);
    const line<float> l = wedge(p, point<float>(float(d(g)), float(d(g)), float(d(g))));
    const plane<float> h(float(d(g) / 10), float(d(g) / 10), float(d(g) / 10), float(d(g)));
    // the reference: the sandwich in double of the same (float) numbers, which are unit to float
    // precision only, so not transform in double (its precondition is checked to double's)
    CHECK(rel_error<float>(transform(q, p), point<double>(sandwich(qr, point<double>(p.x, p.y, p.z, p.w)))) < 2e-5f);
    CHECK(rel_error<float>(transform(q, l), line<double>(sandwich(qr, line<double>(l.vx, l.vy, l.vz, l.mx, l.my, l.mz)))) <
          2e-5f);
    CHECK(rel_error<float>(transform(q, h), plane<double>(sandwich(qr, plane<double>(h.x, h.y, h.z, h.w)))) < 2e-5f);
    CHECK(rel_error<float>(detail::motion::lane_transform(q, p),
                           point<double>(sandwich(qr, point<double>(p.x, p.y, p.z, p.w)))) < 2e-5f);
    CHECK(rel_error<float>(detail::motion::lane_transform(q, h),
                           plane<double>(sandwich(qr, plane<double>(h.x, h.y, h.z, h.w)))) < 2e-5f);
  }
}

// The packed motor products (what the per-item rule picks, 4 lanes with SSE2 and 8 with AVX, and
// binary_product then runs: core/packed_kernel.hpp). On small integers every product and sum is
// exact in float, so any order of the sums gives the exact value: the product in long double, term
// by term from Lengyel's table through the scalar kernel.
template <class Op>
void check_packed_motor_product_exact() {
  using Plan = detail::binary_plan<rigid3, Op, shape_of<motor<float>>, shape_of<motor<float>>>;
  using P = detail::memory_positions<motor<float>>;
  using K = detail::lanes::packed_kernel<float, Plan, Plan::term_count, Plan::size, 8, 8, P, P, P>;
  STATIC_REQUIRE(K::lp.ok);
  STATIC_REQUIRE(Plan::term_count == 48);
  STATIC_REQUIRE(K::chosen_per_item);
  if constexpr (!detail::lanes::packed_broadcast_loads) {
    // without AVX (SSE2): 16-byte lanes, the hand-SSE form's count, 12 multiplies and 14
    // shuffles; the signs sorted (plan_packed's way 3) into two partial sums per result register,
    // one of them all +1 (its all −1 multiply subtracted): one xor each, 2 (the hand form has 3,
    // the broadcasts alone had 6)
    STATIC_REQUIRE(K::W == 4);
    STATIC_REQUIRE(K::lp.columns == 12);
    STATIC_REQUIRE(K::lp.shuffles == 14);
    STATIC_REQUIRE(K::lp.xors == 2);
    STATIC_REQUIRE(K::lp.parts == 4);
    STATIC_REQUIRE(K::lp.broadcasts == 0);
  } else {
    // with AVX (broadcasts from memory are loads): the motor in one 8-lane register [v m], b's
    // eight members broadcast from memory (way 4), each against a signed shuffle of a: the three
    // in-lane shuffles of [v m] with their signs (3 xors) serve v·v and m·v, and their low halves
    // v·m in four half-width multiplies, whose partial sum is inserted into the upper half (the
    // fourth shuffle): 8 multiplies, 2 partial sums. In 16-byte lanes the same way gives 12
    // multiplies, 6 shuffles, 6 xors (packed_kernel takes the wider plan: it weighs less).
    STATIC_REQUIRE(K::W == 8);
    STATIC_REQUIRE(K::lp.columns == 8);
    STATIC_REQUIRE(K::lp.shuffles == 4);
    STATIC_REQUIRE(K::lp.xors == 3);
    STATIC_REQUIRE(K::lp.parts == 2);
    STATIC_REQUIRE(K::lp.broadcasts == 8);
    STATIC_REQUIRE(K::lp_narrow.columns == 12);
    STATIC_REQUIRE(K::lp_narrow.shuffles == 6);
    STATIC_REQUIRE(K::lp_narrow.xors == 6);
  }
  std::mt19937 g(3);
  std::uniform_int_distribution<int> d(-9, 9);
  for (int trial = 0; trial < 300; ++trial) {
    const motor<float> a(float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)));
    const motor<float> b(float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)), float(d(g)));
    float got[8];  // in the members' memory order, vx .. mw
    detail::lanes::packed_emit<K, P, P, Plan::size, 8, 8>(got, detail::slot_pointers(a), detail::slot_pointers(b));
    const motor<long double> la(a.vx, a.vy, a.vz, a.vw, a.mx, a.my, a.mz, a.mw),
        lb(b.vx, b.vy, b.vz, b.vw, b.mx, b.my, b.mz, b.mw);
    motor<long double> w;
    if constexpr (std::is_same_v<Op, ops::geometric_antiproduct>)
      w = motor<long double>(geometric_antiproduct(la, lb));
    else
      w = motor<long double>(geometric_product(la, lb));
    const long double want[] = {w.vx, w.vy, w.vz, w.vw, w.mx, w.my, w.mz, w.mw};
    float rendered[8];  // the scalar rendering that constant evaluation runs
    detail::lanes::packed_eval<K, P, P, Plan::size, 8, 8>(rendered, detail::slot_pointers(a), detail::slot_pointers(b));
    for (std::size_t k = 0; k < 8; ++k) {
      INFO("trial " << trial << ", component " << k);
      CHECK((long double)got[k] == want[k]);
      CHECK((long double)rendered[k] == want[k]);
    }
  }
}

TEST_CASE("the packed motor products are exact on integers", "[lanes]") {
  check_packed_motor_product_exact<ops::geometric_antiproduct>();
  check_packed_motor_product_exact<ops::geometric_product>();
}

// The shipped per-item transforms on lanes (rigid3/lane_formulas.hpp) against the scalar formulas
// they render (rigid3/transform.hpp's point_motor, line_motor, plane_motor): the same operations
// lane by lane, so bit for bit where the compiler does not contract, and the formulas' own tests
// (test_motion, verify/accuracy) then cover them. Unit motors from the screw constructor in
// double, rounded to T.
template <class T>
void check_lane_formulas() {
  using namespace detail::motion;
  std::mt19937 g(11);
  std::uniform_real_distribution<double> d(-10, 10);
  for (int trial = 0; trial < 300; ++trial) {
    const motor<double> qd = unit_motor(g);
    const motor<T> q(T(qd.vx), T(qd.vy), T(qd.vz), T(qd.vw), T(qd.mx), T(qd.my), T(qd.mz), T(qd.mw));
    const point<T> p(T(d(g)), T(d(g)), T(d(g)), trial % 3 == 0 ? T(0) : T(d(g)));
    const line<T> l(T(d(g)), T(d(g)), T(d(g)), T(d(g)), T(d(g)), T(d(g)));
    const plane<T> h(T(d(g)), T(d(g)), T(d(g)), T(d(g)));
    const auto k = parts<T>(q);
    const point<T> ps = point_motor(k, {p.x, p.y, p.z}, p.w), pl = point_motor_lanes(q, p);
    const line<T> ls = line_motor<false>(k, {l.vx, l.vy, l.vz}, {l.mx, l.my, l.mz}), ll = line_motor_lanes(q, l);
    const plane<T> hs = plane_motor<false>(k, {h.x, h.y, h.z}, h.w), hl = plane_motor_lanes(q, h);
    const T pa[] = {pl.x, pl.y, pl.z, pl.w}, pb[] = {ps.x, ps.y, ps.z, ps.w};
    const T la[] = {ll.vx, ll.vy, ll.vz, ll.mx, ll.my, ll.mz}, lb[] = {ls.vx, ls.vy, ls.vz, ls.mx, ls.my, ls.mz};
    const T ha[] = {hl.x, hl.y, hl.z, hl.w}, hb[] = {hs.x, hs.y, hs.z, hs.w};
    expect_same(pa, pb, 4, "point on lanes");
    expect_same(la, lb, 6, "line on lanes");
    expect_same(ha, hb, 4, "plane on lanes");
    // the two-stage forms (rigid3/two_stage.hpp) on lanes against their rendering on scalars
    // (and the scalar rendering transform() runs for every other scalar: the same bits as quad's)
    point<T> p2s = point_two_stage(q, p), p2l = p2s;
    line<T> l2s = line_two_stage(q, l), l2l = l2s;
    plane<T> h2s = plane_two_stage(q, h), h2l = h2s;
    const line<T> l2r = line_two_stage_scalar(q, l);
    const plane<T> h2r = plane_two_stage_scalar(q, h);
    CHECK(std::memcmp(&l2r, &l2s, sizeof l2r) == 0);
    CHECK(std::memcmp(&h2r, &h2s, sizeof h2r) == 0);
    if constexpr (std::is_same_v<T, float>) {
      p2l = point_two_stage_lanes(q, p);
      l2l = line_two_stage_lanes(q, l);
      h2l = plane_two_stage_lanes(q, h);
      const T qa[] = {p2l.x, p2l.y, p2l.z, p2l.w}, qb[] = {p2s.x, p2s.y, p2s.z, p2s.w};
      const T ma[] = {l2l.vx, l2l.vy, l2l.vz, l2l.mx, l2l.my, l2l.mz}, mb[] = {l2s.vx, l2s.vy, l2s.vz, l2s.mx, l2s.my, l2s.mz};
      const T ga[] = {h2l.x, h2l.y, h2l.z, h2l.w}, gb[] = {h2s.x, h2s.y, h2s.z, h2s.w};
      expect_same(qa, qb, 4, "point in two stages on lanes");
      expect_same(ma, mb, 6, "line in two stages on lanes");
      expect_same(ga, gb, 4, "plane in two stages on lanes");
      // every way of taking the operand in the per-item stage (the rule picks one per kind and
      // target): the same operations per lane, the same bits
      const auto each_stage = [&](auto stage) {
        constexpr item_stage S = decltype(stage)::value;
        const point<T> ps2 = point_two_stage_lanes<T, S>(q, p);
        const line<T> ls2 = line_two_stage_lanes<T, S>(q, l);
        const plane<T> hs2 = plane_two_stage_lanes<T, S>(q, h);
        const T sa[] = {ps2.x, ps2.y, ps2.z, ps2.w};
        const T sl[] = {ls2.vx, ls2.vy, ls2.vz, ls2.mx, ls2.my, ls2.mz};
        const T sh[] = {hs2.x, hs2.y, hs2.z, hs2.w};
        INFO("item stage " << int(S));
        expect_same(sa, qb, 4, "point in two stages, each item stage");
        expect_same(sl, mb, 6, "line in two stages, each item stage");
        expect_same(sh, gb, 4, "plane in two stages, each item stage");
      };
      each_stage(std::integral_constant<item_stage, item_stage::from_register>{});
      each_stage(std::integral_constant<item_stage, item_stage::from_memory>{});
      if constexpr (pairs_columns) each_stage(std::integral_constant<item_stage, item_stage::paired>{});
    }
    // and transform() runs the form its rule picks, on lanes where it takes them
    const point<T> pt = transform(q, p);
    const line<T> lt = transform(q, l);
    const plane<T> ht = transform(q, h);
    const auto pick = [](transform_form f, const auto& formula, const auto& one, const auto& two) {
      return f == transform_form::two_stages ? &two : f == transform_form::one_stage ? &one : &formula;
    };
    // (lines and planes: two stages for every scalar, on lanes where the rule takes them)
    CHECK(std::memcmp(&pt, pick(form_of<T, point_lane_cost>(), ps, pl, p2l), sizeof pt) == 0);
    CHECK(std::memcmp(&lt, form_of<T, line_lane_cost>() == transform_form::two_stages ? &l2l : &l2r, sizeof lt) == 0);
    CHECK(std::memcmp(&ht, form_of<T, plane_lane_cost>() == transform_form::two_stages ? &h2l : &h2r, sizeof ht) == 0);
  }
}

// The two-stage maps against the sandwich (Q ⟇ x ⟇ Q̰ from the algebra's tables, not the formulas)
// in double, on the scalar rendering (float on lanes: the test "transform in float on lanes agrees
// with the formula in double" above).
template <class T>
void check_two_stage_maps() {
  using namespace detail::motion;
  std::mt19937 g(5);
  std::uniform_real_distribution<double> d(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const motor<double> qd = unit_motor(g);
    const motor<T> q(T(qd.vx), T(qd.vy), T(qd.vz), T(qd.vw), T(qd.mx), T(qd.my), T(qd.mz), T(qd.mw));
    const point<T> p(T(d(g)), T(d(g)), T(d(g)), trial % 4 == 0 ? T(0) : T(d(g)));
    const line<T> l(T(d(g)), T(d(g)), T(d(g)), T(d(g)), T(d(g)), T(d(g)));
    const plane<T> h(T(d(g)), T(d(g)), T(d(g)), T(d(g)));
    const T tol = T(64) * std::numeric_limits<T>::epsilon();
    CHECK(rel_error<T>(point_two_stage(q, p), point<T>(sandwich(q, p))) < tol);
    CHECK(rel_error<T>(line_two_stage(q, l), line<T>(sandwich(q, l))) < tol);
    CHECK(rel_error<T>(plane_two_stage(q, h), plane<T>(sandwich(q, h))) < tol);
    CHECK(rel_error<T>(transform(q, l), line<T>(sandwich(q, l))) < tol);
    CHECK(rel_error<T>(transform(q, h), plane<T>(sandwich(q, h))) < tol);
    if (p.w != T(0)) CHECK(point_two_stage(q, p).w == p.w);
  }
}

TEST_CASE("the two-stage maps equal the sandwich", "[lanes]") {
  check_two_stage_maps<double>();
}

TEST_CASE("the per-item transforms on lanes equal the scalar formulas", "[lanes]") {
  using namespace detail::motion;
  // the per-item rule: with 16-byte lanes fewer weighted operations than the formula takes all
  // three; with wider lanes (where the compiler vectorizes the formula across items) at most half,
  // which none of them is
  constexpr bool sse = detail::lanes::lane_bytes == 16;
  // float, on every target with lanes: points in one stage, lines and planes in two
  STATIC_REQUIRE(form_of<float, point_lane_cost>() == transform_form::one_stage);
  STATIC_REQUIRE(form_of<float, line_lane_cost>() == transform_form::two_stages);
  STATIC_REQUIRE(form_of<float, plane_lane_cost>() == transform_form::two_stages);
  // the per-item stage's rule (rigid3/two_stage.hpp): with AVX points and planes broadcast from
  // memory and lines paired, with SSE2 points and planes from the register and lines from memory
  STATIC_REQUIRE(item_stage_of<float, point_item_cost>() == (pairs_columns ? item_stage::from_memory : item_stage::from_register));
  STATIC_REQUIRE(item_stage_of<float, plane_item_cost>() == (pairs_columns ? item_stage::from_memory : item_stage::from_register));
  STATIC_REQUIRE(item_stage_of<float, line_item_cost>() == (pairs_columns ? item_stage::paired : item_stage::from_memory));
  STATIC_REQUIRE(item_stage_of<double, line_item_cost>() == item_stage::from_memory);
  STATIC_REQUIRE(lanes_taken<float, float, point_lane_cost>());
  STATIC_REQUIRE(lanes_taken<float, float, line_lane_cost>());
  STATIC_REQUIRE(lanes_taken<float, float, plane_lane_cost>());
  // the rule's thresholds: two stages at most 1.5 times one stage per call, the item stage at
  // most half of it; one stage below the formula
  STATIC_REQUIRE(transform_cost{10, 10, 100, 15, 15, 5, 5}.two_stages_pay());
  STATIC_REQUIRE(!transform_cost{10, 10, 100, 15, 16, 5, 5}.two_stages_pay());
  STATIC_REQUIRE(!transform_cost{10, 10, 100, 15, 15, 5, 6}.two_stages_pay());
  STATIC_REQUIRE(transform_cost{10, 10, 31, 0, 0, 0, 0}.one_stage_pays());
  STATIC_REQUIRE(!transform_cost{10, 10, 30, 0, 0, 0, 0}.one_stage_pays());
  // double keeps the products' rule (and lines and planes their two stages on scalars)
  STATIC_REQUIRE(form_of<double, point_lane_cost>() == (lane_formula_scalar<double> && detail::lanes::per_item_lanes_pay(8, 17, 43)
                                                            ? transform_form::one_stage
                                                            : transform_form::formula));
  // 8 shuffles and 17 other operations weigh 33: under 34 at 16 bytes, at most half of 66 wider
  STATIC_REQUIRE(detail::lanes::per_item_lanes_pay(8, 17, sse ? 34 : 66));
  STATIC_REQUIRE(!detail::lanes::per_item_lanes_pay(8, 17, sse ? 33 : 65));
  STATIC_REQUIRE(!lanes_taken<float, double, point_lane_cost>());
  STATIC_REQUIRE(!lanes_taken<rga_test::counted, rga_test::counted, point_lane_cost>());
  check_lane_formulas<float>();
  if constexpr (lane_formula_scalar<double>) check_lane_formulas<double>();
}

// The packed products' scalar rendering (packed_eval, what constant evaluation runs) against the
// lanes (packed_emit), bit for bit on random floats, where their sums round (not on integers):
// the same operations in the same order per lane. Contraction into multiply-adds (Clang's
// default) may make them differ by an ulp; there within the rounding.
template <class Op, class A, class B>
void check_rendering(std::mt19937& g, int& rendered) {
  using Plan = detail::binary_plan<rigid3, Op, shape_of<A>, shape_of<B>>;
  constexpr std::size_t na = shape_size(shape_of<A>), nb = shape_size(shape_of<B>);
  using R = result_type_t<rigid3, float, Plan::shape>;
  using PA = detail::memory_positions<A>;
  using PB = detail::memory_positions<B>;
  using PR = detail::memory_positions<R>;
  using K = detail::lanes::packed_kernel<float, Plan, Plan::term_count, Plan::size, na, nb, PA, PB, PR>;
  if constexpr (K::lp.ok) {
    ++rendered;
    for (int trial = 0; trial < 50; ++trial) {
      const A a = random_value<A>(g, trial == 49 ? std::numeric_limits<double>::infinity() : 0);
      const B b = random_value<B>(g);
      float lanes[Plan::size], scalar[Plan::size];
      detail::lanes::packed_emit<K, PA, PB, Plan::size, na, nb>(lanes, detail::slot_pointers(a), detail::slot_pointers(b));
      detail::lanes::packed_eval<K, PA, PB, Plan::size, na, nb>(scalar, detail::slot_pointers(a), detail::slot_pointers(b));
      expect_same(lanes, scalar, Plan::size, "packed rendering");
    }
  }
}

TEST_CASE("the packed kernels' scalar rendering gives the lanes' bits", "[lanes]") {
  std::mt19937 g(11);
  int rendered = 0;
  check_rendering<ops::geometric_antiproduct, motor<float>, motor<float>>(g, rendered);
  check_rendering<ops::geometric_product, motor<float>, motor<float>>(g, rendered);
  check_rendering<ops::geometric_antiproduct, flector<float>, flector<float>>(g, rendered);
  check_rendering<ops::geometric_antiproduct, motor<float>, line<float>>(g, rendered);
  check_rendering<ops::geometric_product, motor<float>, flector<float>>(g, rendered);
  check_rendering<ops::wedge, line<float>, point<float>>(g, rendered);
  check_rendering<ops::antiwedge, plane<float>, line<float>>(g, rendered);
  CHECK(rendered == 7);
}

// A float product that binary_product runs on packed lanes gives the same bits constant evaluated
// (packed_eval) and at run time (packed_emit), without contraction.
TEST_CASE("packed products: constant evaluation and run time agree bit for bit", "[lanes]") {
  constexpr motor<float> q(0.1f, -0.7f, 0.3f, 0.6f, 0.25f, -1.3f, 0.7f, 0.01f);
  constexpr motor<float> r(-0.35f, 0.2f, 0.9f, 0.15f, 0.6f, 0.45f, -0.8f, 0.3f);
  using Plan = detail::binary_plan<rigid3, ops::geometric_antiproduct, shape_of<motor<float>>, shape_of<motor<float>>>;
  using P = detail::memory_positions<motor<float>>;
  using K = detail::lanes::packed_kernel<float, Plan, Plan::term_count, Plan::size, 8, 8, P, P, P>;
  STATIC_REQUIRE(K::chosen_per_item);
  constexpr motor<float> c = geometric_antiproduct(q, r), d = geometric_product(q, r);
  const motor<float> c_run = geometric_antiproduct(q, r), d_run = geometric_product(q, r);
  const float want[] = {c.vx, c.vy, c.vz, c.vw, c.mx, c.my, c.mz, c.mw, d.vx, d.vy, d.vz, d.vw, d.mx, d.my, d.mz, d.mw};
  const float got[] = {c_run.vx, c_run.vy, c_run.vz, c_run.vw, c_run.mx, c_run.my, c_run.mz, c_run.mw,
                       d_run.vx, d_run.vy, d_run.vz, d_run.vw, d_run.mx, d_run.my, d_run.mz, d_run.mw};
  expect_same(got, want, 16, "constant evaluated against run time");
}

TEST_CASE("constant evaluation takes the scalar kernels", "[lanes]") {
  constexpr motor<float> q(0, 0, 0.6f, 0.8f, 0.3f, -0.4f, 0, 0);
  constexpr point<float> p(1, 2, 3, 1);
  constexpr point<float> moved = transform(q, p);  // the formula (25 mul 18 add)
  STATIC_REQUIRE(moved.w == 1.0f);
  const point<float> at_run_time = transform(q, p);
  CHECK(std::abs(at_run_time.x - moved.x) < 1e-5f);
  CHECK(std::abs(at_run_time.y - moved.y) < 1e-5f);
  CHECK(std::abs(at_run_time.z - moved.z) < 1e-5f);
  // lines and planes: the two-stage form's scalar rendering in constant evaluation, its lanes at
  // run time (where the rule takes them), the same bits where the compiler does not contract
  constexpr line<float> l(0.3f, -0.4f, 0.5f, 1.5f, 2.5f, 0.9f);
  constexpr plane<float> g(0.48f, -0.6f, 0.64f, -2.0f);
  constexpr line<float> l_moved = transform(q, l);
  constexpr plane<float> g_moved = transform(q, g);
  const line<float> l_run = transform(q, l);
  const plane<float> g_run = transform(q, g);
  const float la[] = {l_run.vx, l_run.vy, l_run.vz, l_run.mx, l_run.my, l_run.mz},
              lb[] = {l_moved.vx, l_moved.vy, l_moved.vz, l_moved.mx, l_moved.my, l_moved.mz};
  const float ga[] = {g_run.x, g_run.y, g_run.z, g_run.w}, gb[] = {g_moved.x, g_moved.y, g_moved.z, g_moved.w};
  expect_same(la, lb, 6, "line: run time against constant evaluation");
  expect_same(ga, gb, 4, "plane: run time against constant evaluation");
  constexpr motor<float> r(0.6f, 0, 0, 0.8f, 0, 0, 0, 1);
  constexpr motor<float> c = motor<float>(geometric_antiproduct(q, r));
  const motor<float> c_run(geometric_antiproduct(q, r));
  CHECK(std::abs(c_run.vx - c.vx) < 1e-6f);
  CHECK(std::abs(c_run.mw - c.mw) < 1e-6f);
}

TEST_CASE("counting and other scalars never take lanes", "[lanes]") {
  STATIC_REQUIRE(!detail::lanes::lane_kernel_scalar<rga_test::counted>);
  STATIC_REQUIRE(!detail::lanes::lane_kernel_scalar<long double>);
  STATIC_REQUIRE(!detail::lanes::lane_kernel_scalar<int>);
  STATIC_REQUIRE(!detail::motion::lane_form_chosen<motor<rga_test::counted>, point<rga_test::counted>>());
}

TEST_CASE("the column batch gives the same bits wherever its arrays start", "[lanes][batch]") {
  std::mt19937 g(5);
  std::uniform_real_distribution<double> d(-10, 10);
  const motor<double> qd = unit_motor(g);
  const motor<float> q = constrain(motor<float>(float(qd.vx), float(qd.vy), float(qd.vz), float(qd.vw), float(qd.mx),
                                                float(qd.my), float(qd.mz), float(qd.mw)));
  constexpr std::size_t max_n = 70, pad = 32;
  std::vector<float> src[3], ref[3];
  for (auto& c : src) {
    c.resize(max_n);
    for (float& v : c) v = float(d(g));
  }
  for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(5), std::size_t(16), std::size_t(17), std::size_t(37), max_n}) {
    // reference: arrays at a 64-byte boundary
    alignas(64) static float in[3][max_n + pad], out[3][max_n + pad];
    const auto run = [&](std::size_t off, bool in_place) {
      for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t i = 0; i < n; ++i) in[k][off + i] = src[k][i];
      float* ox = in_place ? in[0] + off : out[0] + off;
      float* oy = in_place ? in[1] + off : out[1] + off;
      float* oz = in_place ? in[2] + off : out[2] + off;
      transform(q, point_columns<const float>{std::span<const float>(in[0] + off, n), std::span<const float>(in[1] + off, n),
                                              std::span<const float>(in[2] + off, n), {}},
                point_columns<float>{std::span<float>(ox, n), std::span<float>(oy, n), std::span<float>(oz, n), {}});
      std::vector<float> r;
      for (float* c : {ox, oy, oz}) r.insert(r.end(), c, c + n);
      return r;
    };
    const std::vector<float> aligned = run(0, false);
    for (std::size_t i = 0; i < n; ++i) {  // and right: the single-item transform in double
      const point<double> want(sandwich(motor<double>(q.vx, q.vy, q.vz, q.vw, q.mx, q.my, q.mz, q.mw),
                                        point<double>(src[0][i], src[1][i], src[2][i], 1.0)));
      CHECK(std::abs(aligned[i] - want.x) < 1e-4 * std::max(1.0, std::abs(want.x)));
      CHECK(std::abs(aligned[2 * n + i] - want.z) < 1e-4 * std::max(1.0, std::abs(want.z)));
    }
    for (std::size_t off : {std::size_t(1), std::size_t(3), std::size_t(4), std::size_t(8), std::size_t(12)})
      for (bool in_place : {false, true}) {
        INFO("n " << n << ", offset " << off << " floats, in place " << in_place);
        const std::vector<float> r = run(off, in_place);
        REQUIRE(r.size() == aligned.size());
        CHECK((r.empty() || std::memcmp(r.data(), aligned.data(), r.size() * sizeof(float)) == 0));
      }
  }
}
