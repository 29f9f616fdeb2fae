// Exact operation counts of transform (rigid3/transform.hpp) on the counting scalar of
// tests/support/counting.hpp, against the talk's "Motor-Point: 25 multiply-adds (25 multiplies,
// 18 adds)", "Motor-Line: 54", "Motor-Plane: 35", and its "Motor composition: 48". The derivation
// of each count is in the comments of rigid3/transform.hpp; the values computed on the counting
// scalar are checked against the same computation in double.
#include <catch2/catch.hpp>

#include <rga/rga.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "support/counting.hpp"

namespace {

using rga_test::count_scope;
using rga_test::counted;
using rga_test::op_counts;

// A unit motor and a unit flector with no zero or one components (nothing to skip by accident).
const rga::motor<double> q = rga::geometric_antiproduct(
    rga::motor<double>::screw(rga::wedge(rga::point<double>{0.3, -1.2, 0.7}, rga::point<double>{1.1, 0.4, -0.2}), 1.1,
                              0.8),
    rga::motor<double>::rotation(rga::wedge(rga::point<double>{-0.5, 0.6, 1.3}, rga::point<double>{0.9, -0.3, 0.4}),
                                 -2.3));
const rga::flector<double> f = rga::geometric_antiproduct(
    rga::flector<double>::reflection(rga::plane<double>(0.2, -0.7, 0.4, 1.3)), q);

// The same named value on the counting scalar (slot by slot, no arithmetic).
template <template <class> class N>
N<counted> counted_copy(const N<double>& x) {
  N<counted> c{};
  const auto d = rga::to_dense(x);
  constexpr auto blades = rga::blade_indices<N<double>>();
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((rga::set_slot<K>(c) = counted(d[blades[K]])), ...);
  }(std::make_index_sequence<blades.size()>{});
  return c;
}

template <class A, class B>
bool same_values(const A& a, const B& b) {
  const auto x = rga::to_dense(a);
  const auto y = rga::to_dense(b);
  for (std::size_t i = 0; i < 16; ++i)
    if (std::abs(x[i].value - y[i]) > 1e-12) return false;
  return true;
}

// The counts of transform(X, u) on counted copies, and its value against the double computation.
template <class X, class U>
op_counts counts_of(const X& x, const U& u) {
  const auto cx = counted_copy(x);
  const auto cu = counted_copy(u);
  count_scope scope;
  const auto r = rga::transform(cx, cu);
  const op_counts n = scope.counts();
  CHECK(same_values(r, rga::transform(x, u)));
  return n;
}

const rga::point<double> p(0.7, -1.9, 2.3, 1.4);
const rga::line<double> l = rga::wedge(rga::point<double>{1.2, 0.5, -0.8}, rga::point<double>{-0.4, 1.7, 0.6});
const rga::plane<double> g(0.6, -0.3, 0.9, -1.7);
const rga::motor<double> r =
    rga::motor<double>::screw(rga::wedge(rga::point<double>{2.1, -0.4, 0.3}, rga::point<double>{0.2, 0.8, 1.9}), 0.6, -1.3);
const rga::flector<double> h =
    rga::flector<double>::rotoreflection(rga::wedge(rga::point<double>{0.2, 0.3, 0.4}, rga::point<double>{-1.0, 0.5, 2.0}),
                                         0.9, rga::plane<double>(-0.3, 0.8, 0.5, 0.25));

}  // namespace

TEST_CASE("transform by a motor: exact operation counts", "[motion][counts]") {
  // Point: a = v×p + pw m (9, 6), vw a + v×a − (mw pw) v (13, 9), p + 2(...) (3, 3).
  const op_counts point = counts_of(q, p);
  CHECK(point == op_counts{25, 18, 0, 0});
  CHECK(point.multiplies <= 25);
  CHECK(point.adds <= 18);
  // Line, in two stages (rigid3/two_stage.hpp): R and T from the motor (24, 39), then R lv,
  // R lm + T lv (27, 21); the talk says 54 multiply-adds for its one-stage formula.
  const op_counts line = counts_of(q, l);
  CHECK(line == op_counts{51, 60, 0, 0});
  CHECK(line.multiplies <= 54);
  // Plane, in two stages: R and u from the motor (21, 27), then 12 multiplies and 12 adds (3 of
  // them of +0, so that the scalar rendering is the lanes' bit for bit); the talk says 35.
  const op_counts plane = counts_of(q, g);
  CHECK(plane == op_counts{33, 39, 0, 0});
  CHECK(plane.multiplies <= 35);
  // Motor: its bivector part as a line; flector: point part and plane part.
  CHECK(counts_of(q, r) == op_counts{51, 39, 0, 0});
  CHECK(counts_of(q, h) == op_counts{54, 39, 0, 0});
}

TEST_CASE("transform by a flector: the motor counts (one negation for a motor operand)", "[motion][counts]") {
  CHECK(counts_of(f, p) == op_counts{25, 18, 0, 0});
  CHECK(counts_of(f, l) == op_counts{51, 39, 0, 0});
  CHECK(counts_of(f, g) == op_counts{29, 21, 0, 0});
  CHECK(counts_of(f, r) == op_counts{51, 39, 1, 0});
  CHECK(counts_of(f, h) == op_counts{54, 39, 0, 0});
}

TEST_CASE("motor composition is the talk's 48 multiplies", "[motion][counts]") {
  const auto a = counted_copy(q);
  const auto b = counted_copy(r);
  count_scope scope;
  const auto c = rga::geometric_antiproduct(a, b);
  const op_counts n = scope.counts();
  // 64 pairs of components, 16 of them bulk times bulk (zero): 48 products into 8 sums.
  CHECK(n == op_counts{48, 40, 0, 0});
  CHECK(same_values(c, rga::geometric_antiproduct(q, r)));
}
