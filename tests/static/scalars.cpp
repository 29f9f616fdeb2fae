// Scalars and conversions (docs/reference.md, "Scalars and conversions"), checked at compile time:
// - an operation mixing float and double values gives double (std::common_type), in 3D and 2D;
// - conversions between scalar types are implicit when they widen (float -> double, int ->
//   float, double -> a Multiprecision number) and otherwise need value_cast (the narrowing
//   ones fail to compile: tests/fail/narrowing_*.cpp);
// - a scalar with only int construction and + - * / == < (tests/support/minimal_scalar.hpp)
//   runs products, transforms and functions that take roots in constant evaluation, with the
//   same results as double.
#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <support/minimal_scalar.hpp>

#include <cstddef>
#include <type_traits>

namespace {

using rga::scalar_of;
template <class X>
constexpr bool is_double = std::is_same_v<scalar_of<X>, double>;
template <class X>
constexpr bool is_float = std::is_same_v<scalar_of<X>, float>;

// ---- mixing float and double: the common type ----------------------------------------------
namespace r3 {
using namespace rga;
constexpr point<float> pf{1, 2, 3};
constexpr point<double> pd{3, 1, 2};
constexpr line<float> lf = pf ^ point<float>{0, 0, 1};
constexpr line<double> ld = pd ^ point<double>{1, 0, 0};
constexpr plane<float> gf{0, 0, 1, -1};
constexpr plane<double> gd{1, 0, 0, -2};
constexpr motor<float> Qf = motor<float>::translation(1, 2, 3);
constexpr motor<double> Qd = motor<double>::translation(3, 2, 1);
constexpr flector<float> Ff = gf;
constexpr flector<double> Fd = gd;

static_assert(is_double<decltype(pf ^ pd)> && is_double<decltype(wedge(pd, pf))>);
static_assert(is_double<decltype(gf & ld)> && is_double<decltype(antiwedge(gd, lf))>);
static_assert(is_double<decltype(Qf * Qd)> && is_double<decltype(geometric_product(pf, pd))>);
static_assert(is_double<decltype(dot(pf, pd))> && is_double<decltype(antidot(lf, ld))>);
static_assert(is_double<decltype(pf + pd)> && is_double<decltype(pf - pd)>);
static_assert(is_double<decltype(2.0 * pf)> && is_double<decltype(pf * 2.0)> && is_double<decltype(pf / 2.0)>);
static_assert(is_float<decltype(2.0f * pf)> && is_double<decltype(2.0f * pd)>);
static_assert(is_double<decltype(transform(Qf, pd))> && is_double<decltype(transform(Qd, pf))>);
static_assert(is_double<decltype(transform(Qf, ld))> && is_double<decltype(transform(Ff, gd))>);
static_assert(is_double<decltype(transform(Fd, Qf))> && is_double<decltype(sandwich(Qf, pd))>);
static_assert(is_double<decltype(distance(pf, pd))> && is_double<decltype(distance(pf, ld))>);
static_assert(is_double<decltype(angle(gf, gd))> && is_double<decltype(angle(lf, ld))>);
static_assert(is_double<decltype(project(pf, ld))> && is_double<decltype(antiproject(lf, pd))>);
static_assert(is_double<decltype(central_project(pf, gd))> && is_double<decltype(bulk_contraction(lf, pd))>);
static_assert(is_double<decltype(weight_expansion(lf, pd))>);
static_assert(is_double<decltype(motor_from_planes(gf, gd))> && is_double<decltype(motor_from_lines(lf, ld))>);
static_assert(is_double<decltype(motor_from_points(pf, pd))>);
static_assert(is_double<decltype(interpolate(Qf, Qd, 0.5))> && is_double<decltype(blend(Qd, Qf, 0.5))>);
static_assert(is_double<decltype(line_to_line(lf, ld))>);
// A parameter (interpolate's t, an angle) takes the operators' type: float motors stay float.
static_assert(is_float<decltype(interpolate(Qf, Qf, 0.5))> && is_float<decltype(blend(Qf, Qf, 0.5))>);
static_assert(is_double<decltype(rga::eval(rga::lazy(pf) ^ pd))>);

// The values: the mixed operation computes in double what the widened operands give.
static_assert(transform(Qf, pd) == transform(motor<double>(Qf), pd));
static_assert(transform(Qf, pd) == point<double>{4, 3, 5});  // (3, 1, 2) moved by (1, 2, 3)
static_assert((pf ^ pd) == (point<double>(pf) ^ pd));
static_assert((gf & ld) == (plane<double>(gf) & ld));
}  // namespace r3

namespace r2 {
using namespace rga::planar;
constexpr point<float> pf{1, 2};
constexpr point<double> pd{3, 1};
constexpr motor<float> Qf = motor<float>::translation(1, 2);
constexpr motor<double> Qd = motor<double>::translation(3, 2);
static_assert(is_double<decltype(pf ^ pd)> && is_double<decltype((pf ^ pd) & (pd ^ point<float>{0, 1}))>);
static_assert(is_double<decltype(Qf * Qd)> && is_double<decltype(transform(Qf, pd))>);
static_assert(is_double<decltype(distance(pf, pd))> && is_double<decltype(motor_from_points(pf, pd))>);
static_assert(is_double<decltype(interpolate(Qf, Qd, 0.5))> && is_double<decltype(blend(Qd, Qf, 0.5))>);
static_assert(is_double<decltype(line_to_line(pf ^ pd, pd ^ point<float>{0, 1}))>);
static_assert(is_float<decltype(interpolate(Qf, Qf, 0.5))>);  // t = 0.5 (a double) deduces nothing now
static_assert(transform(Qf, pd) == point<double>{4, 3});
}  // namespace r2

// ---- which conversions are implicit ----------------------------------------------------------
using rga::detail::widening_scalar;
using mp50 = boost::multiprecision::cpp_bin_float_50;
static_assert(widening_scalar<float, double> && widening_scalar<double, long double>);
static_assert(!widening_scalar<double, float> && !widening_scalar<long double, double>);
static_assert(widening_scalar<int, double> && widening_scalar<int, float> && widening_scalar<int, long>);
static_assert(!widening_scalar<double, int> && !widening_scalar<float, int> && !widening_scalar<long, int>);
static_assert(widening_scalar<double, mp50> && widening_scalar<int, mp50> && !widening_scalar<mp50, double>);

namespace conversions {
using namespace rga;
constexpr point<double> widened = point<float>{0.1f, 2, 3};
static_assert(widened.x == double(0.1f));
constexpr point<double> o = origin;  // int constants become any floating-point type
constexpr plane<float> h = horizon;
static_assert(o.w == 1 && h.w == 1);
constexpr motor<double> m = line<float>{1, 0, 0, 0, 0, 0};  // a line is a motor, float -> double
static_assert(m.vx == 1 && m.mw == 0);
// value_cast narrows, coefficient by coefficient as static_cast does.
constexpr point<float> narrowed = value_cast<point<float>>(point<double>{0.1, 1e-50, 3});
static_assert(narrowed.x == static_cast<float>(0.1) && narrowed.y == 0.0f && narrowed.w == 1.0f);
constexpr motor<float> mf = value_cast<motor<float>>(line<double>{1, 2, 3, 4, 5, 6});
static_assert(mf.vz == 3.0f && mf.mz == 6.0f && mf.vw == 0.0f);
constexpr auto to_int = value_cast<point<int>>(point<double>{1.75, -2.5, 3});
static_assert(to_int.x == 1 && to_int.y == -2 && to_int.z == 3);
}  // namespace conversions

// ---- a scalar with only + - * / == < in constant evaluation -----------------------------------
namespace minimal {
using namespace rga;
using M = rga_test::minimal_scalar;

// Every coefficient of x (a value of M) equals the one of y (the same value in double): the same
// operations on the same doubles, so equal to the last bit.
template <class XM, class XD>
constexpr bool same(const XM& x, const XD& y) {
  static_assert(shape_of<XM> == shape_of<XD>);
  const auto a = to_dense(x);
  const auto b = to_dense(y);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].get() == b[i])) return false;
  return true;
}
constexpr M m(double v) { return M::of(v); }

constexpr point<M> p{m(1), m(2), m(3), m(1)}, q{m(0), m(1), m(0.5), m(1)}, r{m(2), m(0), m(1), m(2)};
constexpr point<double> pd{1, 2, 3, 1}, qd{0, 1, 0.5, 1}, rd{2, 0, 1, 2};
constexpr line<M> l = p ^ q;
constexpr line<double> ld = pd ^ qd;
constexpr plane<M> g = l ^ r;
constexpr plane<double> gd = ld ^ rd;
static_assert(same(l, ld) && same(g, gd));
static_assert(same(g & l, gd & ld) && same(antiwedge(g, ld ^ rd), gd & (ld ^ rd)));
static_assert(same(l * l, ld * ld) && same(geometric_product(p, q), geometric_product(pd, qd)));
static_assert(same(dot(p, q), dot(pd, qd)) && same(antidot(l, l), antidot(ld, ld)));
constexpr motor<M> Q = motor<M>::translation(m(1), m(-2), m(0.25));
constexpr motor<double> Qd = motor<double>::translation(1, -2, 0.25);
static_assert(same(transform(Q, p), transform(Qd, pd)) && same(transform(Q, l), transform(Qd, ld)));
static_assert(same(sandwich(Q, g), sandwich(Qd, gd)));
static_assert(same(project(p, l), project(pd, ld)) && same(support(l), support(ld)));
// The functions that take a root, through the constexpr fallback (M has no sqrt).
static_assert(same(unitize(l), unitize(ld)) && same(unitize(g), unitize(gd)));
static_assert(same(flector<M>::reflection(g), flector<double>::reflection(gd)));
static_assert(same(distance(p, r), distance(pd, rd)) && same(distance(r, l), distance(rd, ld)));
static_assert(same(bulk_norm(l), bulk_norm(ld)) && same(weight_norm(g), weight_norm(gd)));
static_assert(same(transform(flector<M>::reflection(g), p), transform(flector<double>::reflection(gd), pd)));
}  // namespace minimal

}  // namespace
