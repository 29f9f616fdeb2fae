// rga::shadow<T, H> (include/rga/shadow.hpp): a chain of rga operations run on shadow<float>
// gives, bit for bit, the float program's results as working values and the cpp_bin_float_50
// program's results as references (both run directly here, on the same inputs); ulps() on hand-
// computed cases; the error log; conversions, limits and constant evaluation.
#define RGA_THROW_ON_PRECONDITION
#include <rga/planar.hpp>
#include <rga/rga.hpp>
#include <rga/shadow.hpp>

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

using rga::line;
using rga::motor;
using rga::plane;
using rga::point;
using H = boost::multiprecision::cpp_bin_float_50;
using S = rga::shadow<float>;

namespace {

// Inputs, all float (exact in H).
struct inputs {
  std::array<float, 4> p, q;        // two points (x, y, z, w)
  std::array<float, 3> r, dir;      // a point of an axis and its direction
  std::array<float, 3> move;        // a translation
  float theta, t, d;                // an angle, an interpolation parameter, a screw displacement
};

inputs random_inputs(std::mt19937& gen) {
  std::uniform_real_distribution<float> u(-2, 2), pos(0.5f, 2), ang(-3, 3), unit(0, 1);
  inputs in{};
  in.p = {u(gen), u(gen), u(gen), pos(gen)};
  in.q = {u(gen), u(gen), u(gen), pos(gen)};
  in.r = {u(gen), u(gen), u(gen)};
  in.dir = {u(gen), u(gen), u(gen)};
  in.move = {u(gen), u(gen), u(gen)};
  in.theta = ang(gen);
  in.t = unit(gen);
  in.d = u(gen);
  return in;
}

// A chain of rga operations, templated on the scalar as a user's code would be; every result's
// coefficients are appended to out.
template <class T>
void chain(const inputs& in, std::vector<T>& out) {
  const auto put = [&](const auto& x) {
    for (const auto& c : rga::to_dense(x)) out.push_back(T(c));
  };
  const auto num = [&](const T& x) { out.push_back(x); };
  const point<T> p{T(in.p[0]), T(in.p[1]), T(in.p[2]), T(in.p[3])};
  const point<T> q{T(in.q[0]), T(in.q[1]), T(in.q[2]), T(in.q[3])};
  const point<T> r{T(in.r[0]), T(in.r[1]), T(in.r[2])};
  const point<T> dir{T(in.dir[0]), T(in.dir[1]), T(in.dir[2]), T(0)};
  const line<T> axis = r ^ dir;
  const line<T> pq = p ^ q;
  const plane<T> g = pq ^ r;
  put(pq);
  put(g);
  put(rga::unitize(pq));
  put(rga::weight_norm(pq));
  put(rga::bulk_norm(pq));
  num(rga::geometric_norm(p).value());
  // motions
  const motor<T> R = motor<T>::rotation(axis, T(in.theta));
  const motor<T> M = motor<T>::translation(T(in.move[0]), T(in.move[1]), T(in.move[2]));
  const motor<T> W = motor<T>::screw(axis, T(in.theta) / T(3), T(in.d));
  const motor<T> Q = R * M * W;
  put(R);
  put(Q);
  put(rga::transform(Q, p));
  put(rga::transform(Q, pq));
  put(rga::transform(Q, g));
  put(rga::sandwich(Q, p));
  put(rga::inverse(Q));
  put(rga::constrain(Q));
  // screws
  const line<T> B = rga::log(Q);
  put(B);
  put(rga::exp(B));
  put(rga::sqrt(Q));
  put(rga::interpolate(R, Q, T(in.t)));
  put(rga::blend(R, Q, T(in.t)));
  const auto sp = rga::screw_parameters(Q);
  put(sp.axis);
  num(sp.angle);
  num(sp.displacement);
  // measures
  num(rga::distance(p, q).value());
  num(rga::distance(p, axis).value());
  num(rga::distance(pq, axis).value());
  num(rga::angle(pq, axis).value());
  num(rga::angle(g, plane<T>{T(0), T(0), T(1), T(-1)}).value());
  put(rga::project(p, axis));
  put(rga::euclidean(rga::transform(Q, q)));
  put(rga::line_to_line(pq, axis));
  const auto [on_k, on_l] = rga::closest_points(pq, axis);
  put(on_k);
  put(on_l);
  // matrices
  const auto m = rga::to_matrix(Q);
  for (const auto& row : m)
    for (const auto& c : row) num(c);
  put(rga::motor_from_matrix(m));
  // velocity
  const line<T> V = rga::screw_velocity(axis, T(in.theta), T(in.d));
  put(rga::integrate_world(Q, V, T(in.t) / T(10)));
  // batch transform (for float: the vector lanes; for the class scalars: the scalar path)
  std::vector<point<T>> pts{p, q, r, rga::transform(R, p), rga::transform(M, q)};
  std::vector<point<T>> moved(pts.size());
  rga::transform(Q, std::span<const point<T>>(pts), std::span<point<T>>(moved));
  for (const auto& x : moved) put(x);
  // lazy expressions and a fused kernel
  put(rga::eval(rga::lazy(Q) * p * ~rga::lazy(Q)));
  constexpr auto sw = rga::fuse([](auto X, auto u) { return X * u * ~X; });
  put(sw(Q, pq));
  // the plane: rga::planar
  namespace pl = rga::planar;
  const pl::point<T> a{T(in.p[0]), T(in.p[1]), T(in.p[3])}, b{T(in.q[0]), T(in.q[1])};
  const pl::line<T> ab = a ^ b;
  const pl::motor<T> P = pl::motor<T>::rotation(a, T(in.theta)) * pl::motor<T>::translation(T(in.d), T(in.t));
  put(ab);
  put(P);
  put(rga::transform(P, b));
  put(rga::transform(P, ab));
  put(pl::log(P));
  put(pl::exp(pl::log(P)));
  put(pl::sqrt(P));
  put(pl::interpolate(pl::motor<T>::identity(), P, T(in.t)));
  num(pl::distance(b, ab).value());
  num(pl::distance(a, rga::transform(P, b)).value());
  num(pl::angle(ab, pl::line<T>{T(1), T(0), T(0)}).value());
  put(pl::unitize(ab));
  put(pl::line_to_line(ab, rga::transform(P, ab)));
}

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

}  // namespace

TEST_CASE("shadow<float>: working values are the float program's, references the cpp_bin_float_50 program's",
          "[shadow]") {
  std::mt19937 gen(18);
  int without_divergence = 0;
  for (int run = 0; run < 40; ++run) {
    const inputs in = random_inputs(gen);
    std::vector<float> f;
    std::vector<H> h;
    std::vector<S> s;
    chain(in, f);
    chain(in, h);
    rga::shadow_log::reset();
    chain(in, s);
    REQUIRE(f.size() == s.size());
    REQUIRE(h.size() == s.size());
    std::size_t working_differs = 0, reference_differs = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (!same_bits(s[k].working(), f[k])) {
        ++working_differs;
        UNSCOPED_INFO("run " << run << " result " << k << ": working " << s[k].working() << ", float " << f[k]);
      }
      if (!(s[k].reference() == h[k])) {
        ++reference_differs;
        UNSCOPED_INFO("run " << run << " result " << k << ": reference " << s[k].reference() << ", H " << h[k]);
      }
    }
    CHECK(working_differs == 0);
    // The reference follows the float program's branches; where none went the other way in H,
    // it is the H program's result exactly.
    if (rga::shadow_log::branch_divergences() == 0) {
      ++without_divergence;
      CHECK(reference_differs == 0);
    }
  }
  // the reference check ran (the others: the float program branched where 50 digits would not,
  // e.g. a threshold test on a rounding residue that is exactly 0 in the reference)
  CHECK(without_divergence >= 20);
}

// The products that float runs on packed lanes (core/packed_kernel.hpp, the motor products with
// SSE2): a product of shadows computes its working parts by float's own product of the working
// parts (the split_scalar hook), so they are the float products bit for bit, and its references
// the cpp_bin_float_50 products; also with one float operand.
TEST_CASE("shadow<float> products: working parts are float's products, on lanes or not", "[shadow]") {
  std::mt19937 g(29);
  std::uniform_real_distribution<float> d(-2, 2);
  const auto same = [](float x, float y) { return std::bit_cast<std::uint32_t>(x) == std::bit_cast<std::uint32_t>(y); };
  for (int trial = 0; trial < 100; ++trial) {
    float a[8], b[8];
    for (auto& x : a) x = d(g);
    for (auto& x : b) x = d(g);
    const motor<float> fa(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]), fb(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]);
    const motor<S> sa(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]), sb(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]);
    const motor<H> ha(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]), hb(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]);
    const motor<float> f1(rga::geometric_antiproduct(fa, fb)), f2(rga::geometric_product(fa, fb));
    const motor<S> s1(rga::geometric_antiproduct(sa, sb)), s2(rga::geometric_product(sa, sb)), s3(rga::geometric_antiproduct(sa, fb));
    const motor<H> h1(rga::geometric_antiproduct(ha, hb)), h2(rga::geometric_product(ha, hb));
    const float w1[] = {f1.vx, f1.vy, f1.vz, f1.vw, f1.mx, f1.my, f1.mz, f1.mw}, w2[] = {f2.vx, f2.vy, f2.vz, f2.vw, f2.mx, f2.my, f2.mz, f2.mw};
    const S g1[] = {s1.vx, s1.vy, s1.vz, s1.vw, s1.mx, s1.my, s1.mz, s1.mw}, g2[] = {s2.vx, s2.vy, s2.vz, s2.vw, s2.mx, s2.my, s2.mz, s2.mw},
            g3[] = {s3.vx, s3.vy, s3.vz, s3.vw, s3.mx, s3.my, s3.mz, s3.mw};
    const H r1[] = {h1.vx, h1.vy, h1.vz, h1.vw, h1.mx, h1.my, h1.mz, h1.mw}, r2[] = {h2.vx, h2.vy, h2.vz, h2.vw, h2.mx, h2.my, h2.mz, h2.mw};
    for (int k = 0; k < 8; ++k) {
      INFO("trial " << trial << ", coefficient " << k);
      CHECK(same(g1[k].working(), w1[k]));
      CHECK(same(g2[k].working(), w2[k]));
      CHECK(same(g3[k].working(), w1[k]));
      CHECK(g1[k].reference() == r1[k]);
      CHECK(g2[k].reference() == r2[k]);
      CHECK(g3[k].reference() == r1[k]);
    }
  }
}

TEST_CASE("shadow<double> against double and cpp_bin_float_50, bit for bit", "[shadow]") {
  std::mt19937 gen(19);
  int without_divergence = 0;
  for (int run = 0; run < 10; ++run) {
    const inputs in = random_inputs(gen);
    std::vector<double> f;
    std::vector<H> h;
    std::vector<rga::shadow<double>> s;
    chain(in, f);
    chain(in, h);
    rga::shadow_log::reset();
    chain(in, s);
    REQUIRE(f.size() == s.size());
    const bool same_path = rga::shadow_log::branch_divergences() == 0;
    without_divergence += same_path ? 1 : 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      INFO("result " << k);
      CHECK(std::bit_cast<std::uint64_t>(s[k].working()) == std::bit_cast<std::uint64_t>(f[k]));
      if (same_path) CHECK(s[k].reference() == h[k]);
    }
  }
  CHECK(without_divergence >= 7);
}

TEST_CASE("shadow<long double> against long double and cpp_bin_float_50, bit for bit", "[shadow]") {
  std::mt19937 gen(20);
  int without_divergence = 0;
  for (int run = 0; run < 5; ++run) {
    const inputs in = random_inputs(gen);
    std::vector<long double> f;
    std::vector<H> h;
    std::vector<rga::shadow<long double>> s;
    chain(in, f);
    chain(in, h);
    rga::shadow_log::reset();
    chain(in, s);
    REQUIRE(f.size() == s.size());
    const bool same_path = rga::shadow_log::branch_divergences() == 0;
    without_divergence += same_path ? 1 : 0;
    std::size_t working_differs = 0, reference_differs = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      // (== rather than the bits: long double's 16 bytes hold 6 bytes of padding)
      if (!(s[k].working() == f[k]) && !(std::isnan(f[k]) && std::isnan(s[k].working()))) ++working_differs;
      if (same_path && !(s[k].reference() == h[k])) ++reference_differs;
    }
    CHECK(working_differs == 0);
    CHECK(reference_differs == 0);
  }
  CHECK(without_divergence >= 2);
  CHECK(rga::ulps(rga::shadow<long double>::from_parts(std::nextafter(1.0L, 2.0L), H(1))) == 1.0);
}

TEST_CASE("shadow math functions: std:: of float on the working value, Boost's on the reference", "[shadow]") {
  namespace mp = boost::multiprecision;
  const float a = 0.3125f, b = -1.75f, c = 2.5f;
  const S x(a), y(b), z(c);
#define RGA_CHECK_UNARY(f, arg, sarg)                        \
  CHECK(same_bits(f(sarg).working(), std::f(arg)));          \
  CHECK(f(sarg).reference() == H(mp::f(H(arg))));
  RGA_CHECK_UNARY(sqrt, a, x)
  RGA_CHECK_UNARY(cbrt, b, y)
  RGA_CHECK_UNARY(sin, c, z)
  RGA_CHECK_UNARY(cos, c, z)
  RGA_CHECK_UNARY(tan, b, y)
  RGA_CHECK_UNARY(asin, a, x)
  RGA_CHECK_UNARY(acos, a, x)
  RGA_CHECK_UNARY(atan, b, y)
  RGA_CHECK_UNARY(sinh, a, x)
  RGA_CHECK_UNARY(cosh, b, y)
  RGA_CHECK_UNARY(tanh, a, x)
  RGA_CHECK_UNARY(exp, b, y)
  RGA_CHECK_UNARY(log, c, z)
  RGA_CHECK_UNARY(log2, c, z)
  RGA_CHECK_UNARY(log10, c, z)
  RGA_CHECK_UNARY(floor, b, y)
  RGA_CHECK_UNARY(ceil, b, y)
  RGA_CHECK_UNARY(trunc, b, y)
  RGA_CHECK_UNARY(round, c, z)
#undef RGA_CHECK_UNARY
#define RGA_CHECK_BINARY(f, a1, a2, s1, s2)                     \
  CHECK(same_bits(f(s1, s2).working(), std::f(a1, a2)));        \
  CHECK(f(s1, s2).reference() == H(mp::f(H(a1), H(a2))));
  RGA_CHECK_BINARY(atan2, a, b, x, y)
  RGA_CHECK_BINARY(pow, c, b, z, y)
  RGA_CHECK_BINARY(hypot, a, b, x, y)
  RGA_CHECK_BINARY(fmod, c, a, z, x)
  RGA_CHECK_BINARY(copysign, a, b, x, y)
#undef RGA_CHECK_BINARY
  CHECK(abs(y).working() == 1.75f);
  CHECK(abs(y).reference() == H(1.75));
  CHECK(fabs(S::from_parts(0.0f, H(-1e-30))).reference() == H(1e-30));
  CHECK(same_bits(fma(x, y, z).working(), std::fma(a, b, c)));
  CHECK(fma(x, y, z).reference() == H(a) * H(b) + H(c));
  CHECK(fmin(x, y).working() == b);
  CHECK(fmax(x, y).reference() == H(a));
  CHECK(fmin(S(std::numeric_limits<float>::quiet_NaN()), y).reference() == H(b));
  CHECK(ldexp(y, 3).working() == -14.0f);
  CHECK(ldexp(y, 3).reference() == H(-14));
  int e = 0;
  const S m = frexp(S::from_parts(12.0f, H(12.5)), &e);
  CHECK(e == 4);
  CHECK(m.working() == 0.75f);
  CHECK(m.reference() == H(12.5) / 16);
  CHECK(isnan(S(std::numeric_limits<float>::quiet_NaN())));
  CHECK(isinf(S(std::numeric_limits<float>::infinity())));
  CHECK(!isfinite(S(std::numeric_limits<float>::infinity())));
  CHECK(signbit(y));
  // the operators, against float and H
  CHECK(same_bits((x + y).working(), a + b));
  CHECK(same_bits((x / z).working(), a / c));
  CHECK((x / z).reference() == H(a) / H(c));
  CHECK((x * y - z).reference() == H(a) * H(b) - H(c));
  S acc = x;
  acc += y;
  acc *= z;
  acc -= x;
  acc /= y;
  CHECK(same_bits(acc.working(), ((a + b) * c - a) / b));
  CHECK(acc.reference() == ((H(a) + H(b)) * H(c) - H(a)) / H(b));
  CHECK((-x).reference() == -H(a));
}

TEST_CASE("ulps: hand-computed cases", "[shadow]") {
  using rga::ulps;
  // (1 + 1e-8f) − 1 in float: 1 + 1e-8 rounds to 1, so w = 0; the reference keeps the float 1e-8f
  // = 0x322BCC77 = 11258999 · 2^−50 (significand 0xABCC77), whose ulp is 2^−50.
  const S one(1.0f), small(1e-8f);
  const S c = (one + small) - one;
  CHECK(c.working() == 0.0f);
  CHECK(c.reference() == H(1e-8f));
  CHECK(ulps(c) == 11258999.0);
  CHECK(std::bit_cast<std::uint32_t>(1e-8f) == 0x322BCC77u);
  // (1e8 + 1) − 1e8: floats near 1e8 are 8 apart, so w = 0, r = 1, ulp(1) = 2^−23.
  const S big(1e8f);
  CHECK(ulps((big + S(1)) - big) == 8388608.0);
  // correctly rounded operations: 0 ulps
  CHECK(ulps(S(1) / S(3)) == 0.0);
  CHECK(ulps(sqrt(S(2))) == 0.0);
  CHECK(ulps(S(0.1)) == 0.0);  // w = float(0.1), r = double 0.1: rounds to w
  // one step away: 1 ulp above a power of two, 1/2 below it (ulp(R) is the spacing above |R|)
  CHECK(ulps(S::from_parts(std::nextafter(1.0f, 2.0f), H(1))) == 1.0);
  CHECK(ulps(S::from_parts(std::nextafter(1.0f, 0.0f), H(1))) == 0.5);
  CHECK(ulps(S::from_parts(1.0f, H(std::nextafter(1.0f, 0.0f)))) == 1.0);
  CHECK(ulps(S::from_parts(-3.0f, H(3))) == 6.0 * 4194304.0);  // |−3 − 3| / 2^−22
  // the reference is rounded to nearest, ties to even, before comparing
  const H half_step = H(1) + boost::multiprecision::ldexp(H(1), -24);  // between 1 and 1 + 2^−23
  CHECK(ulps(S::from_parts(1.0f, half_step)) == 0.0);
  CHECK(ulps(S::from_parts(std::nextafter(1.0f, 2.0f), half_step)) == 1.0);
  const H past_half = half_step + boost::multiprecision::ldexp(H(1), -80);
  CHECK(ulps(S::from_parts(std::nextafter(1.0f, 2.0f), past_half)) == 0.0);
  const H odd_half = H(std::nextafter(1.0f, 2.0f)) + boost::multiprecision::ldexp(H(1), -24);  // tie: up to even
  CHECK(ulps(S::from_parts(std::nextafter(std::nextafter(1.0f, 2.0f), 2.0f), odd_half)) == 0.0);
  // zero and near-zero references: ulp(0) = ulp(denormal) = the smallest denormal
  const float dmin = std::numeric_limits<float>::denorm_min();
  CHECK(ulps(S::from_parts(0.0f, H(0))) == 0.0);
  CHECK(ulps(S::from_parts(-0.0f, H(0))) == 0.0);
  CHECK(ulps(S::from_parts(dmin, H(0))) == 1.0);
  CHECK(ulps(S::from_parts(0.0f, H(dmin) / 3)) == 0.0);  // the reference rounds to 0
  CHECK(ulps(S::from_parts(1e-40f, H(0))) == double(1e-40f) / double(dmin));
  CHECK(ulps(S::from_parts(std::numeric_limits<float>::min(), H(0))) == 8388608.0);  // 2^−126 / 2^−149
  // not finite
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(ulps(S::from_parts(inf, H(inf))) == 0.0);
  CHECK(ulps(S::from_parts(inf, H(1e39))) == 0.0);  // 1e39 rounds to +inf in float
  CHECK(std::isinf(ulps(S::from_parts(inf, H(1)))));
  CHECK(std::isinf(ulps(S::from_parts(1.0f, H(inf)))));
  CHECK(ulps(S::from_parts(nan, H(nan))) == 0.0);
  CHECK(std::isinf(ulps(S::from_parts(nan, H(1)))));
  CHECK(std::isinf(ulps(S::from_parts(1.0f, H(nan)))));
  // abs_error: |w − r| in H
  CHECK(rga::abs_error(c) == H(1e-8f));
  // an rga value: the largest over its coefficients
  const point<S> p{S(1), S::from_parts(2.0f, H(2) + boost::multiprecision::ldexp(H(1), -21)), S(3)};
  CHECK(ulps(p) == 2.0);  // y: w = 2, r = 2 + 2^−21, ulp(2) = 2^−22
  CHECK(rga::abs_error(p) == boost::multiprecision::ldexp(H(1), -21));
}

TEST_CASE("shadow_log: worst record per label, the worst overall, counts, reset, branch divergences",
          "[shadow]") {
  using rga::shadow_log;
  shadow_log::reset();
  CHECK(shadow_log::records() == 0);
  CHECK(shadow_log::worst().ulps == 0.0);
  const S one(1.0f);
  const S exact = one / S(4);                                   // 0 ulps
  const S cancel = (one + S(1e-8f)) - one;                      // 11258999 ulps
  const S step = S::from_parts(std::nextafter(1.0f, 2.0f), 1);  // 1 ulp
  CHECK(shadow_log::record(exact, "a") == 0.0);
  CHECK(shadow_log::record(step, "b") == 1.0);
  CHECK(shadow_log::record(cancel, "a") == 11258999.0);
  CHECK(shadow_log::record(exact, "a") == 0.0);  // not the worst: a keeps cancel
  // a value: its most ulps (step's 1; the third coefficient is a tie that rounds to its w: 0
  // ulps), and its largest absolute error (the third's 2^−14)
  const S far = S::from_parts(1024.0f, H(1024) + boost::multiprecision::ldexp(H(1), -14));
  const int line_of_point = __LINE__ + 1;
  shadow_log::record(point<S>{S(1), step, far}, "point");
  CHECK(shadow_log::records() == 5);
  const auto all = shadow_log::entries();
  REQUIRE(all.size() == 3);
  CHECK(all[0].label == "a");
  CHECK(all[0].count == 3);
  CHECK(all[0].ulps == 11258999.0);
  CHECK(all[0].working == 0.0L);
  CHECK(all[0].reference == static_cast<long double>(1e-8f));
  CHECK(all[0].abs_error == static_cast<long double>(1e-8f));
  CHECK(all[1].label == "b");
  CHECK(all[1].ulps == 1.0);
  CHECK(all[2].label == "point");
  CHECK(all[2].ulps == 1.0);
  CHECK(all[2].working == static_cast<long double>(std::nextafter(1.0f, 2.0f)));
  CHECK(all[2].abs_error == std::ldexp(1.0L, -14));
  CHECK(all[2].line == unsigned(line_of_point));
  CHECK(all[2].file.find("test_shadow.cpp") != std::string::npos);
  const auto worst = shadow_log::worst();
  CHECK(worst.label == "a");
  CHECK(worst.ulps == 11258999.0);
  std::ostringstream os;
  shadow_log::print(os);
  CHECK(os.str().find("a: 3 records, worst 1.126e+07 ulps") != std::string::npos);
  // comparisons: on the working values; those that the references decide otherwise are counted
  CHECK(shadow_log::branch_divergences() == 0);
  const S tiny_above = S::from_parts(1.0f, H(1) + boost::multiprecision::ldexp(H(1), -100));
  CHECK(tiny_above == one);  // the float program sees 1 == 1
  CHECK(!(one < tiny_above));
  CHECK(shadow_log::branch_divergences() == 2);
  CHECK(tiny_above >= one);  // true in both
  CHECK(shadow_log::branch_divergences() == 2);
  shadow_log::reset();
  CHECK(shadow_log::records() == 0);
  CHECK(shadow_log::entries().empty());
  CHECK(shadow_log::branch_divergences() == 0);
}

TEST_CASE("shadow_log: records from several threads merge", "[shadow]") {
  using rga::shadow_log;
  shadow_log::reset();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t] {
      const S one(1.0f);
      for (int i = 0; i < 500; ++i) {
        // thread t's worst is t + 1 ulps (1 + (t + 1) 2^−23 against 1)
        const S x = S::from_parts(1.0f + float(i % (t + 2)) * 0x1p-23f, H(1));
        shadow_log::record(x, t % 2 == 0 ? "even" : "odd");
        (void)(x == one);  // diverges (w ≠ 1 but r = 1) for i % (t + 2) ≠ 0
      }
    });
  for (auto& th : threads) th.join();
  CHECK(shadow_log::records() == 2000);
  const auto all = shadow_log::entries();
  REQUIRE(all.size() == 2);
  for (const auto& rec : all) {
    CHECK(rec.count == 1000);
    CHECK(rec.ulps == (rec.label == "even" ? 3.0 : 4.0));
  }
  // comparisons that diverge: i % (t + 2) ≠ 0, i.e. 500 − ⌈500 / (t + 2)⌉ per thread
  CHECK(shadow_log::branch_divergences() == (500 - 250) + (500 - 167) + (500 - 125) + (500 - 100));
  shadow_log::reset();
}

TEST_CASE("shadow: conversions, limits, printing, preconditions", "[shadow]") {
  // from the program's numbers: implicit; back to them: explicit
  static_assert(std::is_convertible_v<float, S> && std::is_convertible_v<int, S> && std::is_convertible_v<double, S>);
  static_assert(!std::is_convertible_v<S, float> && std::is_constructible_v<float, S>);
  static_assert(std::is_convertible_v<S, rga::shadow<double>>);
  static_assert(!std::is_convertible_v<rga::shadow<double>, S> && std::is_constructible_v<S, rga::shadow<double>>);
  static_assert(std::is_same_v<rga::common_scalar_t<S, double>, S>);
  static_assert(std::is_same_v<rga::common_scalar_t<int, S>, S>);
  static_assert(std::is_same_v<rga::common_scalar_t<S, rga::shadow<double>>, rga::shadow<double>>);
  static_assert(std::is_convertible_v<point<float>, point<S>>);
  static_assert(rga::detail::widening_scalar<double, S>);  // point<double> -> point<S> rounds w to float
  const point<S> from_double = point<double>{0.1, 0.2, 0.3};
  CHECK(from_double.x.working() == 0.1f);
  CHECK(from_double.x.reference() == H(0.1));
  static_assert(std::is_convertible_v<point<S>, point<rga::shadow<double>>>);
  static_assert(!rga::detail::widening_scalar<rga::shadow<double>, S>);  // value_cast, as double -> float
  static_assert(std::numeric_limits<S>::digits == 24 && std::numeric_limits<S>::is_specialized);
  CHECK(std::numeric_limits<S>::epsilon().working() == std::numeric_limits<float>::epsilon());
  CHECK(std::numeric_limits<S>::max().reference() == H(std::numeric_limits<float>::max()));
  // a double constant: rounded to float in w, its double value in r
  const S tenth = 0.1;
  CHECK(tenth.working() == 0.1f);
  CHECK(tenth.reference() == H(0.1));
  CHECK(static_cast<long long>(S(7.9f)) == 7);
  // widening keeps the reference
  const rga::shadow<double> wide = tenth;
  CHECK(wide.working() == double(0.1f));
  CHECK(wide.reference() == H(0.1));
  // a value prints as the float program prints it
  const point<float> pf{0.1f, -2.5f, 1e-7f};
  const point<S> ps{S(0.1f), S(-2.5f), S(1e-7f)};
  std::ostringstream a, b;
  a << std::setprecision(9) << pf << " " << rga::motor<float>::translation(1, 2, 3);
  b << std::setprecision(9) << ps << " " << rga::motor<S>::translation(1, 2, 3);
  CHECK(a.str() == b.str());
  std::ostringstream c;
  c << rga::with_reference((S(1) + S(1e-8f)) - S(1));
  CHECK(c.str().rfind("0 (reference 9.99999993922529029077850282192230224609375e-09, 1.1259e+07 ulps)", 0) == 0);
  // preconditions work on the working values
  CHECK_THROWS_AS(rga::unitize(point<S>{S(1), S(2), S(3), S(0)}), rga::precondition_error);
  CHECK_THROWS_AS(rga::transform(motor<S>(S(0), S(0), S(0), S(2), S(0), S(0), S(0), S(0)), point<S>{S(1), S(2), S(3)}),
                  rga::precondition_error);
}

// With a literal reference type (double here), arithmetic, comparisons and what rga computes from
// them are constant expressions; sqrt goes through rga's constexpr fallback.
namespace constant {
using SD = rga::shadow<float, double>;
constexpr point<SD> moved = rga::transform(motor<SD>::translation(1, 2, 3), point<SD>{1, 1, 1});
static_assert(moved.x.working() == 2.0f && moved.y.reference() == 3.0 && moved.z.working() == 4.0f);
constexpr SD third = SD(1) / SD(3);
static_assert(third.working() == 1.0f / 3.0f && third.reference() == 1.0 / 3.0);
constexpr point<SD> unit = rga::unitize(point<SD>{2, 4, 6, 2});
static_assert(unit.x.working() == 1.0f && unit.w.reference() == 1.0);
constexpr auto w = rga::weight_norm(line<SD>(point<SD>{0, 0, 0} ^ point<SD>{3, 4, 0}));
// (the fallback's Newton iteration stops when the working value has converged: the reference is
// then as close as float's iteration brings it, here within 1e-9, not double's own root)
static_assert(rga::coefficient<15>(w).working() == 5.0f && rga::coefficient<15>(w).reference() - 5.0 < 1e-9 &&
              rga::coefficient<15>(w).reference() - 5.0 > -1e-9);
}  // namespace constant
