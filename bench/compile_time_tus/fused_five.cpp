// Compile-time probe (bench/compile_time): a five-product kernel traced by rga::fuse, two motors
// composed and applied to a point (degree 6: 352 expanded terms, 396 nodes). eager_five.cpp
// computes the same products eagerly.
#include <rga/rga.hpp>

rga::point<double> fused_five(const rga::motor<double>& a, const rga::motor<double>& b, const rga::point<double>& p) {
  return rga::fuse([](auto A, auto B, auto u) { return A * B * u * ~B * ~A; })(a, b, p);
}
