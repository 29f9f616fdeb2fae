// rga/eigen.hpp against Eigen itself (an independent implementation of the same geometry): rga's
// transform of an Eigen vector by an Eigen quaternion or isometry against Eigen's q * v and
// iso * v, compositions against Eigen's products, sqrt and interpolate against slerp, inverse
// against Eigen's inverse, a meet against Eigen's line-plane intersection. Only built when Eigen
// is found (tests/CMakeLists.txt).
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/eigen.hpp>

#include <cmath>
#include <random>
#include <span>
#include <type_traits>
#include <vector>

namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

struct fixture {
  std::mt19937 gen{2026};
  std::uniform_real_distribution<double> d{-2, 2};
  Vector3d vector() { return {d(gen), d(gen), d(gen)}; }
  Quaterniond rotation() { return Quaterniond(AngleAxisd(3 * d(gen), vector().normalized())); }
  Isometry3d isometry() {
    Isometry3d iso = Isometry3d::Identity();
    iso.rotate(rotation());
    iso.pretranslate(vector());
    return iso;
  }
};

bool near(const Vector3d& a, const Vector3d& b, double tol = 1e-12) { return (a - b).norm() <= tol * (1 + b.norm()); }
// The same rotation: q or −q.
bool same_rotation(const Quaterniond& a, const Quaterniond& b, double tol = 1e-12) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm()) <= tol;
}
bool near(const Isometry3d& a, const Isometry3d& b, double tol = 1e-12) {
  return (a.matrix() - b.matrix()).norm() <= tol * (1 + b.matrix().norm());
}

}  // namespace

TEST_CASE("an Eigen quaternion moves an Eigen vector as Eigen's q * v", "[eigen]") {
  fixture f;
  for (int i = 0; i < 200; ++i) {
    const Quaterniond q = f.rotation();
    const Vector3d v = f.vector();
    const auto r = rga::transform(q, v);
    static_assert(std::is_same_v<decltype(r), const Vector3d>);
    CHECK(near(r, q * v));
  }
  // rga's own rotation constructor agrees with Eigen's AngleAxis: same axis, same sense.
  const Vector3d axis = Vector3d(1, 2, -2).normalized();
  const rga::motor<double> m = rga::motor<double>::rotation(rga::line<double>(axis.x(), axis.y(), axis.z(), 0, 0, 0), 0.7);
  const Vector3d v(0.3, -1, 2);
  CHECK(near(rga::transform(m, v), AngleAxisd(0.7, axis) * v));
  // And the conversion is the identity on the four numbers.
  const Quaterniond q(AngleAxisd(0.7, axis));
  CHECK(rga::to_dense(rga::to_rga(q)) == rga::to_dense(rga::motor<double>(q.x(), q.y(), q.z(), q.w(), 0, 0, 0, 0)));
  CHECK(std::abs(m.vw - q.w()) < 1e-15);
  CHECK(std::abs(m.vx - q.x()) < 1e-15);
}

TEST_CASE("quaternion compositions, sqrt, interpolate, inverse stay quaternions and agree with Eigen", "[eigen]") {
  fixture f;
  for (int i = 0; i < 100; ++i) {
    const Quaterniond a = f.rotation(), b = f.rotation();
    const auto ab = rga::geometric_antiproduct(a, b);  // b first, then a: Eigen's a * b
    static_assert(std::is_same_v<decltype(ab), const Quaterniond>);
    CHECK(same_rotation(ab, a * b));

    const auto half = rga::sqrt(a);
    static_assert(std::is_same_v<decltype(half), const Quaterniond>);
    CHECK(same_rotation(half, Quaterniond::Identity().slerp(0.5, a), 1e-12));

    const auto mid = rga::interpolate(a, b, 0.3);
    static_assert(std::is_same_v<decltype(mid), const Quaterniond>);
    CHECK(same_rotation(mid, a.slerp(0.3, b), 1e-10));

    const auto bl = rga::blend(a, b, 1.0);
    static_assert(std::is_same_v<decltype(bl), const Quaterniond>);
    CHECK(same_rotation(bl, b, 1e-12));

    const auto inv = rga::inverse(a);
    static_assert(std::is_same_v<decltype(inv), const Quaterniond>);
    CHECK(same_rotation(inv, a.inverse()));

    // With a translation the product is a motor, not a quaternion.
    const auto moved = rga::geometric_antiproduct(rga::motor<double>::translation(1, 2, 3), a);
    static_assert(std::is_same_v<decltype(moved), const rga::motor<double>>);
    const Vector3d v = f.vector();
    CHECK(near(rga::transform(moved, v), a * v + Vector3d(1, 2, 3)));
  }
}

TEST_CASE("an Eigen isometry is a motor: iso * v, products, inverse, sqrt", "[eigen]") {
  fixture f;
  for (int i = 0; i < 100; ++i) {
    const Isometry3d a = f.isometry(), b = f.isometry();
    const Vector3d v = f.vector();
    const auto r = rga::transform(a, v);
    static_assert(std::is_same_v<decltype(r), const Vector3d>);
    CHECK(near(r, a * v));

    const auto ab = rga::geometric_antiproduct(a, b);
    static_assert(std::is_same_v<decltype(ab), const Isometry3d>);
    CHECK(near(ab, a * b, 1e-12));

    const auto inv = rga::inverse(a);
    static_assert(std::is_same_v<decltype(inv), const Isometry3d>);
    CHECK(near(inv, a.inverse(), 1e-12));

    const auto half = rga::sqrt(a);
    static_assert(std::is_same_v<decltype(half), const Isometry3d>);
    CHECK(near(half * half, a, 1e-10));

    const auto mid = rga::interpolate(Isometry3d(Isometry3d::Identity()), a, 0.5);
    CHECK(near(mid, half, 1e-10));

    // Affine mode holding a rigid motion.
    const Eigen::Affine3d aff(a.matrix());
    CHECK(near(rga::transform(aff, v), a * v));
  }
}

TEST_CASE("an Eigen hyperplane is a plane, and a meet agrees with Eigen's intersection", "[eigen]") {
  fixture f;
  for (int i = 0; i < 100; ++i) {
    const Vector3d n = f.vector().normalized();
    const Eigen::Hyperplane<double, 3> h(n, f.d(f.gen));
    const Vector3d p0 = f.vector(), p1 = f.vector();
    const Eigen::ParametrizedLine<double, 3> line = Eigen::ParametrizedLine<double, 3>::Through(p0, p1);
    // The meet of the plane with the join of two Eigen points, written back into a Vector3d.
    const rga::point<double> m = rga::antiwedge(h, rga::wedge(p0, p1));
    const Vector3d x = rga::from_rga<Vector3d>(m);
    CHECK(near(x, line.intersectionPoint(h), 1e-9));
    // A moved plane is a hyperplane again, equal to Eigen's transformed one.
    const Isometry3d a = f.isometry();
    const auto g = rga::transform(a, h);
    static_assert(std::is_same_v<decltype(g), const Eigen::Hyperplane<double, 3>>);
    Eigen::Hyperplane<double, 3> e = h;
    e.transform(Eigen::Affine3d(a.matrix()), Eigen::Isometry);
    CHECK((g.coeffs() - e.coeffs()).norm() < 1e-12);
  }
}

TEST_CASE("the batch transform over a span of Eigen vectors", "[eigen]") {
  fixture f;
  const Isometry3d a = f.isometry();
  std::vector<Vector3d> in(200), out(200);
  for (auto& v : in) v = f.vector();
  rga::transform(rga::to_rga(a), std::span<const Vector3d>(in), std::span<Vector3d>(out));
  for (std::size_t i = 0; i < in.size(); ++i) CHECK(near(out[i], a * in[i]));
  // A direction cannot be written into a Vector3d.
  CHECK_THROWS_AS(rga::from_rga<Vector3d>(rga::point<double>(1, 0, 0, 0)), rga::precondition_error);
}
