// Compile-fail test: rga::euclidean of a line (not a point) must stop with one readable message
// saying that euclidean takes a point. With RGA_FAIL_GOOD the argument is the meet of the line
// with a plane, a point, and the same call compiles.
// expect: rga::euclidean takes a point
#include <rga/rga.hpp>

int main() {
  const rga::line<double> l{0, 0, 1, 0, 0, 0};
#if defined(RGA_FAIL_GOOD)
  const auto e = rga::euclidean(rga::plane<double>{0, 0, 1, -2} & l);
#else
  const auto e = rga::euclidean(l);
#endif
  return static_cast<int>(to_dense(e)[1]);
}
