// A release build (NDEBUG, no RGA_THROW_ON_PRECONDITION) does not evaluate the unit check of the
// fast transforms (core/tolerance.hpp): the formula runs as it always did, at the same speed. The
// weight-6 motor of test_unit_operator.cpp gives what the formula gives for it (not the motion:
// that is why the checked builds refuse it).
#undef RGA_THROW_ON_PRECONDITION
#ifndef NDEBUG
#define NDEBUG
#endif
#include <catch2/catch.hpp>

#include <rga/rga.hpp>

TEST_CASE("release builds do not check the unit precondition at run time", "[unit]") {
  STATIC_REQUIRE(!rga::detail::runtime_unit_checks);
  const rga::line<double> k(3, 0, 0, 0, 0, 0), l(2, 0, 0, 0, 0, -2);
  const rga::motor<double> q = rga::motor_from_lines(l, k);  // weight 6
  const rga::point<double> p = rga::transform(q, rga::point<double>{0, 0, 0});
  // The talk's point formula p' = p + 2 (vw a + v×a − mw pw v), a = v×p + pw m, with v = 0:
  // p' = 2 vw m.
  CHECK(p.x == 2 * q.vw * q.mx);
  CHECK(p.y == 2 * q.vw * q.my);
  CHECK(p.z == 2 * q.vw * q.mz);
  CHECK(p.w == 1);
}
