// The exact predicates of the 3D algebra (rga/ops/predicates.hpp) against exact rational
// arithmetic (cpp_rational) on closed forms written here (tests/support/predicate_inputs.hpp):
// 10^5 configurations per predicate, half random, half adversarial (integer points exactly on a
// plane or line, points built on it in doubles, one-ulp perturbations, 1e±300 and subnormal
// scales, Kettner's near-degenerate grids); every sign must be exact, in double and in float.
// Also: the filter's error bound holds on every input and a bound too small is caught; the
// meaning at infinity, the sign conventions and the precondition on non-finite inputs.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/rga.hpp>

#include <support/predicate_inputs.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace {

using namespace rga_test::pred;
using rga::line;
using rga::plane;
using rga::point;

template <class T>
point<T> pt(const coords<4>& c) {
  return point<T>{T(c[0]), T(c[1]), T(c[2]), T(c[3])};
}
template <class T>
coords<4> back(const point<T>& p) {
  return {double(p.x), double(p.y), double(p.z), double(p.w)};
}
coords<6> comps(const line<double>& l) { return {l.vx, l.vy, l.vz, l.mx, l.my, l.mz}; }
coords<4> comps(const plane<double>& g) { return {g.x, g.y, g.z, g.w}; }

// Closed forms in rationals (operands scaled to integers: signs and zeros are kept).
int ref_orientation(const std::array<coords<4>, 4>& c) {
  return sign(det4(exact_integers(c[0]), exact_integers(c[1]), exact_integers(c[2]), exact_integers(c[3])));
}
int ref_side(const coords<4>& p, const coords<4>& g) {
  const auto a = exact_integers(p), b = exact_integers(g);
  return sign(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
}
// k ∨ l = −(k_v · l_m + k_m · l_v): the Plücker reciprocal product, negated (see the convention test).
Q reciprocal(const std::array<Q, 6>& k, const std::array<Q, 6>& l) {
  return k[0] * l[3] + k[1] * l[4] + k[2] * l[5] + k[3] * l[0] + k[4] * l[1] + k[5] * l[2];
}
int ref_passing(const coords<6>& k, const coords<6>& l) {
  return -sign(reciprocal(exact_integers(k), exact_integers(l)));
}
// p on l (direction v, moment m): v × p + w m = 0 and m · p = 0.
bool ref_point_on_line(const coords<4>& pc, const coords<6>& lc) {
  const auto p = exact_integers(pc);
  const auto l = exact_integers(lc);
  const Q cx = l[1] * p[2] - l[2] * p[1] + p[3] * l[3];
  const Q cy = l[2] * p[0] - l[0] * p[2] + p[3] * l[4];
  const Q cz = l[0] * p[1] - l[1] * p[0] + p[3] * l[5];
  const Q d = l[3] * p[0] + l[4] * p[1] + l[5] * p[2];
  return cx == 0 && cy == 0 && cz == 0 && d == 0;
}
// l in g (normal n, offset d): n · v = 0 and n × m = d v.
bool ref_line_in_plane(const coords<6>& lc, const coords<4>& gc) {
  const auto l = exact_integers(lc);
  const auto g = exact_integers(gc);
  const Q nv = g[0] * l[0] + g[1] * l[1] + g[2] * l[2];
  const Q x = g[1] * l[5] - g[2] * l[4] - g[3] * l[0];
  const Q y = g[2] * l[3] - g[0] * l[5] - g[3] * l[1];
  const Q z = g[0] * l[4] - g[1] * l[3] - g[3] * l[2];
  return nv == 0 && x == 0 && y == 0 && z == 0;
}
// Rank of the 3×4 matrix of rows p, q, r below 3: its four 3×3 minors vanish.
bool ref_collinear(const coords<4>& p, const coords<4>& q, const coords<4>& r) {
  const auto a = exact_integers(p), b = exact_integers(q), c = exact_integers(r);
  for (int skip = 0; skip < 4; ++skip)
    if (minor3(a, b, c, skip) != 0) return false;
  return true;
}

template <class T>
std::array<coords<4>, 4> as_float(const std::array<coords<4>, 4>& c) {
  std::array<coords<4>, 4> r{};
  for (std::size_t k = 0; k < 4; ++k) r[k] = back(pt<T>(c[k]));
  return r;
}

bool all_finite(const std::array<coords<4>, 4>& c) {
  for (const auto& p : c)
    for (const double x : p)
      if (!std::isfinite(x)) return false;
  return true;
}

// The same projective points with every point of largest coordinate beyond 2^300 scaled by a power
// of two down to it: so the lines and planes the tests compute from them stay finite in double.
template <std::size_t K>
std::array<coords<4>, K> tame(std::array<coords<4>, K> c) {
  for (auto& p : c) {
    double m = 0;
    for (const double x : p) m = std::max(m, std::abs(x));
    if (m > 0x1p300) {
      int e = 0;
      std::frexp(m, &e);
      for (auto& x : p) x = std::ldexp(x, 300 - e);
    }
  }
  return c;
}

// Counts of how each sign was decided, printed once per predicate (for docs/predicates.md).
struct tally {
  const char* name;
  std::size_t zeros = 0, total = 0;
  void add(int s) { ++total, zeros += s == 0; }
  ~tally() { std::printf("%-22s %zu cases, %zu exactly zero\n", name, total, zeros); }
};

}  // namespace

TEST_CASE("orientation and coplanar: exact on 10^5 configurations, double and float") {
  configurations<4, 4> gen(19, 3);
  tally t{"orientation/coplanar"};
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    const int want = ref_orientation(c);
    const int got = rga::orientation(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2]), pt<double>(c[3]));
    if (got != want) FAIL_CHECK("case " << n << ": orientation " << got << ", exact " << want);
    if (rga::coplanar(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2]), pt<double>(c[3])) != (want == 0))
      FAIL_CHECK("case " << n << ": coplanar");
    t.add(want);
    if (n % 4 == 1) {  // the same configuration rounded to float
      const auto f = as_float<float>(c);
      if (!all_finite(f)) continue;  // beyond float's range
      const int wf = ref_orientation(f);
      const int gf = rga::orientation(pt<float>(f[0]), pt<float>(f[1]), pt<float>(f[2]), pt<float>(f[3]));
      if (gf != wf) FAIL_CHECK("case " << n << " (float): orientation " << gf << ", exact " << wf);
    }
  }
}

TEST_CASE("side and incident(point, plane): exact on 10^5 configurations") {
  configurations<4, 4> gen(23, 3);
  tally t{"side(point, plane)"};
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    // The plane through points 1, 2, 3, rounded to double: point 0 is on or near it.
    const auto m = tame(c);
    const plane<double> g = rga::wedge(rga::wedge(pt<double>(m[1]), pt<double>(m[2])), pt<double>(m[3]));
    const int want = ref_side(c[0], comps(g));
    const int got = rga::side(pt<double>(c[0]), g);
    if (got != want) FAIL_CHECK("case " << n << ": side " << got << ", exact " << want);
    if (rga::incident(pt<double>(c[0]), g) != (want == 0)) FAIL_CHECK("case " << n << ": incident(point, plane)");
    t.add(want);
  }
}

TEST_CASE("passing: exact on 10^5 pairs of lines (coplanar ones among them)") {
  configurations<4, 4> gen(29, 3);
  tally t{"passing(line, line)"};
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    const auto m = tame(c);
    const line<double> k = rga::wedge(pt<double>(m[0]), pt<double>(m[1]));
    const line<double> l = rga::wedge(pt<double>(m[2]), pt<double>(m[3]));
    const int want = ref_passing(comps(k), comps(l));
    const int got = rga::passing(k, l);
    if (got != want) FAIL_CHECK("case " << n << ": passing " << got << ", exact " << want);
    t.add(want);
  }
}

TEST_CASE("incident(point, line) and collinear: exact on 10^5 configurations") {
  configurations<4, 3> gen(31, 2);
  tally t{"incident(point, line)"};
  tally u{"collinear(3D)"};
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    const auto m = tame(c);
    const line<double> l = rga::wedge(pt<double>(m[1]), pt<double>(m[2]));
    const bool want = ref_point_on_line(c[0], comps(l));
    if (rga::incident(pt<double>(c[0]), l) != want) FAIL_CHECK("case " << n << ": incident(point, line)");
    t.add(want ? 0 : 1);
    const bool col = ref_collinear(c[0], c[1], c[2]);
    if (rga::collinear(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2])) != col)
      FAIL_CHECK("case " << n << ": collinear");
    u.add(col ? 0 : 1);
  }
}

TEST_CASE("incident(line, plane): exact on 10^5 configurations") {
  configurations<4, 4> gen(37, 3);
  tally t{"incident(line, plane)"};
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    const auto m = tame(c);
    const line<double> l = rga::wedge(pt<double>(m[0]), pt<double>(m[1]));
    const plane<double> g = rga::wedge(rga::wedge(pt<double>(m[1]), pt<double>(m[2])), pt<double>(m[3]));
    const bool want = ref_line_in_plane(comps(l), comps(g));
    if (rga::incident(l, g) != want) FAIL_CHECK("case " << n << ": incident(line, plane)");
    t.add(want ? 0 : 1);
  }
}

namespace {

namespace pd = rga::detail::predicate;
constexpr rga::shape_t point_shape = rga::shape_of<point<double>>;
using orient_poly = pd::polynomial<rga::rigid3, point_shape, pd::step<rga::ops::wedge, point_shape>,
                                   pd::step<rga::ops::wedge, point_shape>, pd::step<rga::ops::wedge, point_shape>>;

// Over the configurations: the largest |computed − exact| / bound of the filter of orientation
// (only where the filter applies), and the number of inputs where the error exceeds bound · scale.
struct bound_check {
  double worst = 0, worst2 = 0, worst3 = 0, worst4 = 0;  // double, double-double, translated, packed
  std::size_t violations = 0, violations2 = 0, violations3 = 0, violations4 = 0, checked = 0, translated = 0;
};
constexpr rga::shape_t direction_shape = pd::direction_shape<point<double>>;
using translated_poly = pd::translated<rga::rigid3, direction_shape, pd::step<rga::ops::wedge, direction_shape>,
                                       pd::step<rga::ops::wedge, direction_shape>>;
bound_check check_orientation_bound(double scale, double scale2, std::size_t count) {
  configurations<4, 4> gen(41, 3);
  bound_check r;
  for (std::size_t n = 0; n < count; ++n) {
    auto c = gen(n);
    if (n % 3 == 0) {  // coordinates far from the origin: the largest rounding errors of the chain
      const double off = gen.uniform(100, 1e6);
      for (auto& p : c)
        for (std::size_t i = 0; i < 3; ++i) p[i] += p[3] * off;
    }
    const pd::as_double<point<double>> a(pt<double>(c[0])), b(pt<double>(c[1])), e(pt<double>(c[2])),
        d(pt<double>(c[3]));
    const auto f = pd::filter<orient_poly, pd::step<rga::ops::wedge, point_shape>,
                              pd::step<rga::ops::wedge, point_shape>, pd::step<rga::ops::wedge, point_shape>>(a, b, e, d);
    if (!f.in_range) continue;
    int s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    const auto q0 = exact_integers(c[0], s0), q1 = exact_integers(c[1], s1), q2 = exact_integers(c[2], s2),
               q3 = exact_integers(c[3], s3);
    const Q exact = det4(q0, q1, q2, q3) * pow2(s0 + s1 + s2 + s3);
    const Q err = abs(Q(f.value[0]) - exact);
    const double ratio = static_cast<double>(err / Q(f.bound[0]));
    r.worst = std::max(r.worst, ratio);
    if (err > Q(f.bound[0]) * Q(scale)) ++r.violations;
    // The double-double evaluation against its own bound C2 · M^4.
    const auto v2 = pd::evaluate_double_double<orient_poly>(a, b, e, d)[0];
    const double bound2 = orient_poly::data.bound2[0] * f.m * f.m * f.m * f.m;
    const Q err2 = abs(Q(v2.hi) + Q(v2.lo) - exact);
    r.worst2 = std::max(r.worst2, static_cast<double>(err2 / Q(bound2)));
    if (err2 > Q(bound2) * Q(scale2)) ++r.violations2;
    ++r.checked;
    // Unit weights: the translated chain (q − p) ∧ (r − p) ∧ (s − p) in double, rounded differences
    // and all, against the exact one (= to_antiscalar · det[p; q; r; s]) and C3 · M^3.
    if (c[0][3] == 1 && c[1][3] == 1 && c[2][3] == 1 && c[3][3] == 1) {
      const point<double> p0 = pt<double>(c[0]);
      const auto d1 = pd::difference(pt<double>(c[1]), p0), d2 = pd::difference(pt<double>(c[2]), p0),
                 d3 = pd::difference(pt<double>(c[3]), p0);
      const double m = pd::max_abs_packed(d1, d2, d3);
      {
        // The run-time bound, with no range test (it holds for every M).
        const auto value3 = translated_poly::evaluate(d1, d2, d3);
        const double v3 = *rga::detail::slot_pointers(value3).p[0];
        const Q bound3(pd::translated_bound<translated_poly>(m));
        const Q err3 = abs(Q(v3) - Q(translated_poly::to_antiscalar) * exact);
        r.worst3 = std::max(r.worst3, static_cast<double>(err3 / bound3));
        if (err3 > bound3 * Q(scale)) ++r.violations3;
        ++r.translated;
      }
      {
        // orientation's own first filter (the packed kernel on point<double>): its value against
        // det[p; q; r; s] and the bound it tested against.
        const auto o = pd::orientation_filter(p0, pt<double>(c[1]), pt<double>(c[2]), pt<double>(c[3]));
        const Q err4 = abs(Q(o.value) - exact);
        r.worst4 = std::max(r.worst4, static_cast<double>(err4 / Q(o.bound)));
        if (err4 > Q(o.bound) * Q(scale)) ++r.violations4;
        if (o.decided != (std::fabs(o.value) > o.bound)) ++r.violations4;  // decided by that bound
      }
    }
  }
  return r;
}

}  // namespace

TEST_CASE("the filter's bound holds: |double evaluation - exact| <= C·M1·M2·M3·M4 on every input") {
  const bound_check r = check_orientation_bound(1.0, 1.0, cases / 2);
  std::printf("orientation bound: C = %.4g, worst |error| / bound = %.4g; double-double C2 = %.4g, worst %.4g; "
              "over %zu inputs\n",
              orient_poly::data.bound[0], r.worst, orient_poly::data.bound2[0], r.worst2, r.checked);
  CHECK(r.checked > cases / 4);
  CHECK(r.violations == 0);
  CHECK(r.violations2 == 0);
  std::printf("translated orientation bound: C3 = %.4g, worst |error| / bound = %.4g over %zu inputs\n",
              translated_poly::data.bound[0], r.worst3, r.translated);
  CHECK(r.translated > cases / 8);
  CHECK(r.violations3 == 0);
  std::printf("orientation's packed filter: worst |error| / bound = %.4g\n", r.worst4);
  CHECK(r.violations4 == 0);
  // The derived constant: 24 terms of degree 4 (the 4×4 determinant), C a few times 24·u·(terms).
  STATIC_REQUIRE(orient_poly::data.count == 24);
  STATIC_REQUIRE(orient_poly::data.bound[0] > 24 * 0x1p-53);
  STATIC_REQUIRE(orient_poly::data.bound[0] < 24 * 12 * 0x1p-53);
}

// Unit-weight points at the ends of the range, where the translated filter has no range test: M
// below 2^-293 (products underflow: the slack S covers them) and near 2^341 (products overflow:
// the bound must be infinite there). Wherever the filter decides, its value is finite and within
// the bound of the exact value, and orientation's sign is exact everywhere.
TEST_CASE("the translated filter's bound holds without a range test: tiny, subnormal and huge points") {
  STATIC_REQUIRE(translated_poly::data.log_largest == 4);  // K = 16 ≥ 2 · 6(1 + γ): docs/predicates.md
  STATIC_REQUIRE(pd::packed_layout<point<double>>());  // orientation on point<double> runs the packed kernel
  configurations<4, 4> gen(43, 3);
  const double scales[] = {0x1p-290, 0x1p-300, 0x1p-340, 0x1p-350, 0x1p-353, 0x1p-356, 0x1p-360, 0x1p-1000,
                           0x1p-1070, 0x1p330, 0x1p338, 0x1p339, 0x1p340, 0x1.6p340, 0x1p341, 0x1.4p341, 0x1p400,
                           0x1p1000};
  std::size_t decided_tiny = 0, decided_huge = 0, undecided_huge = 0, violations = 0, wrong = 0, total = 0;
  std::size_t packed_tiny = 0, packed_huge = 0;
  for (std::size_t n = 0; n < cases / 10; ++n) {
    const double scale = scales[n % std::size(scales)];
    std::array<coords<4>, 4> c;
    for (auto& p : c) p = {gen.uniform(-1, 1) * scale, gen.uniform(-1, 1) * scale, gen.uniform(-1, 1) * scale, 1};
    if (n % 2 == 1) {  // nearly coplanar: the first point on the plane of the others, rounded
      const double a = gen.uniform(-1, 1), b = gen.uniform(-1, 1);
      for (std::size_t i = 0; i < 3; ++i)
        c[0][i] = c[1][i] + a * (c[2][i] - c[1][i]) + b * (c[3][i] - c[1][i]);
      if (!std::isfinite(c[0][0]) || !std::isfinite(c[0][1]) || !std::isfinite(c[0][2])) continue;
    }
    if (n % 4 == 2) {  // differences ±scale: every term of the determinant as large as it gets
      c[0] = {0, 0, 0, 1};
      for (std::size_t j = 1; j < 4; ++j)
        for (std::size_t i = 0; i < 3; ++i) c[j][i] = gen.uniform(-1, 1) < 0 ? -scale : scale;
    }
    if (n % 4 == 3) {  // one of q, r, s far from the other three (close together): M is its difference
      const std::size_t far = 1 + (n / 4) % 3;
      for (std::size_t j = 1; j < 4; ++j)
        if (j != far)
          for (std::size_t i = 0; i < 3; ++i) c[j][i] = c[0][i] + gen.uniform(-1, 1) * scale * 0x1p-20;
    }
    const int want = ref_orientation(c);
    ++total;
    if (rga::orientation(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2]), pt<double>(c[3])) != want) ++wrong;
    const point<double> p0 = pt<double>(c[0]);
    const auto d1 = pd::difference(pt<double>(c[1]), p0), d2 = pd::difference(pt<double>(c[2]), p0),
               d3 = pd::difference(pt<double>(c[3]), p0);
    const auto f = pd::translated_filter_of<translated_poly>(d1, d2, d3);
    // orientation's own first filter (the packed kernel) decides only where its value is finite
    // and within its bound of the exact value.
    const auto o = pd::orientation_filter(p0, pt<double>(c[1]), pt<double>(c[2]), pt<double>(c[3]));
    if (o.decided) {
      int t0 = 0, t1 = 0, t2 = 0, t3 = 0;
      const auto e0 = exact_integers(c[0], t0), e1 = exact_integers(c[1], t1), e2 = exact_integers(c[2], t2),
                 e3 = exact_integers(c[3], t3);
      const Q exact = det4(e0, e1, e2, e3) * pow2(t0 + t1 + t2 + t3);
      // Decided means |value| > bound (the AVX kernel tests it lane by lane: the same decision).
      if (!std::isfinite(o.value) || !std::isfinite(o.bound) || !(std::fabs(o.value) > o.bound) ||
          abs(Q(o.value) - exact) > Q(o.bound))
        ++violations;
      (scale < 1 ? packed_tiny : packed_huge) += 1;
    }
    if (!f.decided) {
      undecided_huge += scale > 1;
      continue;
    }
    (scale < 1 ? decided_tiny : decided_huge) += 1;
    int s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    const auto q0 = exact_integers(c[0], s0), q1 = exact_integers(c[1], s1), q2 = exact_integers(c[2], s2),
               q3 = exact_integers(c[3], s3);
    const Q exact = Q(translated_poly::to_antiscalar) * det4(q0, q1, q2, q3) * pow2(s0 + s1 + s2 + s3);
    const double bound = pd::translated_bound<translated_poly>(f.m);
    if (!std::isfinite(f.value) || !std::isfinite(bound) || abs(Q(f.value) - exact) > Q(bound)) ++violations;
  }
  std::printf("translated filter at the range's ends: %zu configurations, decided %zu tiny, %zu huge, %zu huge "
              "undecided\n", total, decided_tiny, decided_huge, undecided_huge);
  CHECK(wrong == 0);
  CHECK(violations == 0);
  CHECK(decided_tiny > total / 20);
  CHECK(decided_huge > total / 40);
  CHECK(undecided_huge > total / 20);
  CHECK(packed_tiny > total / 20);
  CHECK(packed_huge > total / 40);
}

// Integer unit-weight points: the translated value is exact while the differences stay within
// integer_limit (exact_magnitude · limit^3 ≤ 2^53), and orientation then returns its sign without
// the exact arithmetic. Around the limit, coplanar integer points and ±1 perturbations of them;
// also half-integers and integers past 2^50, which must take the general path.
TEST_CASE("integer points: exact translated value up to integer_limit, general path beyond") {
  constexpr double limit = pd::integer_limit<translated_poly>;
  STATIC_REQUIRE(limit == 114501);  // 6 · 114501^3 ≤ 2^53 < 6 · 114502^3
  static_assert(6ull * 114501 * 114501 * 114501 <= 1ull << 53 && 6ull * 114502 * 114502 * 114502 > 1ull << 53);
  STATIC_REQUIRE(pd::integer_limit<pd::translated_of<rga::planar::point<double>, rga::planar::point<double>,
                                                     rga::planar::point<double>>> == 67108864);  // 2 · 2^52 = 2^53
  CHECK(pd::is_small_integer(0.0));
  CHECK(pd::is_small_integer(-0.0));
  CHECK(pd::is_small_integer(3.0));
  CHECK(pd::is_small_integer(-0x1p50));
  CHECK(pd::is_small_integer(0x1p50));
  CHECK_FALSE(pd::is_small_integer(0x1p50 - 0.5));
  CHECK_FALSE(pd::is_small_integer(-0x1p50 + 0.25));
  CHECK_FALSE(pd::is_small_integer(0x1p51));  // an integer, but past the range of the test
  CHECK_FALSE(pd::is_small_integer(-0x1p51 - 0.5));
  CHECK_FALSE(pd::is_small_integer(0.5));
  CHECK_FALSE(pd::is_small_integer(std::nextafter(1.0, 2.0)));
  CHECK_FALSE(pd::is_small_integer(1e-300));
  CHECK_FALSE(pd::is_small_integer(std::numeric_limits<double>::infinity()));
  CHECK_FALSE(pd::is_small_integer(std::numeric_limits<double>::quiet_NaN()));
  configurations<4, 4> gen(47, 3);
  std::size_t wrong = 0, zeros = 0, integer_path = 0, total = 0;
  const double ranges[] = {1000, 16384, 40000, 57000, 80000, 100000, 120000, 150000, 1e6, 0x1p49, 0x1p52};
  for (std::size_t n = 0; n < cases / 2; ++n) {
    const double range = ranges[n % std::size(ranges)];
    std::array<coords<4>, 4> c;
    for (std::size_t j = 1; j < 4; ++j)
      c[j] = {std::round(gen.uniform(-range, range)), std::round(gen.uniform(-range, range)),
              std::round(gen.uniform(-range, range)), 1};
    const double a = std::round(gen.uniform(-2, 2)), b = std::round(gen.uniform(-2, 2));
    c[0][3] = 1;
    for (std::size_t i = 0; i < 3; ++i) c[0][i] = c[1][i] + a * (c[2][i] - c[1][i]) + b * (c[3][i] - c[1][i]);
    c[0][n % 3] += double(int(n / 3 % 3) - 1);  // −1, 0, +1 off the plane
    if (n % 7 == 0) c[n % 4][n % 3] += 0.5;      // a half-integer
    const int want = ref_orientation(c);
    zeros += want == 0;
    ++total;
    const point<double> p0 = pt<double>(c[0]), p1 = pt<double>(c[1]), p2 = pt<double>(c[2]), p3 = pt<double>(c[3]);
    if (rga::orientation(p0, p1, p2, p3) != want) ++wrong;
    const auto f = pd::filter_translated(p0, p1, p2, p3);
    integer_path += !f.decided && pd::integer_points(f.m, p0, p1, p2, p3);
  }
  std::printf("integer points: %zu configurations, %zu exactly coplanar, %zu through the integer path\n", total, zeros,
              integer_path);
  CHECK(wrong == 0);
  CHECK(zeros > total / 5);
  CHECK(integer_path > total / 20);
}

TEST_CASE("a bound too small is caught by the same check") {
  // The check above fails for a bound 1/64 of the derived one: on these inputs (coordinates up to
  // 1e6 from the origin, near-coplanar) the error reaches about 1/28 of the worst case; for the
  // double-double bound (16u² per operation, over twice the published ones) about 1/500: it fails
  // for 1/8192 of it.
  const bound_check r = check_orientation_bound(1.0 / 64, 1.0 / 8192, cases / 10);
  CHECK(r.violations > 0);
  CHECK(r.violations2 > 0);
  CHECK(r.violations3 > 0);
  CHECK(r.violations4 > 0);
}

TEST_CASE("sign conventions: Lengyel's wedge, Shewchuk's orient3d, CGAL's orientation") {
  const point<double> o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  // p ∧ q ∧ r ∧ s = det[p; q; r; s] e1234 (rows x y z w): −1 for the right-handed tetrahedron,
  // as Shewchuk's orient3d; CGAL::orientation gives POSITIVE there (det[q − p, r − p, s − p]).
  CHECK(rga::orientation(o, x, y, z) == -1);
  CHECK(rga::orientation(o, x, z, y) == 1);
  const plane<double> g = rga::wedge(rga::wedge(o, x), y);  // z = 0, normal +z
  CHECK(rga::side(z, g) == 1);
  CHECK(rga::side(point<double>{0, 0, -1}, g) == -1);
  CHECK(rga::orientation(o, x, y, z) == -rga::side(z, g));
  // passing(p ∧ q, r ∧ s) = orientation(p, q, r, s).
  CHECK(rga::passing(line<double>(rga::wedge(o, x)), line<double>(rga::wedge(y, z))) == rga::orientation(o, x, y, z));
  CHECK(rga::passing(line<double>(rga::wedge(o, x)), line<double>(rga::wedge(z, y))) == rga::orientation(o, x, z, y));
}

TEST_CASE("points at infinity and zero weights") {
  const point<double> o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
  const plane<double> g = rga::wedge(rga::wedge(o, x), y);  // z = 0
  // A direction: the sign of its dot with the normal; a horizontal direction lies in the plane.
  CHECK(rga::side(point<double>{0, 0, 2, 0}, g) == 1);
  CHECK(rga::side(point<double>{0, 0, -2, 0}, g) == -1);
  CHECK(rga::incident(point<double>{3, -1, 0, 0}, g));
  // The point at infinity of a line's direction lies on the line.
  const line<double> l = rga::wedge(o, x);
  CHECK(rga::incident(point<double>{5, 0, 0, 0}, l));
  CHECK(!rga::incident(point<double>{0, 5, 0, 0}, l));
  // Three points, one at infinity along the line of the other two: collinear.
  CHECK(rga::collinear(o, x, point<double>{-2, 0, 0, 0}));
  // Orientation with a point at infinity: the side of that direction to the plane of the others.
  CHECK(rga::orientation(o, x, y, point<double>{0, 0, 1, 0}) == -1);
  // A line parallel to a plane is not in it; a line in it is.
  CHECK(!rga::incident(line<double>(rga::wedge(point<double>{0, 0, 1}, point<double>{1, 0, 1})), g));
  CHECK(rga::incident(line<double>(rga::wedge(point<double>{2, 3, 0}, point<double>{1, 0, 0})), g));
  // The zero point: every wedge vanishes.
  CHECK(rga::orientation(point<double>{0, 0, 0, 0}, x, y, o) == 0);
}

TEST_CASE("extreme scales: 1e300, subnormals, mixed float and double operands") {
  const double h = 1e300, t = 1e-300, s = std::numeric_limits<double>::denorm_min();
  // Coplanar at every scale: the four points of z = 0 scaled by different factors.
  CHECK(rga::orientation(point<double>{0, 0, 0, h}, point<double>{h, 0, 0, h}, point<double>{0, t, 0, t},
                         point<double>{s, s, 0, s}) == 0);
  CHECK(rga::orientation(point<double>{0, 0, 0, h}, point<double>{h, 0, 0, h}, point<double>{0, t, 0, t},
                         point<double>{s, s, s, s}) == -1);
  CHECK(rga::orientation(point<double>{0, 0, 0, h}, point<double>{h, 0, 0, h}, point<double>{0, t, 0, t},
                         point<double>{s, s, -s, s}) == 1);
  // A product of four tiny coordinates underflows in double; the exact path still sees it.
  CHECK(rga::orientation(point<double>{t, 0, 0, 0}, point<double>{0, t, 0, 0}, point<double>{0, 0, t, 0},
                         point<double>{0, 0, 0, t}) == 1);
  CHECK(rga::orientation(point<float>{0, 0, 0}, point<double>{1, 0, 0}, point<float>{0, 1, 0},
                         point<double>{0, 0, 1}) == -1);
}

TEST_CASE("non-finite inputs violate a precondition") {
  const point<double> o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(rga::orientation(o, x, y, point<double>{inf, 0, 0}), rga::precondition_error);
  CHECK_THROWS_AS(rga::orientation(o, x, y, point<double>{nan, 0, 0}), rga::precondition_error);
  CHECK_THROWS_AS(rga::side(point<double>{0, 0, nan}, plane<double>{0, 0, 1, 0}), rga::precondition_error);
}

namespace {
template <class A, class B>
concept can_side = requires(A a, B b) { rga::side(a, b); };
template <class A, class B>
concept can_incident = requires(A a, B b) { rga::incident(a, b); };
template <class A, class B>
concept can_pass = requires(A a, B b) { rga::passing(a, b); };
template <class... P>
concept can_orient = requires(P... p) { rga::orientation(p...); };
}  // namespace

TEST_CASE("predicates accept only flats of the right grades, in float or double") {
  STATIC_REQUIRE(can_side<point<double>, plane<double>>);
  STATIC_REQUIRE(can_side<point<float>, plane<double>>);
  STATIC_REQUIRE(!can_side<plane<double>, point<double>>);
  STATIC_REQUIRE(!can_side<point<double>, line<double>>);
  STATIC_REQUIRE(!can_side<point<long double>, plane<long double>>);
  STATIC_REQUIRE(can_orient<point<double>, point<double>, point<double>, point<double>>);
  STATIC_REQUIRE(!can_orient<point<double>, point<double>, point<double>>);
  STATIC_REQUIRE(!can_incident<plane<double>, line<double>>);
  STATIC_REQUIRE(!can_incident<line<double>, line<double>>);
  STATIC_REQUIRE(can_incident<point<float>, line<float>>);
  STATIC_REQUIRE(can_incident<point<float>, plane<float>>);
  STATIC_REQUIRE(can_incident<line<float>, plane<float>>);
  STATIC_REQUIRE(can_pass<line<double>, line<float>>);
  STATIC_REQUIRE(!can_pass<point<double>, line<double>>);
}
