// The exact predicates of rga::planar (rga/planar.hpp) against exact rational
// arithmetic (cpp_rational) on closed forms: orientation(p, q, r) = sign det[p; q; r] (rows
// x y w), collinear, side(p, l) = sign(l·p), incident(p, l); 10^5 configurations per predicate,
// half random, half adversarial (tests/support/predicate_inputs.hpp: integer points exactly on a
// line, points built on it in doubles, one-ulp perturbations, 1e±300 and subnormal scales,
// Kettner's grid near y = x). Every sign must be exact, in double and in float.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/planar.hpp>

#include <support/predicate_inputs.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace {

using namespace rga_test::pred;
namespace pl = rga::planar;

template <class T>
pl::point<T> pt(const coords<3>& c) {
  return pl::point<T>{T(c[0]), T(c[1]), T(c[2])};
}
coords<3> comps(const pl::line<double>& l) { return {l.x, l.y, l.z}; }

int ref_orientation(const std::array<coords<3>, 3>& c) {
  return sign(det3(exact_integers(c[0]), exact_integers(c[1]), exact_integers(c[2])));
}
int ref_side(const coords<3>& p, const coords<3>& l) {
  const auto a = exact_integers(p), b = exact_integers(l);
  return sign(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// Points beyond 2^400 scaled down by a power of two (the same projective points), so the lines
// the tests compute from them stay finite.
std::array<coords<3>, 3> tame(std::array<coords<3>, 3> c) {
  for (auto& p : c) {
    double m = 0;
    for (const double x : p) m = std::max(m, std::abs(x));
    if (m > 0x1p400) {
      int e = 0;
      std::frexp(m, &e);
      for (auto& x : p) x = std::ldexp(x, 400 - e);
    }
  }
  return c;
}

}  // namespace

TEST_CASE("planar orientation and collinear: exact on 10^5 configurations, double and float") {
  configurations<3, 3> gen(43, 2);
  std::size_t zeros = 0;
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    const int want = ref_orientation(c);
    zeros += want == 0;
    const int got = pl::orientation(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2]));
    if (got != want) FAIL_CHECK("case " << n << ": orientation " << got << ", exact " << want);
    if (pl::collinear(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2])) != (want == 0))
      FAIL_CHECK("case " << n << ": collinear");
    if (n % 4 == 1) {
      std::array<coords<3>, 3> f{};
      bool finite = true;
      for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t i = 0; i < 3; ++i) {
          f[k][i] = double(float(c[k][i]));
          finite = finite && std::isfinite(f[k][i]);
        }
      if (!finite) continue;
      const int wf = ref_orientation(f);
      const int gf = pl::orientation(pt<float>(f[0]), pt<float>(f[1]), pt<float>(f[2]));
      if (gf != wf) FAIL_CHECK("case " << n << " (float): orientation " << gf << ", exact " << wf);
    }
  }
  std::printf("planar orientation     %zu cases, %zu exactly zero\n", cases, zeros);
}

TEST_CASE("planar side and incident(point, line): exact on 10^5 configurations") {
  configurations<3, 3> gen(47, 2);
  std::size_t zeros = 0;
  for (std::size_t n = 0; n < cases; ++n) {
    const auto c = gen(n);
    const auto m = tame(c);
    const pl::line<double> l = pl::wedge(pt<double>(m[1]), pt<double>(m[2]));
    const int want = ref_side(c[0], comps(l));
    zeros += want == 0;
    const int got = pl::side(pt<double>(c[0]), l);
    if (got != want) FAIL_CHECK("case " << n << ": side " << got << ", exact " << want);
    if (pl::incident(pt<double>(c[0]), l) != (want == 0)) FAIL_CHECK("case " << n << ": incident");
  }
  std::printf("planar side            %zu cases, %zu exactly zero\n", cases, zeros);
}

// orientation's first filter on unit-weight points (the packed kernel on point<double>: the 2×2
// determinant of the differences, its bound fl(fl(|c0| + |c1|)·4u(1 + 2^-40)) + S from the two
// products c), with no range test: wherever it decides, its value is finite and within the bound
// of the exact value, at every scale (products underflowing at 2^-540, overflowing near 2^512),
// far from the origin (rounded differences) and nearly collinear; orientation's sign is exact on
// all of them. With 1/16 of the bound the same check must fail (the error reaches about half of
// it here; with 1/2 of it the first check fails already).
namespace {
struct planar_filter_check {
  std::size_t total = 0, wrong = 0, decided = 0, violations = 0, tight = 0, decided_tiny = 0, decided_huge = 0,
              undecided_huge = 0;
  double worst = 0;
};
planar_filter_check check_planar_filter(std::size_t count, double scale_of_bound) {
  namespace pd = rga::detail::predicate;
  static_assert(pd::packed_layout<pl::point<double>>(), "orientation on planar::point<double> runs the packed kernel");
  configurations<3, 3> gen(53, 2);
  const double scales[] = {1, 0x1p-500, 0x1p-537, 0x1p-540, 0x1p-560, 0x1p-1000, 0x1p-1070, 0x1p500, 0x1p509,
                           0x1p510, 0x1.6p510, 0x1p511, 0x1.8p511, 0x1.fp511, 0x1p600, 0x1p1000};
  planar_filter_check r;
  for (std::size_t n = 0; n < count; ++n) {
    const double scale = scales[n % std::size(scales)];
    std::array<coords<3>, 3> c;
    for (auto& p : c) p = {gen.uniform(-1, 1) * scale, gen.uniform(-1, 1) * scale, 1};
    if (n % 3 == 1) {  // far from the origin: the differences round
      const double ox = gen.uniform(-1e6, 1e6) * scale, oy = gen.uniform(-1e6, 1e6) * scale;
      for (auto& p : c) p[0] += ox, p[1] += oy;
    }
    if (n % 2 == 1) {  // nearly collinear: the first point on the line of the others, rounded
      const double a = gen.uniform(-3, 3);
      for (std::size_t i = 0; i < 2; ++i) c[0][i] = c[1][i] + a * (c[2][i] - c[1][i]);
    }
    if (n % 7 == 3) {  // differences ±scale: both products as large as they get
      c[0] = {0, 0, 1};
      for (std::size_t j = 1; j < 3; ++j)
        for (std::size_t i = 0; i < 2; ++i) c[j][i] = gen.uniform(-1, 1) < 0 ? -scale : scale;
    }
    bool finite = true;
    for (const auto& p : c) finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]);
    if (!finite) continue;
    ++r.total;
    const int want = ref_orientation(c);
    if (pl::orientation(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2])) != want) ++r.wrong;
    const auto o = pd::orientation_filter(pt<double>(c[0]), pt<double>(c[1]), pt<double>(c[2]));
    if (!o.decided) {
      r.undecided_huge += scale > 1;
      continue;
    }
    ++r.decided;
    r.decided_tiny += scale < 1;
    r.decided_huge += scale > 1;
    int s0 = 0, s1 = 0, s2 = 0;
    const auto e0 = exact_integers(c[0], s0), e1 = exact_integers(c[1], s1), e2 = exact_integers(c[2], s2);
    const Q exact = det3(e0, e1, e2) * pow2(s0 + s1 + s2);
    if (!std::isfinite(o.value) || !std::isfinite(o.bound) || !(o.bound > 0)) {  // S > 0: a decided value is non-zero
      ++r.violations;
      continue;
    }
    const Q err = abs(Q(o.value) - exact);
    if (err > Q(o.bound)) ++r.violations;
    if (err > Q(o.bound) * Q(scale_of_bound)) ++r.tight;
    r.worst = std::max(r.worst, static_cast<double>(err / Q(o.bound)));
  }
  return r;
}
}  // namespace

TEST_CASE("planar orientation's first filter: within its bound at every scale, no range test") {
  const auto r = check_planar_filter(cases / 5, 1);
  std::printf("planar packed filter: %zu configurations, %zu decided (%zu tiny, %zu huge), %zu huge undecided, "
              "worst |error| / bound = %.4g\n", r.total, r.decided, r.decided_tiny, r.decided_huge, r.undecided_huge,
              r.worst);
  CHECK(r.wrong == 0);
  CHECK(r.violations == 0);
  CHECK(r.decided_tiny > r.total / 100);
  CHECK(r.decided_huge > r.total / 40);
  CHECK(r.undecided_huge > r.total / 40);
}

TEST_CASE("planar orientation's first filter: a bound too small is caught by the same check") {
  CHECK(check_planar_filter(cases / 10, 1.0 / 16).tight > 0);
}

TEST_CASE("planar sign conventions and points at infinity") {
  const pl::point<double> o{0, 0}, x{1, 0}, y{0, 1};
  CHECK(pl::orientation(o, x, y) == 1);  // counterclockwise: CGAL's LEFT_TURN, orient2d > 0
  CHECK(pl::orientation(o, y, x) == -1);
  const pl::line<double> l = pl::wedge(o, x);  // from o to x
  CHECK(pl::side(y, l) == 1);                  // left of the line's direction
  CHECK(pl::side(pl::point<double>{0, -1}, l) == -1);
  CHECK(pl::orientation(o, x, y) == pl::side(y, l));
  CHECK(pl::side(pl::point<double>{0, 3, 0}, l) == 1);  // a direction: against the normal
  CHECK(pl::incident(pl::point<double>{-4, 0, 0}, l));   // the line's own point at infinity
  CHECK(pl::collinear(o, x, pl::point<double>{7, 0, 0}));
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(pl::orientation(o, x, pl::point<double>{inf, 0}), rga::precondition_error);
  // Extreme scales: collinear points scaled by 1e300, 1e-300 and the smallest subnormal.
  const double h = 1e300, t = 1e-300, s = std::numeric_limits<double>::denorm_min();
  CHECK(pl::orientation(pl::point<double>{h, h, h}, pl::point<double>{2 * t, 2 * t, t},
                        pl::point<double>{-s, -s, s}) == 0);
  CHECK(pl::orientation(pl::point<double>{h, h, h}, pl::point<double>{2 * t, 2 * t, t},
                        pl::point<double>{0, -s, s}) == -1);
}
