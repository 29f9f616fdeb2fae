// Compile-time probe (bench/compile_time): the eager forms of fused.cpp's sandwiches, X ⟇ u then
// (X ⟇ u) ⟇ ~X, one product at a time (the results are flectors and motors).
#include <rga/rga.hpp>

template <class U>
auto eager_sandwich(const rga::motor<double>& m, const U& u) {
  return rga::geometric_antiproduct(rga::geometric_antiproduct(m, u), rga::antireverse(m));
}
double use(const rga::motor<double>& m, const rga::point<double>& p, const rga::line<double>& l,
           const rga::plane<double>& g) {
  return rga::to_dense(eager_sandwich(m, p))[1] + rga::to_dense(eager_sandwich(m, l))[5] +
         rga::to_dense(eager_sandwich(m, g))[14];
}
