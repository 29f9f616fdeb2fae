// The reflection DSL (issue 3): user types declared with RGA_COMPONENTS, an existing struct adapted
// with RGA_ADAPT, result types, conversions, Boost.Hana's Struct concept, for_each_component,
// blade_indices and printing in Lengyel's notation.
//
// Note on lookup: rga's operators (^ & * ~ ! + - == <<) live in namespace rga and are found by ADL
// when an operand is one of rga's types. An expression whose operands are all user types (in
// another namespace, or an adapted global struct) does not bring namespace rga into ADL, so the
// code says `using namespace rga;` (or calls the named functions rga::wedge, ...). The tests below
// do the same.
#include <catch2/catch.hpp>

#include <rga/rga.hpp>

#include <boost/hana/accessors.hpp>
#include <boost/hana/at_key.hpp>
#include <boost/hana/concept/struct.hpp>
#include <boost/hana/equal.hpp>
#include <boost/hana/first.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/keys.hpp>
#include <boost/hana/length.hpp>
#include <boost/hana/members.hpp>
#include <boost/hana/second.hpp>
#include <boost/hana/string.hpp>
#include <boost/hana/tuple.hpp>

#include <array>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

// ---------------------------------------------------------------------------------------------
// User code: two new types and one existing struct.
// ---------------------------------------------------------------------------------------------
namespace user {

// A direction (a point at infinity without its e4 slot): x e1 + y e2 + z e3.
template <class T = double>
struct direction {
  RGA_COMPONENTS(direction, rga::rigid3, T, (x, e1), (y, e2), (z, e3))
};

// A rotation about an axis through the origin: vx e41 + vy e42 + vz e43 + w e1234.
template <class T = double>
struct rotor {
  RGA_COMPONENTS(rotor, rga::rigid3, T, (vx, e41), (vy, e42), (vz, e43), (w, e1234))
};

}  // namespace user

// Every computed value of the rotor's shape becomes a user::rotor<T> (in this translation unit).
RGA_RESULT_TYPE(rga::rigid3, user::rotor)

// A struct of an existing code base, adapted without touching it.
struct Vec4 {
  float x, y, z, w;
};
RGA_ADAPT(Vec4, rga::rigid3, (x, e1), (y, e2), (z, e3), (w, e4))

namespace {

namespace hana = boost::hana;

template <class X>
std::string str(const X& x) {
  using rga::operator<<;
  std::ostringstream os;
  os << x;
  return os.str();
}

template <class X>
std::vector<std::size_t> indices() {
  const auto a = rga::blade_indices<X>();
  return {a.begin(), a.end()};
}

// One component as for_each_component reports it.
struct component {
  std::string name, blade;
  double value;
  bool operator==(const component&) const = default;
};

template <class X>
std::vector<component> components(const X& x) {
  std::vector<component> r;
  rga::for_each_component(x, [&](std::string_view name, std::string_view blade, const auto& c) {
    r.push_back({std::string(name), std::string(blade), static_cast<double>(c)});
  });
  return r;
}

// The result types of API.md, for one scalar type.
template <class T>
constexpr bool result_types_for() {
  using rga::line, rga::motor, rga::plane, rga::point;
  static_assert(std::is_same_v<decltype(rga::wedge(point<T>{}, point<T>{})), line<T>>);
  static_assert(std::is_same_v<decltype(rga::wedge(line<T>{}, point<T>{})), plane<T>>);
  static_assert(std::is_same_v<decltype(rga::antiwedge(plane<T>{}, line<T>{})), point<T>>);
  static_assert(std::is_same_v<decltype(rga::antiwedge(plane<T>{}, plane<T>{})), line<T>>);
  static_assert(std::is_same_v<decltype(motor<T>{} * motor<T>{}), motor<T>>);
  static_assert(std::is_same_v<decltype(rga::geometric_antiproduct(motor<T>{}, motor<T>{})), motor<T>>);
  return true;
}

}  // namespace

TEST_CASE("result types: a value of a named type's shape is that named type", "[reflect]") {
  STATIC_REQUIRE(result_types_for<double>());
  STATIC_REQUIRE(result_types_for<float>());
  STATIC_REQUIRE(result_types_for<int>());
  // Mixed scalars: the common type.
  STATIC_REQUIRE(std::is_same_v<decltype(rga::wedge(rga::point<float>{}, rga::point<double>{})), rga::line<double>>);
  // A shape no named type has stays a basic_multivector.
  STATIC_REQUIRE(std::is_same_v<decltype(2.0 * rga::e41 + rga::e23),
                                rga::basic_multivector<rga::rigid3, double, (1u << 5) | (1u << 8)>>);

  const rga::line<double> l = rga::wedge(rga::point<double>{0, 0, 0}, rga::point<double>{1, 0, 0});
  CHECK(l == rga::line<double>{1, 0, 0, 0, 0, 0});
  const rga::point<double> p = rga::antiwedge(rga::plane<double>{1, 0, 0, -2}, rga::line<double>{1, 0, 0, 0, 0, 0});
  CHECK(p == rga::point<double>{-2, 0, 0, -1});  // the point (2, 0, 0) with weight -1
}

TEST_CASE("a declared type: direction", "[reflect]") {
  using namespace rga;
  using user::direction;
  using D = named_description<direction<double>>;
  STATIC_REQUIRE(named_type<direction<double>>);
  STATIC_REQUIRE(std::is_same_v<D::algebra_type, rigid3>);
  STATIC_REQUIRE(std::is_same_v<scalar_of<direction<float>>, float>);
  CHECK(D::names == std::array<name_view, 3>{"x", "y", "z"});
  CHECK(D::blades == std::array<name_view, 3>{"e1", "e2", "e3"});
  CHECK(indices<direction<double>>() == std::vector<std::size_t>{1, 2, 3});

  const direction<double> zero{};
  CHECK(zero.x == 0);
  CHECK(zero.y == 0);
  CHECK(zero.z == 0);

  const direction<double> d{1, 2, 3};
  CHECK(d.x == 1);
  CHECK(d.z == 3);
  CHECK(to_dense(d) == std::array<double, 16>{0, 1, 2, 3});

  // The line through the origin with direction d: d ^ o = -(o ^ d), and o ^ d = d_x e41 + ...
  const auto l = d ^ point<double>{0, 0, 0};
  STATIC_REQUIRE(std::is_same_v<decltype(l), const line<double>>);
  CHECK(l == line<double>{-1, -2, -3, 0, 0, 0});
  CHECK(wedge(point<double>{0, 0, 0}, d) == line<double>{1, 2, 3, 0, 0, 0});
  // A point holds all of a direction's blades: the direction converts to a point at infinity.
  const point<double> at_infinity = d;
  CHECK(at_infinity == point<double>{1, 2, 3, 0});
  CHECK(d == at_infinity);
  CHECK(!(d == point<double>{1, 2, 3}));
}

TEST_CASE("a declared type: rotor, a registered result type", "[reflect]") {
  using namespace rga;
  using user::rotor;
  CHECK(indices<rotor<double>>() == std::vector<std::size_t>{5, 6, 7, 15});
  CHECK(named_description<rotor<double>>::names == std::array<name_view, 4>{"vx", "vy", "vz", "w"});

  // e43 + e1234 is the rotation by 90 degrees about the z axis (unnormalized); its square is the
  // rotation by 180 degrees: (e43 + e1234) * (e43 + e1234) = e43 * e43 + 2 e43 + e1234 = 2 e43.
  const rotor<double> r{0, 0, 1, 1};
  const auto rr = r * r;
  STATIC_REQUIRE(std::is_same_v<decltype(rr), const rotor<double>>);
  // Both operands are user types, so only the using-directive finds rga::operator==: the extra
  // parentheses keep Catch from evaluating the comparison inside its own namespace.
  CHECK((rr == rotor<double>{0, 0, 2, 0}));
  CHECK(rr.vz == 2);

  // A rotor converts to a motor (the motor holds all its blades; the others are zero).
  const motor<double> m = r;
  CHECK(m == motor<double>{0, 0, 1, 1, 0, 0, 0, 0});
  CHECK(m.mw == 0);
  // A rotor times a motor is a motor.
  STATIC_REQUIRE(std::is_same_v<decltype(r * motor<double>::identity()), motor<double>>);
  CHECK(r * motor<double>::identity() == m);
}

TEST_CASE("an adapted struct: Vec4 with library types", "[reflect]") {
  using namespace rga;
  STATIC_REQUIRE(named_type<Vec4>);
  STATIC_REQUIRE(value<Vec4>);
  STATIC_REQUIRE(std::is_same_v<scalar_of<Vec4>, float>);
  STATIC_REQUIRE(shape_of<Vec4> == shape_of<point<float>>);
  CHECK(indices<Vec4>() == std::vector<std::size_t>{1, 2, 3, 4});

  const Vec4 a{1, 0, 0, 1};
  const Vec4 b{0, 1, 0, 1};

  // Join with a library point and with another Vec4: a line<float>.
  const auto l = wedge(a, point<float>{0, 1, 0});
  STATIC_REQUIRE(std::is_same_v<decltype(l), const line<float>>);
  CHECK(l == line<float>{-1, 1, 0, 0, 0, 1});
  CHECK((a ^ b) == l);
  // Mixed with double: line<double>.
  STATIC_REQUIRE(std::is_same_v<decltype(wedge(a, point<double>{})), line<double>>);

  // Meet of the plane y = 1/2 with that line: the point (1/2, 1/2, 0), here with weight -1.
  const auto p = antiwedge(plane<float>{0, 1, 0, -0.5f}, l);
  STATIC_REQUIRE(std::is_same_v<decltype(p), const point<float>>);
  CHECK(p == point<float>{-0.5f, -0.5f, 0, -1});
  // Back into the user's struct.
  const Vec4 back = value_cast<Vec4>(p);
  CHECK(back.x == -0.5f);
  CHECK(back.y == -0.5f);
  CHECK(back.z == 0);
  CHECK(back.w == -1);

  // Geometric antiproduct with a library point: (e1 + e4) * e4 = e1 * e4 + e4 * e4 = -e23 - e1234,
  // a shape without a named type, which converts to a motor (mw is zero).
  const auto q = geometric_antiproduct(a, point<float>{0, 0, 0});
  CHECK(q == -1.0f * e23 - e1234);
  const motor<float> m = q;
  CHECK(m == motor<float>{0, 0, 0, -1, -1, 0, 0, 0});
  CHECK(m.mw == 0);
}

TEST_CASE("conversion to a named type that holds all the blades, the rest zero", "[reflect]") {
  using namespace rga;
  const point<double> p = 2.0 * e1 + 3.0 * e4;
  CHECK(p.x == 2);
  CHECK(p.y == 0);
  CHECK(p.z == 0);
  CHECK(p.w == 3);

  const flector<double> f = point<double>{1, 2, 3};
  CHECK(f == flector<double>{1, 2, 3, 1, 0, 0, 0, 0});

  const motor<double> m = line<double>{1, 2, 3, 4, 5, 6};
  CHECK(m == motor<double>{1, 2, 3, 0, 4, 5, 6, 0});
  CHECK(m.vw == 0);
  CHECK(m.mw == 0);

  const magnitude<double> s = 5.0 * scalar_one;
  CHECK(s.scalar == 5);
  CHECK(s.antiscalar == 0);

  const multivector<double> dense = motor<double>::identity();
  CHECK(dense[15] == 1);
  CHECK(dense[0] == 0);

  const Vec4 v = value_cast<Vec4>(2.0f * e2 + e4);
  CHECK(v.x == 0);
  CHECK(v.y == 2);
  CHECK(v.w == 1);
  const auto d = value_cast<user::direction<int>>(e3);
  CHECK(d.z == 1);
  CHECK(d.x == 0);
}

TEST_CASE("Boost.Hana's Struct concept on point, motor and Vec4", "[reflect][hana]") {
  STATIC_REQUIRE(hana::Struct<rga::point<double>>::value);
  STATIC_REQUIRE(hana::Struct<rga::motor<float>>::value);
  STATIC_REQUIRE(hana::Struct<Vec4>::value);
  STATIC_REQUIRE(hana::Struct<user::direction<int>>::value);
  SECTION("point") {
    rga::point<double> p{1, 2, 3, 4};
    STATIC_REQUIRE(hana::keys(p) == hana::make_tuple(hana::string_c<'x'>, hana::string_c<'y'>, hana::string_c<'z'>,
                                                     hana::string_c<'w'>));
    CHECK(hana::equal(hana::members(p), hana::make_tuple(1.0, 2.0, 3.0, 4.0)));
    CHECK(hana::at_key(p, BOOST_HANA_STRING("z")) == 3.0);

    std::string seen;
    hana::for_each(p, [&](auto pair) {
      seen += hana::to<const char*>(hana::first(pair));
      seen += '=' + std::to_string(static_cast<int>(hana::second(pair))) + ' ';
    });
    CHECK(seen == "x=1 y=2 z=3 w=4 ");

    // The accessors are writable.
    constexpr auto acc = hana::accessors<rga::point<double>>();
    STATIC_REQUIRE(hana::length(acc) == hana::size_c<4>);
    STATIC_REQUIRE(hana::first(hana::at_c<3>(acc)) == hana::string_c<'w'>);
    hana::second(hana::at_c<1>(acc))(p) = 7;
    CHECK(p.y == 7);
    CHECK(hana::second(hana::at_c<3>(acc))(p) == 4);
  }
  SECTION("motor") {
    const rga::motor<double> m{1, 2, 3, 4, 5, 6, 7, 8};
    STATIC_REQUIRE(hana::keys(m) == hana::make_tuple(BOOST_HANA_STRING("vx"), BOOST_HANA_STRING("vy"),
                                                     BOOST_HANA_STRING("vz"), BOOST_HANA_STRING("vw"),
                                                     BOOST_HANA_STRING("mx"), BOOST_HANA_STRING("my"),
                                                     BOOST_HANA_STRING("mz"), BOOST_HANA_STRING("mw")));
    CHECK(hana::equal(hana::members(m), hana::make_tuple(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)));
    CHECK(hana::at_key(m, BOOST_HANA_STRING("vw")) == 4.0);
    CHECK(hana::at_key(m, BOOST_HANA_STRING("mw")) == 8.0);

    std::vector<std::string> keys;
    double sum = 0;
    hana::for_each(m, [&](auto pair) {
      keys.emplace_back(hana::to<const char*>(hana::first(pair)));
      sum += hana::second(pair);
    });
    CHECK(keys == std::vector<std::string>{"vx", "vy", "vz", "vw", "mx", "my", "mz", "mw"});
    CHECK(sum == 36);
  }
  SECTION("Vec4 (adapted)") {
    Vec4 v{1, 2, 3, 4};
    STATIC_REQUIRE(hana::keys(v) == hana::make_tuple(hana::string_c<'x'>, hana::string_c<'y'>, hana::string_c<'z'>,
                                                     hana::string_c<'w'>));
    CHECK(hana::equal(hana::members(v), hana::make_tuple(1.0f, 2.0f, 3.0f, 4.0f)));
    std::string seen;
    hana::for_each(v, [&](auto pair) {
      seen += hana::to<const char*>(hana::first(pair));
      seen += std::to_string(static_cast<int>(hana::second(pair)));
    });
    CHECK(seen == "x1y2z3w4");
    constexpr auto acc = hana::accessors<Vec4>();
    hana::second(hana::at_c<0>(acc))(v) = 9;
    CHECK(v.x == 9);
  }
}

TEST_CASE("for_each_component: names, blades and values", "[reflect]") {
  using namespace rga;
  // Named types: declaration order and member names.
  CHECK(components(point<double>{1, 2, 3}) == std::vector<component>{
                                                  {"x", "e1", 1}, {"y", "e2", 2}, {"z", "e3", 3}, {"w", "e4", 1}});
  CHECK(components(motor<double>{1, 2, 3, 4, 5, 6, 7, 8}) ==
        std::vector<component>{{"vx", "e41", 1}, {"vy", "e42", 2}, {"vz", "e43", 3}, {"vw", "e1234", 4},
                               {"mx", "e23", 5}, {"my", "e31", 6}, {"mz", "e12", 7}, {"mw", "1", 8}});
  CHECK(components(Vec4{1, 2, 3, 4}) == std::vector<component>{
                                            {"x", "e1", 1}, {"y", "e2", 2}, {"z", "e3", 3}, {"w", "e4", 4}});
  CHECK(components(user::rotor<double>{1, 2, 3, 4}) ==
        std::vector<component>{{"vx", "e41", 1}, {"vy", "e42", 2}, {"vz", "e43", 3}, {"w", "e1234", 4}});
  // Other values: basis order, the blade name stands for the member name.
  CHECK(components(e23 + 2.0 * e41) == std::vector<component>{{"e41", "e41", 2}, {"e23", "e23", 1}});
  CHECK(components(e1 ^ e1).empty());  // zero is the empty shape
}

TEST_CASE("blade_indices: the shape, reflected", "[reflect]") {
  using namespace rga;
  STATIC_REQUIRE(blade_indices<point<double>>() == std::array<std::size_t, 4>{1, 2, 3, 4});
  STATIC_REQUIRE(blade_indices<motor<double>>() == std::array<std::size_t, 8>{0, 5, 6, 7, 8, 9, 10, 15});
  CHECK(indices<line<double>>() == std::vector<std::size_t>{5, 6, 7, 8, 9, 10});
  CHECK(indices<plane<double>>() == std::vector<std::size_t>{11, 12, 13, 14});
  CHECK(indices<flector<double>>() == std::vector<std::size_t>{1, 2, 3, 4, 11, 12, 13, 14});
  CHECK(indices<magnitude<double>>() == std::vector<std::size_t>{0, 15});
  CHECK(indices<multivector<double>>().size() == 16);
  CHECK(indices<decltype(e1 ^ e1)>().empty());
}

TEST_CASE("printing in Lengyel's notation", "[reflect][print]") {
  using namespace rga;
  CHECK(str(3.0 * e41 + 4.0 * e42 - 12.0 * e23) == "3 e41 + 4 e42 - 12 e23");
  CHECK(str(line<double>{3, 4, 0, -12, 0, 0}) == "3 e41 + 4 e42 - 12 e23");
  CHECK(str(line<double>{-3, 4, 0, -12, 0, 0}) == "-3 e41 + 4 e42 - 12 e23");
  CHECK(str(point<double>{1, 2, 3}) == "e1 + 2 e2 + 3 e3 + e4");
  CHECK(str(point<double>{-1, 0, 0.5, 0}) == "-e1 + 0.5 e3");
  CHECK(str(motor<double>::identity()) == "e1234");
  CHECK(str(e1234) == "e1234");
  CHECK(str(-e1234) == "-e1234");
  CHECK(str(0.5 * e1234) == "0.5 e1234");
  // Zero: a zero value of any shape and the empty shape.
  CHECK(str(point<double>{}) == "0");
  CHECK(str(motor<double>{}) == "0");
  CHECK(str(e1 ^ e1) == "0");
  // A scalar prints as the number, also as a part of a sum (basis order: 1 first).
  CHECK(str(2.5 * scalar_one) == "2.5");
  CHECK(str(scalar_one) == "1");
  CHECK(str(magnitude<double>{2.5, 0}) == "2.5");
  CHECK(str(magnitude<double>{-2, 1}) == "-2 + e1234");
  CHECK(str(motor<double>{0, 0, 1, 1, 0, 0, 0, -0.5}) == "-0.5 + e43 + e1234");
  CHECK(str(motor<int>{1, 0, 0, 2, 0, 0, -3, 4}) == "4 + e41 - 3 e12 + 2 e1234");
  // User types print the same way.
  CHECK(str(Vec4{1, -2, 0, 0.5f}) == "e1 - 2 e2 + 0.5 e4");
  CHECK(str(user::direction<int>{0, -1, 7}) == "-e2 + 7 e3");
  CHECK(str(user::rotor<double>{0, 0, 1, 1}) == "e43 + e1234");
  // The stream's format is kept.
  std::ostringstream os;
  os << std::setprecision(3) << (1.0 / 3.0) * e1 - (2.0 / 3.0) * e4;
  CHECK(os.str() == "0.333 e1 - 0.667 e4");
}
