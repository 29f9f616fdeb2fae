// Own types, first class (issue 15, item 6): a struct of x, y, z adapted as a point of weight 1
// (RGA_ADAPT_POINT), an explicit direction (RGA_ADAPT_DIRECTION), nested members, a pose of
// quaternion + translation adapted by conversion functions (rga::adapt<U>), and the operations
// that take named types taking them: transform (fast path), exp, log, sqrt, interpolate, blend,
// inverse, constrain, the batch transform over spans. The references are elementary vector
// geometry in plain doubles (a rotation by a unit quaternion, v' = v + 2w (u×v) + 2u×(u×v), then
// a translation), written here without rga.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "support/counting.hpp"

// ---- user code -------------------------------------------------------------------------------
struct Vec3 {
  double x, y, z;
};
RGA_ADAPT_POINT(Vec3, rga::rigid3, (x, e1), (y, e2), (z, e3))

struct Vec2 {
  float x, y;
};
RGA_ADAPT_POINT(Vec2, rga::rigid2, (x, e1), (y, e2))

struct Mot2 {
  double x, y, z, w;
};
RGA_ADAPT(Mot2, rga::rigid2, (x, e1), (y, e2), (z, e3), (w, e123))

struct Dir3 {
  double x, y, z;
};
RGA_ADAPT_DIRECTION(Dir3, rga::rigid3, (x, e1), (y, e2), (z, e3))

// One member per blade, in an order that is not the basis order.
struct Vec4f {
  float w, x, y, z;
};
RGA_ADAPT(Vec4f, rga::rigid3, (w, e4), (x, e1), (y, e2), (z, e3))

// Nested members.
struct Position {
  double x, y, z;
};
struct Body {
  int id;
  struct {
    Position position;
  } pose;
};
RGA_ADAPT_POINT(Body, rga::rigid3, (pose.position.x, e1), (pose.position.y, e2), (pose.position.z, e3))

struct Homogeneous {
  struct {
    double x, y, z;
  } t;
  double w;
};
RGA_ADAPT(Homogeneous, rga::rigid3, (t.x, e1), (t.y, e2), (t.z, e3), (w, e4))

// A motor struct with its own member names (one member per blade).
struct Motor8 {
  double a, b, c, d, e, f, g, h;
};
RGA_ADAPT(Motor8, rga::rigid3, (a, e41), (b, e42), (c, e43), (d, e1234), (e, e23), (f, e31), (g, e12), (h, 1))

struct Line6 {
  double vx, vy, vz, mx, my, mz;
};
RGA_ADAPT(Line6, rga::rigid3, (vx, e41), (vy, e42), (vz, e43), (mx, e23), (my, e31), (mz, e12))

// Counting-scalar point (one member per blade) for the fast-path op count.
struct CountedPoint {
  rga_test::counted x, y, z, w;
};
RGA_ADAPT(CountedPoint, rga::rigid3, (x, e1), (y, e2), (z, e3), (w, e4))

// A pose stored as a unit quaternion (w, x, y, z: the rotation first) and a translation t.
struct QPose {
  double qw, qx, qy, qz;
  double tx, ty, tz;
};
// The rotation about the unit axis u by angle a is the quaternion (cos a/2, u sin a/2) and
// rga's motor u sin a/2 + e1234 cos a/2 (API.md): the same four numbers. The pose is the
// translation after the rotation, T ⟇ R.
template <>
struct rga::adapt<QPose> {
  static constexpr rga::motor<double> to_rga(const QPose& p) {
    const rga::motor<double> r(p.qx, p.qy, p.qz, p.qw, 0, 0, 0, 0);
    return rga::geometric_antiproduct(rga::motor<double>::translation(p.tx, p.ty, p.tz), r);
  }
  static constexpr QPose from_rga(const rga::motor<double>& q) {
    const auto m = rga::to_matrix(q);
    const double s = m[3][3];
    return {q.vw, q.vx, q.vy, q.vz, m[0][3] / s, m[1][3] / s, m[2][3] / s};
  }
};

namespace {

using rga::motor;
using rga::point;

// ---- plain-double references -----------------------------------------------------------------
struct v3 {
  double x, y, z;
};
v3 cross(v3 a, v3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
v3 apply(const QPose& p, v3 v) {
  const v3 u{p.qx, p.qy, p.qz};
  const v3 c = cross(u, v);
  const v3 cc = cross(u, c);
  return {v.x + 2 * (p.qw * c.x + cc.x) + p.tx, v.y + 2 * (p.qw * c.y + cc.y) + p.ty,
          v.z + 2 * (p.qw * c.z + cc.z) + p.tz};
}

QPose random_pose(std::mt19937& gen) {
  std::uniform_real_distribution<double> d(-2, 2);
  double w = d(gen), x = d(gen), y = d(gen), z = d(gen);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (w < 0) w = -w;
  return {w / n, x / n, y / n, z / n, d(gen), d(gen), d(gen)};
}

bool near(double a, double b, double tol = 1e-12) { return std::abs(a - b) <= tol * (1 + std::abs(b)); }
bool near(v3 a, v3 b, double tol = 1e-12) { return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol); }
bool near(const Vec3& a, v3 b, double tol = 1e-12) { return near(v3{a.x, a.y, a.z}, b, tol); }
// The same motion: Q or −Q.
bool same_motion(const QPose& a, const QPose& b, double tol = 1e-12) {
  const double s = a.qw * b.qw + a.qx * b.qx + a.qy * b.qy + a.qz * b.qz < 0 ? -1 : 1;
  return near(a.qw, s * b.qw, tol) && near(a.qx, s * b.qx, tol) && near(a.qy, s * b.qy, tol) &&
         near(a.qz, s * b.qz, tol) && near(a.tx, b.tx, tol) && near(a.ty, b.ty, tol) && near(a.tz, b.tz, tol);
}

}  // namespace

TEST_CASE("an x, y, z struct adapted with RGA_ADAPT_POINT is a point of weight 1", "[adapt]") {
  const Vec3 a{1, 2, 3};
  const point<double> p = rga::to_rga(a);
  CHECK(p == point<double>(1, 2, 3, 1));
  // A translation moves it (a direction would stay), and the result is a Vec3.
  const auto moved = rga::transform(motor<double>::translation(10, 20, 30), a);
  static_assert(std::is_same_v<decltype(moved), const Vec3>);
  CHECK(near(moved, {11, 22, 33}));
  // Writing a point back is Euclidean: coordinates divided by w.
  const Vec3 b = rga::from_rga<Vec3>(point<double>(2, 4, 6, 2));
  CHECK(near(b, {1, 2, 3}));
  const Vec3 c = rga::from_rga<Vec3>(point<double>(2, 4, 6, -2));
  CHECK(near(c, {-1, -2, -3}));
  CHECK_THROWS_AS(rga::from_rga<Vec3>(point<double>(1, 0, 0, 0)), rga::precondition_error);
  // Its join with another is a line, through both.
  const rga::line<double> l = rga::wedge(a, Vec3{4, 6, 3});
  CHECK(l == rga::line<double>(rga::wedge(point<double>(1, 2, 3), point<double>(4, 6, 3))));
  static_assert(std::is_same_v<rga::rga_type_t<Vec3>, point<double>>);
  // euclidean takes it too (its weight is 1, so it comes back unchanged, as a Vec3).
  const auto e = rga::euclidean(a);
  static_assert(std::is_same_v<decltype(e), const Vec3>);
  CHECK(near(e, {1, 2, 3}));
}

TEST_CASE("RGA_ADAPT_POINT in the plane: w = 1 on e3", "[adapt]") {
  const Vec2 a{1, 2};
  CHECK(rga::to_rga(a) == rga::planar::point<float>(1, 2, 1));
  const auto moved = rga::transform(rga::planar::motor<float>::translation(3, -1), a);
  static_assert(std::is_same_v<decltype(moved), const Vec2>);
  CHECK(moved.x == 4);
  CHECK(moved.y == 1);
  const Vec2 b = rga::from_rga<Vec2>(rga::planar::point<float>(3, 6, 3));
  CHECK(b.x == 1);
  CHECK(b.y == 2);

  // A planar motor of the user's: rga::sqrt and rga::interpolate find rigid2's by ADL.
  const rga::planar::motor<double> q = rga::planar::motor<double>::rotation(rga::planar::point<double>(1, 2), 1.1);
  const Mot2 m = rga::value_cast<Mot2>(q);
  const auto h = rga::sqrt(m);
  static_assert(std::is_same_v<decltype(h), const Mot2>);
  CHECK(rga::to_dense(h) == rga::to_dense(rga::planar::sqrt(q)));
  const auto t = rga::interpolate(m, Mot2{0, 0, 0, 1}, 0.25);
  static_assert(std::is_same_v<decltype(t), const Mot2>);
  CHECK(rga::to_dense(t) == rga::to_dense(rga::planar::interpolate(q, rga::planar::motor<double>::identity(), 0.25)));
}

TEST_CASE("a direction is explicit: RGA_ADAPT_DIRECTION, untouched by translations", "[adapt]") {
  const Dir3 d{0, 0, 1};
  const point<double> moved = rga::transform(motor<double>::translation(10, 20, 30), d);
  CHECK(moved == point<double>(0, 0, 1, 0));
  const point<double> turned = rga::transform(motor<double>::rotation(rga::line<double>(1, 0, 0, 0, 0, 0), M_PI / 2), d);
  CHECK(near(turned.y, -1.0));
}

TEST_CASE("nested members in the member list", "[adapt]") {
  const Body body{7, {{1, 2, 3}}};
  const point<double> p = rga::to_rga(body);
  CHECK(p == point<double>(1, 2, 3, 1));
  const Body moved = rga::transform(motor<double>::translation(1, 1, 1), body);
  CHECK(moved.pose.position.x == 2);
  CHECK(moved.pose.position.y == 3);
  CHECK(moved.pose.position.z == 4);
  CHECK(moved.id == 7);  // a member outside the list stays as it was
  // The same in a batch, and from_rga (a new Body: id value-initialized).
  std::vector<Body> bodies{{1, {{0, 0, 0}}}, {2, {{1, 0, 0}}}};
  rga::transform(motor<double>::translation(0, 0, 5), std::span<Body>(bodies), std::span<Body>(bodies));
  CHECK(bodies[1].id == 2);
  CHECK(bodies[1].pose.position.x == 1);
  CHECK(bodies[1].pose.position.z == 5);
  CHECK(rga::from_rga<Body>(point<double>(1, 1, 1)).id == 0);

  const Homogeneous h{{2, 4, 6}, 2};
  static_assert(rga::shape_of<Homogeneous> == rga::shape_of<point<double>>);
  CHECK(rga::to_dense(h)[4] == 2);
  std::string names;
  rga::for_each_component(h, [&](std::string_view n, std::string_view, double) { names += std::string(n) + " "; });
  CHECK(names == "t.x t.y t.z w ");
  const Homogeneous moved_h = rga::transform(motor<double>::translation(1, 0, 0), h);
  CHECK(moved_h.t.x == 4);  // (2 + 1·2, ...) with w = 2 kept
  CHECK(moved_h.w == 2);
  const Homogeneous back = rga::value_cast<Homogeneous>(point<double>(1, 2, 3, 4));
  CHECK(back.t.z == 3);
  CHECK(back.w == 4);
}

TEST_CASE("a quaternion + translation pose adapted by conversion functions moves points as the pose does", "[adapt]") {
  std::mt19937 gen(15);
  std::uniform_real_distribution<double> d(-3, 3);
  for (int i = 0; i < 200; ++i) {
    const QPose pose = random_pose(gen);
    const v3 v{d(gen), d(gen), d(gen)};
    // The pose as the operator, a Vec3 as the operand: the result is a Vec3.
    const Vec3 moved = rga::transform(pose, Vec3{v.x, v.y, v.z});
    CHECK(near(moved, apply(pose, v), 1e-12));
    // The round trip through the motor.
    CHECK(same_motion(rga::from_rga<QPose>(rga::to_rga(pose)), pose));
  }
}

TEST_CASE("sqrt, interpolate, blend, inverse, log and exp of a pose", "[adapt]") {
  std::mt19937 gen(20);
  std::uniform_real_distribution<double> d(-3, 3);
  const QPose identity{1, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 100; ++i) {
    const QPose pose = random_pose(gen);
    const v3 v{d(gen), d(gen), d(gen)};
    const Vec3 x{v.x, v.y, v.z};

    const auto half = rga::sqrt(pose);
    static_assert(std::is_same_v<decltype(half), const QPose>);
    // Half the motion twice is the motion.
    CHECK(near(rga::transform(half, rga::transform(half, x)), apply(pose, v), 1e-10));

    const auto mid = rga::interpolate(identity, pose, 0.5);
    static_assert(std::is_same_v<decltype(mid), const QPose>);
    CHECK(same_motion(mid, half, 1e-10));

    const auto b0 = rga::blend(pose, identity, 0.0);
    const auto b1 = rga::blend(identity, pose, 1.0);
    static_assert(std::is_same_v<decltype(b0), const QPose>);
    CHECK(same_motion(b0, pose, 1e-12));
    CHECK(same_motion(b1, pose, 1e-12));

    const auto inv = rga::inverse(pose);
    static_assert(std::is_same_v<decltype(inv), const QPose>);
    CHECK(near(rga::transform(inv, rga::transform(pose, x)), v, 1e-10));

    const auto constrained = rga::constrain(pose);
    static_assert(std::is_same_v<decltype(constrained), const QPose>);
    CHECK(same_motion(constrained, pose, 1e-12));

    // log gives a line (not a pose), exp a motor.
    const auto b = rga::log(pose);
    static_assert(std::is_same_v<decltype(b), const rga::line<double>>);
    const motor<double> q = rga::exp(b);
    CHECK(same_motion(rga::from_rga<QPose>(q), pose, 1e-10));

    // Composition with the named function: a pose again.
    const auto twice = rga::geometric_antiproduct(pose, pose);
    static_assert(std::is_same_v<decltype(twice), const QPose>);
    CHECK(near(rga::transform(twice, x), apply(pose, apply(pose, v)), 1e-10));
  }
}

TEST_CASE("named user types of a named type's shape: results in the user's type", "[adapt]") {
  const motor<double> q = rga::geometric_antiproduct(motor<double>::translation(1, -2, 0.5),
                                                     motor<double>::rotation(rga::line<double>(0.6, 0, 0.8, 0, 0, 0), 1.2));
  const Motor8 m = rga::value_cast<Motor8>(q);
  const Line6 l = rga::value_cast<Line6>(rga::log(q));

  const auto e = rga::exp(l);
  static_assert(std::is_same_v<decltype(e), const motor<double>>);
  CHECK(rga::to_dense(e) == rga::to_dense(rga::exp(rga::log(q))));
  const auto lg = rga::log(m);
  static_assert(std::is_same_v<decltype(lg), const rga::line<double>>);
  const auto s = rga::sqrt(m);
  static_assert(std::is_same_v<decltype(s), const Motor8>);
  CHECK(rga::to_dense(s) == rga::to_dense(rga::sqrt(q)));
  const auto it = rga::interpolate(m, Motor8{0, 0, 0, 1, 0, 0, 0, 0}, 0.3);
  static_assert(std::is_same_v<decltype(it), const Motor8>);
  CHECK(rga::to_dense(it) == rga::to_dense(rga::interpolate(q, motor<double>::identity(), 0.3)));
  const auto bl = rga::blend(m, Motor8{0, 0, 0, 1, 0, 0, 0, 0}, 0.3);
  static_assert(std::is_same_v<decltype(bl), const Motor8>);
  CHECK(rga::to_dense(bl) == rga::to_dense(rga::blend(q, motor<double>::identity(), 0.3)));
  const auto inv = rga::inverse(m);
  static_assert(std::is_same_v<decltype(inv), const Motor8>);
  CHECK(rga::to_dense(inv) == rga::to_dense(rga::inverse(q)));
  const auto moved = rga::transform(q, m);
  static_assert(std::is_same_v<decltype(moved), const Motor8>);
  CHECK(rga::to_dense(moved) == rga::to_dense(rga::transform(q, q)));

  // A Vec4f (members in another order than the basis) moved by a float motor: a Vec4f, equal to
  // the named type's result.
  const motor<float> qf = rga::value_cast<motor<float>>(q);
  const Vec4f a{1, 0.5f, -2, 3};
  const auto b = rga::transform(qf, a);
  static_assert(std::is_same_v<decltype(b), const Vec4f>);
  CHECK(rga::to_dense(b) == rga::to_dense(rga::transform(qf, point<float>(0.5f, -2, 3, 1))));
  // A double motor on a float Vec4f: a point<double> (no narrowing back into the floats).
  static_assert(std::is_same_v<decltype(rga::transform(q, a)), point<double>>);
  // The user motor as the operator.
  const auto c = rga::transform(m, point<double>(1, 2, 3));
  static_assert(std::is_same_v<decltype(c), const point<double>>);
  CHECK(rga::to_dense(c) == rga::to_dense(rga::transform(q, point<double>(1, 2, 3))));
}

TEST_CASE("transform of a motor on a one-member-per-blade point takes the point formula", "[adapt]") {
  using rga_test::counted;
  const motor<counted> q(0.1, 0.2, 0.3, 0.9, 0.4, -0.5, 0.6, -0.2);
  const CountedPoint p{1, 2, 3, 1};
  const point<counted> named(1, 2, 3, 1);
  rga_test::count_scope named_scope;
  const auto r_named = rga::transform(q, named);
  const rga_test::op_counts named_counts = named_scope.counts();
  rga_test::count_scope scope;
  const auto r = rga::transform(q, p);
  const rga_test::op_counts counts = scope.counts();
  static_assert(std::is_same_v<decltype(r), const CountedPoint>);
  CHECK(counts == rga_test::op_counts{25, 18, 0, 0});
  CHECK(counts == named_counts);
  CHECK(r.x.value == r_named.x.value);
  CHECK(r.w.value == r_named.w.value);
}

TEST_CASE("the batch transform over spans of user types", "[adapt]") {
  std::mt19937 gen(6);
  std::uniform_real_distribution<double> d(-3, 3);
  const QPose pose = random_pose(gen);
  const motor<double> q = rga::to_rga(pose);
  std::vector<Vec3> in(300), out(300);
  for (auto& v : in) v = {d(gen), d(gen), d(gen)};
  rga::transform(q, std::span<const Vec3>(in), std::span<Vec3>(out));
  for (std::size_t i = 0; i < in.size(); ++i) CHECK(near(out[i], apply(pose, {in[i].x, in[i].y, in[i].z}), 1e-12));
  // In place.
  std::vector<Vec3> same = in;
  rga::transform(q, std::span<Vec3>(same), std::span<Vec3>(same));
  for (std::size_t i = 0; i < in.size(); ++i) CHECK(near(same[i], {out[i].x, out[i].y, out[i].z}, 1e-15));
  // Sizes must match.
  CHECK_THROWS_AS(rga::transform(q, std::span<const Vec3>(in), std::span<Vec3>(out).first(299)), rga::precondition_error);

  // One member per blade, float.
  const motor<float> qf = rga::value_cast<motor<float>>(q);
  std::vector<Vec4f> a(37), b(37);
  for (auto& v : a) v = {1, float(d(gen)), float(d(gen)), float(d(gen))};
  rga::transform(qf, std::span<const Vec4f>(a), std::span<Vec4f>(b));
  for (std::size_t i = 0; i < a.size(); ++i) {
    const point<float> r = rga::transform(qf, point<float>(a[i].x, a[i].y, a[i].z, a[i].w));
    CHECK(near(v3{b[i].x, b[i].y, b[i].z}, {r.x, r.y, r.z}, 1e-5));
    CHECK(near(b[i].w, r.w, 1e-6));
  }
}
