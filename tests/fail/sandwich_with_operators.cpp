// Compile-fail test: Q * p * ~Q written with the operators has the point's blades and the four
// of a plane (they cancel only in exact arithmetic), so it does not convert to a point; the
// message spells the blades the value holds and those the point lacks, and points to sandwich
// and transform, which return the point's type. With RGA_FAIL_GOOD it is rga::sandwich(Q, p).
// expect: If the value is a sandwich Q \* u \* ~Q, write rga::sandwich\(Q, u\) or rga::transform\(Q, u\)
// expect: target_type_lacks_blades<'e', '4', '2', '3', ' ', 'e', '4', '3', '1', ' ', 'e', '4', '1', '2', ' ', 'e', '3', '2', '1'>
// expect: value_blades<'e', '1', ' ', 'e', '2', ' ', 'e', '3', ' ', 'e', '4', ' ', 'e', '4', '2', '3',
#include <rga/rga.hpp>

int main() {
  using namespace rga;
  const motor<double> Q = motor<double>::translation(1, 2, 3);
  const point<double> p{1, 2, 3};
#if defined(RGA_FAIL_GOOD)
  const point<double> r = sandwich(Q, p);
#else
  const point<double> r = Q * p * ~Q;
#endif
  return static_cast<int>(r.x);
}
