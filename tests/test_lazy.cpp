// Lazy expressions (expr/expression.hpp): rga::lazy(v) makes a leaf, any operation with an
// expression operand builds a node, evaluation (eval, conversion, keep<Target>) is demand-driven.
// References: the eager operations on the same values (exactly on integers, to a tolerance on
// double), hand formulas, and exact operation counts on the counting scalar of
// tests/support/counting.hpp. The constant-evaluation checks are in tests/static/expr.cpp.
//
// This file was also built once by hand with g++ -fsanitize=address,undefined and run (the
// dangling checks below); see docs/expressions.md.
#include <catch2/catch.hpp>

#include <rga/rga.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "support/counting.hpp"
#include "support/random_values.hpp"

namespace {

using rga_test::count_of;
using rga_test::count_scope;
using rga_test::counted;
using rga_test::counted_copy;
using rga_test::op_counts;
using rga_test::random_value;

template <std::size_t N>
using indices = std::array<std::size_t, N>;

double plain(double x) { return x; }

template <class A, class B>
bool near_dense(const A& a, const B& b, double tol = 1e-12) {
  const auto x = rga::to_dense(a);
  const auto y = rga::to_dense(b);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double u = plain(x[i]), v = plain(y[i]);
    if (std::abs(u - v) > tol * (1.0 + std::max(std::abs(u), std::abs(v)))) return false;
  }
  return true;
}
template <class A, class B>
bool same_dense(const A& a, const B& b) {
  return rga::to_dense(a) == rga::to_dense(b);
}

// ---- every operation, with an expression in each operand position ----------------------------
// f(lazy(a), b), f(a, lazy(b)), f(lazy(a), lazy(b)) and f on inner nodes are expressions whose
// value has the eager result's type and coefficients (integers: exact).
template <class A, class B, class F>
void check_binary(const A& a, const B& b, F f) {
  using E = decltype(f(a, b));
  static_assert(rga::value<E>);
  const E expected = f(a, b);
  const auto l1 = f(rga::lazy(a), b);
  const auto l2 = f(a, rga::lazy(b));
  const auto l3 = f(rga::lazy(a), rga::lazy(b));
  const auto l4 = f(-(-rga::lazy(a)), rga::lazy(b) * 1);  // inner nodes instead of leaves
  static_assert(rga::expression<decltype(l1)> && rga::expression<decltype(l2)> && rga::expression<decltype(l3)> &&
                rga::expression<decltype(l4)>);
  static_assert(std::is_same_v<decltype(rga::eval(l1)), E> && std::is_same_v<decltype(rga::eval(l2)), E> &&
                std::is_same_v<decltype(rga::eval(l3)), E> && std::is_same_v<decltype(rga::eval(l4)), E>);
  CHECK(same_dense(rga::eval(l1), expected));
  CHECK(same_dense(rga::eval(l2), expected));
  CHECK(same_dense(rga::eval(l3), expected));
  CHECK(same_dense(rga::eval(l4), expected));
}
template <class A, class F>
void check_unary(const A& a, F f) {
  using E = decltype(f(a));
  static_assert(rga::value<E>);
  const E expected = f(a);
  const auto l1 = f(rga::lazy(a));
  const auto l2 = f(rga::lazy(a) + rga::basic_multivector<rga::rigid3, int, 0>{});  // an inner node
  static_assert(rga::expression<decltype(l1)> && rga::expression<decltype(l2)>);
  static_assert(std::is_same_v<decltype(rga::eval(l1)), E> && std::is_same_v<decltype(rga::eval(l2)), E>);
  CHECK(same_dense(rga::eval(l1), expected));
  CHECK(same_dense(rga::eval(l2), expected));
}

template <class A, class B>
void check_every_operation(const A& a, const B& b) {
  check_binary(a, b, [](const auto& x, const auto& y) { return rga::wedge(x, y); });
  check_binary(a, b, [](const auto& x, const auto& y) { return rga::antiwedge(x, y); });
  check_binary(a, b, [](const auto& x, const auto& y) { return rga::geometric_product(x, y); });
  check_binary(a, b, [](const auto& x, const auto& y) { return rga::geometric_antiproduct(x, y); });
  check_binary(a, b, [](const auto& x, const auto& y) { return rga::dot(x, y); });
  check_binary(a, b, [](const auto& x, const auto& y) { return rga::antidot(x, y); });
  check_binary(a, b, [](const auto& x, const auto& y) { return x ^ y; });
  check_binary(a, b, [](const auto& x, const auto& y) { return x & y; });
  check_binary(a, b, [](const auto& x, const auto& y) { return x * y; });
  check_binary(a, b, [](const auto& x, const auto& y) { return x + y; });
  check_binary(a, b, [](const auto& x, const auto& y) { return x - y; });

  check_unary(a, [](const auto& x) { return rga::right_complement(x); });
  check_unary(a, [](const auto& x) { return rga::left_complement(x); });
  check_unary(a, [](const auto& x) { return rga::reverse(x); });
  check_unary(a, [](const auto& x) { return rga::antireverse(x); });
  check_unary(a, [](const auto& x) { return rga::bulk(x); });
  check_unary(a, [](const auto& x) { return rga::weight(x); });
  check_unary(a, [](const auto& x) { return rga::bulk_dual(x); });
  check_unary(a, [](const auto& x) { return rga::weight_dual(x); });
  check_unary(a, [](const auto& x) { return rga::left_bulk_dual(x); });
  check_unary(a, [](const auto& x) { return rga::left_weight_dual(x); });
  check_unary(a, [](const auto& x) { return rga::attitude(x); });
  check_unary(a, [](const auto& x) { return ~x; });
  check_unary(a, [](const auto& x) { return !x; });
  check_unary(a, [](const auto& x) { return -x; });
  check_unary(a, [](const auto& x) { return 3 * x; });
  check_unary(a, [](const auto& x) { return x * 3; });
  check_unary(a, [](const auto& x) { return x / 2; });  // integer division both ways
}

rga::point<double> make_point(double s) { return rga::point<double>(1.5 * s, -0.5 * s, 2.0, 1.0 + s); }
rga::motor<double> make_motor() { return rga::motor<double>(0.3, -0.4, 0.5, 0.7, 0.2, 0.1, -0.6, 0.25); }

// Overwrites a stretch of stack, so that a dangling reference into a dead temporary would read
// garbage (and ASan would report it).
[[gnu::noinline]] double scribble(double x) {
  volatile double junk[64];
  for (int i = 0; i < 64; ++i) junk[i] = x * i - 1e300;
  return junk[63];
}

}  // namespace

// ---- evaluation ---------------------------------------------------------------------------

TEST_CASE("lazy: eval(lazy(a) ^ b) is wedge(a, b)", "[lazy]") {
  std::mt19937 gen(301);
  for (int i = 0; i < 25; ++i) {
    const auto p = random_value<rga::point<double>>(gen);
    const auto q = random_value<rga::point<double>>(gen);
    const auto e = rga::lazy(p) ^ q;
    static_assert(rga::expression<decltype(e)>);
    static_assert(std::is_same_v<decltype(rga::eval(e)), rga::line<double>>);
    CHECK(same_dense(rga::eval(e), rga::wedge(p, q)));
    // By hand: direction pw q − qw p, moment p × q.
    const rga::line<double> l = rga::eval(e);
    CHECK(l.vx == Approx(p.w * q.x - q.w * p.x));
    CHECK(l.vy == Approx(p.w * q.y - q.w * p.y));
    CHECK(l.vz == Approx(p.w * q.z - q.w * p.z));
    CHECK(l.mx == Approx(p.y * q.z - p.z * q.y));
    CHECK(l.my == Approx(p.z * q.x - p.x * q.z));
    CHECK(l.mz == Approx(p.x * q.y - p.y * q.x));
  }
  // eval of a value is the value.
  const rga::point<int> p{1, 2, 3, 4};
  static_assert(std::is_same_v<decltype(rga::eval(p)), rga::point<int>>);
  CHECK(rga::eval(p) == p);
}

TEST_CASE("lazy: conversion to value types", "[lazy]") {
  std::mt19937 gen(302);
  const auto p = random_value<rga::point<double>>(gen);
  const auto q = random_value<rga::point<double>>(gen);
  const auto a = random_value<rga::motor<double>>(gen);
  const auto b = random_value<rga::motor<double>>(gen);

  const rga::line<double> l = rga::lazy(p) ^ q;  // copy-initialization from an expression
  CHECK(same_dense(l, rga::wedge(p, q)));
  rga::line<double> l2;
  l2 = q ^ rga::lazy(p);  // assignment
  CHECK(same_dense(l2, rga::wedge(q, p)));
  const rga::motor<double> m = rga::lazy(a) * b;
  CHECK(same_dense(m, rga::geometric_antiproduct(a, b)));
  const rga::multivector<double> d = rga::lazy(a) * b + (p ^ rga::lazy(q));  // into a wider type
  CHECK(same_dense(d, rga::geometric_antiproduct(a, b) + rga::wedge(p, q)));
  const auto c = rga::value_cast<rga::multivector<double>>(rga::lazy(p) ^ q);
  CHECK(same_dense(c, rga::wedge(p, q)));
  // A conversion evaluates the whole expression once: the cost of the eager wedge.
  const auto cp = counted_copy(p), cq = counted_copy(q);
  CHECK(count_of([&] { return rga::line<counted>(rga::lazy(cp) ^ cq); }) == op_counts{12, 6, 0, 0});
  CHECK(count_of([&] { return rga::wedge(cp, cq); }) == op_counts{12, 6, 0, 0});
}

TEST_CASE("lazy: keep<point>(lazy(Q) * p * ~lazy(Q)) is the point part of the eager chain", "[lazy][keep]") {
  std::mt19937 gen(303);
  for (int i = 0; i < 25; ++i) {
    const auto q = random_value<rga::motor<double>>(gen);
    const auto p = random_value<rga::point<double>>(gen);
    const auto chain = rga::geometric_antiproduct(rga::geometric_antiproduct(q, p), rga::antireverse(q));
    const auto e = rga::lazy(q) * p * ~rga::lazy(q);
    static_assert(std::is_same_v<decltype(rga::eval(e)), std::remove_const_t<decltype(chain)>>);
    const auto k = rga::keep<rga::point<double>>(e);
    static_assert(std::is_same_v<decltype(k), const rga::point<double>>);
    const auto full = rga::to_dense(chain);
    CHECK(k.x == Approx(full[1]));
    CHECK(k.y == Approx(full[2]));
    CHECK(k.z == Approx(full[3]));
    CHECK(k.w == Approx(full[4]));
    CHECK(near_dense(rga::eval(e), chain));
  }
  // Exactly on integers.
  std::mt19937 igen(304);
  for (int i = 0; i < 25; ++i) {
    const auto q = random_value<rga::motor<long long>>(igen);
    const auto p = random_value<rga::point<long long>>(igen);
    const auto chain = rga::to_dense(rga::geometric_antiproduct(rga::geometric_antiproduct(q, p), rga::antireverse(q)));
    const auto k = rga::keep<rga::point<long long>>(rga::lazy(q) * p * ~rga::lazy(q));
    CHECK(k == rga::point<long long>(chain[1], chain[2], chain[3], chain[4]));
  }
  // keep projects: blades of the expression outside Target are dropped, not checked.
  const rga::point<int> p{1, 2, 3, 4};
  const rga::plane<int> g{5, 6, 7, 8};
  CHECK(rga::keep<rga::point<int>>(rga::lazy(p) + g) == p);
  CHECK(rga::keep<rga::plane<int>>(rga::lazy(p) + g) == g);
}

// ---- demand-driven evaluation: exact operation counts ---------------------------------------

TEST_CASE("lazy: only the wanted blades are computed", "[lazy][counts]") {
  std::mt19937 gen(305);
  const auto a = random_value<rga::motor<double>>(gen);
  const auto b = random_value<rga::motor<double>>(gen);
  const auto ca = counted_copy(a), cb = counted_copy(b);

  // The full motor product: 64 blade pairs, of which 16 vanish (e4 · e4 = 0).
  CHECK(count_of([&] { return ca * cb; }) == op_counts{48, 40, 0, 0});

  // bulk keeps 1 e23 e31 e12: 32 of the 48 products reach them.
  const op_counts bulk_eager = count_of([&] { return rga::bulk(ca * cb); });
  const op_counts bulk_lazy = count_of([&] { return rga::eval(rga::bulk(rga::lazy(ca) * cb)); });
  CHECK(bulk_eager == op_counts{48, 40, 0, 0});
  CHECK(bulk_lazy == op_counts{32, 28, 0, 0});
  CHECK(bulk_lazy.multiplies < bulk_eager.multiplies);
  CHECK(near_dense(rga::eval(rga::bulk(rga::lazy(a) * b)), rga::bulk(a * b)));
  static_assert(std::is_same_v<decltype(rga::eval(rga::bulk(rga::lazy(a) * b))), decltype(rga::bulk(a * b))>);

  // weight keeps e41 e42 e43 e1234: 16 products.
  const op_counts weight_eager = count_of([&] { return rga::weight(ca * cb); });
  const op_counts weight_lazy = count_of([&] { return rga::eval(rga::weight(rga::lazy(ca) * cb)); });
  CHECK(weight_eager == op_counts{48, 40, 0, 0});
  CHECK(weight_lazy == op_counts{16, 12, 0, 0});
  CHECK(weight_lazy.multiplies < weight_eager.multiplies);
  CHECK(near_dense(rga::eval(rga::weight(rga::lazy(a) * b)), rga::weight(a * b)));

  // attitude(x) = x ∨ e321 reads only the e4 blades of x (the weight), 16 products.
  const op_counts att_eager = count_of([&] { return rga::attitude(ca * cb); });
  const op_counts att_lazy = count_of([&] { return rga::eval(rga::attitude(rga::lazy(ca) * cb)); });
  CHECK(att_eager == op_counts{48, 40, 0, 0});
  CHECK(att_lazy == op_counts{16, 12, 0, 0});
  CHECK(att_lazy.multiplies < att_eager.multiplies);
  CHECK(near_dense(rga::eval(rga::attitude(rga::lazy(a) * b)), rga::attitude(a * b)));

  // The motor sandwich of a point: keep<point> against the eager chain (Q ⟇ p is a full flector).
  const auto cp = counted_copy(random_value<rga::point<double>>(gen));
  const op_counts chain = count_of([&] { return ca * cp * ~ca; });
  const op_counts kept = count_of([&] { return rga::keep<rga::point<counted>>(rga::lazy(ca) * cp * ~rga::lazy(ca)); });
  CHECK(chain == op_counts{68, 52, 6, 0});
  CHECK(kept == op_counts{48, 36, 6, 0});
  // Evaluating all of it costs what the eager chain costs (nothing is pruned, nothing is shared).
  CHECK(count_of([&] { return rga::eval(rga::lazy(ca) * cp * ~rga::lazy(ca)); }) == chain);
}

TEST_CASE("lazy: the auto pitfall, an expression is evaluated at each use", "[lazy][counts]") {
  std::mt19937 gen(306);
  const auto a = counted_copy(random_value<rga::motor<double>>(gen));
  const auto b = counted_copy(random_value<rga::motor<double>>(gen));
  const auto e = rga::lazy(a) * b;  // an expression, not a motor: no .vx, recomputed at each use
  static_assert(!rga::value<decltype(e)>);
  CHECK(count_of([&] { return rga::eval(e); }) == op_counts{48, 40, 0, 0});
  count_scope scope;
  const auto twice = rga::to_dense(e)[0] + rga::to_dense(e)[0];
  CHECK(scope.counts() == op_counts{96, 81, 0, 0});  // two evaluations and one add
  scope.reset();
  const rga::motor<counted> m = e;  // evaluate once ...
  const auto once = m.mw + m.mw;    // ... then use the value
  CHECK(scope.counts() == op_counts{48, 41, 0, 0});
  CHECK(twice.value == once.value);
}

// ---- the value-like interface ---------------------------------------------------------------

TEST_CASE("lazy: to_dense, blade_indices, printing and == take expressions", "[lazy]") {
  std::mt19937 gen(307);
  const auto p = random_value<rga::point<double>>(gen);
  const auto q = random_value<rga::point<double>>(gen);
  const auto a = random_value<rga::motor<double>>(gen);
  const auto e = rga::lazy(p) ^ q;
  const auto m = rga::lazy(a) * p * ~rga::lazy(a);

  CHECK(rga::to_dense(e) == rga::to_dense(rga::wedge(p, q)));
  CHECK(rga::to_dense(m) == rga::to_dense(rga::geometric_antiproduct(rga::geometric_antiproduct(a, p), ~a)));

  static_assert(rga::blade_indices<decltype(e)>() == indices<6>{5, 6, 7, 8, 9, 10});
  static_assert(rga::blade_indices<decltype(e)>() == rga::blade_indices<rga::line<double>>());
  static_assert(rga::blade_indices<decltype(rga::lazy(a) * a)>() == indices<8>{0, 5, 6, 7, 8, 9, 10, 15});
  static_assert(rga::blade_indices<decltype(m)>() == rga::blade_indices<decltype(a * p * ~a)>());
  static_assert(rga::blade_indices<decltype(rga::lazy(p) ^ p)>().size() == 6);  // no cancellation in a lazy node

  std::ostringstream lazy_text, eager_text;
  lazy_text << e << " | " << m << " | " << (rga::lazy(p) & rga::plane<double>(1, 2, 3, 4));
  eager_text << rga::wedge(p, q) << " | " << a * p * ~a << " | " << (p & rga::plane<double>(1, 2, 3, 4));
  CHECK(lazy_text.str() == eager_text.str());
  CHECK(!lazy_text.str().empty());

  // == with an expression on either side or both (mind the precedence: == binds tighter than ^).
  CHECK((rga::lazy(p) ^ q) == rga::wedge(p, q));
  CHECK(rga::wedge(p, q) == (p ^ rga::lazy(q)));
  CHECK((rga::lazy(p) ^ q) == (p ^ rga::lazy(q)));
  CHECK(!((rga::lazy(p) ^ q) == (q ^ rga::lazy(p))));
  CHECK(e == -(q ^ rga::lazy(p)));
}

TEST_CASE("lazy: expressions are operands of every operation", "[lazy]") {
  std::mt19937 gen(308);
  using T = long long;
  for (int i = 0; i < 3; ++i) {
    check_every_operation(random_value<rga::multivector<T>>(gen), random_value<rga::multivector<T>>(gen));
    check_every_operation(random_value<rga::point<T>>(gen), random_value<rga::plane<T>>(gen));
    check_every_operation(random_value<rga::motor<T>>(gen), random_value<rga::flector<T>>(gen));
    check_every_operation(random_value<rga::line<T>>(gen), random_value<rga::line<T>>(gen));
  }
  // Scalars of other types: 0.5 * an integer expression is double, as eagerly.
  const rga::point<int> p{1, 2, 3, 4};
  static_assert(std::is_same_v<decltype(rga::eval(0.5 * rga::lazy(p))), decltype(0.5 * p)>);
  CHECK(rga::eval(0.5 * rga::lazy(p)) == 0.5 * p);
  CHECK(rga::eval(rga::lazy(p) / 2.0) == p / 2.0);
  // Blade constants and mixed trees.
  CHECK(rga::eval((rga::lazy(p) ^ rga::e4) + 2 * rga::e41) == (p ^ rga::e4) + 2 * rga::e41);
  CHECK(rga::eval(rga::e1234 * rga::lazy(p) * ~rga::e1234) == p);
}

// ---- storage: nodes hold their operands by value --------------------------------------------

TEST_CASE("lazy: nodes own copies of their operands, nothing dangles", "[lazy][lifetime]") {
  using P = rga::point<double>;
  // A leaf holds V itself (no reference, no pointer) and nothing else.
  static_assert(std::is_same_v<decltype(rga::leaf<P>::v), P>);
  static_assert(sizeof(rga::leaf<P>) == sizeof(P));
  using W = decltype(rga::lazy(P{}) ^ P{});
  static_assert(std::is_same_v<W, rga::binary_node<rga::ops::wedge, rga::leaf<P>, rga::leaf<P>>>);
  static_assert(std::is_same_v<decltype(W::l), rga::leaf<P>> && std::is_same_v<decltype(W::r), rga::leaf<P>>);
  using N = decltype(~(rga::lazy(P{}) ^ P{}) * 2.0);
  static_assert(std::is_same_v<decltype(N::e), rga::unary_node<rga::ops::antireverse, W>>);
  static_assert(std::is_same_v<decltype(N::s), double>);

  // Operands that are temporaries, evaluated after their full-expressions have ended.
  auto e = rga::lazy(make_point(1.0)) ^ make_point(2.0);
  auto s = (~(rga::lazy(make_motor()) * make_point(3.0)) + make_point(4.0)) * 2.0;
  CHECK(scribble(1.0) != 0.0);
  CHECK(same_dense(rga::eval(e), rga::wedge(make_point(1.0), make_point(2.0))));
  CHECK(same_dense(rga::eval(s), (~(make_motor() * make_point(3.0)) + make_point(4.0)) * 2.0));

  // An expression returned from a function, built from its locals.
  const auto build = [](double t) {
    const P a = make_point(t), b = make_point(-t);
    return rga::lazy(a) ^ b;
  };
  const auto f = build(0.5);
  CHECK(scribble(2.0) != 0.0);
  CHECK(same_dense(rga::eval(f), rga::wedge(make_point(0.5), make_point(-0.5))));

  // A snapshot: changing the source afterwards does not change the expression.
  P p = make_point(1.0);
  const auto g = rga::lazy(p) ^ make_point(2.0);
  p = make_point(7.0);
  CHECK(same_dense(rga::eval(g), rga::wedge(make_point(1.0), make_point(2.0))));
}
