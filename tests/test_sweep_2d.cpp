// The bad-input sweep over the public 2D functions (rga::planar; tests/support/sweep.hpp; the
// table is docs/reference.md's "What bad inputs get", printed with RGA_SWEEP_TABLE=1).
#define RGA_THROW_ON_PRECONDITION
#include "support/sweep.hpp"

#include <cstdlib>
#include <iostream>

#include <rga/planar.hpp>

namespace pl = rga::planar;
using sweep::expectations;
using sweep::ld;
using sweep::members;
using namespace sweep::presets;
using sweep::refuses;
using C = sweep::cls;

namespace {

const pl::point<ld> p1(1.5L, -2, 1), p2(-0.5L, 1, 1.25L), p3(2, 0.25L, 1), p4(0.5L, 3, 1);
const pl::line<ld> l1 = pl::wedge(p1, p2), l2 = pl::wedge(p3, p4);
const pl::motor<ld> q1 = pl::motor<ld>::rotation(p3, 1.1L);
const pl::motor<ld> q2(pl::geometric_antiproduct(pl::motor<ld>::rotation(p4, -0.6L), pl::motor<ld>::translation(0.3L, -0.2L)));
const pl::flector<ld> f1 = pl::flector<ld>::reflection(l1), f2 = pl::flector<ld>::transflection(l2, 0.4L);

template <template <class> class V>
auto value_arg(const V<ld>& a, const V<ld>& b, const V<ld>& simple, std::vector<bool> weight) {
  return sweep::make_arg(members(a), members(b), members(simple), std::move(weight), [](const auto& c) {
    using T = typename std::decay_t<decltype(c)>::value_type;
    if constexpr (std::is_same_v<V<T>, pl::point<T>> || std::is_same_v<V<T>, pl::line<T>>)
      return V<T>(c[0], c[1], c[2]);
    else
      return V<T>(c[0], c[1], c[2], c[3]);
  });
}
std::vector<ld> flat(const pl::matrix3<ld>& m) {
  std::vector<ld> r;
  for (const auto& row : m)
    for (ld x : row) r.push_back(x);
  return r;
}
std::vector<bool> corner() {
  std::vector<bool> w(9, false);
  w[8] = true;
  return w;
}

// simple values: the origin, the x axis (y = 0), the identity, the reflection in y = 0
const auto P = value_arg(p1, p2, pl::point<ld>(0, 0, 1), {false, false, true});
const auto L = value_arg(l1, l2, pl::line<ld>(0, 1, 0), {true, true, false});
const auto Q = value_arg(q1, q2, pl::motor<ld>::identity(), {false, false, true, true});
const auto F = value_arg(f1, f2, pl::flector<ld>(0, 1, 0, 0), {true, true, false, false});
const auto S = sweep::make_arg({1.1L}, {-0.6L}, {0.0L}, {false}, [](const auto& c) { return c[0]; });
const auto M = sweep::make_arg(flat(pl::to_matrix(q1)), std::vector<ld>{0.33L, 0.21L, 0, -1.87L, -1.19L, 0, 0, 0, 1},
                               flat(pl::to_matrix(pl::motor<ld>::identity())), corner(),
                               [](const auto& c) {
                                 using T = typename std::decay_t<decltype(c)>::value_type;
                                 pl::matrix3<T> m{};
                                 for (std::size_t i = 0; i < 9; ++i) m[i / 3][i % 3] = c[i];
                                 return m;
                               },
                               true);


}  // namespace

TEST_CASE("sweep: bad inputs through every public 2D function", "[sweep][2d]") {
  sweep::table t;
  t.row("planar wedge(p, q)", {poly()}, [](auto a, auto b) { return pl::wedge(a, b); }, P, P);
  t.row("planar antiwedge(l, k)", {poly()}, [](auto a, auto b) { return pl::antiwedge(a, b); }, L, L);
  t.row("planar geometric_antiproduct(Q, R)", {poly()}, [](auto a, auto b) { return pl::geometric_antiproduct(a, b); }, Q, Q);
  t.row("planar geometric_product(p, q)", {poly()}, [](auto a, auto b) { return pl::geometric_product(a, b); }, P, P);
  t.row("planar dot(l, k)", {poly()}, [](auto a, auto b) { return pl::dot(a, b); }, L, L);
  t.row("planar antidot(p, q)", {poly()}, [](auto a, auto b) { return pl::antidot(a, b); }, P, P);
  t.row("planar right_complement(p)", {at_any_scale()}, [](auto a) { return pl::right_complement(a); }, P);
  t.row("planar left_complement(l)", {at_any_scale()}, [](auto a) { return pl::left_complement(a); }, L);
  t.row("planar antireverse(Q)", {at_any_scale()}, [](auto a) { return pl::antireverse(a); }, Q);
  t.row("planar bulk(l)", {at_any_scale()}, [](auto a) { return pl::bulk(a); }, L);
  t.row("planar weight(F)", {at_any_scale()}, [](auto a) { return pl::weight(a); }, F);
  t.row("planar weight_dual(l)", {at_any_scale()}, [](auto a) { return pl::weight_dual(a); }, L);
  t.row("planar attitude(l)", {at_any_scale()}, [](auto a) { return pl::attitude(a); }, L);
  t.row("planar bulk_norm(p)", {at_any_scale()}, [](auto a) { return pl::bulk_norm(a); }, P);
  t.row("planar weight_norm(l)", {at_any_scale()}, [](auto a) { return pl::weight_norm(a); }, L);
  t.row("planar unitize(p)", {weighted("zero weight")}, [](auto a) { return pl::unitize(a); }, P);
  t.row("planar unitize(l)", {weighted("zero weight")}, [](auto a) { return pl::unitize(a); }, L);
  t.row("planar weight_contraction(l, k)", {poly()}, [](auto a, auto b) { return pl::weight_contraction(a, b); }, L, L);
  t.row("planar weight_expansion(p, l)", {poly()}, [](auto a, auto b) { return pl::weight_expansion(a, b); }, P, L);
  t.row("planar project(p, l)", {poly()}, [](auto a, auto b) { return pl::project(a, b); }, P, L);
  t.row("planar antiproject(l, p)", {poly()}, [](auto a, auto b) { return pl::antiproject(a, b); }, L, P);
  t.row("planar support(l)", {poly()}, [](auto a) { return pl::support(a); }, L);
  t.row("planar distance(p, q)", {measured()}, [](auto a, auto b) { return pl::distance(a, b); }, P, P);
  t.row("planar distance(p, l)", {measured()}, [](auto a, auto b) { return pl::distance(a, b); }, P, L);
  t.row("planar angle(l, k)", {measured()}, [](auto a, auto b) { return pl::angle(a, b); }, L, L);
  const expectations angle_arg = expectations().set({C::denormal, C::tiny}, {sweep::value}).set(C::huge, {sweep::finite});
  t.row("planar motor::rotation(center, angle)", {weighted("the center has zero weight"), angle_arg},
        [](auto c, auto s) { return pl::motor<decltype(s)>::rotation(c, s); }, P, S);
  t.row("planar motor::translation(x, y)", {at_any_scale()}, [](auto s) { return pl::motor<decltype(s)>::translation(s, -2 * s); }, S);
  t.row("planar flector::reflection(l)", {weighted("the mirror has zero weight")},
        [](auto l) { return pl::flector<rga::scalar_of<decltype(l)>>::reflection(l); }, L);
  t.row("planar flector::transflection(l, d)", {weighted("the mirror has zero weight"), at_any_scale()},
        [](auto l, auto d) { return pl::flector<decltype(d)>::transflection(l, d); }, L, S);
  t.row("planar motor_from_lines(l, k)", {poly()}, [](auto a, auto b) { return pl::motor_from_lines(a, b); }, L, L);
  t.row("planar motor_from_points(q, p)", {poly()}, [](auto a, auto b) { return pl::motor_from_points(a, b); }, P, P);
  t.row("planar line_to_line(k, l)",
        {expectations()
             .set({C::pzero, C::nzero, C::at_infinity}, refuses("zero weight"))
             .set({C::denormal, C::tiny, C::huge}, {sweep::invariant})
             .set(C::opposite, refuses("antiparallel"))},
        [](auto a, auto b) { return pl::line_to_line(a, b); }, L, L);
  t.row("planar sandwich(Q, p)", {poly()}, [](auto a, auto b) { return pl::sandwich(a, b); }, Q, P);
  t.row("planar transform(Q, p)", {unit_operator(), poly()}, [](auto a, auto b) { return pl::transform(a, b); }, Q, P);
  t.row("planar transform(F, l)", {unit_operator(), poly()}, [](auto a, auto b) { return pl::transform(a, b); }, F, L);
  t.row("planar inverse(Q)", {weighted("zero weight")}, [](auto a) { return pl::inverse(a); }, Q);
  t.row("planar exp(b)", {expectations().set({C::denormal, C::tiny}, {sweep::value}).set(C::huge, {sweep::finite})},
        [](auto b) { return pl::exp(b); }, P);
  t.row("planar log(Q)", {weighted("zero weight")}, [](auto a) { return pl::log(a); }, Q);
  t.row("planar sqrt(Q)", {weighted("zero weight")}, [](auto a) { return pl::sqrt(a); }, Q);
  t.row("planar interpolate(Q1, Q2, t)", {weighted("zero weight")},
        [](auto a, auto b) { return pl::interpolate(a, b, rga::scalar_of<decltype(a)>(0.3)); }, Q, Q);
  t.row("planar blend(Q1, Q2, t)", {weighted("zero weight").set(C::opposite, {sweep::value})},
        [](auto a, auto b) { return pl::blend(a, b, rga::scalar_of<decltype(a)>(0.3)); }, Q, Q);
  const expectations from_matrix = expectations()
                                       .set({C::pzero, C::nzero, C::at_infinity}, refuses("m[2][2] is zero"))
                                       .set({C::tiny, C::huge}, {sweep::invariant})
                                       .set(C::denormal, {sweep::any});
  t.row("planar to_matrix(Q)", {poly()}, [](auto a) { return pl::to_matrix(a); }, Q);
  t.row("planar to_inverse_matrix(F)", {poly()}, [](auto a) { return pl::to_inverse_matrix(a); }, F);
  t.row("planar motor_from_matrix(M)", {expectations(from_matrix).set(C::same, refuses("determinant <= 0"))},
        [](auto m) { return pl::motor_from_matrix(m); }, M);
  t.row("planar flector_from_matrix(M)", {expectations(from_matrix).set(C::same, refuses("determinant >= 0"))},
        [](auto m) {
          for (auto& row : m) row[0] = -row[0];  // an improper matrix
          return pl::flector_from_matrix(m);
        },
        M);
  t.row("planar exomorphism(M)", {poly()}, [](auto m) { return pl::exomorphism(m).matrix; }, M);

  if (std::getenv("RGA_SWEEP_TABLE") != nullptr) std::cout << t.markdown();
}
