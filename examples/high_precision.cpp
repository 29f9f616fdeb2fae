// The same computation in double and in 100-digit binary floating point
// (boost::multiprecision::cpp_bin_float_100), side by side: every rga type and function is a
// template on the scalar, and sqrt, sin, cos, atan2 of a Boost.Multiprecision number are found
// by ADL, so nothing changes but the T.
//
// The computation: turn a point about a skew axis by n = 1000 small screw motions of 1/1000 of
// a full turn each (and a small advance along the axis), composing the motors one by one as an
// animation would. After the n steps the motion is exactly one full turn plus n advances, so
// the point must be back where it started, shifted along the axis by the total advance. Then the
// log of the accumulated motor is taken back to the screw parameters.
//
// The example prints both results and the error of double against the 100-digit result, and
// checks that double lost no more than ~1e-11 and cpp_bin_float_100 no more than 1e-90.
#include <rga/rga.hpp>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <iomanip>
#include <iostream>

using big = boost::multiprecision::cpp_bin_float_100;

struct result {
  rga::point<double> start, end, expected;  // converted to double for printing
  double end_error;                         // |end - expected|, in the type's own precision
  double angle_error, displacement_error;   // screw_parameters of the product, against n steps
};

template <class T>
result run(int n) {
  using rga::line;
  using rga::motor;
  using rga::point;
  const T pi = boost::math::constants::pi<T>();
  const T step_angle = T(2) * pi / T(n);
  const T step_advance = T(1) / T(1000);  // 1 mm per step, if the units are metres

  // The axis: through (1, 2, 0) in the direction (1, 1, 1) (skew to every coordinate axis).
  const line<T> axis = point<T>{T(1), T(2), T(0)} ^ point<T>{T(1), T(1), T(1), T(0)};
  const motor<T> step = motor<T>::screw(axis, step_angle, step_advance);

  motor<T> q = motor<T>::identity();
  for (int i = 0; i < n; ++i) q = step * q;  // one more step after all the previous ones

  // Where the point goes, and where it should go: back to itself plus n advances along the unit
  // direction of the axis.
  const point<T> p{T(3), T(-1), T(2)};
  const point<T> moved = rga::euclidean(rga::transform(q, p));
  const T advance = T(n) * step_advance;
  const T inv_len = T(1) / sqrt(T(3));
  const point<T> expected{p.x + advance * inv_len, p.y + advance * inv_len, p.z + advance * inv_len};
  const T end_error = rga::distance(moved, expected).value();

  // log / screw_parameters of the product: a full turn is the identity motion, angle 0 (the
  // principal branch), and the displacement is the total advance.
  const auto sp = rga::screw_parameters(q);
  const T angle_error = abs(sp.angle);
  const T displacement_error = abs(abs(sp.displacement) - advance);

  const auto d = [](const point<T>& x) {
    return rga::point<double>{static_cast<double>(x.x), static_cast<double>(x.y), static_cast<double>(x.z),
                              static_cast<double>(x.w)};
  };
  return {d(p), d(moved), d(expected), static_cast<double>(end_error), static_cast<double>(angle_error),
          static_cast<double>(displacement_error)};
}

// A point as its position (x, y, z), read with euclidean: three numbers of 17 digits line up
// better as a tuple than as rga's 0.42 e1 + ... form.
std::ostream& operator<<(std::ostream& out, const rga::point<double>& p) {
  const rga::point<double> e = rga::euclidean(p);
  return out << '(' << e.x << ", " << e.y << ", " << e.z << ')';
}

int main() {
  constexpr int n = 1000;
  const result lo = run<double>(n);
  const result hi = run<big>(n);

  std::cout << std::setprecision(17);
  std::cout << n << " screw steps of 1/" << n << " turn and 1/1000 advance about the axis (1,2,0) + t(1,1,1)\n";
  std::cout << "expected end point     " << hi.expected << '\n';
  std::cout << "double                 " << lo.end << '\n';
  std::cout << "cpp_bin_float_100      " << hi.end << "  (rounded to double)\n\n";

  std::cout << std::setprecision(3);
  std::cout << "                         double      cpp_bin_float_100\n";
  std::cout << "end point error          " << std::setw(10) << lo.end_error << "  " << std::setw(10) << hi.end_error << '\n';
  std::cout << "angle of the product     " << std::setw(10) << lo.angle_error << "  " << std::setw(10) << hi.angle_error
            << "   (a full turn: 0)\n";
  std::cout << "displacement error       " << std::setw(10) << lo.displacement_error << "  " << std::setw(10)
            << hi.displacement_error << '\n';
  const double double_vs_big = rga::distance(lo.end, hi.end).value();
  std::cout << "double vs 100 digits     " << std::setw(10) << double_vs_big << "   (distance of the end points)\n";

  // double keeps about 1e-13 after 1000 compositions; 100 digits keep everything that a double
  // can show (its own error is far below 1e-90).
  const bool ok = lo.end_error < 1e-11 && hi.end_error < 1e-90 && hi.angle_error < 1e-90 &&
                  hi.displacement_error < 1e-90 && double_vs_big < 1e-11 && lo.angle_error < 1e-9;
  if (!ok) std::cout << "FAIL\n";
  return ok ? 0 : 1;
}
