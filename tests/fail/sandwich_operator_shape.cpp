// Compile-fail test: sandwich_operator<Alg, T, SX, SU> reads the slots of an operator of shape
// SX; built from a value of another shape (here a flector, which has as many slots as a motor),
// it would read the wrong coefficients, so the constructor rejects it by name. With
// RGA_FAIL_GOOD it is built from a motor. The message spells both shapes' blades (the type's
// template arguments are masks).
// expect: operator of another shape
// expect: expected_blades<'1', ' ', 'e', '4', '1', ' ', 'e', '4', '2', ' ', 'e', '4', '3', ' ', 'e', '2', '3', ' ', 'e', '3', '1', ' ', 'e', '1', '2', ' ', 'e', '1', '2', '3', '4'>
// expect: given_blades<'e', '1', ' ', 'e', '2', ' ', 'e', '3', ' ', 'e', '4', ' ', 'e', '4', '2', '3',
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
