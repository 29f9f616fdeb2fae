// Compile-time probe (bench/compile_time): the fused sandwich of a motor on a point, a line and a
// plane, traced by rga::fuse (rga::sandwich is fuse of X ⟇ u ⟇ ~X). eager.cpp computes the same
// products eagerly.
#include <rga/rga.hpp>

double use(const rga::motor<double>& m, const rga::point<double>& p, const rga::line<double>& l,
           const rga::plane<double>& g) {
  return rga::sandwich(m, p).x + rga::sandwich(m, l).vx + rga::sandwich(m, g).w;
}
