// rga::euclidean (ops/norm.hpp): the point with weight +1, checked against elementary geometry
// computed here in plain doubles (3x3 and 2x2 linear systems by Cramer's rule, a line's
// parameter), never against rga: meets of three planes, of a plane and a line, of two planar
// lines, with the operands' signs flipped at random so that the meet's weight has both signs
// (unitize keeps that sign; euclidean must not). Also: exact rationals, expressions, a partial
// point shape, constant evaluation, the precondition w != 0.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <boost/multiprecision/cpp_int.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <random>

namespace {

using v3 = std::array<double, 3>;

double det3(const v3& a, const v3& b, const v3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The point x with n_i·x = r_i (i = 0, 1, 2), by Cramer's rule on the rows n_i.
v3 solve3(const std::array<v3, 3>& n, const v3& r) {
  const v3 c0{n[0][0], n[1][0], n[2][0]}, c1{n[0][1], n[1][1], n[2][1]}, c2{n[0][2], n[1][2], n[2][2]};
  const double d = det3(c0, c1, c2);
  return {det3(r, c1, c2) / d, det3(c0, r, c2) / d, det3(c0, c1, r) / d};
}

double close_tol(double scale) { return 1e-9 * (1.0 + scale); }

}  // namespace

TEST_CASE("euclidean of the meet of three planes is their common point, for either sign of the weight") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-3, 3);
  std::bernoulli_distribution flip(0.5);
  int negative = 0, positive = 0;
  for (int i = 0; i < 500; ++i) {
    std::array<v3, 3> n;
    v3 w;
    std::array<rga::plane<double>, 3> g;
    for (int k = 0; k < 3; ++k) {
      n[k] = {u(rng), u(rng), u(rng)};
      w[k] = u(rng);
      const double s = flip(rng) ? -1.0 : 1.0;  // the same plane, the other orientation
      g[k] = rga::plane<double>{s * n[k][0], s * n[k][1], s * n[k][2], s * w[k]};
    }
    if (std::abs(det3(n[0], n[1], n[2])) < 0.05) continue;  // nearly parallel: ill-conditioned
    const v3 x = solve3(n, {-w[0], -w[1], -w[2]});            // n·x + w = 0
    const rga::point<double> m = (g[0] & g[1]) & g[2];
    (m.w < 0 ? negative : positive)++;
    const rga::point<double> e = rga::euclidean(m);
    const double scale = std::abs(x[0]) + std::abs(x[1]) + std::abs(x[2]);
    CHECK(e.w == 1.0);
    CHECK(std::abs(e.x - x[0]) < close_tol(scale));
    CHECK(std::abs(e.y - x[1]) < close_tol(scale));
    CHECK(std::abs(e.z - x[2]) < close_tol(scale));
    // unitize keeps the sign: |w| = 1, and x y z are ± the position.
    const rga::point<double> h = rga::unitize(m);
    CHECK(std::abs(std::abs(h.w) - 1.0) < 1e-12);
    CHECK(std::abs(h.x * h.w - x[0]) < close_tol(scale));
  }
  CHECK(negative > 100);  // both signs of w were exercised
  CHECK(positive > 100);
}

TEST_CASE("euclidean of a plane meeting a line is the point c + t v with n·(c + t v) + w = 0") {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-3, 3);
  std::bernoulli_distribution flip(0.5);
  int negative = 0;
  for (int i = 0; i < 500; ++i) {
    const v3 c{u(rng), u(rng), u(rng)}, v{u(rng), u(rng), u(rng)}, n{u(rng), u(rng), u(rng)};
    const double w = u(rng);
    const double nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
    if (std::abs(nv) < 0.1) continue;
    const double t = -(n[0] * c[0] + n[1] * c[1] + n[2] * c[2] + w) / nv;
    const v3 x{c[0] + t * v[0], c[1] + t * v[1], c[2] + t * v[2]};
    // The line from API.md's components: direction v, moment c × v; random orientations.
    const double s = flip(rng) ? -2.5 : 0.5, r = flip(rng) ? -1.0 : 3.0;
    const rga::line<double> l{s * v[0], s * v[1], s * v[2], s * (c[1] * v[2] - c[2] * v[1]),
                              s * (c[2] * v[0] - c[0] * v[2]), s * (c[0] * v[1] - c[1] * v[0])};
    const rga::plane<double> g{r * n[0], r * n[1], r * n[2], r * w};
    const rga::point<double> m = g & l;
    if (m.w < 0) ++negative;
    const rga::point<double> e = rga::euclidean(m);
    const double scale = std::abs(x[0]) + std::abs(x[1]) + std::abs(x[2]);
    CHECK(e.w == 1.0);
    CHECK(std::abs(e.x - x[0]) < close_tol(scale));
    CHECK(std::abs(e.y - x[1]) < close_tol(scale));
    CHECK(std::abs(e.z - x[2]) < close_tol(scale));
  }
  CHECK(negative > 100);
}

TEST_CASE("euclidean divides exactly: cpp_rational meets of integer planes equal Cramer's rule in rationals") {
  using Q = boost::multiprecision::cpp_rational;
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> u(-9, 9);
  for (int i = 0; i < 100; ++i) {
    std::array<std::array<Q, 4>, 3> g;
    for (auto& row : g)
      for (auto& c : row) c = u(rng);
    const auto det = [](const auto& a, const auto& b, const auto& c) {
      return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
    };
    const std::array<Q, 3> c0{g[0][0], g[1][0], g[2][0]}, c1{g[0][1], g[1][1], g[2][1]},
        c2{g[0][2], g[1][2], g[2][2]}, r{-g[0][3], -g[1][3], -g[2][3]};
    const Q d = det(c0, c1, c2);
    if (d == 0) continue;
    const rga::point<Q> m = (rga::plane<Q>{g[0][0], g[0][1], g[0][2], g[0][3]} &
                             rga::plane<Q>{g[1][0], g[1][1], g[1][2], g[1][3]}) &
                            rga::plane<Q>{g[2][0], g[2][1], g[2][2], g[2][3]};
    const rga::point<Q> e = rga::euclidean(m);
    CHECK(e == rga::point<Q>{det(r, c1, c2) / d, det(c0, r, c2) / d, det(c0, c1, r) / d, Q(1)});
  }
}

TEST_CASE("euclidean takes expressions and any value of point shape") {
  const rga::plane<double> g{0, 0, 2, -4}, h{1, 0, 0, 3}, k{0, -1, 0, 5};  // z = 2, x = -3, y = 5
  const rga::point<double> want{-3, 5, 2};
  CHECK(rga::euclidean(rga::lazy(g) & h & k) == want);  // an expression: evaluated first
  CHECK(rga::euclidean((g & h) & k) == want);
  CHECK(rga::euclidean(rga::lazy(-(g & h) & k)) == want);
  // A sparse value holding part of a point's blades (with the weight): its missing coordinates are 0.
  const auto partial = 3.0 * rga::e2 - 2.0 * rga::e4;
  static_assert(!std::is_same_v<std::remove_cvref_t<decltype(partial)>, rga::point<double>>);
  const rga::point<double> e = rga::euclidean(partial);
  CHECK(e == rga::point<double>{0, -1.5, 0, 1});
  STATIC_REQUIRE(std::is_same_v<decltype(rga::euclidean(partial)), rga::point<double>>);
}

TEST_CASE("euclidean in constant evaluation") {
  constexpr rga::point<double> p{2, -4, 6, -2};
  static_assert(rga::euclidean(p) == rga::point<double>{-1, 2, -3, 1});
  // An integer point is refused (x/w would truncate): tests/fail/euclidean_integer.cpp.
  constexpr rga::planar::point<double> q{3, 6, -3};
  static_assert(rga::planar::euclidean(q) == rga::planar::point<double>{-1, -2, 1});
  // unitize keeps the sign of the weight (the talk's â).
  static_assert(rga::unitize(rga::point<double>{2, -4, 6, -2}).w == -1);
  SUCCEED();
}

TEST_CASE("euclidean refuses a point at infinity through the named precondition") {
  const rga::point<double> dir{1, 2, 3, 0};
  CHECK_THROWS_AS(rga::euclidean(dir), rga::precondition_error);
  try {
    (void)rga::euclidean(dir);
  } catch (const rga::precondition_error& e) {
    CHECK(std::strstr(e.what(), "rga::euclidean") != nullptr);
  }
  // Parallel planes meet at infinity.
  CHECK_THROWS_AS(rga::euclidean((rga::plane<double>{0, 0, 1, 1} & rga::plane<double>{0, 0, 2, 5}) &
                                 rga::plane<double>{1, 0, 0, 0}),
                  rga::precondition_error);
  CHECK_THROWS_AS(rga::planar::euclidean(rga::planar::point<double>{1, 1, 0}), rga::precondition_error);
  CHECK_NOTHROW(rga::euclidean(rga::point<double>{0, 0, 0, 1e-300}));
}

TEST_CASE("planar euclidean of the meet of two lines is the 2x2 solution, for either sign") {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-3, 3);
  int negative = 0, positive = 0;
  for (int i = 0; i < 500; ++i) {
    const double a0 = u(rng), b0 = u(rng), c0 = u(rng), a1 = u(rng), b1 = u(rng), c1 = u(rng);
    const double d = a0 * b1 - a1 * b0;
    if (std::abs(d) < 0.05) continue;
    // a x + b y + c = 0 for both lines.
    const double x = (-c0 * b1 + c1 * b0) / d, y = (-a0 * c1 + a1 * c0) / d;
    const rga::planar::line<double> k{a0, b0, c0}, l{a1, b1, c1};
    const rga::planar::point<double> m = k & l;
    (m.w < 0 ? negative : positive)++;
    const rga::planar::point<double> e = rga::planar::euclidean(m);
    const double scale = std::abs(x) + std::abs(y);
    CHECK(e.w == 1.0);
    CHECK(std::abs(e.x - x) < close_tol(scale));
    CHECK(std::abs(e.y - y) < close_tol(scale));
  }
  CHECK(negative > 100);
  CHECK(positive > 100);
  // An expression and a partial shape in 2D.
  CHECK(euclidean(rga::lazy(rga::planar::line<double>{1, 0, -2}) & rga::planar::line<double>{0, 1, 4}) ==
        rga::planar::point<double>{2, -4});
  CHECK(rga::planar::euclidean(4.0 * rga::planar::e1 + 2.0 * rga::planar::e3) == rga::planar::point<double>{2, 0});
}
