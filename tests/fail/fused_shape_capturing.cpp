// Compile-fail test: fused_shape, like fuse, traces its lambda's body by default-constructing
// the lambda, so a capturing lambda is rejected with the same readable message (not an error
// from deep in the tracer). With RGA_FAIL_GOOD the lambda captures nothing.
// expect: needs a captureless lambda
#include <rga/rga.hpp>

int main() {
#if defined(RGA_FAIL_GOOD)
  auto join = [](auto a, auto b) { return a ^ b; };
#else
  const int k = 2;
  auto join = [k](auto a, auto b) { return (a ^ b) * k; };
#endif
  constexpr rga::shape_t s = rga::fused_shape<decltype(join), rga::point<double>, rga::point<double>>;
  static_assert(s == rga::shape_of<rga::line<double>>);
  return 0;
}
