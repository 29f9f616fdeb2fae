// Compile-fail test: euclidean divides by the weight, so an integer point (where 3/2 would
// truncate to 1) is refused with a message saying so; with RGA_FAIL_GOOD the same point as
// double gives (1.5, 2, 2.5).
// expect: rga::euclidean divides by the weight: an integer scalar would truncate
#include <rga/rga.hpp>

#if defined(RGA_FAIL_GOOD)
using S = double;
#else
using S = int;
#endif

int main() {
  constexpr auto e = rga::euclidean(rga::point<S>{3, 4, 5, 2});
  static_assert(e.w == 1);
  return static_cast<int>(e.x);
}
