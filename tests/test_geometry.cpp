// Joins, meets, projections, supports and the talk's weight-expansion constructions, checked on
// random data (fixed seeds, a few hundred cases each) against elementary vector geometry
// (tests/support/geometry_reference.hpp: cross and dot products, Cramer's rule), never against
// rga itself. Values enter rga only through the documented component conventions of API.md
// (point x y z w, plane n·x + w = 0, line direction v and moment m = point × v) and leave it the
// same way (a point is xyz / w, a line has direction v and closest point v × m / |v|²).
// The degenerate cases: unitizing zero-weight values throws rga::precondition_error, meets of
// parallel planes are lines at infinity, joins of coincident points are the zero line.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/ops/interior.hpp>
#include <rga/ops/norm.hpp>
#include <rga/ops/projection.hpp>
#include <rga/rga.hpp>
#include <rga/rigid3/constants.hpp>

#include <support/geometry_reference.hpp>

#include <cmath>
#include <type_traits>

namespace {

using ref::vec3;
using namespace ref::sampled;

constexpr int cases = 300;

// Out of rga.
template <class P>
vec3 position(const P& p) {
  return {double(p.x) / double(p.w), double(p.y) / double(p.w), double(p.z) / double(p.w)};
}
template <class L>
vec3 direction(const L& l) {
  return {double(l.vx), double(l.vy), double(l.vz)};
}
template <class L>
vec3 moment(const L& l) {
  return {double(l.mx), double(l.my), double(l.mz)};
}
template <class L>
ref::ray as_ray(const L& l) {
  const vec3 v = direction(l);
  return {ref::scale(1.0 / ref::dot(v, v), ref::cross(v, moment(l))), v};
}
template <class G>
ref::flat as_flat(const G& g) {
  return {{double(g.x), double(g.y), double(g.z)}, double(g.w)};
}
// |n·p + w| / |n| for a plane read back from rga: the incidence test, as a distance.
inline double off_plane(const vec3& p, const ref::flat& g) { return ref::point_plane(p, g); }

}  // namespace

TEMPLATE_TEST_CASE("join of two points is the line through them", "[geometry][join]", float, double) {
  ref::random_source rnd(101);
  for (int i = 0; i < cases; ++i) {
    const vec3 p = rounded<TestType>(rnd.vec()), q = rounded<TestType>(rnd.vec());
    const double pw = 1.0, qw = 1.0;
    const rga::line<TestType> l = rga::wedge(make_point<TestType>(p, pw), make_point<TestType>(q, qw));
    // direction q − p, moment p × q (= p × direction)
    CHECK(near<TestType>(direction(l), ref::sub(q, p), 5.0));
    CHECK(near<TestType>(moment(l), ref::cross(p, q), 25.0));
    // and, read back, both points lie on it
    CHECK(ref::point_line(p, as_ray(l)) <= tol<TestType>() * 50.0);
    CHECK(ref::point_line(q, as_ray(l)) <= tol<TestType>() * 50.0);
  }
}

TEMPLATE_TEST_CASE("the plane through three points has the cross-product normal", "[geometry][join]", float, double) {
  ref::random_source rnd(102);
  for (int i = 0; i < cases; ++i) {
    const vec3 p = rounded<TestType>(rnd.vec()), q = rounded<TestType>(rnd.vec()), r = rounded<TestType>(rnd.vec());
    const ref::flat expected = ref::plane_through(p, q, r);
    const auto P = make_point<TestType>(p), Q = make_point<TestType>(q), R = make_point<TestType>(r);
    const rga::plane<TestType> g = rga::wedge(rga::wedge(P, Q), R);
    const rga::plane<TestType> g2 = rga::wedge(P, rga::wedge(Q, R));
    const ref::flat got = as_flat(g), got2 = as_flat(g2);
    CHECK(near<TestType>(got.n, expected.n, 100.0));
    CHECK(near<TestType>(got.w, expected.w, 500.0));
    CHECK(near<TestType>(got2.n, expected.n, 100.0));
    CHECK(near<TestType>(got2.w, expected.w, 500.0));
  }
}

TEMPLATE_TEST_CASE("the meet of three planes is the point of Cramer's rule", "[geometry][meet]", float, double) {
  ref::random_source rnd(103);
  int checked = 0;
  while (checked < cases) {
    const ref::flat a = random_plane<TestType>(rnd), b = random_plane<TestType>(rnd), c = random_plane<TestType>(rnd);
    // well-conditioned systems only: |det| not small against the normals' lengths
    if (std::abs(ref::det(a.n, b.n, c.n)) < 0.3 * ref::norm(a.n) * ref::norm(b.n) * ref::norm(c.n)) continue;
    ++checked;
    const vec3 expected = ref::cramer(a, b, c);
    const rga::point<TestType> x =
        rga::antiwedge(rga::antiwedge(make_plane<TestType>(a), make_plane<TestType>(b)), make_plane<TestType>(c));
    CHECK(near<TestType>(position(x), expected, 10.0));
    const rga::point<TestType> u = rga::unitize(x);
    CHECK(near<TestType>(position(u), expected, 10.0));
  }
}

TEMPLATE_TEST_CASE("the meet of a line and a plane is their intersection point", "[geometry][meet]", float, double) {
  ref::random_source rnd(104);
  int checked = 0;
  while (checked < cases) {
    const vec3 a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    const ref::flat g = random_plane<TestType>(rnd);
    const vec3 d = ref::sub(b, a);
    if (ref::norm(d) < 1.0 || std::abs(ref::dot(d, g.n)) < 0.3 * ref::norm(d) * ref::norm(g.n)) continue;
    ++checked;
    const double t = -(ref::dot(g.n, a) + g.w) / ref::dot(g.n, d);
    const vec3 expected = ref::add(a, ref::scale(t, d));
    const rga::line<TestType> l = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::point<TestType> x = rga::antiwedge(make_plane<TestType>(g), l);
    CHECK(near<TestType>(position(x), expected, 20.0));
  }
}

TEMPLATE_TEST_CASE("orthogonal projection of a point onto a plane", "[geometry][projection]", float, double) {
  ref::random_source rnd(105);
  for (int i = 0; i < cases; ++i) {
    const vec3 p = rounded<TestType>(rnd.vec());
    const double pw = random_weight(rnd);
    const ref::flat g = random_plane<TestType>(rnd);
    const rga::point<TestType> x = rga::project(make_point<TestType>(p, pw), make_plane<TestType>(g));
    CHECK(near<TestType>(position(x), ref::project_point_plane(p, g), 10.0));
    // weight pw ‖g‖○²: same sign as the point's
    CHECK((double(x.w) > 0) == (pw > 0));
  }
}

TEMPLATE_TEST_CASE("orthogonal projection of a point onto a line", "[geometry][projection]", float, double) {
  ref::random_source rnd(106);
  int checked = 0;
  while (checked < cases) {
    const vec3 p = rounded<TestType>(rnd.vec()), a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    if (ref::point_point(a, b) < 1.0) continue;
    ++checked;
    const double pw = random_weight(rnd);
    const ref::ray l{a, ref::sub(b, a)};
    const rga::line<TestType> L = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::point<TestType> x = rga::project(make_point<TestType>(p, pw), L);
    CHECK(near<TestType>(position(x), ref::project_point_line(p, l), 10.0));
    CHECK((double(x.w) > 0) == (pw > 0));  // weight pw ‖l‖○²
  }
}

TEMPLATE_TEST_CASE("orthogonal projection of a line onto a plane", "[geometry][projection]", float, double) {
  ref::random_source rnd(107);
  int checked = 0;
  while (checked < cases) {
    const vec3 a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    const ref::flat g = random_plane<TestType>(rnd);
    const vec3 d = ref::sub(b, a);
    // not (nearly) perpendicular to the plane: the projection is then a line, not a point
    if (ref::norm(d) < 1.0 || ref::sine(d, g.n) < 0.3) continue;
    ++checked;
    const rga::line<TestType> L = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::line<TestType> k = rga::project(L, make_plane<TestType>(g));
    const vec3 pa = ref::project_point_plane(a, g), pb = ref::project_point_plane(b, g);
    const ref::ray got = as_ray(k);
    // it contains the projections of a and b, is directed like b − a, and lies in the plane
    CHECK(ref::point_line(pa, got) <= tol<TestType>() * 50.0);
    CHECK(ref::point_line(pb, got) <= tol<TestType>() * 50.0);
    CHECK(ref::sine(got.dir, ref::sub(pb, pa)) <= tol<TestType>() * 10.0);
    CHECK(ref::dot(got.dir, ref::sub(pb, pa)) > 0.0);
    CHECK(std::abs(ref::cos_between(got.dir, g.n)) <= tol<TestType>() * 10.0);
  }
}

TEMPLATE_TEST_CASE("central projection of a point onto a plane goes toward the origin", "[geometry][projection]", float,
                   double) {
  ref::random_source rnd(108);
  int checked = 0;
  while (checked < cases) {
    const vec3 p = rounded<TestType>(rnd.vec());
    const ref::flat g = random_plane<TestType>(rnd);
    if (std::abs(ref::dot(g.n, p)) < 0.3 * ref::norm(g.n) * ref::norm(p) || std::abs(g.w) < 0.5) continue;
    ++checked;
    const vec3 expected = ref::scale(-g.w / ref::dot(g.n, p), p);  // the ray from the origin through p
    const rga::point<TestType> x = rga::central_project(make_point<TestType>(p, random_weight(rnd)), make_plane<TestType>(g));
    CHECK(near<TestType>(position(x), expected, 20.0));
  }
}

TEMPLATE_TEST_CASE("antiprojections onto a point are the parallel flats through it", "[geometry][projection]", float,
                   double) {
  ref::random_source rnd(109);
  int checked = 0;
  while (checked < cases) {
    const vec3 p = rounded<TestType>(rnd.vec()), a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    if (ref::point_point(a, b) < 1.0) continue;
    ++checked;
    const ref::flat g = random_plane<TestType>(rnd);
    const auto P = make_point<TestType>(p, random_weight(rnd));
    const rga::line<TestType> L = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::line<TestType> k = rga::antiproject(L, P);
    CHECK(ref::point_line(p, as_ray(k)) <= tol<TestType>() * 50.0);
    CHECK(ref::sine(direction(k), ref::sub(b, a)) <= tol<TestType>() * 10.0);
    const rga::plane<TestType> h = rga::antiproject(make_plane<TestType>(g), P);
    CHECK(off_plane(p, as_flat(h)) <= tol<TestType>() * 50.0);
    CHECK(ref::sine(as_flat(h).n, g.n) <= tol<TestType>() * 10.0);
  }
}

TEMPLATE_TEST_CASE("support is the point closest to the origin, antisupport the farthest flat", "[geometry][support]",
                   float, double) {
  ref::random_source rnd(110);
  int checked = 0;
  const vec3 zero{0.0, 0.0, 0.0};
  while (checked < cases) {
    const vec3 a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    if (ref::point_point(a, b) < 1.0) continue;
    ++checked;
    const ref::ray l{a, ref::sub(b, a)};
    const ref::flat g = random_plane<TestType>(rnd);
    const rga::line<TestType> L = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::point<TestType> sl = rga::support(L);
    const rga::point<TestType> sg = rga::support(make_plane<TestType>(g));
    CHECK(near<TestType>(position(sl), ref::project_point_line(zero, l), 10.0));
    CHECK(near<TestType>(position(sg), ref::project_point_plane(zero, g), 10.0));
    CHECK(double(sl.w) > 0.0);  // weight ‖a‖○²
    CHECK(double(sg.w) > 0.0);
    // antisupport of a point: the plane through it orthogonal to the segment from the origin
    const rga::plane<TestType> hp = rga::antisupport(make_point<TestType>(a, random_weight(rnd)));
    CHECK(off_plane(a, as_flat(hp)) <= tol<TestType>() * 50.0);
    CHECK(ref::sine(as_flat(hp).n, a) <= tol<TestType>() * 10.0);
    // antisupport of a line: the plane through it orthogonal to its support point's position
    const rga::plane<TestType> hl = rga::antisupport(L);
    CHECK(off_plane(a, as_flat(hl)) <= tol<TestType>() * 50.0);
    CHECK(off_plane(b, as_flat(hl)) <= tol<TestType>() * 50.0);
    const vec3 c = ref::project_point_line(zero, l);
    if (ref::norm(c) > 0.5) CHECK(ref::sine(as_flat(hl).n, c) <= tol<TestType>() * 20.0);
  }
}

TEMPLATE_TEST_CASE("weight expansion: the line through a point orthogonal to a plane", "[geometry][expansion]", float,
                   double) {
  ref::random_source rnd(111);
  for (int i = 0; i < cases; ++i) {
    const vec3 p = rounded<TestType>(rnd.vec());
    const double pw = random_weight(rnd);
    const ref::flat g = random_plane<TestType>(rnd);
    const rga::line<TestType> k = rga::weight_expansion(make_point<TestType>(p, pw), make_plane<TestType>(g));
    CHECK(ref::point_line(p, as_ray(k)) <= tol<TestType>() * 50.0);          // incidence
    CHECK(ref::sine(direction(k), g.n) <= tol<TestType>() * 10.0);            // orthogonal to g
    CHECK(near<TestType>(direction(k), ref::scale(-pw, g.n), 10.0));         // −pw g_n (the talk's sign)
    // the same line as the join of p with the foot of the perpendicular
    const vec3 foot = ref::project_point_plane(p, g);
    if (ref::point_point(p, foot) > 0.5) CHECK(ref::point_line(foot, as_ray(k)) <= tol<TestType>() * 50.0);
  }
}

TEMPLATE_TEST_CASE("weight expansion: the plane through a point orthogonal to a line", "[geometry][expansion]", float,
                   double) {
  ref::random_source rnd(112);
  int checked = 0;
  while (checked < cases) {
    const vec3 p = rounded<TestType>(rnd.vec()), a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    if (ref::point_point(a, b) < 1.0) continue;
    ++checked;
    const double pw = random_weight(rnd);
    const rga::line<TestType> L = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::plane<TestType> h = rga::weight_expansion(make_point<TestType>(p, pw), L);
    CHECK(off_plane(p, as_flat(h)) <= tol<TestType>() * 50.0);              // incidence
    CHECK(ref::sine(as_flat(h).n, ref::sub(b, a)) <= tol<TestType>() * 10.0);  // orthogonal to the line
    // it contains the projection of p onto the line
    CHECK(off_plane(ref::project_point_line(p, {a, ref::sub(b, a)}), as_flat(h)) <= tol<TestType>() * 50.0);
  }
}

TEMPLATE_TEST_CASE("weight expansion: the plane through a line orthogonal to a plane", "[geometry][expansion]", float,
                   double) {
  ref::random_source rnd(113);
  int checked = 0;
  while (checked < cases) {
    const vec3 a = rounded<TestType>(rnd.vec()), b = rounded<TestType>(rnd.vec());
    const ref::flat g = random_plane<TestType>(rnd);
    const vec3 d = ref::sub(b, a);
    if (ref::norm(d) < 1.0 || ref::sine(d, g.n) < 0.3) continue;  // a line along the normal spans no unique plane
    ++checked;
    const rga::line<TestType> L = rga::wedge(make_point<TestType>(a), make_point<TestType>(b));
    const rga::plane<TestType> h = rga::weight_expansion(L, make_plane<TestType>(g));
    const ref::flat f = as_flat(h);
    CHECK(off_plane(a, f) <= tol<TestType>() * 50.0);  // contains the line
    CHECK(off_plane(b, f) <= tol<TestType>() * 50.0);
    CHECK(std::abs(ref::cos_between(f.n, g.n)) <= tol<TestType>() * 10.0);  // orthogonal to g
    // normal g_n × l_v (the algebra's sign; the talk's slide has the opposite one)
    CHECK(near<TestType>(f.n, ref::cross(g.n, d), 50.0));
  }
}

TEMPLATE_TEST_CASE("the contractions and expansions are the named compositions", "[geometry][interior]", float, double) {
  // Shape-level identities (no numbers): each interior product is its definition.
  using P = rga::point<TestType>;
  using L = rga::line<TestType>;
  using G = rga::plane<TestType>;
  STATIC_REQUIRE(std::is_same_v<decltype(rga::weight_expansion(P{}, G{})), L>);
  STATIC_REQUIRE(std::is_same_v<decltype(rga::weight_expansion(P{}, L{})), G>);
  STATIC_REQUIRE(std::is_same_v<decltype(rga::weight_expansion(L{}, G{})), G>);
  STATIC_REQUIRE(std::is_same_v<decltype(rga::project(P{}, G{})), P>);
  STATIC_REQUIRE(std::is_same_v<decltype(rga::project(P{}, L{})), P>);
  STATIC_REQUIRE(std::is_same_v<decltype(rga::project(L{}, G{})), L>);
  ref::random_source rnd(114);
  for (int i = 0; i < 50; ++i) {
    const auto p = make_point<TestType>(rounded<TestType>(rnd.vec()), random_weight(rnd));
    const auto g = make_plane<TestType>(random_plane<TestType>(rnd));
    CHECK(rga::bulk_contraction(g, p) == rga::antiwedge(g, rga::bulk_dual(p)));
    CHECK(rga::weight_contraction(g, p) == rga::antiwedge(g, rga::weight_dual(p)));
    CHECK(rga::bulk_expansion(p, g) == rga::wedge(p, rga::bulk_dual(g)));
    CHECK(rga::weight_expansion(p, g) == rga::wedge(p, rga::weight_dual(g)));
    // the bulk contraction of a point with itself is its squared bulk norm (p • p)
    CHECK(near<TestType>(double(rga::bulk_contraction(p, p).coefficients[0]),
                         double(p.x * p.x + p.y * p.y + p.z * p.z), 10.0));
  }
}

TEST_CASE("unitizing a zero-weight value is a precondition error", "[geometry][precondition]") {
  // a point at infinity, the horizon, a line at infinity
  REQUIRE_THROWS_AS(rga::unitize(rga::point<double>{1.0, 2.0, 3.0, 0.0}), rga::precondition_error);
  REQUIRE_THROWS_AS(rga::unitize(rga::plane<double>{0.0, 0.0, 0.0, 5.0}), rga::precondition_error);
  REQUIRE_THROWS_AS(rga::unitize(rga::plane<double>(rga::horizon)), rga::precondition_error);
  REQUIRE_THROWS_AS(rga::unitize(rga::line<double>{0.0, 0.0, 0.0, 1.0, 2.0, 3.0}), rga::precondition_error);
  REQUIRE_THROWS_AS(rga::unitize(rga::point<float>{1.0f, 0.0f, 0.0f, 0.0f}), rga::precondition_error);
  // the meet of two parallel planes is such a line: unitizing it is the same error
  const rga::line<double> at_infinity =
      rga::antiwedge(rga::plane<double>{1.0, 2.0, 2.0, 1.0}, rga::plane<double>{2.0, 4.0, 4.0, 7.0});
  REQUIRE_THROWS_AS(rga::unitize(at_infinity), rga::precondition_error);
  // the exception is a std::exception whose what() names the precondition
  REQUIRE_THROWS_WITH(rga::unitize(at_infinity), Catch::Contains("rga::unitize") && Catch::Contains("zero weight"));
  REQUIRE_THROWS_AS(rga::unitize(at_infinity), std::exception);
  // and a finite value is fine
  REQUIRE_NOTHROW(rga::unitize(rga::point<double>{2.0, 4.0, 6.0, 2.0}));
  CHECK(rga::unitize(rga::point<double>{2.0, 4.0, 6.0, 2.0}) == rga::point<double>{1.0, 2.0, 3.0});
}

TEMPLATE_TEST_CASE("meets of parallel planes are lines at infinity", "[geometry][meet][degenerate]", float, double) {
  ref::random_source rnd(115);
  const double scales[] = {2.0, -2.0, 0.5, -0.25, 4.0, 1.0};
  for (int i = 0; i < cases; ++i) {
    const ref::flat g = random_plane<TestType>(rnd);
    const double s = scales[i % 6];  // powers of two: the normals are exactly parallel
    double w2 = double(TestType(rnd.uniform(-5.0, 5.0)));
    if (std::abs(w2 - s * g.w) < 0.5) w2 += 2.0;  // distinct planes
    const ref::flat h{ref::scale(s, g.n), w2};
    const rga::line<TestType> l = rga::antiwedge(make_plane<TestType>(g), make_plane<TestType>(h));
    // zero direction (exactly), non-zero moment parallel to the common normal
    CHECK(l.vx == TestType(0));
    CHECK(l.vy == TestType(0));
    CHECK(l.vz == TestType(0));
    CHECK(ref::norm(moment(l)) > 0.1);
    CHECK(ref::sine(moment(l), g.n) <= tol<TestType>() * 10.0);
    // coincident planes (h = s g) meet in the zero line
    const rga::line<TestType> z = rga::antiwedge(make_plane<TestType>(g), make_plane<TestType>({ref::scale(s, g.n), s * g.w}));
    CHECK(z == rga::line<TestType>{});
  }
}

TEMPLATE_TEST_CASE("joins of coincident points are the zero line", "[geometry][join][degenerate]", float, double) {
  ref::random_source rnd(116);
  const double scales[] = {1.0, 2.0, -0.5, 4.0};
  for (int i = 0; i < cases; ++i) {
    const vec3 p = rounded<TestType>(rnd.vec());
    const auto P = make_point<TestType>(p);
    const auto Q = make_point<TestType>(p, scales[i % 4]);  // the same point with another weight
    CHECK(rga::wedge(P, Q) == rga::line<TestType>{});
    CHECK(rga::wedge(P, P) == rga::line<TestType>{});
    // and a point joined with a line through it is the zero plane (up to rounding: the
    // terms cancel only in exact arithmetic, which the static tests check with integers)
    const auto R = make_point<TestType>(rounded<TestType>(rnd.vec()));
    const rga::plane<TestType> z = rga::wedge(rga::wedge(P, R), P);
    CHECK(ref::norm(as_flat(z).n) + std::abs(double(z.w)) <= tol<TestType>() * 100.0);
  }
}

TEST_CASE("origin and horizon", "[geometry][constants]") {
  STATIC_REQUIRE(rga::origin == rga::point<int>{0, 0, 0});
  STATIC_REQUIRE(rga::horizon == rga::right_complement(rga::origin));
  STATIC_REQUIRE(rga::horizon == rga::weight_dual(rga::origin));
  STATIC_REQUIRE(rga::wedge(rga::origin, rga::horizon) == rga::e1234);
  // the attitude is the meet with the horizon; the support of a plane through the origin is the origin
  const rga::line<double> l{1.0, 2.0, 3.0, 4.0, -5.0, 2.0};
  CHECK(rga::attitude(l) == rga::antiwedge(l, rga::horizon));
  CHECK(rga::support(rga::plane<double>{0.0, 0.0, 2.0, 0.0}) == 4.0 * rga::origin);
}
