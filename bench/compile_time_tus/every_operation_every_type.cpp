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

struct sink {
  double s = 0;
  template <class X>
  void operator()(const X& x) {
    for (double c : to_dense(x)) s += c;
  }
};

template <class A, class B>
void binary_ops(sink& add, const A& a, const B& b) {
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
}

template <class A, class B>
void flat_pair_ops(sink& add, const A& a, const B& b) {
  add(project(a, b));
  add(antiproject(a, b));
  add(central_project(a, b));
  add(central_antiproject(a, b));
  add(distance(a, b));
  add(angle(a, b));
}

template <class A>
void unary_ops(sink& add, const A& a) {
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
  const multivector<T> dense = a;
  add(dense);
  const matrix4<T> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  add(exomorphism(m)(a));
  add(metric_exomorphism<rigid3, T>()(a));
  add(antimetric_exomorphism<rigid3, T>()(a));
}

template <class X, class U>
void motion_ops(sink& add, const X& x, const U& u) {
  add(sandwich(x, u));
  add(transform(x, u));
}

template <class... A>
void all_pairs(sink& add, const A&... a) {
  (unary_ops(add, a), ...);
  auto row = [&](const auto& x) { (binary_ops(add, x, a), ...); };
  (row(a), ...);
}

template <class... A>
void flat_pairs(sink& add, const A&... a) {
  auto row = [&](const auto& x) { (flat_pair_ops(add, x, a), ...); };
  (row(a), ...);
  (add(support(a)), ...);
  (add(antisupport(a)), ...);
}
}  // namespace

double every_operation_every_type(const point<T>& p, const point<T>& q, const line<T>& l, const plane<T>& g,
                                  const motor<T>& m, const flector<T>& f, const magnitude<T>& s, T t) {
  sink add;
  all_pairs(add, p, l, g, m, f, s);
  flat_pairs(add, p, l, g);

  // Isometries.
  auto moved = [&](const auto& x) {
    motion_ops(add, x, p);
    motion_ops(add, x, l);
    motion_ops(add, x, g);
    motion_ops(add, x, m);
    motion_ops(add, x, f);
  };
  moved(m);
  moved(f);
  add(sandwich(g, p));
  add(sandwich(g, l));
  add(sandwich(g, g));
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
