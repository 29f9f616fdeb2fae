// A struct of x, y, z adapted with plain RGA_ADAPT would be a direction (w = 0), which
// translations leave where it is: refused, naming the two explicit ways.
// expect: RGA_ADAPT_POINT for a point with w = 1, or RGA_ADAPT_DIRECTION
#include <rga/rga.hpp>

struct Vec3 {
  double x, y, z;
};
#ifdef RGA_FAIL_GOOD
RGA_ADAPT_POINT(Vec3, rga::rigid3, (x, e1), (y, e2), (z, e3))
#else
RGA_ADAPT(Vec3, rga::rigid3, (x, e1), (y, e2), (z, e3))
#endif

int main() {
  const Vec3 v{1, 2, 3};
  const Vec3 moved = rga::transform(rga::motor<double>::translation(1, 0, 0), v);
  return static_cast<int>(moved.x);
}
