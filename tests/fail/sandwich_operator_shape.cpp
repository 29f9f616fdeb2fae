// Compile-fail test: sandwich_operator<Alg, T, SX, SU> reads the slots of an operator of shape
// SX; built from a value of another shape (here a flector, which has as many slots as a motor),
// it would read the wrong coefficients, so the constructor rejects it by name. With
// RGA_FAIL_GOOD it is built from a motor.
// expect: operator of another shape
#include <rga/rga.hpp>

int main() {
  using namespace rga;
  using op = sandwich_operator<rigid3, double, shape_of<motor<double>>, shape_of<point<double>>>;
#if defined(RGA_FAIL_GOOD)
  const op m(motor<double>::translation(1, 2, 3));
#else
  const op m(flector<double>::reflection(plane<double>{0, 0, 1, 0}));
#endif
  return static_cast<int>(m(point<double>{1, 2, 3}).x);
}
