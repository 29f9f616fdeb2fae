// Compile-fail test: every function that only computes a value is [[nodiscard]], so a call whose
// result is dropped (a mistake: rga never changes its arguments) is a warning, an error here
// (-Werror). With RGA_FAIL_GOOD the results are used and the file compiles. One call per family
// of the public API; each expect line requires that call's diagnostic (g++ names the function
// in the message, clang quotes the source line).
// expect: nodiscard
// expect: wedge
// expect: antiwedge
// expect: geometric_antiproduct
// expect: unitize
// expect: euclidean
// expect: weight_norm
// expect: distance
// expect: closest_points
// expect: project
// expect: sandwich
// expect: transform
// expect: inverse
// expect: rotation
// expect: screw_parameters
// expect: interpolate
// expect: to_matrix
// expect: value_cast
// expect: motor_from_velocity
#include <rga/rga.hpp>

#if defined(RGA_FAIL_GOOD)
#define USE(x) sum += rga::to_dense(x)[0]
#else
#define USE(x) x
#endif

int main() {
  using namespace rga;
  double sum = 0;
  const point<double> p{1, 2, 3}, q{4, 6, 3};
  const line<double> l = wedge(p, q), k = wedge(p, point<double>{0, 0, 1});
  const plane<double> g{0, -1, 0, 4};
  const motor<double> Q = motor<double>::rotation(l, 0.5);
  USE(wedge(p, q));
  USE(antiwedge(g, l));
  USE(geometric_antiproduct(Q, Q));
  USE(unitize(l));
  USE(euclidean(antiwedge(g, l)));
  USE(weight_norm(l));
  USE(distance(p, l));
#if defined(RGA_FAIL_GOOD)
  USE(closest_points(k, l).on_k);
#else
  closest_points(k, l);
#endif
  USE(project(p, g));
  USE(sandwich(Q, p));
  USE(transform(Q, p));
  USE(inverse(Q));
  USE(motor<double>::rotation(k, 1.0));
#if defined(RGA_FAIL_GOOD)
  sum += screw_parameters(Q).angle;
  sum += to_matrix(Q)[0][0];
#else
  screw_parameters(Q);
  to_matrix(Q);
#endif
  USE(interpolate(Q, motor<double>::identity(), 0.5));
  USE(value_cast<point<float>>(p));
  USE(motor_from_velocity(velocity(0.0, 0.0, 1.0, 0.5, 0.0, 0.0), 1.0));
  return static_cast<int>(sum);
}
