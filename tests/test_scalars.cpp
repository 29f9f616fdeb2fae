// Scalars and conversions at run time (tests/static/scalars.cpp checks the types and the constant
// evaluation): a mixed float/double operation computes in double exactly what the widened operands
// give, and moves points as elementary geometry says; value_cast rounds as static_cast does; a
// scalar without sqrt (tests/support/minimal_scalar.hpp) takes roots at run time through rga's
// fallback, close to double's.
#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <support/minimal_scalar.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>

namespace {

template <class X, class Y>
bool bitwise_equal(const X& x, const Y& y) {
  const auto a = rga::to_dense(x);
  const auto b = rga::to_dense(y);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i])) return false;
  return true;
}

}  // namespace

TEST_CASE("mixed float and double operations compute in double on the widened operands", "[scalars]") {
  using namespace rga;
  std::mt19937 gen(15);
  std::uniform_real_distribution<float> uf(-2, 2);
  std::uniform_real_distribution<double> ud(-2, 2);
  for (int i = 0; i < 200; ++i) {
    const point<float> pf{uf(gen), uf(gen), uf(gen), uf(gen)};
    const point<double> pd{ud(gen), ud(gen), ud(gen), ud(gen)};
    const line<float> lf = pf ^ point<float>{uf(gen), uf(gen), uf(gen)};
    const line<double> ld = pd ^ point<double>{ud(gen), ud(gen), ud(gen)};
    const plane<double> gd = ld ^ point<double>{ud(gen), ud(gen), ud(gen)};
    const motor<float> Qf = motor<float>::screw(lf, uf(gen), uf(gen));
    const motor<double> Qd = motor<double>::screw(ld, ud(gen), ud(gen));
    const point<double> pw = pf;
    const line<double> lw = lf;
    const motor<double> Qw = Qf;
    CHECK(bitwise_equal(pf ^ pd, pw ^ pd));
    CHECK(bitwise_equal(gd & lf, gd & lw));
    CHECK(bitwise_equal(Qf * Qd, Qw * Qd));
    CHECK(bitwise_equal(transform(Qf, pd), transform(Qw, pd)));
    CHECK(bitwise_equal(transform(Qd, lf), transform(Qd, lw)));
    CHECK(bitwise_equal(sandwich(Qf, gd), sandwich(Qw, gd)));
    CHECK(bitwise_equal(distance(pf, ld), distance(pw, ld)));
    CHECK(bitwise_equal(interpolate(Qf, Qd, 0.3), interpolate(Qw, Qd, 0.3)));
    CHECK(bitwise_equal(blend(Qd, Qf, 0.7), blend(Qd, Qw, 0.7)));
    CHECK(bitwise_equal(line_to_line(lf, ld), line_to_line(lw, ld)));
  }
}

TEST_CASE("a float motor moves a double point as elementary geometry does", "[scalars]") {
  using namespace rga;
  // A quarter turn about the z axis (through the origin), then the translation by (1, 2, 3).
  const line<float> z_axis = point<float>{0, 0, 0} ^ point<float>{0, 0, 1};
  const motor<float> Q = motor<float>::translation(1, 2, 3) * motor<float>::rotation(z_axis, 1.5707963f);
  const point<double> p{0.3, -1.25, 2};
  const point<double> r = transform(Q, p);  // double: no narrowing, no cast
  // (x, y, z) -> (-y, x, z) + (1, 2, 3), to float's precision (the motor is float)
  CHECK(r.x / r.w == Approx(1.25 + 1).epsilon(1e-6));
  CHECK(r.y / r.w == Approx(0.3 + 2).epsilon(1e-6));
  CHECK(r.z / r.w == Approx(2 + 3).epsilon(1e-6));
}

TEST_CASE("mixed planar operations compute in double on the widened operands", "[scalars]") {
  namespace pl = rga::planar;
  const pl::point<float> pf{0.25f, -1.5f};
  const pl::point<double> pd{2.5, 0.125};
  const pl::motor<float> Qf = pl::motor<float>::translation(0.5f, -2);
  const pl::motor<double> Qd = pl::motor<double>::translation(1, 3);
  const pl::motor<double> Qw = Qf;
  CHECK(bitwise_equal(pf ^ pd, pl::point<double>(pf) ^ pd));
  CHECK(bitwise_equal(pl::transform(Qf, pd), pl::transform(Qw, pd)));
  CHECK(bitwise_equal(pl::interpolate(Qf, Qd, 0.25), pl::interpolate(Qw, Qd, 0.25)));
  const pl::point<double> moved = pl::transform(Qf, pd);
  CHECK(moved.x / moved.w == 3.0);
  CHECK(moved.y / moved.w == -1.875);
}

TEST_CASE("value_cast narrows each coefficient as static_cast does", "[scalars]") {
  using namespace rga;
  const line<double> l{0.1, 1.0 / 3, -2e-45, 1e39, 5, 6};
  const motor<float> m = value_cast<motor<float>>(l);
  CHECK(m.vx == static_cast<float>(0.1));
  CHECK(m.vy == static_cast<float>(1.0 / 3));
  CHECK(m.vz == static_cast<float>(-2e-45));
  CHECK(std::isinf(m.mx));  // 1e39 is beyond float's range
  CHECK(m.vw == 0.0f);
  CHECK(m.mw == 0.0f);
}

TEST_CASE("a scalar without sqrt takes roots at run time through the fallback", "[scalars]") {
  using namespace rga;
  using M = rga_test::minimal_scalar;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 100; ++i) {
    const std::array<double, 6> c{u(gen), u(gen), u(gen), u(gen), u(gen), u(gen)};
    const line<double> ld{c[0], c[1], c[2], c[3], c[4], c[5]};
    const line<M> lm{M::of(c[0]), M::of(c[1]), M::of(c[2]), M::of(c[3]), M::of(c[4]), M::of(c[5])};
    const line<M> um = unitize(lm);  // not a constant expression: run-time fallback
    const line<double> ud = unitize(ld);
    const auto a = to_dense(um);
    const auto b = to_dense(ud);
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k].get() == Approx(b[k]).epsilon(1e-14).margin(1e-300));
    const double dm = distance(point<M>{M::of(c[0]), M::of(c[1]), M::of(c[2])}, lm).value().get();
    const double dd = distance(point<double>{c[0], c[1], c[2]}, ld).value();
    CHECK(dm == Approx(dd).epsilon(1e-14));
  }
}
