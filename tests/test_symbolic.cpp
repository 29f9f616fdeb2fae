// rga::symbolic: exact polynomial scalars, and the engine's formulas computed with them, checked
// against formulas derived by hand (e4 ^ e1 = e41, e1 ^ e4 = -e41, ...).
#include <catch2/catch.hpp>

#include <rga/rga.hpp>
#include <rga/symbolic.hpp>
#include <rga/symbolic.hpp>
#if __has_include(<rga/expr/expression.hpp>)
#include <rga/expr/expression.hpp>
#define RGA_TEST_HAVE_EXPRESSIONS 1
#endif

#include <array>
#include <cstddef>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace {

using rga::symbolic;

symbolic var(const char* name) { return symbolic(name); }

template <class X>
std::string streamed(const X& x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

TEST_CASE("symbolic: polynomial arithmetic", "[symbolic]") {
  const symbolic x = var("x"), y = var("y");

  CHECK(symbolic().is_zero());
  CHECK(symbolic(0) == symbolic());
  CHECK(symbolic(3).str() == "3");
  CHECK(symbolic(-3).str() == "-3");
  CHECK(symbolic(0).str() == "0");
  CHECK(x.str() == "x");
  CHECK((-x).str() == "-x");
  CHECK((x + y).str() == "x + y");
  CHECK((y + x) == (x + y));
  CHECK((x - y).str() == "x - y");
  CHECK((y - x).str() == "y - x");  // positive terms first
  CHECK((x - x).is_zero());
  CHECK((x - x) == 0);
  CHECK((x + 2 * x).str() == "3*x");
  CHECK((x * y - y * x).is_zero());  // like terms combine whatever the order of the factors
  CHECK((x * x).str() == "x^2");
  // Expansion, highest degree first: (x + 1)(x - 1) = x^2 - 1.
  CHECK(((x + 1) * (x - 1)).str() == "x^2 - 1");
  CHECK(((x + y) * (x + y)).str() == "x^2 + 2*x*y + y^2");
  CHECK(((x + y) * (x - y)) == x * x - y * y);
  CHECK((x * y * x).str() == "x^2*y");
  CHECK((2 * x * (3 * y)).str() == "6*x*y");
  CHECK((symbolic(1) * x) == x);
  CHECK((symbolic(0) * x).is_zero());
  // Exact division by constants.
  CHECK((x / 2).str() == "1/2*x");
  CHECK((x / 2 + x / 2) == x);
  CHECK((-x / 4 - y / 6).str() == "-1/4*x - 1/6*y");
  CHECK((symbolic::constant(6, -4)).str() == "-3/2");
  CHECK((x / symbolic::constant(1, 3)) == 3 * x);
  CHECK_THROWS_AS(x / y, std::domain_error);
  CHECK_THROWS_AS(x / 0, std::domain_error);
  CHECK_THROWS_AS(symbolic(9'000'000'000'000'000'000LL) * 2, std::overflow_error);
  // Constant term, evaluation.
  CHECK(x.is_constant() == false);
  CHECK(symbolic(5).is_constant());
  CHECK((x + 5).constant_term() == symbolic::rational{5, 1});
  const std::map<std::string, double, std::less<>> at{{"x", 2.0}, {"y", -3.0}};
  const auto value_of = [&](std::string_view n) { return at.find(n)->second; };
  CHECK(((x + y) * (x - y) / 2).evaluate<double>(value_of) == Approx((4.0 - 9.0) / 2));
  // Streaming prints the polynomial.
  CHECK(streamed(x * y - 1) == "x*y - 1");
  CHECK(rga::formula(x * y - 1) == "x*y - 1");
}

TEST_CASE("symbolic_value: a value whose components are named variables", "[symbolic]") {
  using namespace rga;
  const auto p = symbolic_value<point>("p");
  STATIC_REQUIRE(std::is_same_v<decltype(p), const point<symbolic>>);
  CHECK(p.x == var("p.x"));
  CHECK(p.y == var("p.y"));
  CHECK(p.z == var("p.z"));
  CHECK(p.w == var("p.w"));
  CHECK(symbolic_value<point<symbolic>>("p") == p);

  const auto m = symbolic_value<motor>("Q");
  CHECK(m.vw == var("Q.vw"));
  CHECK(m.mw == var("Q.mw"));
  // Not a named type: the blade names stand for the member names.
  const auto b = symbolic_value<basic_multivector<rigid3, symbolic, (1u << 5) | (1u << 15)>>("b");
  CHECK(formula(b) == "(b.e41) e41 + (b.e1234) e1234");
}

TEST_CASE("symbolic: the wedge of two points is the hand-derived line", "[symbolic]") {
  using namespace rga;
  const auto p = symbolic_value<point>("p");
  const auto q = symbolic_value<point>("q");
  const symbolic px = p.x, py = p.y, pz = p.z, pw = p.w, qx = q.x, qy = q.y, qz = q.z, qw = q.w;

  const auto l = wedge(p, q);
  STATIC_REQUIRE(std::is_same_v<decltype(l), const line<symbolic>>);
  // p ^ q = sum p_i q_j e_i ^ e_j with e4 ^ e1 = e41 = -(e1 ^ e4), e2 ^ e3 = e23, e3 ^ e1 = e31, ...
  CHECK(l.vx == pw * qx - px * qw);
  CHECK(l.vy == pw * qy - py * qw);
  CHECK(l.vz == pw * qz - pz * qw);
  CHECK(l.mx == py * qz - pz * qy);
  CHECK(l.my == pz * qx - px * qz);
  CHECK(l.mz == px * qy - py * qx);
  CHECK(l.vx.str() == "p.w*q.x - p.x*q.w");
  CHECK(formula(l) ==
        "(p.w*q.x - p.x*q.w) e41 + (p.w*q.y - p.y*q.w) e42 + (p.w*q.z - p.z*q.w) e43 + "
        "(p.y*q.z - p.z*q.y) e23 + (p.z*q.x - p.x*q.z) e31 + (p.x*q.y - p.y*q.x) e12");
  CHECK(streamed(l) == formula(l));
  // Antisymmetry, exactly.
  CHECK(wedge(q, p) == -l);
#ifdef RGA_TEST_HAVE_EXPRESSIONS
  // A lazy expression prints as the value it evaluates to.
  CHECK(formula(lazy(p) ^ q) == formula(l));
#endif
}

TEST_CASE("symbolic: cancellation, p ^ p is zero", "[symbolic]") {
  using namespace rga;
  const auto p = symbolic_value<point>("p");
  const auto pp = p ^ p;
  CHECK(pp == line<symbolic>{});
  CHECK(pp.vx.is_zero());
  CHECK(pp.mz.is_zero());
  CHECK(formula(pp) == "0");
  const auto g = symbolic_value<plane>("g");
  CHECK(formula(g & g) == "0");
  const auto l = symbolic_value<line>("l");
  CHECK(formula(l ^ p ^ p) == "0");
  // A point on the line through p and q: p ^ q ^ (p + q) vanishes.
  const auto q = symbolic_value<point>("q");
  CHECK(formula(p ^ q ^ (p + q)) == "0");
}

TEST_CASE("symbolic: the motor product's e1234 and scalar coefficients", "[symbolic]") {
  using namespace rga;
  const auto Q = symbolic_value<motor>("Q");
  const auto R = symbolic_value<motor>("R");
  const auto QR = Q * R;
  STATIC_REQUIRE(std::is_same_v<decltype(QR), const motor<symbolic>>);

  // e1234 is the unit of the antiproduct and e41 * e41 = e42 * e42 = e43 * e43 = -e1234; the moment
  // blades never reach e1234 (their products all carry e4 twice or land on the scalar).
  const symbolic vw = var("Q.vw") * var("R.vw") - var("Q.vx") * var("R.vx") - var("Q.vy") * var("R.vy") -
                      var("Q.vz") * var("R.vz");
  CHECK(QR.vw == vw);
  CHECK(QR.vw.str() == "Q.vw*R.vw - Q.vx*R.vx - Q.vy*R.vy - Q.vz*R.vz");

  // The scalar: e1234 * 1 = 1 * e1234 = 1 and e41 * e23 = e23 * e41 = -1 (likewise 42/31, 43/12).
  const symbolic mw = var("Q.vw") * var("R.mw") + var("Q.mw") * var("R.vw") - var("Q.vx") * var("R.mx") -
                      var("Q.mx") * var("R.vx") - var("Q.vy") * var("R.my") - var("Q.my") * var("R.vy") -
                      var("Q.vz") * var("R.mz") - var("Q.mz") * var("R.vz");
  CHECK(QR.mw == mw);

  // Every component, evaluated at small integers, equals the product over int.
  const motor<int> qi{1, -2, 3, 4, -5, 6, 7, -8}, ri{2, 3, -1, 5, 4, -3, 2, 6};
  const auto value_of = [&](std::string_view n) {
    const motor<int>& m = n[0] == 'Q' ? qi : ri;
    const std::string_view member = n.substr(2);
    int v = 0;
    for_each_component(m, [&](std::string_view name, std::string_view, int c) {
      if (name == member) v = c;
    });
    return v;
  };
  const auto expect = qi * ri;
  const auto dq = to_dense(QR);
  const auto de = to_dense(expect);
  for (std::size_t i = 0; i < 16; ++i) {
    INFO("blade " << blade_name<rigid3>(i));
    CHECK(dq[i].evaluate<long long>(value_of) == de[i]);
  }
}

TEST_CASE("symbolic: the rest of the engine runs on symbolic scalars", "[symbolic]") {
  using namespace rga;
  const auto p = symbolic_value<point>("p");
  const auto g = symbolic_value<plane>("g");
  CHECK(formula(right_complement(p)) == "(p.x) e423 + (p.y) e431 + (p.z) e412 + (p.w) e321");
  CHECK(formula(p + p) == "(2*p.x) e1 + (2*p.y) e2 + (2*p.z) e3 + (2*p.w) e4");
  CHECK(formula(p - p) == "0");
  CHECK(formula(2 * p / 4) == "(1/2*p.x) e1 + (1/2*p.y) e2 + (1/2*p.z) e3 + (1/2*p.w) e4");
  CHECK(formula(e4 ^ p) == "(p.x) e41 + (p.y) e42 + (p.z) e43");
  CHECK(bulk_norm_squared(p).str() == "p.x^2 + p.y^2 + p.z^2");
  CHECK(weight_norm_squared(p).str() == "p.w^2");
  CHECK(formula(antidot(p, p)) == "(p.w^2) e1234");
  CHECK(formula(dot(p, p)) == "(p.x^2 + p.y^2 + p.z^2)");
  // The plane's weight is its normal, the point's bulk its position.
  CHECK(formula(weight(g)) == "(g.x) e423 + (g.y) e431 + (g.z) e412");
  CHECK(formula(bulk(p)) == "(p.x) e1 + (p.y) e2 + (p.z) e3");
  // p ^ g is the antiscalar g.x p.x + g.y p.y + g.z p.z + g.w p.w: the plane equation.
  CHECK(formula(p ^ g) == "(g.w*p.w + g.x*p.x + g.y*p.y + g.z*p.z) e1234");
  // A magnitude of symbolic scalars, and the scalar component printed alone.
  const magnitude<symbolic> mag{var("s"), var("t")};
  CHECK(formula(mag) == "(s) + (t) e1234");
  CHECK(streamed(mag) == "(s) + (t) e1234");
}
