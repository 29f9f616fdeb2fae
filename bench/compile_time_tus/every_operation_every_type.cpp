// Compile-time probe (bench/compile_time): the umbrella header and every public operation of
// API.md on every named type it applies to, for double (issue 7's "one TU that uses every
// operation on every named type"; target: under 2 s with g++ -O2).
//
// What is instantiated (6 named types: point, line, plane, motor, flector, magnitude):
//   - the six binary products and the four interior products on all 36 ordered pairs (360);
//   - the eleven unary maps, the norms (bulk, weight, geometric, squared) and unitize on each
//     type (96), ==, to_dense, blade_indices, conversion to the dense multivector<double> and
//     exomorphism, metric_exomorphism and antimetric_exomorphism applied to each type;
//   - the projections (project, antiproject, central_project, central_antiproject), distance
//     and angle on the 9 ordered pairs of flats (point, line, plane), support and antisupport
//     on each flat: these are defined on every shape, but are geometry only for flats;
//   - sandwich and transform of motor and flector on point, line, plane, motor and flector,
//     the plane as a reflection operator on the flats, inverse of motor and flector;
//   - every constructor of motor and flector, motors from planes, lines and points, exp, log,
//     sqrt, screw_parameters, interpolate, blend, line_to_line, to_matrix, to_inverse_matrix,
//     motor_from_matrix, flector_from_matrix, the blade constants, the operators.
// Not here: rga::fuse (fused.cpp) and printing (which needs a stream header).
#include <rga/rga.hpp>

namespace {
using namespace rga;
using T = double;

// Each result is consumed by summing the coefficients its shape stores (get_slot), so that the
// harness adds one addition per computed coefficient and no more; summing to_dense(x) (16
// coefficients, zeros included, for every result) made the harness cost more code than most of
// the operations it consumed. to_dense itself is used once per named type below. Each function
// sums into a local sink and returns the sum (a sink passed by reference would be memory that
// may alias the operands: every addition would be a store the optimizer must order loads around).
struct sink {
  double s = 0;
  template <class X>
  void operator()(const X& x) {
    [&]<std::size_t... K>(std::index_sequence<K...>) { ((s += get_slot<K>(x)), ...); }(
        std::make_index_sequence<shape_size(shape_of<X>)>{});
  }
};

template <class A, class B>
double binary_ops(const A& a, const B& b) {
  sink add;
  add(wedge(a, b));
  add(antiwedge(a, b));
  add(geometric_product(a, b));
  add(geometric_antiproduct(a, b));
  add(dot(a, b));
  add(antidot(a, b));
  add(bulk_contraction(a, b));
  add(weight_contraction(a, b));
  add(bulk_expansion(a, b));
  add(weight_expansion(a, b));
  return add.s;
}

template <class A, class B>
double flat_pair_ops(const A& a, const B& b) {
  sink add;
  add(project(a, b));
  add(antiproject(a, b));
  add(central_project(a, b));
  add(central_antiproject(a, b));
  add(distance(a, b));
  add(angle(a, b));
  return add.s;
}

template <class A>
double unary_ops(const A& a) {
  sink add;
  add(right_complement(a));
  add(left_complement(a));
  add(reverse(a));
  add(antireverse(a));
  add(bulk(a));
  add(weight(a));
  add(bulk_dual(a));
  add(weight_dual(a));
  add(left_bulk_dual(a));
  add(left_weight_dual(a));
  add(attitude(a));
  add(bulk_norm(a));
  add(weight_norm(a));
  add(geometric_norm(a));
  add(unitize(a));
  add.s += bulk_norm_squared(a) + weight_norm_squared(a);
  add.s += (a == a) ? 1.0 : 0.0;
  add.s += static_cast<double>(blade_indices<A>()[0]);
  for (double c : to_dense(a)) add.s += c;
  const multivector<T> dense = a;
  add(dense);
  const matrix4<T> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  add(exomorphism(m)(a));
  add(metric_exomorphism<rigid3, T>()(a));
  add(antimetric_exomorphism<rigid3, T>()(a));
  return add.s;
}

// every_operation_every_type_untraced.cpp builds this file with the sandwiches as two eager
// products (X ⟇ u, then ⟇ X̰): the difference of the two TUs is the cost of tracing.
#ifdef RGA_PROBE_UNTRACED
template <class X, class U>
auto traced_sandwich(const X& x, const U& u) {
  return geometric_antiproduct(geometric_antiproduct(x, u), antireverse(x));
}
#else
template <class X, class U>
auto traced_sandwich(const X& x, const U& u) {
  return sandwich(x, u);
}
#endif

template <class X, class U>
double motion_ops(const X& x, const U& u) {
  sink add;
  add(traced_sandwich(x, u));
  add(transform(x, u));
  return add.s;
}

template <class... A>
double all_pairs(const A&... a) {
  double s = (unary_ops(a) + ...);
  auto row = [&](const auto& x) { return (binary_ops(x, a) + ...); };
  return s + (row(a) + ...);
}

template <class... A>
double flat_pairs(const A&... a) {
  sink add;
  auto row = [&](const auto& x) { return (flat_pair_ops(x, a) + ...); };
  add.s = (row(a) + ...);
  (add(support(a)), ...);
  (add(antisupport(a)), ...);
  return add.s;
}
}  // namespace

double every_operation_every_type(const point<T>& p, const point<T>& q, const line<T>& l, const plane<T>& g,
                                  const motor<T>& m, const flector<T>& f, const magnitude<T>& s, T t) {
  sink add;
  add.s = all_pairs(p, l, g, m, f, s) + flat_pairs(p, l, g);

  // Isometries.
  auto moved = [&](const auto& x) {
    return motion_ops(x, p) + motion_ops(x, l) + motion_ops(x, g) + motion_ops(x, m) + motion_ops(x, f);
  };
  add.s += moved(m) + moved(f);
  add(traced_sandwich(g, p));
  add(traced_sandwich(g, l));
  add(traced_sandwich(g, g));
  add(inverse(m));
  add(inverse(f));

  // Constructors and motors from geometry.
  add(motor<T>::identity());
  add(motor<T>::rotation(l, t));
  add(motor<T>::translation(t, 2 * t, 3 * t));
  add(motor<T>::screw(l, t, 2 * t));
  add(flector<T>::reflection(g));
  add(flector<T>::rotoreflection(l, t, g));
  add(flector<T>::transflection(g, t, 0, 0));
  add(flector<T>::inversion(p));
  add(motor_from_planes(g, g));
  add(motor_from_lines(l, l));
  add(motor_from_points(p, q));

  // The screw parameterization.
  add(exp(l));
  add(log(m));
  add(sqrt(m));
  const screw_params<T> sp = screw_parameters(m);
  add(sp.axis);
  add.s += sp.angle + sp.displacement;
  add(interpolate(m, m, t));
  add(blend(m, m, t));
  add(line_to_line(l, wedge(p, q)));

  // Matrices.
  const matrix4<T> mm = to_matrix(m), mi = to_inverse_matrix(m);
  const matrix4<T> fm = to_matrix(f), fi = to_inverse_matrix(f);
  add(motor_from_matrix(mm));
  add(flector_from_matrix(fm));
  add.s += mi[0][0] + fi[0][0];

  // Blade constants and operators.
  add(2.0 * e41 + e23 - e1234 / 2.0);
  add((p ^ q) & g);
  add(m * m);
  add(~m);
  add(!p);
  add(-(p + q));
  add(t * l - l / t);
  return add.s;
}
