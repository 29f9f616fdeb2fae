// rga::planar against elementary plane geometry, on random data (fixed seeds, a few hundred cases
// each): homogeneous cross products for joins and meets, the textbook distance, angle and
// projection formulas, the rotation matrix [cos −sin; sin cos] about a center, the mirror formula
// p − 2 (n·p + d) n / |n|², shifts, composition of maps, fixed points of a motion. The reference
// below uses plain std::array<double> arithmetic and never rga. Values enter rga through the
// documented components (point x y w, line x y z with x X + y Y + z = 0) and leave it the same way
// (a point is (x/w, y/w)).
//
// The engine's laws on rigid2 (associativity, distributivity, De Morgan with both complements,
// complements of every blade, reverse/antireverse of products, every product against a brute
// force) are in tests/test_laws.cpp, which runs them over rga::rigid2 among other algebras; here
// only their named-type forms are checked.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/planar.hpp>

#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <type_traits>

namespace {

namespace pl = rga::planar;

// ---------------------------------------------------------------------------------------------
// Elementary plane geometry (no rga).
// ---------------------------------------------------------------------------------------------
namespace ref {
using vec2 = std::array<double, 2>;
using vec3 = std::array<double, 3>;  // homogeneous point (x, y, w) or line (a, b, c): a x + b y + c w = 0

constexpr double pi = 3.141592653589793238462643383279502884;

inline vec2 add(vec2 a, vec2 b) { return {a[0] + b[0], a[1] + b[1]}; }
inline vec2 sub(vec2 a, vec2 b) { return {a[0] - b[0], a[1] - b[1]}; }
inline vec2 scale(double s, vec2 a) { return {s * a[0], s * a[1]}; }
inline double dot(vec2 a, vec2 b) { return a[0] * b[0] + a[1] * b[1]; }
inline double cross(vec2 a, vec2 b) { return a[0] * b[1] - a[1] * b[0]; }
inline double norm(vec2 a) { return std::sqrt(dot(a, a)); }
inline vec3 cross(const vec3& a, const vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline vec2 normal(const vec3& l) { return {l[0], l[1]}; }
// the signed value a x + b y + c at p, and the distance
inline double side(vec2 p, const vec3& l) { return l[0] * p[0] + l[1] * p[1] + l[2]; }
inline double point_line(vec2 p, const vec3& l) { return std::abs(side(p, l)) / norm(normal(l)); }
inline vec2 foot(vec2 p, const vec3& l) {
  const vec2 n = normal(l);
  return sub(p, scale(side(p, l) / dot(n, n), n));
}
inline vec2 mirror(vec2 p, const vec3& l) {
  const vec2 n = normal(l);
  return sub(p, scale(2 * side(p, l) / dot(n, n), n));
}
inline vec2 rotate(vec2 v, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}
inline vec2 rotate_about(vec2 p, vec2 c, double phi) { return add(c, rotate(sub(p, c), phi)); }
// the direction of a x + b y + c = 0 as rga orients it: the normal turned clockwise
inline vec2 direction(const vec3& l) { return {l[1], -l[0]}; }
// intersection of two lines by Cramer's rule
inline vec2 intersect(const vec3& l, const vec3& k) {
  const double det = l[0] * k[1] - l[1] * k[0];
  return {(l[1] * k[2] - l[2] * k[1]) / det, (l[2] * k[0] - l[0] * k[2]) / det};
}
// the oriented angle from a to b, in (−π, π]
inline double oriented_angle(vec2 a, vec2 b) { return std::atan2(cross(a, b), dot(a, b)); }

// A rigid map x ↦ R x + t as a 2×3 matrix.
struct affine {
  std::array<std::array<double, 3>, 2> m{};
  vec2 operator()(vec2 p) const {
    return {m[0][0] * p[0] + m[0][1] * p[1] + m[0][2], m[1][0] * p[0] + m[1][1] * p[1] + m[1][2]};
  }
};
inline affine rotation_map(vec2 c, double phi) {
  const double co = std::cos(phi), s = std::sin(phi);
  const vec2 t = sub(c, rotate(c, phi));
  return {{{{co, -s, t[0]}, {s, co, t[1]}}}};
}
// The fixed point of a proper rigid map that is not a translation: (I − R) c = t.
inline vec2 fixed_point(const affine& a) {
  const double a00 = 1 - a.m[0][0], a01 = -a.m[0][1], a10 = -a.m[1][0], a11 = 1 - a.m[1][1];
  const double det = a00 * a11 - a01 * a10;
  return {(a.m[0][2] * a11 - a01 * a.m[1][2]) / det, (a00 * a.m[1][2] - a10 * a.m[0][2]) / det};
}
inline double rotation_angle(const affine& a) { return std::atan2(a.m[1][0], a.m[0][0]); }

struct random_source {
  std::mt19937_64 rng;
  explicit random_source(unsigned seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  vec2 vec(double r = 10.0) { return {uniform(-r, r), uniform(-r, r)}; }
  double angle() { return uniform(-pi, pi); }
  // a homogeneous weight of either sign, away from zero
  double weight() {
    const double w = uniform(0.5, 3.0);
    return uniform(0.0, 1.0) < 0.5 ? -w : w;
  }
  // a line a x + b y + c = 0 with |(a, b)| in [0.5, 3]
  vec3 line() {
    const double phi = angle(), r = uniform(0.5, 3.0);
    return {r * std::cos(phi), r * std::sin(phi), uniform(-10.0, 10.0)};
  }
};
}  // namespace ref

using ref::vec2;
using ref::vec3;

template <class T>
constexpr double tol() {
  return std::is_same_v<T, float> ? 2e-3 : 1e-9;
}
template <class T = double>
bool near(double a, double b, double scale = 1.0) {
  return std::abs(a - b) <= tol<T>() * (scale + std::abs(b));
}
template <class T = double>
bool near(vec2 a, vec2 b, double scale = 1.0) {
  return near<T>(a[0], b[0], scale) && near<T>(a[1], b[1], scale);
}
template <class T = double>
bool near(const vec3& a, const vec3& b, double scale = 1.0) {
  return near<T>(a[0], b[0], scale) && near<T>(a[1], b[1], scale) && near<T>(a[2], b[2], scale);
}

// Into rga.
template <class T = double>
pl::point<T> make_point(vec2 p, double w = 1.0) {
  return pl::point<T>{T(w * p[0]), T(w * p[1]), T(w)};
}
template <class T = double>
pl::line<T> make_line(const vec3& l) {
  return pl::line<T>{T(l[0]), T(l[1]), T(l[2])};
}
// Out of rga.
template <class P>
vec2 position(const P& p) {
  return {double(p.x) / double(p.w), double(p.y) / double(p.w)};
}
template <class P>
vec3 hom(const P& p) {
  return {double(p.x), double(p.y), double(p.w)};
}
template <class L>
vec3 coeffs(const L& l) {
  return {double(l.x), double(l.y), double(l.z)};
}
template <class X>
std::array<double, 4> comps(const X& x) {
  return {double(x.x), double(x.y), double(x.z), double(x.w)};
}
bool near4(const std::array<double, 4>& a, const std::array<double, 4>& b, double scale = 1.0) {
  for (std::size_t i = 0; i < 4; ++i)
    if (!near(a[i], b[i], scale)) return false;
  return true;
}
// X and Y are the same motion: they move three generic points alike.
template <class X, class Y>
bool same_motion(const X& x, const Y& y, double scale = 10.0) {
  for (const vec2 p : {vec2{0.3, -0.7}, vec2{5.0, 2.0}, vec2{-4.0, 6.5}}) {
    const vec2 a = position(pl::sandwich(x, make_point(p))), b = position(pl::sandwich(y, make_point(p)));
    if (!near(a, b, scale)) return false;
  }
  return true;
}

template <class T>
ref::affine as_affine(const pl::matrix3<T>& m) {
  ref::affine a;
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 3; ++j) a.m[i][j] = double(m[i][j]) / double(m[2][2]);
  return a;
}

constexpr int cases = 300;

}  // namespace

// ---------------------------------------------------------------------------------------------
// Join, meet, incidence
// ---------------------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("planar: the join of two points is their homogeneous cross product", "[planar][join]", float, double,
                   long double) {
  using T = TestType;
  ref::random_source rnd(801);
  for (int i = 0; i < cases; ++i) {
    const vec2 p = rnd.vec(), q = rnd.vec();
    const double pw = rnd.weight(), qw = rnd.weight();
    const pl::point<T> P = make_point<T>(p, pw), Q = make_point<T>(q, qw);
    const pl::line<T> l = P ^ Q;
    CHECK(near<T>(coeffs(l), ref::cross(hom(P), hom(Q)), 100.0));
    // both points lie on it, and it runs from p to q
    CHECK(ref::point_line(p, coeffs(l)) <= tol<T>() * 100);
    CHECK(ref::point_line(q, coeffs(l)) <= tol<T>() * 100);
    const vec2 d = ref::direction(coeffs(l));
    CHECK(ref::dot(d, ref::sub(q, p)) * pw * qw > 0);
  }
}

TEMPLATE_TEST_CASE("planar: the meet of two lines is their intersection", "[planar][meet]", float, double, long double) {
  using T = TestType;
  ref::random_source rnd(802);
  for (int i = 0; i < cases; ++i) {
    const vec3 l = rnd.line(), k = rnd.line();
    const pl::point<T> m = make_line<T>(l) & make_line<T>(k);
    CHECK(near<T>(hom(m), ref::cross(l, k), 100.0));
    if (std::abs(ref::cross(ref::normal(l), ref::normal(k))) > 0.2) {
      CHECK(near<T>(position(m), ref::intersect(l, k), 100.0));
      CHECK(ref::point_line(position(m), l) <= tol<T>() * 1000);
      CHECK(ref::point_line(position(m), k) <= tol<T>() * 1000);
    }
  }
}

TEST_CASE("planar: parallel lines meet at infinity, coincident points join to zero", "[planar][meet]") {
  ref::random_source rnd(803);
  for (int i = 0; i < cases; ++i) {
    const vec3 l = rnd.line();
    // exactly parallel: a power-of-two scale of the normal
    const double s = std::ldexp(rnd.uniform(0, 1) < 0.5 ? -1.0 : 1.0, static_cast<int>(rnd.uniform(-2, 3)));
    const vec3 k{s * l[0], s * l[1], rnd.uniform(-10, 10)};
    const pl::point<double> m = make_line(l) & make_line(k);
    CHECK(m.w == 0.0);
    // along the common direction
    CHECK(std::abs(ref::cross({m.x, m.y}, ref::direction(l))) <= 1e-12 * (1 + std::abs(m.x) + std::abs(m.y)));
    const vec2 p = rnd.vec();
    const pl::line<double> z = make_point(p, 2.0) ^ make_point(p, -0.5);
    CHECK(rga::weight_norm_squared(z) == Approx(0).margin(1e-20));
    CHECK(z.z == Approx(0).margin(1e-12));
  }
}

TEST_CASE("planar: incidence of a point and a line is p ∧ l = (n·p + d w) e123", "[planar][join]") {
  ref::random_source rnd(804);
  for (int i = 0; i < cases; ++i) {
    const vec2 p = rnd.vec();
    const double w = rnd.weight();
    const vec3 l = rnd.line();
    const auto a = make_point(p, w) ^ make_line(l);
    CHECK(near(rga::coefficient<7>(a), w * ref::side(p, l), 10.0));
    // the right complement of a point is the line with the same numbers (De Morgan: the join of
    // two points is the complement of the meet of their complements)
    const vec2 q = rnd.vec();
    const pl::line<double> pq = make_point(p) ^ make_point(q);
    const pl::point<double> dual = !make_point(p) & !make_point(q);
    CHECK(near(coeffs(pq), hom(dual)));
    CHECK(near(hom(pl::point<double>(!pq)), hom(dual)));
    CHECK(near(hom(pl::point<double>(rga::left_complement(pq))), hom(dual)));
  }
}

// ---------------------------------------------------------------------------------------------
// Measures and projections
// ---------------------------------------------------------------------------------------------

TEST_CASE("planar: distances between points, a point and a line, two lines", "[planar][measure]") {
  ref::random_source rnd(805);
  for (int i = 0; i < cases; ++i) {
    const vec2 p = rnd.vec(), q = rnd.vec();
    const pl::point<double> P = make_point(p, rnd.weight()), Q = make_point(q, rnd.weight());
    CHECK(near(rga::distance(P, Q).value(), ref::norm(ref::sub(q, p)), 10.0));
    CHECK(near(rga::distance(Q, P).value(), ref::norm(ref::sub(q, p)), 10.0));
    const vec3 l = rnd.line();
    const pl::line<double> L = make_line(l);
    CHECK(near(rga::distance(P, L).value(), ref::point_line(p, l), 10.0));
    CHECK(near(rga::distance(L, P).value(), ref::point_line(p, l), 10.0));
    // parallel lines: the distance of any point of one from the other; crossing lines: 0. (The
    // normals must be exactly parallel: the generic rule tests the formula's weight for zero, and
    // rounding noise there means crossing lines, at distance 0.)
    const double s = std::ldexp(rnd.uniform(0, 1) < 0.5 ? -1.0 : 1.0, static_cast<int>(rnd.uniform(-2, 3)));
    const vec3 k{s * l[0], s * l[1], rnd.uniform(-10, 10)};
    CHECK(near(rga::distance(L, make_line(k)).value(), ref::point_line(ref::foot({0, 0}, k), l), 10.0));
    const vec3 c = rnd.line();
    if (std::abs(ref::cross(ref::normal(l), ref::normal(c))) > 0.2) CHECK(rga::distance(L, make_line(c)).value() == 0.0);
    // the geometric norm is the distance from the origin
    CHECK(near(rga::geometric_norm(P).value(), ref::norm(p), 10.0));
    CHECK(near(rga::geometric_norm(L).value(), ref::point_line({0, 0}, l), 10.0));
  }
}

TEST_CASE("planar: the angle between two lines is the signed cosine of their normals", "[planar][measure]") {
  ref::random_source rnd(806);
  for (int i = 0; i < cases; ++i) {
    const vec3 l = rnd.line(), k = rnd.line();
    const pl::magnitude<double> a = rga::angle(make_line(l), make_line(k));
    const double phi = ref::oriented_angle(ref::normal(l), ref::normal(k));
    CHECK(near(a.value(), std::cos(phi)));
    CHECK(near(a.antiscalar, ref::norm(ref::normal(l)) * ref::norm(ref::normal(k))));
  }
}

TEST_CASE("planar: projections and supports", "[planar][projection]") {
  ref::random_source rnd(807);
  for (int i = 0; i < cases; ++i) {
    const vec2 p = rnd.vec();
    const double w = rnd.weight();
    const pl::point<double> P = make_point(p, w);
    const vec3 l = rnd.line();
    const pl::line<double> L = make_line(l);
    // the foot of the perpendicular, with weight w |n|²
    const pl::point<double> f = rga::project(P, L);
    CHECK(near(position(f), ref::foot(p, l), 10.0));
    CHECK(near(f.w, w * ref::dot(ref::normal(l), ref::normal(l))));
    // the parallel to l through p
    const pl::line<double> par = rga::antiproject(L, P);
    CHECK(ref::point_line(p, coeffs(par)) <= 1e-9 * 10);
    CHECK(std::abs(ref::cross(ref::normal(coeffs(par)), ref::normal(l))) <= 1e-9 * 10);
    // toward the origin: where the line from the origin through p meets l
    const pl::point<double> c = rga::central_project(P, L);
    if (std::abs(ref::dot(ref::normal(l), p)) > 0.5) {
      CHECK(ref::point_line(position(c), l) <= 1e-8);
      CHECK(std::abs(ref::cross(position(c), p)) <= 1e-8 * (1 + ref::norm(p) * ref::norm(position(c))));
    }
    // the point of l closest to the origin, and the line through p farthest from it
    CHECK(near(position(rga::support(L)), ref::foot({0, 0}, l), 10.0));
    const pl::line<double> far = rga::antisupport(P);
    CHECK(ref::point_line(p, coeffs(far)) <= 1e-9 * 10);
    CHECK(std::abs(ref::cross(ref::normal(coeffs(far)), p)) <= 1e-9 * 10 * ref::norm(ref::normal(coeffs(far))));
    // duals and the attitude: the normal and the direction as points at infinity
    CHECK(near(hom(pl::point<double>(rga::weight_dual(L))), {l[0], l[1], 0}));
    CHECK(near(hom(pl::point<double>(rga::attitude(L))), {l[1], -l[0], 0}));
  }
}

TEST_CASE("planar: unitize gives unit weight and keeps the element", "[planar][norm]") {
  ref::random_source rnd(808);
  for (int i = 0; i < cases; ++i) {
    const vec2 p = rnd.vec();
    const pl::point<double> u = rga::unitize(make_point(p, rnd.weight()));
    CHECK(std::abs(u.w) == Approx(1));
    CHECK(near(position(u), p, 10.0));
    const vec3 l = rnd.line();
    const pl::line<double> k = rga::unitize(make_line(l));
    CHECK(ref::norm(ref::normal(coeffs(k))) == Approx(1));
    CHECK(near(coeffs(k), {l[0] / ref::norm(ref::normal(l)), l[1] / ref::norm(ref::normal(l)),
                           l[2] / ref::norm(ref::normal(l))}));
  }
  CHECK_THROWS_AS(rga::unitize(pl::point<double>{1, 2, 0}), rga::precondition_error);
  CHECK_THROWS_AS(rga::unitize(pl::line<double>{0, 0, 1}), rga::precondition_error);
}

// ---------------------------------------------------------------------------------------------
// Motions against the elementary maps
// ---------------------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("planar: rotation about a point is the 2D rotation formula", "[planar][motion]", float, double,
                   long double) {
  using T = TestType;
  ref::random_source rnd(811);
  for (int i = 0; i < cases; ++i) {
    const vec2 c = rnd.vec(), p = rnd.vec();
    const double phi = rnd.angle(), cw = rnd.weight();
    const auto Q = pl::motor<T>::rotation(make_point<T>(c, cw), T(phi));
    CHECK(near<T>(double(Q.z * Q.z + Q.w * Q.w), 1.0));
    const vec2 expected = ref::rotate_about(p, c, phi);
    CHECK(near<T>(position(pl::transform(Q, make_point<T>(p))), expected, 20.0));
    CHECK(near<T>(position(pl::sandwich(Q, make_point<T>(p, rnd.weight()))), expected, 20.0));
    // the center stays, and a positive angle turns counterclockwise
    CHECK(near<T>(position(pl::transform(Q, make_point<T>(c))), c, 20.0));
  }
  const auto quarter = pl::motor<double>::rotation(pl::origin, ref::pi / 2);
  CHECK(near(position(pl::transform(quarter, pl::point<double>{1, 0})), {0, 1}));
}

TEST_CASE("planar: translation moves every point by (x, y)", "[planar][motion]") {
  ref::random_source rnd(812);
  for (int i = 0; i < cases; ++i) {
    const vec2 t = rnd.vec(), p = rnd.vec();
    const auto Q = pl::motor<double>::translation(t[0], t[1]);
    CHECK(near(position(pl::transform(Q, make_point(p))), ref::add(p, t), 10.0));
    CHECK(near(position(pl::sandwich(Q, make_point(p, rnd.weight()))), ref::add(p, t), 10.0));
    // points at infinity (directions) do not move
    const pl::point<double> d{p[0], p[1], 0};
    CHECK(near(hom(pl::transform(Q, d)), hom(d)));
  }
}

TEMPLATE_TEST_CASE("planar: reflection in a line is the mirror formula", "[planar][motion]", float, double, long double) {
  using T = TestType;
  ref::random_source rnd(813);
  for (int i = 0; i < cases; ++i) {
    const vec3 l = rnd.line();
    const vec2 p = rnd.vec();
    const auto F = pl::flector<T>::reflection(make_line<T>(l));
    const pl::point<T> r = pl::transform(F, make_point<T>(p));
    CHECK(near<T>(position(r), ref::mirror(p, l), 20.0));
    // a flector reverses orientation: the unit point comes back with weight −1
    CHECK(double(r.w) == Approx(-1));
    CHECK(near<T>(position(pl::sandwich(F, make_point<T>(p, rnd.weight()))), ref::mirror(p, l), 20.0));
    // the mirror is fixed pointwise, and the reflection is an involution
    const vec2 on = ref::foot(p, l);
    CHECK(near<T>(position(pl::transform(F, make_point<T>(on))), on, 20.0));
    CHECK(near<T>(position(pl::transform(F, r)), p, 20.0));
  }
}

TEST_CASE("planar: a glide reflection mirrors and shifts along the mirror", "[planar][motion]") {
  ref::random_source rnd(814);
  for (int i = 0; i < cases; ++i) {
    const vec3 l = rnd.line();
    const vec2 p = rnd.vec();
    const double d = rnd.uniform(-5, 5);
    const auto F = pl::flector<double>::transflection(make_line(l), d);
    const vec2 dir = ref::scale(1 / ref::norm(ref::normal(l)), ref::direction(l));
    const vec2 expected = ref::add(ref::mirror(p, l), ref::scale(d, dir));
    CHECK(near(position(pl::transform(F, make_point(p))), expected, 10.0));
    CHECK(near(position(pl::sandwich(F, make_point(p))), expected, 10.0));
    // twice: the translation by 2d along the mirror
    const pl::motor<double> twice = F * F;
    CHECK(near(position(pl::transform(twice, make_point(p))), ref::add(p, ref::scale(2 * d, dir)), 10.0));
  }
}

TEST_CASE("planar: lines move as the joins of their moved points, with orientation", "[planar][motion]") {
  ref::random_source rnd(815);
  for (int i = 0; i < cases; ++i) {
    const vec2 p = rnd.vec(), q = rnd.vec(), c = rnd.vec(), t = rnd.vec();
    const pl::line<double> l = make_point(p) ^ make_point(q);
    const pl::motor<double> Q =
        pl::motor<double>::translation(t[0], t[1]) * pl::motor<double>::rotation(make_point(c), rnd.angle());
    const pl::flector<double> F = pl::flector<double>::transflection(make_line(rnd.line()), rnd.uniform(-3, 3));
    // motor: the image passes through the images of p and q and runs from the first to the second
    const pl::line<double> lq = pl::transform(Q, l);
    const vec2 pq = position(pl::transform(Q, make_point(p))), qq = position(pl::transform(Q, make_point(q)));
    CHECK(ref::point_line(pq, coeffs(lq)) <= 1e-9 * 100);
    CHECK(ref::point_line(qq, coeffs(lq)) <= 1e-9 * 100);
    CHECK(ref::dot(ref::direction(coeffs(lq)), ref::sub(qq, pq)) > 0);
    CHECK(near(coeffs(lq), coeffs(pl::transform(Q, make_point(p)) ^ pl::transform(Q, make_point(q))), 100.0));
    // flector: the same (the weight signs of the two image points cancel in the join)
    const pl::line<double> lf = pl::transform(F, l);
    const vec2 pf = position(pl::transform(F, make_point(p))), qf = position(pl::transform(F, make_point(q)));
    CHECK(ref::point_line(pf, coeffs(lf)) <= 1e-9 * 100);
    CHECK(ref::point_line(qf, coeffs(lf)) <= 1e-9 * 100);
    CHECK(ref::dot(ref::direction(coeffs(lf)), ref::sub(qf, pf)) > 0);
    CHECK(near(coeffs(lf), coeffs(pl::transform(F, make_point(p)) ^ pl::transform(F, make_point(q))), 100.0));
  }
}

TEST_CASE("planar: transform equals the sandwich for unit motors and flectors", "[planar][motion]") {
  ref::random_source rnd(816);
  for (int i = 0; i < cases; ++i) {
    const pl::motor<double> Q = rga::unitize(pl::motor<double>{rnd.uniform(-3, 3), rnd.uniform(-3, 3),
                                                               rnd.uniform(-1, 1), rnd.uniform(-1, 1)});
    const pl::flector<double> F = rga::unitize(pl::flector<double>{rnd.uniform(-1, 1), rnd.uniform(-1, 1),
                                                                   rnd.uniform(-3, 3), rnd.uniform(-3, 3)});
    const pl::point<double> p = make_point(rnd.vec(), rnd.weight());
    const pl::line<double> l = make_line(rnd.line());
    CHECK(near(hom(pl::transform(Q, p)), hom(pl::sandwich(Q, p)), 100.0));
    CHECK(near(coeffs(pl::transform(Q, l)), coeffs(pl::sandwich(Q, l)), 100.0));
    CHECK(near(hom(pl::transform(F, p)), hom(pl::sandwich(F, p)), 100.0));
    CHECK(near(coeffs(pl::transform(F, l)), coeffs(pl::sandwich(F, l)), 100.0));
    // the batch form
    const auto op = pl::make_transform_operator(Q);
    CHECK(near(hom(op(p)), hom(pl::sandwich(Q, p)), 100.0));
    // other operands go through the sandwich
    const pl::motor<double> R{1, 2, 3, 4};
    CHECK(near4(comps(pl::motor<double>(pl::transform(Q, R))), comps(pl::motor<double>(pl::sandwich(Q, R))), 100.0));
  }
}

TEST_CASE("planar: composition applies the right operand first", "[planar][motion]") {
  ref::random_source rnd(817);
  for (int i = 0; i < cases; ++i) {
    const vec2 c1 = rnd.vec(), c2 = rnd.vec(), p = rnd.vec(), t = rnd.vec();
    const double a1 = rnd.angle(), a2 = rnd.angle();
    const auto R = pl::motor<double>::rotation(make_point(c1), a1);
    const auto Q = pl::motor<double>::rotation(make_point(c2), a2);
    const vec2 expected = ref::rotate_about(ref::rotate_about(p, c1, a1), c2, a2);
    CHECK(near(position(pl::transform(Q * R, make_point(p))), expected, 20.0));
    CHECK(near(position(pl::transform(rga::geometric_antiproduct(Q, R), make_point(p))), expected, 20.0));
    // a translation after a reflection
    const vec3 l = rnd.line();
    const pl::flector<double> G = pl::motor<double>::translation(t[0], t[1]) * pl::flector<double>::reflection(make_line(l));
    CHECK(near(position(pl::transform(G, make_point(p))), ref::add(ref::mirror(p, l), t), 20.0));
    // associativity on the named types
    const auto F = pl::flector<double>::reflection(make_line(l));
    CHECK(near4(comps(pl::flector<double>((Q * R) * F)), comps(pl::flector<double>(Q * (R * F))), 10.0));
  }
}

TEST_CASE("planar: two reflections make a rotation or a translation, two half turns a translation",
          "[planar][motion]") {
  ref::random_source rnd(818);
  for (int i = 0; i < cases; ++i) {
    const vec3 k = rnd.line(), l = rnd.line();
    const vec2 p = rnd.vec();
    const pl::motor<double> Q = pl::motor_from_lines(rga::unitize(make_line(l)), rga::unitize(make_line(k)));
    const vec2 expected = ref::mirror(ref::mirror(p, k), l);
    CHECK(near(position(pl::transform(Q, make_point(p))), expected, 20.0));
    if (std::abs(ref::cross(ref::normal(k), ref::normal(l))) > 0.2) {
      // about the intersection, through twice the angle from k's normal to l's
      const double alpha = ref::oriented_angle(ref::normal(k), ref::normal(l));
      CHECK(near(expected, ref::rotate_about(p, ref::intersect(k, l), 2 * alpha), 20.0));
    }
    // parallel mirrors: the translation by twice their distance, from k toward l
    const vec3 m{k[0], k[1], rnd.uniform(-10, 10)};
    const pl::motor<double> T = pl::motor_from_lines(rga::unitize(make_line(m)), rga::unitize(make_line(k)));
    const vec2 shift = ref::sub(ref::foot({0, 0}, m), ref::foot({0, 0}, k));
    CHECK(near(position(pl::transform(T, make_point(p))), ref::add(p, ref::scale(2, shift)), 20.0));
    // half turns about p0, then about q0
    const vec2 p0 = rnd.vec(), q0 = rnd.vec();
    const pl::motor<double> H = pl::motor_from_points(make_point(q0), make_point(p0));
    CHECK(near(position(pl::sandwich(H, make_point(p))), ref::add(p, ref::scale(2, ref::sub(q0, p0))), 20.0));
    CHECK(same_motion(pl::motor<double>(make_point(p0)), pl::motor<double>::rotation(make_point(p0), ref::pi)));
  }
}

TEST_CASE("planar: inverse undoes a motion", "[planar][motion]") {
  ref::random_source rnd(819);
  for (int i = 0; i < cases; ++i) {
    const double s = rnd.weight();
    const pl::motor<double> Q = s * pl::motor<double>::rotation(make_point(rnd.vec()), rnd.angle());
    const pl::flector<double> F = s * pl::flector<double>::transflection(make_line(rnd.line()), rnd.uniform(-3, 3));
    const pl::motor<double> qi = rga::inverse(Q) * Q;
    CHECK(near4(comps(qi), {0, 0, 0, 1}));
    const pl::motor<double> fi = rga::inverse(F) * F;
    CHECK(near4(comps(fi), {0, 0, 0, 1}));
    const vec2 p = rnd.vec();
    CHECK(near(position(pl::sandwich(rga::inverse(Q), pl::sandwich(Q, make_point(p)))), p, 10.0));
    CHECK(near(position(pl::sandwich(rga::inverse(F), pl::sandwich(F, make_point(p)))), p, 10.0));
  }
  CHECK_THROWS_AS(rga::inverse(pl::motor<double>{1, 2, 0, 0}), rga::precondition_error);
}

// ---------------------------------------------------------------------------------------------
// Matrices
// ---------------------------------------------------------------------------------------------

TEST_CASE("planar: to_matrix is the rotation-and-shift matrix, to_inverse_matrix its inverse", "[planar][matrix]") {
  ref::random_source rnd(821);
  for (int i = 0; i < cases; ++i) {
    const vec2 c = rnd.vec(), p = rnd.vec();
    const double phi = rnd.angle();
    const auto Q = pl::motor<double>::rotation(make_point(c), phi);
    const pl::matrix3<double> m = pl::to_matrix(Q);
    const ref::affine expected = ref::rotation_map(c, phi);
    for (std::size_t r = 0; r < 2; ++r)
      for (std::size_t k = 0; k < 3; ++k) CHECK(near(m[r][k], expected.m[r][k], 10.0));
    CHECK(m[2][0] == 0.0);
    CHECK(m[2][1] == 0.0);
    CHECK(m[2][2] == Approx(1));
    // the inverse matrix undoes it
    const vec2 moved = as_affine(m)(p);
    CHECK(near(as_affine(pl::to_inverse_matrix(Q))(moved), p, 10.0));
    // the reflection in a unit line (n, d): I − 2 n nᵀ and the shift −2 d n
    const vec3 l = rnd.line();
    const auto F = pl::flector<double>::reflection(make_line(l));
    const pl::matrix3<double> f = pl::to_matrix(F);
    CHECK(near(as_affine(f)(p), ref::mirror(p, l), 10.0));
    CHECK(f[2][2] == Approx(1));
    CHECK(near(as_affine(pl::to_inverse_matrix(F))(ref::mirror(p, l)), p, 10.0));
    // homogeneous: to_matrix(s X) = s² to_matrix(X), so non-unit X give the same map
    const double s = rnd.weight();
    CHECK(near(as_affine(pl::to_matrix(pl::motor<double>(s * Q)))(p), moved, 10.0));
    // products of motors are products of matrices
    const auto R = pl::motor<double>::translation(rnd.uniform(-5, 5), rnd.uniform(-5, 5));
    CHECK(near(as_affine(pl::to_matrix(pl::motor<double>(R * Q)))(p), as_affine(pl::to_matrix(R))(moved), 10.0));
  }
}

TEST_CASE("planar: motors and flectors from matrices", "[planar][matrix]") {
  ref::random_source rnd(822);
  for (int i = 0; i < cases; ++i) {
    const vec2 c = rnd.vec(), p = rnd.vec();
    // every angle, the half turn and the identity included
    const double phi = i == 0 ? ref::pi : i == 1 ? 0.0 : i == 2 ? -ref::pi / 2 : rnd.angle();
    const ref::affine a = ref::rotation_map(c, phi);
    const double s = rnd.weight();  // a homogeneous scale of the whole matrix
    pl::matrix3<double> m{};
    for (std::size_t r = 0; r < 2; ++r)
      for (std::size_t k = 0; k < 3; ++k) m[r][k] = s * a.m[r][k];
    m[2] = {0, 0, s};
    const pl::motor<double> Q = pl::motor_from_matrix(m);
    CHECK(Q.w >= 0);
    CHECK(near(Q.z * Q.z + Q.w * Q.w, 1.0));
    CHECK(near(position(pl::transform(Q, make_point(p))), a(p), 20.0));
    CHECK(same_motion(pl::motor_from_matrix(pl::to_matrix(Q)), Q));
    // a glide reflection: mirror in l, then shift along it
    const vec3 l = rnd.line();
    const vec2 dir = ref::scale(1 / ref::norm(ref::normal(l)), ref::direction(l));
    const double d = rnd.uniform(-4, 4);
    const auto glide = [&](vec2 x) { return ref::add(ref::mirror(x, l), ref::scale(d, dir)); };
    const vec2 o = glide({0, 0}), ex = ref::sub(glide({1, 0}), o), ey = ref::sub(glide({0, 1}), o);
    const pl::matrix3<double> g{{{ex[0], ey[0], o[0]}, {ex[1], ey[1], o[1]}, {0, 0, 1}}};
    const pl::flector<double> F = pl::flector_from_matrix(g);
    CHECK(near(F.x * F.x + F.y * F.y, 1.0));
    CHECK(near(position(pl::transform(F, make_point(p))), glide(p), 20.0));
    CHECK(same_motion(pl::flector_from_matrix(pl::to_matrix(F)), F));
  }
  const pl::matrix3<double> mirror_x{{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  CHECK_THROWS_AS(pl::motor_from_matrix(mirror_x), rga::precondition_error);
  CHECK_THROWS_AS(pl::flector_from_matrix(pl::to_matrix(pl::motor<double>::identity())), rga::precondition_error);
  CHECK_THROWS_AS(pl::motor_from_matrix(pl::matrix3<double>{}), rga::precondition_error);
}

TEST_CASE("planar: the exomorphism of the matrix moves points and lines as the motor does", "[planar][matrix]") {
  ref::random_source rnd(823);
  for (int i = 0; i < 100; ++i) {
    const auto Q = pl::motor<double>::rotation(make_point(rnd.vec()), rnd.angle());
    const auto E = pl::exomorphism(pl::to_matrix(Q));
    const pl::point<double> p = make_point(rnd.vec(), rnd.weight()), q = make_point(rnd.vec());
    CHECK(near(hom(pl::point<double>(E(p))), hom(pl::transform(Q, p)), 10.0));
    CHECK(near(coeffs(pl::line<double>(E(p ^ q))), coeffs(pl::transform(Q, p ^ q)), 100.0));
    // a flector's sandwich is (−1)^(antigrade + 1) times the exomorphism of its point map: points
    // (antigrade 2) negated, lines (antigrade 1) as they are
    const auto F = pl::flector<double>::transflection(make_line(rnd.line()), rnd.uniform(-3, 3));
    const auto G = pl::exomorphism(pl::to_matrix(F));
    CHECK(near(hom(pl::point<double>(G(p))), hom(pl::point<double>(-pl::sandwich(F, p))), 10.0));
    CHECK(near(coeffs(pl::line<double>(G(p ^ q))), coeffs(pl::sandwich(F, p ^ q)), 100.0));
    // bulk and weight are the metric and antimetric exomorphisms of rigid2
    const pl::line<double> l = make_line(rnd.line());
    CHECK(near(coeffs(pl::line<double>(pl::metric_exomorphism()(l))), coeffs(pl::line<double>(rga::bulk(l)))));
    CHECK(near(coeffs(pl::line<double>(pl::antimetric_exomorphism()(l))), coeffs(pl::line<double>(rga::weight(l)))));
  }
}

// ---------------------------------------------------------------------------------------------
// exp, log, sqrt, interpolation
// ---------------------------------------------------------------------------------------------

TEST_CASE("planar: exp and log are inverse, and name rotations and translations", "[planar][exp]") {
  ref::random_source rnd(831);
  for (int i = 0; i < cases; ++i) {
    // log(exp(b)) = b on the principal branch |b.w| < π/2
    const pl::point<double> b{rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-1.5, 1.5)};
    const pl::motor<double> e = pl::exp(b);
    CHECK(near(e.z * e.z + e.w * e.w, 1.0));
    CHECK(near(hom(pl::log(e)), hom(b), 10.0));
    // exp(log(Q)) is Q unitized, up to sign
    const pl::motor<double> Q{rnd.uniform(-3, 3), rnd.uniform(-3, 3), rnd.uniform(-1, 1), rnd.uniform(-1, 1)};
    const pl::motor<double> u = rga::unitize(Q), back = pl::exp(pl::log(Q));
    const double sign = (back.w * u.w + back.z * u.z) < 0 ? -1 : 1;
    CHECK(near4(comps(back), comps(pl::motor<double>(sign * u)), 10.0));
    // exp(2 log Q) = Q ⟇ Q
    CHECK(same_motion(pl::exp(pl::point<double>(2.0 * pl::log(Q))), pl::motor<double>(u * u), 100.0));
    // the generator of rotation(c, φ) is −(φ/2) ĉ, of translation(t) (ty/2) e1 − (tx/2) e2
    const vec2 c = rnd.vec(), t = rnd.vec();
    const double phi = rnd.uniform(-3.1, 3.1);
    CHECK(near(hom(pl::log(pl::motor<double>::rotation(make_point(c, rnd.weight()), phi))),
               {-phi / 2 * c[0], -phi / 2 * c[1], -phi / 2}, 10.0));
    CHECK(near(hom(pl::log(pl::motor<double>::translation(t[0], t[1]))), {t[1] / 2, -t[0] / 2, 0}, 10.0));
    CHECK(same_motion(pl::exp(pl::point<double>{t[1] / 2, -t[0] / 2, 0}), pl::motor<double>::translation(t[0], t[1])));
  }
  CHECK_THROWS_AS(pl::log(pl::motor<double>{1, 2, 0, 0}), rga::precondition_error);
}

TEST_CASE("planar: sqrt is half the motion", "[planar][sqrt]") {
  ref::random_source rnd(832);
  for (int i = 0; i < cases; ++i) {
    const vec2 c = rnd.vec(), t = rnd.vec(), p = rnd.vec();
    const double phi = rnd.uniform(-3.1, 3.1), s = rnd.weight();
    const pl::motor<double> R = pl::sqrt(pl::motor<double>(s * pl::motor<double>::rotation(make_point(c), phi)));
    CHECK(R.w >= 0);
    CHECK(near(R.z * R.z + R.w * R.w, 1.0));
    CHECK(near(position(pl::transform(R, make_point(p))), ref::rotate_about(p, c, phi / 2), 20.0));
    const pl::motor<double> T = pl::sqrt(pl::motor<double>::translation(t[0], t[1]));
    CHECK(near(position(pl::transform(T, make_point(p))), ref::add(p, ref::scale(0.5, t)), 20.0));
    // the square of the root is the motion
    const pl::motor<double> Q = rga::unitize(pl::motor<double>{rnd.uniform(-3, 3), rnd.uniform(-3, 3),
                                                               rnd.uniform(-1, 1), rnd.uniform(-1, 1)});
    const pl::motor<double> r = pl::sqrt(Q);
    CHECK(same_motion(pl::motor<double>(r * r), Q, 100.0));
  }
  CHECK_THROWS_AS(pl::sqrt(pl::motor<double>{}), rga::precondition_error);
}

TEST_CASE("planar: interpolation turns about the fixed point at constant speed", "[planar][interpolate]") {
  ref::random_source rnd(833);
  for (int i = 0; i < cases; ++i) {
    const auto Q1 = pl::motor<double>::translation(rnd.uniform(-5, 5), rnd.uniform(-5, 5)) *
                    pl::motor<double>::rotation(make_point(rnd.vec()), rnd.angle());
    const auto Q2 = pl::motor<double>::rotation(make_point(rnd.vec()), rnd.angle()) *
                    pl::motor<double>::translation(rnd.uniform(-5, 5), rnd.uniform(-5, 5));
    const vec2 p = rnd.vec();
    const double t = rnd.uniform(0, 1);
    CHECK(same_motion(pl::interpolate(Q1, Q2, 0.0), Q1));
    CHECK(same_motion(pl::interpolate(Q1, Q2, 1.0), Q2, 100.0));
    // the relative motion D = Q2 Q1⁻¹ as an elementary map: its fixed point and angle
    const ref::affine m1 = as_affine(pl::to_matrix(Q1)), m2 = as_affine(pl::to_matrix(Q2));
    const ref::affine m1i = as_affine(pl::to_inverse_matrix(Q1));
    const vec2 o = m2(m1i({0, 0})), ex = ref::sub(m2(m1i({1, 0})), o), ey = ref::sub(m2(m1i({0, 1})), o);
    const ref::affine d{{{{ex[0], ey[0], o[0]}, {ex[1], ey[1], o[1]}}}};
    const double psi = ref::rotation_angle(d);
    if (std::abs(psi) > 0.1 && std::abs(psi) < ref::pi - 0.01) {
      const vec2 center = ref::fixed_point(d);
      const vec2 expected = ref::rotate_about(m1(p), center, t * psi);
      CHECK(near(position(pl::transform(pl::interpolate(Q1, Q2, t), make_point(p))), expected, 100.0));
    }
    // between translations: linear
    const vec2 t1 = rnd.vec(), t2 = rnd.vec();
    const auto T = pl::interpolate(pl::motor<double>::translation(t1[0], t1[1]),
                                   pl::motor<double>::translation(t2[0], t2[1]), t);
    CHECK(near(position(pl::transform(T, make_point(p))), ref::add(p, ref::add(ref::scale(1 - t, t1), ref::scale(t, t2))),
               20.0));
    // the halfway point from the identity is the square root
    CHECK(same_motion(pl::interpolate(pl::motor<double>::identity(), Q2, 0.5), pl::sqrt(Q2)));
  }
}

TEST_CASE("planar: blend is unit, hits its endpoints and takes the shorter way", "[planar][interpolate]") {
  ref::random_source rnd(834);
  for (int i = 0; i < cases; ++i) {
    const auto Q1 = pl::motor<double>::rotation(make_point(rnd.vec()), rnd.angle());
    const auto Q2 = pl::motor<double>::rotation(make_point(rnd.vec()), rnd.angle());
    const pl::motor<double> b = pl::blend(Q1, Q2, rnd.uniform(0, 1));
    CHECK(near(b.z * b.z + b.w * b.w, 1.0));
    CHECK(same_motion(pl::blend(Q1, Q2, 0.0), Q1));
    CHECK(same_motion(pl::blend(Q1, Q2, 1.0), Q2));
    CHECK(same_motion(pl::blend(Q1, pl::motor<double>(-Q1), 0.5), Q1));
  }
}

TEST_CASE("planar: line_to_line carries one oriented line onto another", "[planar][motion]") {
  ref::random_source rnd(835);
  for (int i = 0; i < cases; ++i) {
    const vec3 k = rnd.line(), l = rnd.line();
    const double a = ref::oriented_angle(ref::normal(k), ref::normal(l));
    if (std::abs(a) > ref::pi - 0.05) continue;
    const pl::motor<double> Q = pl::line_to_line(make_line(k), make_line(l));
    const pl::line<double> moved = rga::unitize(pl::transform(Q, make_line(k)));
    CHECK(near(coeffs(moved), coeffs(pl::line<double>(rga::unitize(make_line(l)))), 10.0));
    if (std::abs(a) > 0.1) {
      const vec2 p = rnd.vec();
      CHECK(near(position(pl::transform(Q, make_point(p))), ref::rotate_about(p, ref::intersect(k, l), a), 20.0));
    }
  }
  // parallel lines of one orientation: a translation across
  const pl::motor<double> T = pl::line_to_line(pl::line<double>{0, 1, 0}, pl::line<double>{0, 2, -6});
  CHECK(near(position(pl::transform(T, pl::point<double>{5, 1})), {5, 4}));
  CHECK_THROWS_AS(pl::line_to_line(pl::line<double>{0, 1, 0}, pl::line<double>{0, -1, 3}), rga::precondition_error);
}

TEST_CASE("planar: constructors check their preconditions", "[planar][precondition]") {
  CHECK_THROWS_AS(pl::motor<double>::rotation(pl::point<double>{1, 0, 0}, 1.0), rga::precondition_error);
  CHECK_THROWS_AS(pl::flector<double>::reflection(pl::line<double>{0, 0, 1}), rga::precondition_error);
  CHECK_THROWS_AS(pl::flector<double>::transflection(pl::line<double>{0, 0, 2}, 1.0), rga::precondition_error);
  // a center of negative weight is the same point: the rotation keeps its sense
  CHECK(same_motion(pl::motor<double>::rotation(pl::point<double>{-2, -4, -2}, 0.7),
                    pl::motor<double>::rotation(pl::point<double>{1, 2}, 0.7)));
}

TEST_CASE("planar: named types print in Lengyel's notation", "[planar][print]") {
  std::ostringstream os;
  os << pl::point<int>{1, -2} << " | " << pl::line<int>{3, 0, -1} << " | " << pl::motor<int>::identity() << " | "
     << pl::flector<int>{0, 1, 0, -2};
  CHECK(os.str() == "e1 - 2 e2 + e3 | 3 e23 - e12 | e123 | -2 + e31");
}
