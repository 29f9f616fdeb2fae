// Silent wrong answers that the bad-input sweep of issue 20 found, one check each against plain
// vector geometry in long double: NaN swallowed by exp and screw_parameters, line_to_line's
// cancellation for nearly opposite lines and its scales, motor_from_matrix / flector_from_matrix
// on singular matrices, and the constant-evaluated sine and cosine over the whole range.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>

#include <rga/planar.hpp>
#include <rga/rga.hpp>

using namespace rga;

namespace {
using ld = long double;
const double nan_d = std::numeric_limits<double>::quiet_NaN();

// Two random orthonormal directions in long double: a normal sample a, unitized, and a second
// normal sample made orthogonal to a (Gram-Schmidt) and unitized. Draws a's three samples, then c's.
template <class G>
void random_orthonormal_pair(G& g, ld (&a)[3], ld (&c)[3]) {
  std::normal_distribution<double> nd;
  for (auto& x : a) x = nd(g);
  for (auto& x : c) x = nd(g);
  const ld la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (auto& x : a) x /= la;
  const ld ac = a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
  for (int i = 0; i < 3; ++i) c[i] -= ac * a[i];
  const ld lc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  for (auto& x : c) x /= lc;
}

template <class V>
bool any_nan(const V& v) {
  for (auto c : to_dense(v))
    if (std::isnan(c)) return true;
  return false;
}
template <class T>
bool any_nan(const screw_params<T>& s) {
  return any_nan(s.axis) || std::isnan(s.angle) || std::isnan(s.displacement);
}
// The largest component difference of two values of the same type (up to the sign of b when
// Sign: a motor and its negative are the same motion).
template <class A, class B>
ld max_diff(const A& a, const B& b, bool sign = false) {
  const auto x = to_dense(a);
  const auto y = to_dense(b);
  ld plus = 0, minus = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    plus = std::max(plus, std::abs(ld(x[k]) - ld(y[k])));
    minus = std::max(minus, std::abs(ld(x[k]) + ld(y[k])));
  }
  return sign ? std::min(plus, minus) : plus;
}
}  // namespace

TEST_CASE("exp and screw_parameters carry a NaN instead of swallowing it", "[bad_inputs][screw]") {
  // direction (NaN, 0, 0): the scaled norm compared NaN with 0 and took the zero line's branch
  CHECK(any_nan(exp(line<double>(nan_d, 0, 0, 0, 0, 0))));
  CHECK(any_nan(exp(line<double>(0, 0, nan_d, 1, 0, 0))));
  CHECK(any_nan(exp(line<double>(0, 0, 0, nan_d, 0, 0))));
  CHECK(any_nan(exp(line<float>(std::numeric_limits<float>::quiet_NaN(), 0, 0, 0, 0, 0))));
  // a translation with a NaN: was {e43, 0, 0}
  CHECK(any_nan(screw_parameters(motor<double>(0, 0, 0, 1, nan_d, 0, 0, 0))));
  CHECK(any_nan(screw_parameters(motor<double>(0, 0, 0, 1, 0, 0, 0, nan_d))));
  CHECK(any_nan(screw_parameters(motor<double>(0, 0, 0, 1, 0.5, nan_d, 0, 0))));
  // the finite cases are unchanged
  const auto id = screw_parameters(motor<double>::identity());
  CHECK((id.axis == line<double>(0, 0, 1, 0, 0, 0) && id.angle == 0 && id.displacement == 0));
  CHECK(exp(line<double>(0, 0, 0, 1, 2, 3)) == motor<double>(0, 0, 0, 1, 1, 2, 3, 0));
}

// Lines through the origin with unit directions a and b, b at angle π − δ from a. The reference
// from the rounded inputs in long double: the rotation about a × b through atan2(|a × b|, a·b).
template <class T>
void check_nearly_opposite(std::mt19937& g, ld delta, ld tol) {
  for (int trial = 0; trial < 50; ++trial) {
    ld a[3], c[3];
    random_orthonormal_pair(g, a, c);
    const ld alpha = std::acos(ld(-1)) - delta;
    // trial 0: axis-aligned directions, exactly representable
    const line<T> k = trial == 0 ? line<T>(1, 0, 0, 0, 0, 0) : line<T>(T(a[0]), T(a[1]), T(a[2]), 0, 0, 0);
    const line<T> l = trial == 0 ? line<T>(T(std::cos(alpha)), T(std::sin(alpha)), 0, 0, 0, 0)
                                 : line<T>(T(std::cos(alpha) * a[0] + std::sin(alpha) * c[0]),
                                           T(std::cos(alpha) * a[1] + std::sin(alpha) * c[1]),
                                           T(std::cos(alpha) * a[2] + std::sin(alpha) * c[2]), 0, 0, 0);
    const ld u[3] = {k.vx, k.vy, k.vz}, w[3] = {l.vx, l.vy, l.vz};
    const ld n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const ld sn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const ld cs = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
    const ld lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), lw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const ld angle = std::atan2(sn / (lu * lw), cs / (lu * lw));
    const auto ref = motor<ld>::rotation(line<ld>(n[0] / sn, n[1] / sn, n[2] / sn, 0, 0, 0), angle);
    const auto r = line_to_line(k, l);
    INFO("trial " << trial << " delta " << double(delta));
    CHECK(double(max_diff(r, ref)) <= double(tol));
    // and its defining property (as ill-conditioned: the axis a × b / |a × b| is off by ε/δ)
    CHECK(double(max_diff(transform(r, unitize(k)), unitize(l))) <= double(2 * tol));
    // The same directions through x: the rounded moments x × d leave the lines a rounding apart
    // (mw ≠ 0, the general form of the root, where 2 + 2 vw had cancelled). The weight of R
    // depends on the directions alone; its bulk (the common perpendicular's place along the
    // nearly parallel lines) is ill-conditioned.
    const ld x[3] = {1.5L, -2.25L, 0.75L};
    const auto through_x = [&](const line<T>& d) {
      return line<T>(d.vx, d.vy, d.vz, T(x[1] * d.vz - x[2] * d.vy), T(x[2] * d.vx - x[0] * d.vz),
                     T(x[0] * d.vy - x[1] * d.vx));
    };
    const auto rx = line_to_line(through_x(k), through_x(l));
    const ld weight_diff = std::max({std::abs(rx.vx - ref.vx), std::abs(rx.vy - ref.vy), std::abs(rx.vz - ref.vz),
                                     std::abs(rx.vw - ref.vw)});
    CHECK(double(weight_diff) <= double(tol));
  }
}

TEST_CASE("line_to_line of nearly opposite lines: no cancellation in 1 + cos", "[bad_inputs][line_to_line]") {
  std::mt19937 g(2020);
  // double: the bisector sum of size δ carries the unit directions' roundings, ε/δ of the
  // geometry; 1 + cos α had carried ε/δ² (1.3e-4 at δ = 1e-6)
  for (ld delta : {1e-3L, 1e-6L, 1e-9L}) check_nearly_opposite<double>(g, delta, 8 * 2.2e-16L / delta);
  // float: computed in double from the exact float inputs, rounded once (was 4.6 % at 1e-6)
  for (ld delta : {1e-3L, 1e-5L, 1e-6L}) check_nearly_opposite<float>(g, delta, 2 * 1.2e-7L);
}

// Lines far from the origin whose common perpendicular passes through it: k and l cross the axis
// n (through the origin) at heights h ∈ [40, 80] and h + d (|d| ≤ 1), at an angle α ≤ π/2 about it.
// Their unit moments have the size D = max(|m̂_k|, |m̂_l|) ≈ h, the result's only ~d/2: every
// rounding of a moment-sized term is (D / |R|) ulps of the result. The error of the double result
// (in ulps of its largest component |R|, against line_to_line in long double on the same inputs,
// 11 bits more) is bounded by a few roundings of such terms, e (1 + D) / (cos(α/2) |R|) ulps
// (cos(α/2) = N/2, the normalization's divisor): e = 0.81 here, 1.25 over 20 000 such inputs with
// h up to 100. It was 2.7-3.3 when 𝟙 + Q was formed from the rounded moment sum m̂_k + m̂_l of the
// unit lines (docs/accuracy.md, line_to_line).
TEST_CASE("line_to_line of lines far from the origin: no rounded moment sum", "[bad_inputs][line_to_line]") {
  if (std::numeric_limits<ld>::digits < 64) {
    WARN("long double is not wider than double here: not measured");
    return;
  }
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> u01(0, 1);
  double worst = 0;
  for (int trial = 0; trial < 400; ++trial) {
    ld n[3], e[3];
    random_orthonormal_pair(g, n, e);
    const ld f[3] = {n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]};
    const ld alpha = 1.5707963L * u01(g), h = 40 + 40 * u01(g), d = 2 * u01(g) - 1;
    const ld w[3] = {std::cos(alpha) * e[0] + std::sin(alpha) * f[0], std::cos(alpha) * e[1] + std::sin(alpha) * f[1],
                     std::cos(alpha) * e[2] + std::sin(alpha) * f[2]};
    // the line through the point c n with direction t: (t, (c n) × t)
    const auto at = [&](ld c, const ld* t) {
      return line<double>(double(t[0]), double(t[1]), double(t[2]), double(c * (n[1] * t[2] - n[2] * t[1])),
                          double(c * (n[2] * t[0] - n[0] * t[2])), double(c * (n[0] * t[1] - n[1] * t[0])));
    };
    const line<double> k = at(h, e), l = at(h + d, w);
    const auto widen = [](const line<double>& a) { return line<ld>(a.vx, a.vy, a.vz, a.mx, a.my, a.mz); };
    const auto ref = line_to_line(widen(k), widen(l));
    const auto r = line_to_line(k, l);
    // the reference is the motion: it carries k onto l
    REQUIRE(double(max_diff(transform(ref, unitize(widen(k))), unitize(widen(l)))) <= 1e-12);
    ld mag = 0;
    for (auto c : to_dense(ref)) mag = std::max(mag, std::abs(c));
    const ld ulp = std::ldexp(ld(1), std::ilogb(double(mag)) - 52);
    const ld big = std::max(std::abs(h), std::abs(h + d));
    const ld bound = (1 + big) / (std::cos(alpha / 2) * mag);
    worst = std::max(worst, double(max_diff(r, ref) / ulp / bound));
  }
  INFO("max error / ((1 + D) / (cos(α/2) |R|)) = " << worst);
  CHECK(worst <= 2.0);
}

TEST_CASE("line_to_line refuses opposite lines within rounding, accepts any scale", "[bad_inputs][line_to_line]") {
  const auto opposite = Catch::Contains("opposite");
  const line<double> k = wedge(point<double>(1, 2, 3), point<double>(-2, 0.5, 4));
  CHECK_THROWS_WITH(line_to_line(k, -k), opposite);
  CHECK_THROWS_WITH(line_to_line(k, -3.0 * k), opposite);
  CHECK_THROWS_WITH(line_to_line(line<float>(1, 2, 3, 0, 0, 0), line<float>(-1, -2, -3, 0, 0, 0)), opposite);
  CHECK_THROWS_WITH(line_to_line(k, line<double>()), Catch::Contains("zero weight"));
  // the weight of either line does not matter, from 1e-300 to 1e300 (the squares would under- or
  // overflow)
  const line<double> l = wedge(point<double>(0, 1, -1), point<double>(2, 2, 2));
  const auto r = line_to_line(k, l);
  for (double s : {1e-300, 1e-200, 1e-20, 1e20, 1e200, 1e300})
    for (double t : {1e-300, 1.0, 1e300}) {
      INFO("scales " << s << " " << t);
      CHECK(double(max_diff(line_to_line(s * k, t * l), r)) <= 1e-15);
    }
  // NaN in, NaN out
  CHECK(any_nan(line_to_line(line<double>(nan_d, 0, 1, 0, 0, 0), l)));
}

TEST_CASE("planar line_to_line of nearly opposite lines", "[bad_inputs][line_to_line][planar]") {
  namespace pl = rga::planar;
  for (ld delta : {1e-3L, 1e-6L, 1e-9L})
    for (double phi : {0.0, 0.3, 1.7, -2.9}) {
      const ld alpha = std::acos(ld(-1)) - delta;
      const pl::line<double> k(std::cos(phi), std::sin(phi), 0);
      const pl::line<double> l(double(std::cos(phi + alpha)), double(std::sin(phi + alpha)), 0);
      // the rotation about the origin from k's normal to l's
      const ld angle = std::atan2(ld(k.x) * l.y - ld(k.y) * l.x, ld(k.x) * l.x + ld(k.y) * l.y);
      const auto ref = pl::motor<ld>::rotation(pl::point<ld>(0, 0), angle);
      INFO("delta " << double(delta) << " phi " << phi);
      CHECK(double(max_diff(pl::line_to_line(k, l), ref, true)) <= double(8 * 2.2e-16L / delta));
      const pl::line<float> kf(float(k.x), float(k.y), 0), lf(float(l.x), float(l.y), 0);
      const ld anglef = std::atan2(ld(kf.x) * lf.y - ld(kf.y) * lf.x, ld(kf.x) * lf.x + ld(kf.y) * lf.y);
      if (delta > 1e-7L)
        CHECK(double(max_diff(pl::line_to_line(kf, lf), pl::motor<ld>::rotation(pl::point<ld>(0, 0), anglef), true)) <=
              2 * 1.2e-7);
    }
  CHECK_THROWS_WITH(pl::line_to_line(pl::line<double>(1, 2, 3), pl::line<double>(-1, -2, -3)), Catch::Contains("antiparallel"));
  CHECK(double(max_diff(pl::line_to_line(pl::line<double>(1e-300, 0, 1e-300), pl::line<double>(0, 1e300, 0)),
                        pl::line_to_line(pl::line<double>(1, 0, 1), pl::line<double>(0, 1, 0)))) <= 1e-15);
}

// 2D's analogue of the far-lines case above: k at distance h ∈ [40, 80] from the origin, l
// through the point at h + d (|d| ≤ 1) on k's normal, turned by ±α about it; half the trials with
// α ∈ [0, π/2], half with α ∈ [1e-8, 1] (nearly parallel: the result's translation ~ d/2, its
// terms ~ h). Error in ulps of the result's largest component |R|, against line_to_line in long
// double on the same inputs, over (1 + D) / (cos(α/2) |R|), D the larger offset: 1.47 here, 2.05
// over 200 000 such inputs. Forming all of 𝟙 + Q from the bisector (l̂ + k̂) ⟇ k̂, which rounded
// the offset sum and the unit lines' offsets twice each, measured 3.09 here, 3.89 over 200 000.
TEST_CASE("planar line_to_line of lines far from the origin: no rounded offset sum", "[bad_inputs][line_to_line][planar]") {
  namespace pl = rga::planar;
  if (std::numeric_limits<ld>::digits < 64) {
    WARN("long double is not wider than double here: not measured");
    return;
  }
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> u01(0, 1);
  double worst = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const ld phi = 6.283185307L * u01(g), h = 40 + 40 * u01(g), d = 2 * u01(g) - 1;
    ld alpha = trial % 2 == 0 ? 1.5707963L * u01(g) : std::pow(10.0L, -8 * u01(g));
    if (u01(g) < 0.5) alpha = -alpha;
    // the line with unit normal (cos t, sin t) through the point c (cos φ, sin φ)
    const auto at = [&](ld t, ld c) {
      return pl::line<double>{double(std::cos(t)), double(std::sin(t)),
                              double(-c * (std::cos(t) * std::cos(phi) + std::sin(t) * std::sin(phi)))};
    };
    const pl::line<double> k = at(phi, h), l = at(phi + alpha, h + d);
    const auto widen = [](const pl::line<double>& a) { return pl::line<ld>(a.x, a.y, a.z); };
    const auto ref = pl::line_to_line(widen(k), widen(l));
    const auto r = pl::line_to_line(k, l);
    // the reference is the motion: it carries k onto l
    REQUIRE(double(max_diff(pl::transform(ref, pl::unitize(widen(k))), pl::unitize(widen(l)))) <= 1e-12);
    ld mag = 0;
    for (auto c : to_dense(ref)) mag = std::max(mag, std::abs(c));
    const ld ulp = std::ldexp(ld(1), std::ilogb(double(mag)) - 52);
    const ld big = std::max(std::abs(ld(k.z)), std::abs(ld(l.z)));
    const ld bound = (1 + big) / (std::cos(alpha / 2) * mag);
    worst = std::max(worst, double(max_diff(r, ref) / ulp / bound));
  }
  INFO("max error / ((1 + D) / (cos(α/2) |R|)) = " << worst);
  CHECK(worst <= 2.0);
}

TEST_CASE("motor_from_matrix and flector_from_matrix refuse singular matrices, carry NaN", "[bad_inputs][matrix]") {
  const auto positive = Catch::Contains("determinant <= 0"), negative = Catch::Contains("determinant >= 0");
  matrix4<double> zero{};
  zero[3][3] = 1;
  CHECK_THROWS_WITH(motor_from_matrix(zero), positive);
  CHECK_THROWS_WITH(flector_from_matrix(zero), negative);
  // rank 1: u vᵀ, whose computed det is rounding noise of either sign
  const double u[3] = {0.3, -1.7, 2.9}, v[3] = {1.1, 0.7, -0.45};
  matrix4<double> rank1{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rank1[i][j] = u[i] * v[j];
  rank1[3][3] = 1;
  CHECK_THROWS_WITH(motor_from_matrix(rank1), positive);
  CHECK_THROWS_WITH(flector_from_matrix(rank1), negative);
  // rank 2: a projection onto the xy plane
  matrix4<double> flat = to_matrix(motor<double>::identity());
  flat[2][2] = 0;
  CHECK_THROWS_WITH(motor_from_matrix(flat), positive);
  // a scaled rotation is fine at any scale (the test is relative)
  const auto q = motor<double>::rotation(line<double>(0, 0.6, 0.8, 0, 0, 0), 2.0);
  matrix4<double> small = to_matrix(q);
  for (auto& row : small)
    for (auto& x : row) x *= 1e-100;
  CHECK(double(max_diff(motor_from_matrix(small), q)) <= 1e-15);
  matrix4<double> nan_m = to_matrix(q);
  nan_m[0][1] = nan_d;
  CHECK(any_nan(motor_from_matrix(nan_m)));
  CHECK(any_nan(flector_from_matrix(nan_m)));

  namespace pl = rga::planar;
  pl::matrix3<double> z2{};
  z2[2][2] = 1;
  CHECK_THROWS_WITH(pl::motor_from_matrix(z2), positive);
  CHECK_THROWS_WITH(pl::flector_from_matrix(z2), negative);
  pl::matrix3<double> r1{{{0.3 * 1.1, 0.3 * 0.7, 0}, {-1.7 * 1.1, -1.7 * 0.7, 0}, {0, 0, 1}}};
  CHECK_THROWS_WITH(pl::motor_from_matrix(r1), positive);
  CHECK_THROWS_WITH(pl::flector_from_matrix(r1), negative);
  pl::matrix3<double> n2 = pl::to_matrix(pl::motor<double>::rotation(pl::point<double>(1, 2), 0.5));
  n2[1][0] = nan_d;
  CHECK(any_nan(pl::motor_from_matrix(n2)));
}

// ---- constant-evaluated sine and cosine ------------------------------------------------------

namespace {
// Finite T with exponents spread over the whole range: random bit patterns, non-finite ones
// skipped; plus hard cases (near multiples of π/2, the largest value).
template <class T, std::size_t N>
struct trig_table {
  T x[N]{}, s[N]{}, c[N]{};
};
template <class T, std::size_t N>
consteval trig_table<T, N> make_trig_table() {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  trig_table<T, N> t;
  std::uint64_t state = 0x9e3779b97f4a7c15u;
  // 6381956970095103 2^797: the double nearest a multiple of π/2 (2^−61 from it)
  const T special[] = {sizeof(T) == 8 ? T(6381956970095103.0 * 0x1p797) : T(1.5707964f), std::numeric_limits<T>::max(), T(1e15), T(1e17), T(1e20),
                       T(1e6), T(355), T(1.5707963267948966), T(3.141592653589793), T(-7.0), T(0.78), T(1e-30)};
  std::size_t i = 0;
  for (const T& x : special) t.x[i++] = x;
  while (i < N) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    const U bits = U(state >> (64 - 8 * sizeof(U)));
    const U exponent = sizeof(U) == 8 ? U(0x7ff0000000000000u) : U(0x7f800000u);
    if ((bits & exponent) == exponent) continue;  // Inf, NaN
    t.x[i++] = std::bit_cast<T>(bits);
  }
  for (std::size_t k = 0; k < N; ++k) t.s[k] = rga::math::sin(t.x[k]), t.c[k] = rga::math::cos(t.x[k]);
  return t;
}
// The distance in representable values (ulps) between a and b.
template <class T>
long long ulps(T a, T b) {
  using S = std::conditional_t<sizeof(T) == 8, std::int64_t, std::int32_t>;
  const auto ordered = [](T v) {
    const S i = std::bit_cast<S>(v);
    return i < 0 ? (long long)(std::numeric_limits<S>::min()) - i : (long long)i;
  };
  return std::llabs(ordered(a) - ordered(b));
}
constexpr auto doubles = make_trig_table<double, 600>();
constexpr auto floats = make_trig_table<float, 300>();
}  // namespace

TEST_CASE("constant-evaluated sin and cos agree with std::sin and std::cos over the whole range", "[bad_inputs][math]") {
  static_assert(std::numeric_limits<long double>::digits >= 64, "the comparison assumes x87 long double");
  // The double nearest a multiple of π/2: its cosine to 25 digits (mpmath, 3000 bits), where
  // glibc 2.36's std::cos is 8 ulps off (−4.68716592425461995e−19); the reduction here is exact.
  CHECK(ulps(doubles.c[0], -4.687165924254627611122583e-19) == 0);
  CHECK(doubles.s[0] == 1.0);
  long long worst = 0;
  for (std::size_t k = 1; k < 600; ++k) {
    INFO("x = " << doubles.x[k]);
    worst = std::max({worst, ulps(doubles.s[k], std::sin(doubles.x[k])), ulps(doubles.c[k], std::cos(doubles.x[k]))});
    CHECK(ulps(doubles.s[k], std::sin(doubles.x[k])) <= 1);
    CHECK(ulps(doubles.c[k], std::cos(doubles.x[k])) <= 1);
  }
  for (std::size_t k = 0; k < 300; ++k) {
    INFO("x = " << floats.x[k]);
    CHECK(ulps(floats.s[k], std::sin(floats.x[k])) <= 1);
    CHECK(ulps(floats.c[k], std::cos(floats.x[k])) <= 1);
  }
  WARN("worst double: " << worst << " ulp");
}

TEST_CASE("constant-evaluated rotations and exp by huge angles equal their run-time values", "[bad_inputs][math]") {
  const line<double> z(0, 0, 1, 0, 0, 0);
  // was vz −0.86538 against −0.86983 at 1e15, the identity from 1e17 to 1e20
  constexpr motor<double> r15 = motor<double>::rotation(line<double>(0, 0, 1, 0, 0, 0), 1e15);
  constexpr motor<double> r19 = motor<double>::rotation(line<double>(0, 0, 1, 0, 0, 0), 1e19);
  constexpr motor<double> r300 = motor<double>::rotation(line<double>(0, 0, 1, 0, 0, 0), 1e300);
  volatile double a15 = 1e15, a19 = 1e19, a300 = 1e300;
  CHECK(double(max_diff(r15, motor<double>::rotation(z, a15))) <= 4e-16);
  CHECK(double(max_diff(r19, motor<double>::rotation(z, a19))) <= 4e-16);
  CHECK(double(max_diff(r300, motor<double>::rotation(z, a300))) <= 4e-16);
  // float by 1e6 rad: was 0.2027 against 0.1778
  constexpr motor<float> f6 = motor<float>::rotation(line<float>(0, 0, 1, 0, 0, 0), 1e6f);
  volatile float a6 = 1e6f;
  CHECK(double(max_diff(f6, motor<float>::rotation(line<float>(0, 0, 1, 0, 0, 0), a6))) <= 1.2e-7);
  // exp of a line of weight 1e18: was components near 1e51
  constexpr motor<double> e18 = exp(line<double>(0.6e18, 0, 0.8e18, 1, 2, 3));
  volatile double w = 1e18;
  CHECK(double(max_diff(e18, exp(line<double>(0.6 * w, 0, 0.8 * w, 1, 2, 3)))) <= 1e-15);
}
