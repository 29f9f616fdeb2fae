// Compile-time checks of the norms at extreme scales (core/scaling.hpp): in constant evaluation
// an overflowing square is a compile error, so these compile only if the scaled path is taken
// before anything is squared. Expected values by hand: (3, 4) scaled by 2^k has norm 5·2^k, a
// unitized value does not depend on its scale, (e, e, e, e) is the point (1, 1, 1).
#include <rga/ops/measure.hpp>
#include <rga/ops/norm.hpp>
#include <rga/planar.hpp>
#include <rga/rga.hpp>

namespace {

using rga::line;
using rga::point;

constexpr double p2(int k) {  // 2^k, exact
  double r = 1;
  for (; k > 0; --k) r *= 2;
  for (; k < 0; ++k) r /= 2;
  return r;
}

// Norms of (3, 4)·2^k over the whole range, denormals included.
static_assert(rga::detail::antiscalar_coefficient(rga::weight_norm(line<double>(3 * p2(1000), 4 * p2(1000), 0, 0, 0, 0))) ==
              5 * p2(1000));
static_assert(rga::detail::antiscalar_coefficient(rga::weight_norm(line<double>(3 * p2(-1070), 4 * p2(-1070), 0, 0, 0, 0))) ==
              5 * p2(-1070));
static_assert(rga::detail::scalar_coefficient(rga::bulk_norm(point<double>(0, 3 * p2(700), 4 * p2(700), 1))) == 5 * p2(700));
static_assert(rga::detail::scalar_coefficient(rga::bulk_norm(point<float>(3e30f, 4e30f, 0, 1))) > 4.99e30f);

// unitize: the same value at scale 2^±1000 as at scale 1.
constexpr line<double> u = rga::unitize(line<double>(3 * p2(-1000), 4 * p2(-1000), 0, 0, 0, 5 * p2(-1000)));
static_assert(u.vx == 0.6 && u.vy == 0.8 && u.mz == 1.0);
constexpr point<double> v = rga::unitize(point<double>(p2(1000), 2 * p2(1000), 0, 2 * p2(1000)));
static_assert(v.x == 0.5 && v.y == 1 && v.w == 1);
static_assert(rga::unitize(point<float>(1e-40f, 0, 0, 1e-40f)).w == 1.0f);  // a denormal weight

// distance of (e, e, e, e) from the origin: √3 (constexpr sqrt: within an ulp).
constexpr double d = rga::distance(point<double>(1e200, 1e200, 1e200, 1e200), point<double>(0, 0, 0, 1)).value();
static_assert(d > 1.732050807568876 && d < 1.732050807568878);
// angle of lines of weights 2^-900 and 2^900: the cosine of the unit lines, 0.6.
constexpr double c = rga::angle(line<double>(p2(-900), 0, 0, 0, 0, 0), line<double>(0.6 * p2(900), 0.8 * p2(900), 0, 0, 0, 0)).value();
static_assert(c > 0.6 - 1e-15 && c < 0.6 + 1e-15);

// A rotation about an axis of weight 2^-1000: the rotation about the unit axis.
constexpr rga::motor<double> r1 = rga::motor<double>::rotation(line<double>(0, 0, p2(-1000), 0, 0, 0), 1.0);
constexpr rga::motor<double> r0 = rga::motor<double>::rotation(line<double>(0, 0, 1, 0, 0, 0), 1.0);
static_assert(r1.vz == r0.vz && r1.vw == r0.vw);

// 2D: unitize of a line of weight 2^-1000.
static_assert(rga::unitize(rga::planar::line<double>(3 * p2(-1000), 4 * p2(-1000), 0)).x == 0.6);

}  // namespace
