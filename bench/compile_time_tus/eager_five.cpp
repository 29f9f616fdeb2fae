// Compile-time probe (bench/compile_time): the eager form of fused_five.cpp's kernel, one product
// at a time (the result is a flector).
#include <rga/rga.hpp>

rga::flector<double> eager_five(const rga::motor<double>& a, const rga::motor<double>& b, const rga::point<double>& p) {
  using rga::antireverse, rga::geometric_antiproduct;
  return geometric_antiproduct(geometric_antiproduct(geometric_antiproduct(geometric_antiproduct(a, b), p), antireverse(b)),
                               antireverse(a));
}
