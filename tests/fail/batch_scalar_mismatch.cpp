// Compile-fail test: float points moved by a double motor in a batch (the output is the caller's
// array, so the batch does not widen): one line says so and how to convert the motor. With
// RGA_FAIL_GOOD the motor is value_cast to float first.
// expect: rga: batch transform\(X, in, out\): the items' scalar type is not X's
#include <vector>

#include <rga/rga.hpp>

int main() {
  using namespace rga;
  const motor<double> Q = motor<double>::translation(1, 2, 3);
  std::vector<point<float>> in(4), out(4);
#if defined(RGA_FAIL_GOOD)
  transform(value_cast<motor<float>>(Q), in, out);
#else
  transform(Q, in, out);
#endif
  return static_cast<int>(out[0].x);
}
