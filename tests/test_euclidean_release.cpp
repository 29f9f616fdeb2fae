// rga::euclidean's release-build answer to its precondition (ops/norm.hpp): without
// RGA_THROW_ON_PRECONDITION and with NDEBUG (the tests' Release build), w = 0 gives a point
// whose every coordinate is NaN, never a finite point (x / 0 alone would give 0 or ±Inf).
// With assertions on, the precondition asserts instead, and this test has nothing to check.
#include <catch2/catch.hpp>

#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <cmath>

TEST_CASE("euclidean of a point at infinity is NaN in a release build") {
#if defined(NDEBUG) && !defined(RGA_THROW_ON_PRECONDITION)
  const rga::point<double> e = rga::euclidean(rga::point<double>{1, 0, -2, 0});
  CHECK(std::isnan(e.x));
  CHECK(std::isnan(e.y));
  CHECK(std::isnan(e.z));
  CHECK(std::isnan(e.w));
  const rga::planar::point<float> f = rga::planar::euclidean(rga::planar::point<float>{0, 0, 0});
  CHECK(std::isnan(f.x));
  CHECK(std::isnan(f.y));
  CHECK(std::isnan(f.w));
  // A finite point is unaffected.
  CHECK(rga::euclidean(rga::point<double>{2, 4, 6, -2}) == rga::point<double>{-1, -2, -3, 1});
#else
  SUCCEED("assertions are on: the precondition asserts");
#endif
}
