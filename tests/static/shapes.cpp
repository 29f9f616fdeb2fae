// Shapes, blade constants and small identities checked at compile time: if it builds, it passes.
// The expected blade lists and coefficients are written out by hand from API.md's basis order.
#include <rga/core.hpp>
#include <rga/rigid2/algebra.hpp>
#include <rga/rigid3/algebra.hpp>
#include <rga/rigid3/blades.hpp>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <type_traits>

namespace {

using rga::shape_t;

constexpr shape_t blades(std::initializer_list<std::size_t> indices) {
  shape_t s = 0;
  for (std::size_t i : indices) s |= shape_t{1} << i;
  return s;
}

// point e1 e2 e3 e4; line e41 e42 e43 e23 e31 e12; plane e423 e431 e412 e321;
// motor e41 e42 e43 e1234 e23 e31 e12 1
constexpr shape_t point_shape = blades({1, 2, 3, 4});
constexpr shape_t line_shape = blades({5, 6, 7, 8, 9, 10});
constexpr shape_t plane_shape = blades({11, 12, 13, 14});
constexpr shape_t motor_shape = blades({15, 5, 6, 7, 8, 9, 10, 0});

template <shape_t S, class T = double>
using mv = rga::basic_multivector<rga::rigid3, T, S>;
using point_t = mv<point_shape>;
using line_t = mv<line_shape>;
using plane_t = mv<plane_shape>;
using motor_t = mv<motor_shape>;

template <std::size_t N>
using indices = std::array<std::size_t, N>;

// --- product shapes --------------------------------------------------------------------------
static_assert(rga::product_shape<rga::ops::wedge, point_t, point_t> == line_shape);
static_assert(rga::blade_indices<decltype(rga::wedge(point_t{}, point_t{}))>() == indices<6>{5, 6, 7, 8, 9, 10});

static_assert(rga::product_shape<rga::ops::antiwedge, plane_t, plane_t> == line_shape);
static_assert(rga::shape_of<decltype(rga::antiwedge(plane_t{}, plane_t{}))> == line_shape);
static_assert(rga::blade_indices<decltype(rga::antiwedge(plane_t{}, plane_t{}))>() == indices<6>{5, 6, 7, 8, 9, 10});

// zero is a shape: two planes have no join
static_assert(rga::product_shape<rga::ops::wedge, plane_t, plane_t> == 0);
static_assert(rga::blade_indices<decltype(rga::wedge(plane_t{}, plane_t{}))>().empty());
static_assert(decltype(rga::wedge(plane_t{}, plane_t{}))::size == 0);

// two lines meet in a scalar only
static_assert(rga::product_shape<rga::ops::antiwedge, line_t, line_t> == blades({0}));
static_assert(rga::blade_indices<decltype(rga::antiwedge(line_t{}, line_t{}))>() == indices<1>{0});

// motors are closed under the antiproduct
static_assert(rga::product_shape<rga::ops::geometric_antiproduct, motor_t, motor_t> == motor_shape);
static_assert(rga::blade_indices<decltype(rga::geometric_antiproduct(motor_t{}, motor_t{}))>() ==
              indices<8>{0, 5, 6, 7, 8, 9, 10, 15});

// line ^ point is a plane; point ^ plane is antiscalar-only and plane v point scalar-only
static_assert(rga::product_shape<rga::ops::wedge, line_t, point_t> == plane_shape);
static_assert(rga::product_shape<rga::ops::wedge, point_t, plane_t> == blades({15}));
static_assert(rga::product_shape<rga::ops::antiwedge, plane_t, point_t> == blades({0}));
// the meet of a line and a plane is a point
static_assert(rga::product_shape<rga::ops::antiwedge, line_t, plane_t> == point_shape);

// the shape does not depend on the scalar type
static_assert(rga::product_shape<rga::ops::wedge, mv<point_shape, int>, mv<point_shape, float>> == line_shape);
static_assert(std::is_same_v<rga::scalar_of<decltype(rga::wedge(mv<point_shape, int>{}, mv<point_shape, float>{}))>,
                             float>);

// --- the join of two integer points ----------------------------------------------------------
// p = (1, 2, 3, 1), q = (4, 6, 3, 1): v = q.xyz - p.xyz = (3, 4, 0), m = p x q = (-12, 9, -2)
constexpr auto p = 1 * rga::e1 + 2 * rga::e2 + 3 * rga::e3 + 1 * rga::e4;
constexpr auto q = 4 * rga::e1 + 6 * rga::e2 + 3 * rga::e3 + 1 * rga::e4;
static_assert(rga::shape_of<decltype(p)> == point_shape);
constexpr auto pq = rga::to_dense(rga::wedge(p, q));
static_assert(pq == std::array<int, 16>{0, 0, 0, 0, 0, 3, 4, 0, -12, 9, -2, 0, 0, 0, 0, 0});
static_assert(rga::to_dense(rga::wedge(q, p)) == std::array<int, 16>{0, 0, 0, 0, 0, -3, -4, 0, 12, -9, 2, 0, 0, 0, 0, 0});
// the same through the operator
static_assert(rga::to_dense(p ^ q) == pq);
// p lies on its join with q: p ^ (p ^ q) is plane-shaped with every coefficient zero
static_assert(rga::blade_indices<decltype(rga::wedge(p, rga::wedge(p, q)))>() == indices<4>{11, 12, 13, 14});
static_assert(rga::to_dense(rga::wedge(p, rga::wedge(p, q))) == std::array<int, 16>{});

// --- De Morgan on two dense integer multivectors, in a constant expression --------------------
constexpr rga::multivector<int> a(std::array<int, 16>{1, -2, 3, 0, 4, -1, 2, 5, -3, 1, 0, 2, -4, 3, 1, -2});
constexpr rga::multivector<int> b(std::array<int, 16>{-1, 3, 0, 2, -2, 4, 1, -3, 2, 0, 5, -1, 1, 2, -2, 3});
static_assert(rga::to_dense(rga::right_complement(rga::antiwedge(a, b))) ==
              rga::to_dense(rga::wedge(rga::right_complement(a), rga::right_complement(b))));
static_assert(rga::to_dense(rga::left_complement(rga::antiwedge(a, b))) ==
              rga::to_dense(rga::wedge(rga::left_complement(a), rga::left_complement(b))));
static_assert(rga::to_dense(rga::right_complement(rga::geometric_antiproduct(a, b))) ==
              rga::to_dense(rga::geometric_product(rga::right_complement(a), rga::right_complement(b))));
static_assert(rga::to_dense(rga::left_complement(rga::right_complement(a))) == rga::to_dense(a));
// the library's own == agrees
static_assert(rga::right_complement(rga::antiwedge(a, b)) == rga::wedge(rga::right_complement(a), rga::right_complement(b)));
static_assert(!(a == b));

// --- blade constants --------------------------------------------------------------------------
constexpr auto s = 2.0 * rga::e41 + rga::e23;
static_assert(decltype(s)::size == 2);
static_assert(rga::blade_indices<decltype(s)>() == indices<2>{5, 8});
static_assert(std::is_same_v<rga::scalar_of<decltype(s)>, double>);
static_assert(rga::coefficient<5>(s) == 2.0 && rga::coefficient<8>(s) == 1.0);
static_assert(rga::to_dense(s) == std::array<double, 16>{0, 0, 0, 0, 0, 2.0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0, 0});
// the constants are int-valued, so they take the other operand's scalar type
static_assert(std::is_same_v<rga::scalar_of<decltype(rga::e1)>, int>);
static_assert(std::is_same_v<rga::scalar_of<decltype(rga::e1 ^ (2.5f * rga::e2))>, float>);
// e4 ^ e1 = e41 and e1 ^ e4 = -e41 (API.md: e41 means e4 ^ e1)
static_assert(rga::to_dense(rga::e4 ^ rga::e1) == rga::to_dense(rga::e41));
static_assert(rga::to_dense(rga::e1 ^ rga::e4) == rga::to_dense(-rga::e41));
static_assert(rga::blade_indices<decltype(rga::e4 ^ rga::e1)>() == indices<1>{5});
// e3 ^ e2 ^ e1 = e321, the horizon; e1 ^ e2 ^ e3 ^ e4 = e1234, the antiscalar
static_assert(rga::to_dense(rga::e3 ^ rga::e2 ^ rga::e1) == rga::to_dense(rga::e321));
static_assert(rga::to_dense(rga::e1 ^ rga::e2 ^ rga::e3 ^ rga::e4) == rga::to_dense(rga::e1234));
// the sum of a blade and its negation keeps its shape: zero is a shape, not a value
static_assert(rga::blade_indices<decltype(rga::e12 - rga::e12)>() == indices<1>{10});
static_assert(rga::to_dense(rga::e12 - rga::e12) == std::array<int, 16>{});

// --- things that are not valid expressions ----------------------------------------------------
// (a requires-expression outside a template must have dependent operands to be a check rather
// than a hard error, hence the small concepts)
template <class A, class B>
concept can_wedge = requires(const A& a, const B& b) { rga::wedge(a, b); };
template <class A, class B>
concept can_caret = requires(const A& a, const B& b) { a ^ b; };
template <class A, class B>
concept can_amp = requires(const A& a, const B& b) { a & b; };
template <class A, class B>
concept can_divide = requires(const A& a, const B& b) { a / b; };
template <class A>
concept can_complement = requires(const A& a) { rga::right_complement(a); };
using e1_t = std::remove_cvref_t<decltype(rga::e1)>;
using e2_t = std::remove_cvref_t<decltype(rga::e2)>;

// the positive cases, so the concepts are known to work
static_assert(can_wedge<e1_t, e2_t> && can_caret<e1_t, e2_t> && can_amp<e1_t, e2_t> && can_complement<e1_t>);
static_assert(can_divide<e1_t, double>);
// products and maps take rga values, not bare scalars
static_assert(!can_wedge<double, double>);
static_assert(!can_wedge<e1_t, double>);
static_assert(!can_complement<int>);
static_assert(!can_caret<e1_t, int>);
static_assert(!can_amp<int, e1_t>);
// dividing by a multivector is not defined
static_assert(!can_divide<e1_t, e2_t>);
static_assert(!can_divide<double, e2_t>);
// the concepts
static_assert(rga::value<decltype(rga::e1)>);
static_assert(!rga::value<double>);
static_assert(rga::scalar<double> && rga::scalar<int>);
static_assert(!rga::scalar<decltype(rga::e1)>);
static_assert(!rga::algebra_descriptor<int>);
static_assert(rga::algebra_descriptor<rga::rigid3> && rga::algebra_descriptor<rga::rigid2>);

// The result types registered by shape (RGA_RESULT_TYPE_SHAPE in rigid3/types.hpp and
// rigid2/types.hpp) hold the shape each type's description declares: a product of that shape
// returns the named type, for any scalar.
template <class Alg, template <class> class X>
constexpr bool registered_by_its_description =
    std::is_same_v<rga::result_type_t<Alg, float, rga::detail::described_shape<X<int>>>, X<float>> &&
    std::is_same_v<rga::result_type_t<Alg, long double, rga::shape_of<X<double>>>, X<long double>>;
static_assert(registered_by_its_description<rga::rigid3, rga::point>);
static_assert(registered_by_its_description<rga::rigid3, rga::line>);
static_assert(registered_by_its_description<rga::rigid3, rga::plane>);
static_assert(registered_by_its_description<rga::rigid3, rga::motor>);
static_assert(registered_by_its_description<rga::rigid3, rga::flector>);
static_assert(registered_by_its_description<rga::rigid3, rga::magnitude>);
static_assert(registered_by_its_description<rga::rigid2, rga::planar::point>);
static_assert(registered_by_its_description<rga::rigid2, rga::planar::line>);
static_assert(registered_by_its_description<rga::rigid2, rga::planar::motor>);
static_assert(registered_by_its_description<rga::rigid2, rga::planar::flector>);
static_assert(registered_by_its_description<rga::rigid2, rga::planar::magnitude>);
static_assert(rga::blade_shape(1, 2, 3, 4) == point_shape && rga::blade_shape() == 0);

}  // namespace
