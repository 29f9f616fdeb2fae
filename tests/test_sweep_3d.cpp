// The bad-input sweep over the public 3D functions (tests/support/sweep.hpp; the table of what
// each class gets is docs/reference.md's "What bad inputs get", printed by
// `test_sweep_3d "[print]" -s`).
#define RGA_THROW_ON_PRECONDITION
#include "support/sweep.hpp"

#include <iostream>
#include <span>

using namespace rga;
using sweep::expect;
using sweep::expectations;
using sweep::ld;
using sweep::members;
using namespace sweep::presets;
using sweep::refuses;
using C = sweep::cls;

namespace {

const point<ld> p1(1.5L, -2, 0.5L, 1), p2(-0.5L, 1, 2, 1.25L), p3(2, 0.25L, -1, 1), p4(0.5L, 0.5L, 3, 1);
const line<ld> l1 = wedge(p1, p2), l2 = wedge(p3, p4);
const plane<ld> g1 = wedge(l1, p3), g2 = wedge(wedge(p2, p3), p4);
const motor<ld> q1 = motor<ld>::screw(l1, 1.1L, 0.7L);
const motor<ld> q2(geometric_antiproduct(motor<ld>::rotation(l2, -0.6L), motor<ld>::translation(0.3L, -0.2L, 0.5L)));
const flector<ld> f1 = flector<ld>::reflection(g1), f2 = flector<ld>::reflection(g2);

std::vector<ld> rank1() {
  std::vector<ld> m(16, 0);
  const ld u[3] = {0.3L, -1.7L, 2.9L}, v[3] = {1.1L, 0.7L, -0.45L};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[std::size_t(4 * i + j)] = u[i] * v[j];
  m[15] = 1;
  return m;
}
std::vector<ld> flat(const matrix4<ld>& m) {
  std::vector<ld> r;
  for (const auto& row : m)
    for (ld x : row) r.push_back(x);
  return r;
}

template <template <class> class V>
auto value_arg(const V<ld>& a, const V<ld>& b, const V<ld>& simple, std::vector<bool> weight) {
  return sweep::make_arg(members(a), members(b), members(simple), std::move(weight), [](const auto& c) {
    using T = typename std::decay_t<decltype(c)>::value_type;
    if constexpr (std::is_same_v<V<T>, point<T>> || std::is_same_v<V<T>, plane<T>>)
      return V<T>(c[0], c[1], c[2], c[3]);
    else if constexpr (std::is_same_v<V<T>, line<T>>)
      return V<T>(c[0], c[1], c[2], c[3], c[4], c[5]);
    else
      return V<T>(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
  });
}

// simple values: the origin, the z axis, the xy plane, the identity, the reflection in z = 0
const auto P = value_arg(p1, p2, point<ld>(0, 0, 0, 1), {false, false, false, true});
const auto L = value_arg(l1, l2, line<ld>(0, 0, 1, 0, 0, 0), {true, true, true, false, false, false});
// A second line for rows whose two lines must differ: the distance of a line from itself is 0 / 0
// at extreme scales, in every precision.
const auto L2 = value_arg(l2, l1, line<ld>(0, 0, 1, 0, 0, 0), {true, true, true, false, false, false});
const auto G = value_arg(g1, g2, plane<ld>(0, 0, 1, 0), {true, true, true, false});
const auto Q = value_arg(q1, q2, motor<ld>::identity(), {true, true, true, true, false, false, false, false});
const auto F = value_arg(f1, f2, flector<ld>(0, 0, 0, 0, 0, 0, 1, 0), {false, false, false, true, true, true, true, false});
const auto S = sweep::make_arg({1.1L}, {-0.6L}, {0.0L}, {false}, [](const auto& c) { return c[0]; });
std::vector<bool> corner() {
  std::vector<bool> w(16, false);
  w[15] = true;
  return w;
}
const auto M = sweep::make_arg(
    flat(to_matrix(q1)), rank1(), flat(to_matrix(motor<ld>::identity())), corner(),
    [](const auto& c) {
      using T = typename std::decay_t<decltype(c)>::value_type;
      matrix4<T> m{};
      for (std::size_t i = 0; i < 16; ++i) m[i / 4][i % 4] = c[i];
      return m;
    },
    true);

const char* const zero_weight = "zero weight";

}  // namespace

TEST_CASE("sweep: bad inputs through every public 3D function", "[sweep][3d]") {
  sweep::table t;
  const auto w2 = [](auto a, auto b) { return wedge(a, b); };
  const auto aw = [](auto a, auto b) { return antiwedge(a, b); };
  // products
  t.row("wedge(p, q)", {poly()}, w2, P, P);
  t.row("wedge(l, p)", {poly()}, w2, L, P);
  t.row("antiwedge(g, h)", {poly()}, aw, G, G);
  t.row("antiwedge(l, g)", {poly()}, aw, L, G);
  t.row("antiwedge(l, k)", {poly()}, aw, L, L);
  t.row("geometric_product(l, k)", {poly()}, [](auto a, auto b) { return geometric_product(a, b); }, L, L);
  t.row("geometric_antiproduct(Q, R)", {poly()}, [](auto a, auto b) { return geometric_antiproduct(a, b); }, Q, Q);
  t.row("geometric_antiproduct(F, Q)", {poly()}, [](auto a, auto b) { return geometric_antiproduct(a, b); }, F, Q);
  t.row("dot(p, q)", {poly()}, [](auto a, auto b) { return dot(a, b); }, P, P);
  t.row("antidot(l, k)", {poly()}, [](auto a, auto b) { return antidot(a, b); }, L, L);
  // unary maps
  t.row("right_complement(p)", {at_any_scale()}, [](auto a) { return right_complement(a); }, P);
  t.row("left_complement(l)", {at_any_scale()}, [](auto a) { return left_complement(a); }, L);
  t.row("reverse(Q)", {at_any_scale()}, [](auto a) { return reverse(a); }, Q);
  t.row("antireverse(F)", {at_any_scale()}, [](auto a) { return antireverse(a); }, F);
  t.row("bulk(l)", {at_any_scale()}, [](auto a) { return bulk(a); }, L);
  t.row("weight(g)", {at_any_scale()}, [](auto a) { return weight(a); }, G);
  t.row("bulk_dual(g)", {at_any_scale()}, [](auto a) { return bulk_dual(a); }, G);
  t.row("weight_dual(l)", {at_any_scale()}, [](auto a) { return weight_dual(a); }, L);
  t.row("left_bulk_dual(p)", {at_any_scale()}, [](auto a) { return left_bulk_dual(a); }, P);
  t.row("left_weight_dual(Q)", {at_any_scale()}, [](auto a) { return left_weight_dual(a); }, Q);
  t.row("attitude(l)", {at_any_scale()}, [](auto a) { return attitude(a); }, L);
  t.row("attitude(g)", {at_any_scale()}, [](auto a) { return attitude(a); }, G);
  // norms
  t.row("bulk_norm(l)", {at_any_scale()}, [](auto a) { return bulk_norm(a); }, L);
  t.row("weight_norm(g)", {at_any_scale()}, [](auto a) { return weight_norm(a); }, G);
  t.row("geometric_norm(p)", {at_any_scale()}, [](auto a) { return geometric_norm(a); }, P);
  t.row("bulk_norm_squared(Q)", {poly()}, [](auto a) { return bulk_norm_squared(a); }, Q);
  t.row("weight_norm_squared(l)", {poly()}, [](auto a) { return weight_norm_squared(a); }, L);
  t.row("unitize(p)", {weighted(zero_weight)}, [](auto a) { return unitize(a); }, P);
  t.row("unitize(l)", {weighted(zero_weight)}, [](auto a) { return unitize(a); }, L);
  t.row("unitize(g)", {weighted(zero_weight)}, [](auto a) { return unitize(a); }, G);
  t.row("unitize(Q)", {weighted(zero_weight)}, [](auto a) { return unitize(a); }, Q);
  // interior products, projections
  t.row("bulk_contraction(l, k)", {poly()}, [](auto a, auto b) { return bulk_contraction(a, b); }, L, L);
  t.row("weight_contraction(g, h)", {poly()}, [](auto a, auto b) { return weight_contraction(a, b); }, G, G);
  t.row("bulk_expansion(p, g)", {poly()}, [](auto a, auto b) { return bulk_expansion(a, b); }, P, G);
  t.row("weight_expansion(p, l)", {poly()}, [](auto a, auto b) { return weight_expansion(a, b); }, P, L);
  t.row("project(p, l)", {poly()}, [](auto a, auto b) { return project(a, b); }, P, L);
  t.row("project(l, g)", {poly()}, [](auto a, auto b) { return project(a, b); }, L, G);
  t.row("antiproject(l, p)", {poly()}, [](auto a, auto b) { return antiproject(a, b); }, L, P);
  t.row("central_project(p, g)", {poly()}, [](auto a, auto b) { return central_project(a, b); }, P, G);
  t.row("central_antiproject(l, p)", {poly()}, [](auto a, auto b) { return central_antiproject(a, b); }, L, P);
  t.row("support(l)", {poly()}, [](auto a) { return support(a); }, L);
  t.row("antisupport(p)", {poly()}, [](auto a) { return antisupport(a); }, P);
  // measures (magnitudes: their two components)
  t.row("distance(p, q)", {measured()}, [](auto a, auto b) { return distance(a, b); }, P, P);
  t.row("distance(p, l)", {measured()}, [](auto a, auto b) { return distance(a, b); }, P, L);
  t.row("distance(l, k)", {measured()}, [](auto a, auto b) { return distance(a, b); }, L, L2);
  t.row("distance(p, g)", {measured()}, [](auto a, auto b) { return distance(a, b); }, P, G);
  t.row("angle(g, h)", {measured()}, [](auto a, auto b) { return angle(a, b); }, G, G);
  t.row("angle(l, k)", {measured()}, [](auto a, auto b) { return angle(a, b); }, L, L);
  // motions
  const char* axis_zero = "the axis has zero weight";
  const expectations angle_arg = expectations().set({C::denormal, C::tiny}, {sweep::value}).set(C::huge, {sweep::finite});
  t.row("motor::rotation(axis, angle)", {weighted(axis_zero), angle_arg},
        [](auto a, auto s) { return motor<decltype(s)>::rotation(a, s); }, L, S);
  t.row("motor::translation(x, y, z)", {at_any_scale()}, [](auto s) { return motor<decltype(s)>::translation(s, 2 * s, -s); }, S);
  t.row("motor::screw(axis, angle, d)", {weighted(axis_zero), angle_arg},
        [](auto a, auto s) { return motor<decltype(s)>::screw(a, s, decltype(s)(0.7)); }, L, S);
  t.row("motor_from_planes(h, g)", {poly()}, [](auto a, auto b) { return motor_from_planes(a, b); }, G, G);
  t.row("motor_from_lines(l, k)", {poly()}, [](auto a, auto b) { return motor_from_lines(a, b); }, L, L);
  t.row("motor_from_points(q, p)", {poly()}, [](auto a, auto b) { return motor_from_points(a, b); }, P, P);
  const char* plane_zero = "the plane has zero weight";
  t.row("flector::reflection(g)", {weighted(plane_zero)}, [](auto g) { return flector<scalar_of<decltype(g)>>::reflection(g); }, G);
  t.row("flector::transflection(g, x, y, z)", {weighted(plane_zero)},
        [](auto g) { using T = scalar_of<decltype(g)>; return flector<T>::transflection(g, T(0), T(0), T(0.5)); }, G);
  t.row("flector::rotoreflection(axis, angle, g)", {weighted("zero weight")},
        [](auto l) { using T = scalar_of<decltype(l)>; return flector<T>::rotoreflection(l, T(0.8), plane<T>(T(l.vx), T(l.vy), T(l.vz), T(0))); }, L);
  t.row("flector::inversion(p)", {weighted("the point has zero weight")},
        [](auto p) { return flector<scalar_of<decltype(p)>>::inversion(p); }, P);
  t.row("sandwich(Q, p)", {poly()}, [](auto a, auto b) { return sandwich(a, b); }, Q, P);
  t.row("sandwich(F, l)", {poly()}, [](auto a, auto b) { return sandwich(a, b); }, F, L);
  t.row("transform(Q, p)", {unit_operator(), poly()}, [](auto a, auto b) { return transform(a, b); }, Q, P);
  t.row("transform(Q, l)", {unit_operator(), poly()}, [](auto a, auto b) { return transform(a, b); }, Q, L);
  t.row("transform(F, g)", {unit_operator(), poly()}, [](auto a, auto b) { return transform(a, b); }, F, G);
  t.row("transform(Q, span of points)", {unit_operator(), poly()},
        [](auto q, auto p) {
          using U = decltype(p);
          std::vector<U> in(7, p), out(7);
          transform(q, std::span<const U>(in), std::span<U>(out));
          return out;
        },
        Q, P);
  t.row("transform(F, line_columns)", {unit_operator(), poly()},
        [](auto f, auto l) {
          using T = scalar_of<decltype(l)>;
          std::vector<std::vector<T>> in(6, std::vector<T>(5)), out(6, std::vector<T>(5));
          const T c[6] = {l.vx, l.vy, l.vz, l.mx, l.my, l.mz};
          for (int k = 0; k < 6; ++k) std::fill(in[k].begin(), in[k].end(), c[k]);
          transform(f, line_columns<const T>{in[0], in[1], in[2], in[3], in[4], in[5]},
                    line_columns<T>{out[0], out[1], out[2], out[3], out[4], out[5]});
          return out;
        },
        F, L);
  t.row("inverse(Q)", {weighted("zero weight")}, [](auto a) { return inverse(a); }, Q);
  t.row("inverse(F)", {weighted("zero weight")}, [](auto a) { return inverse(a); }, F);
  t.row("constrain(Q)", {weighted("zero weight")}, [](auto a) { return constrain(a); }, Q);
  t.row("constrain(F)", {weighted("zero weight")}, [](auto a) { return constrain(a); }, F);
  // screws: exp, screw_parameters and line_to_line at every scale; a huge exp is an angle known
  // to no digit (finite only)
  t.row("exp(B)", {expectations().set({C::denormal, C::tiny}, {sweep::value}).set(C::huge, {sweep::finite})},
        [](auto b) { return exp(b); }, L);
  const char* motor_zero = "the motor has zero weight";
  t.row("log(Q)", {weighted(motor_zero)}, [](auto a) { return log(a); }, Q);
  t.row("screw_parameters(Q)", {weighted(motor_zero)}, [](auto a) { return screw_parameters(a); }, Q);
  t.row("sqrt(Q)", {weighted(motor_zero)}, [](auto a) { return sqrt(a); }, Q);
  t.row("interpolate(Q1, Q2, t)", {weighted(motor_zero)},
        [](auto a, auto b) { return interpolate(a, b, scalar_of<decltype(a)>(0.3)); }, Q, Q);
  t.row("blend(Q1, Q2, t)", {weighted(motor_zero).set(C::opposite, {sweep::value})},
        [](auto a, auto b) { return blend(a, b, scalar_of<decltype(a)>(0.3)); }, Q, Q);
  t.row("line_to_line(k, l)",
        {expectations()
             .set({C::pzero, C::nzero, C::at_infinity}, refuses("a line has zero weight"))
             .set({C::denormal, C::tiny, C::huge}, {sweep::invariant})
             .set(C::opposite, refuses("opposite directions"))},
        [](auto a, auto b) { return line_to_line(a, b); }, L, L);
  // matrices: at infinity = m[3][3] zero, same = a rank-1 3×3 part, opposite = −M (the same motion)
  const expectations from_matrix = expectations()
                                       .set({C::pzero, C::nzero, C::at_infinity}, refuses("m[3][3] is zero"))
                                       .set({C::tiny, C::huge}, {sweep::invariant})
                                       .set(C::denormal, {sweep::any});
  t.row("to_matrix(Q)", {poly()}, [](auto a) { return to_matrix(a); }, Q);
  t.row("to_inverse_matrix(F)", {poly()}, [](auto a) { return to_inverse_matrix(a); }, F);
  t.row("motor_from_matrix(M)", {expectations(from_matrix).set(C::same, refuses("determinant <= 0"))},
        [](auto m) { return motor_from_matrix(m); }, M);
  t.row("flector_from_matrix(M)", {expectations(from_matrix).set(C::same, refuses("determinant >= 0"))},
        [](auto m) {
          for (auto& row : m) row[0] = -row[0];  // an improper matrix
          return flector_from_matrix(m);
        },
        M);
  t.row("exomorphism(M)", {poly()}, [](auto m) { return exomorphism(m).matrix; }, M);

  if (std::getenv("RGA_SWEEP_TABLE") != nullptr) std::cout << t.markdown();
}
