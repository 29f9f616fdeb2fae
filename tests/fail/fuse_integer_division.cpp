// Compile-fail test: a fused kernel multiplies by 1 / s for a division in its body, which is 0
// in an integer kernel (the eager (a ^ b) / 2 truncates each quotient instead), so an integer
// kernel with a division is rejected with a message that says why. With RGA_FAIL_GOOD the
// arguments are double points.
// expect: division in a fused body
#include <rga/rga.hpp>

int main() {
#if defined(RGA_FAIL_GOOD)
  using T = double;
#else
  using T = int;
#endif
  constexpr auto half_join = rga::fuse([](auto a, auto b) { return (a ^ b) / 2; });
  const auto l = half_join(rga::point<T>{1, 2, 3, 1}, rga::point<T>{3, 0, 2, 1});
  return static_cast<int>(l.vx);
}
