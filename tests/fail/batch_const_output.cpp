// Compile-fail test: a batch transform into a const vector cannot write its output; one line says
// so. With RGA_FAIL_GOOD the output vector is not const.
// expect: rga: batch transform\(X, in, out\): out must be writable
#include <vector>

#include <rga/rga.hpp>

int main() {
  using namespace rga;
  const motor<double> Q = motor<double>::translation(1, 2, 3);
  const std::vector<plane<double>> in(4, plane<double>{0, 0, 1, 0});
#if defined(RGA_FAIL_GOOD)
  std::vector<plane<double>> out(4);
#else
  const std::vector<plane<double>> out(4);
#endif
  transform(Q, in, out);
  return static_cast<int>(out[0].z);
}
