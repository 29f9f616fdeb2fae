// Compile-fail test: the batch transform moves arrays by a motor or a flector; a line is neither
// (move by motor<T>::rotation(line, angle) instead), and the concept that rejects it is named in
// the message. With RGA_FAIL_GOOD the operator is the half turn about the line, a motor.
// expect: rigid_operator
#include <vector>

#include <rga/rga.hpp>

int main() {
  const rga::line<float> axis(0, 0, 1, 0, 0, 0);
  std::vector<rga::point<float>> in(4), out(4);
#if defined(RGA_FAIL_GOOD)
  rga::transform(rga::motor<float>::rotation(axis, 3.14159265f), in, out);
#else
  rga::transform(axis, in, out);
#endif
  return static_cast<int>(out[0].w);
}
