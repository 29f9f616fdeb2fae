// The reflection DSL at compile time: shapes, result types, conversions and the descriptions of
// named types, for library types, a declared user type and an adapted struct. If it builds, it
// passes.
#include <rga/rga.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>

namespace static_reflect {

template <class T = double>
struct direction {
  RGA_COMPONENTS(direction, rga::rigid3, T, (x, e1), (y, e2), (z, e3))
};

template <class T = double>
struct rotor {
  RGA_COMPONENTS(rotor, rga::rigid3, T, (vx, e41), (vy, e42), (vz, e43), (w, e1234))
};

struct Vec4 {
  float x, y, z, w;
};

// Past the macros' direct forms of up to 8 members (reflect/describe.hpp chains them by 8): every
// blade of rigid3, in an order of its own, and an adapted struct of 12.
template <class T = double>
struct dense {
  RGA_COMPONENTS(dense, rga::rigid3, T, (a, e1234), (b, 1), (c, e1), (d, e2), (e, e3), (f, e4), (g, e41), (h, e42),
                 (i, e43), (j, e23), (k, e31), (l, e12), (m, e423), (n, e431), (o, e412), (p, e321))
};
struct Twelve {
  float c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11;
};

}  // namespace static_reflect

RGA_RESULT_TYPE(rga::rigid3, static_reflect::rotor)
RGA_ADAPT(static_reflect::Vec4, rga::rigid3, (x, e1), (y, e2), (z, e3), (w, e4))
RGA_ADAPT(static_reflect::Twelve, rga::rigid3, (c0, e41), (c1, e42), (c2, e43), (c3, e23), (c4, e31), (c5, e12), (c6, e1),
          (c7, e2), (c8, e3), (c9, e4), (c10, e1234), (c11, 1))

namespace static_reflect {

using namespace rga;

// ---- shapes, reflected -------------------------------------------------------------------------
static_assert(blade_indices<point<double>>() == std::array<std::size_t, 4>{1, 2, 3, 4});
static_assert(blade_indices<line<double>>() == std::array<std::size_t, 6>{5, 6, 7, 8, 9, 10});
static_assert(blade_indices<plane<double>>() == std::array<std::size_t, 4>{11, 12, 13, 14});
static_assert(blade_indices<motor<double>>() == std::array<std::size_t, 8>{0, 5, 6, 7, 8, 9, 10, 15});
static_assert(blade_indices<flector<double>>() == std::array<std::size_t, 8>{1, 2, 3, 4, 11, 12, 13, 14});
static_assert(blade_indices<magnitude<double>>() == std::array<std::size_t, 2>{0, 15});
static_assert(blade_indices<direction<double>>() == std::array<std::size_t, 3>{1, 2, 3});
static_assert(blade_indices<rotor<double>>() == std::array<std::size_t, 4>{5, 6, 7, 15});
static_assert(blade_indices<Vec4>() == std::array<std::size_t, 4>{1, 2, 3, 4});
static_assert(shape_of<Vec4> == shape_of<point<float>>);
static_assert(shape_of<point<int>> == shape_of<point<long double>>);  // the shape does not depend on T

// ---- descriptions ------------------------------------------------------------------------------
static_assert(named_type<point<double>> && named_type<Vec4> && named_type<direction<int>>);
static_assert(!named_type<multivector<double>> && !named_type<double>);
static_assert(value<Vec4> && value<direction<float>>);
static_assert(std::is_same_v<scalar_of<Vec4>, float>);
static_assert(std::is_same_v<algebra_of<direction<int>>, rigid3>);
// The descriptions hold rga::name_view (core/name.hpp: <string_view> stays off the lean path),
// compared by characters with literals and string_views, and read as std::string_view.
static_assert(std::is_same_v<decltype(named_description<motor<double>>::names), const std::array<name_view, 8>>);
static_assert(std::is_same_v<decltype(named_description<Vec4>::blades), const std::array<name_view, 4>>);
static_assert(named_description<motor<double>>::names ==
              std::array<name_view, 8>{"vx", "vy", "vz", "vw", "mx", "my", "mz", "mw"});
static_assert(named_description<motor<double>>::blades ==
              std::array<name_view, 8>{"e41", "e42", "e43", "e1234", "e23", "e31", "e12", "1"});
static_assert(named_description<Vec4>::names == std::array<name_view, 4>{"x", "y", "z", "w"});
static_assert(named_description<rotor<float>>::blades == std::array<name_view, 4>{"e41", "e42", "e43", "e1234"});
static_assert(named_description<motor<double>>::names != std::array<name_view, 8>{"vx", "vy", "vz", "vw", "mx", "my", "mz", "m"});
static_assert(named_description<dense<>>::names == std::array<name_view, 16>{"a", "b", "c", "d", "e", "f", "g", "h", "i",
                                                                             "j", "k", "l", "m", "n", "o", "p"});
static_assert(named_description<dense<>>::blades ==
              std::array<name_view, 16>{"e1234", "1", "e1", "e2", "e3", "e4", "e41", "e42", "e43", "e23", "e31", "e12",
                                        "e423", "e431", "e412", "e321"});
static_assert(named_description<Twelve>::names ==
              std::array<name_view, 12>{"c0", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9", "c10", "c11"});
static_assert(named_description<Twelve>::blades == std::array<name_view, 12>{"e41", "e42", "e43", "e23", "e31", "e12",
                                                                             "e1", "e2", "e3", "e4", "e1234", "1"});
static_assert(shape_of<dense<int>> == full_shape<rigid3> && shape_of<Twelve> == (full_shape<rigid3> & ~shape_of<plane<float>>));
// the component constructor takes the members in declaration order
static_assert(dense<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}.a == 1 &&
              dense<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}.i == 9 &&
              dense<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}.p == 16);
static_assert(multivector<int>(dense<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16})[15] == 1 &&
              multivector<int>(dense<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16})[14] == 16);

// ---- names -------------------------------------------------------------------------------------
static_assert(std::is_same_v<decltype(blade_name<rigid3>(5)), name_view>);
static_assert(blade_name<rigid3>(5) == "e41" && "e41" == blade_name<rigid3>(5));
static_assert(blade_name<rigid3>(5) != "e4" && blade_name<rigid3>(5) != "e42" && blade_name<rigid3>(5) != "e413");
static_assert(blade_name<rigid3>(0) == "1" && blade_name<rigid3>(15) == "e1234");
static_assert(blade_name<rigid3>(5).size() == 3 && blade_name<rigid3>(5)[1] == '4' && !blade_name<rigid3>(5).empty());
static_assert(name_view().empty() && name_view() == "" && name_view("e1", 1) == "e");
constexpr std::string_view e41_view = blade_name<rigid3>(5);  // converts to std::string_view
static_assert(e41_view == "e41" && e41_view.size() == 3);
static_assert(blade_name<rigid3>(5) == e41_view && e41_view == blade_name<rigid3>(5));
static_assert(blade_name<rigid3>(6) != e41_view && e41_view != blade_name<rigid3>(6));
static_assert(blade_index<rigid3>(e41_view) == 5 && blade_index<rigid3>(std::string_view("e12")) == 10);
static_assert(blade_index<rigid3>("e14") == -1 && blade_index<rigid3>("e5") == -1);
static_assert(std::is_convertible_v<name_view, std::string_view> && std::is_convertible_v<std::string_view, name_view>);
static_assert(!std::is_convertible_v<name_view, std::string> && std::is_constructible_v<std::string, name_view>);
static_assert(!std::is_convertible_v<name_view, bool> && !std::is_convertible_v<name_view, const char*>);

// ---- result types ------------------------------------------------------------------------------
template <class T>
constexpr bool result_types() {
  static_assert(std::is_same_v<decltype(wedge(point<T>{}, point<T>{})), line<T>>);
  static_assert(std::is_same_v<decltype(wedge(line<T>{}, point<T>{})), plane<T>>);
  static_assert(std::is_same_v<decltype(wedge(wedge(point<T>{}, point<T>{}), point<T>{})), plane<T>>);
  static_assert(std::is_same_v<decltype(antiwedge(plane<T>{}, plane<T>{})), line<T>>);
  static_assert(std::is_same_v<decltype(antiwedge(plane<T>{}, line<T>{})), point<T>>);
  static_assert(std::is_same_v<decltype(antiwedge(line<T>{}, plane<T>{})), point<T>>);
  static_assert(std::is_same_v<decltype(motor<T>{} * motor<T>{}), motor<T>>);
  static_assert(std::is_same_v<decltype(rotor<T>{} * rotor<T>{}), rotor<T>>);  // a registered user type
  static_assert(std::is_same_v<decltype(rotor<T>{} * motor<T>{}), motor<T>>);
  static_assert(std::is_same_v<decltype(wedge(direction<T>{}, point<T>{})), line<T>>);
  return true;
}
static_assert(result_types<double>() && result_types<float>() && result_types<int>());
static_assert(std::is_same_v<decltype(wedge(Vec4{}, Vec4{})), line<float>>);
static_assert(std::is_same_v<decltype(wedge(Vec4{}, point<double>{})), line<double>>);
static_assert(std::is_same_v<decltype(antiwedge(plane<float>{}, wedge(Vec4{}, Vec4{}))), point<float>>);
// A shape without a named type is a basic_multivector: point * point has the shape of a
// translation (e23 e31 e12 e1234), which no named type has exactly.
static_assert(std::is_same_v<decltype(geometric_antiproduct(Vec4{}, point<float>{})),
                             basic_multivector<rigid3, float, (1u << 8) | (1u << 9) | (1u << 10) | (1u << 15)>>);

// ---- values at compile time --------------------------------------------------------------------
static_assert(wedge(point<int>{0, 0, 0}, point<int>{1, 0, 0}) == line<int>{1, 0, 0, 0, 0, 0});
static_assert(antiwedge(plane<int>{1, 0, 0, -2}, line<int>{1, 0, 0, 0, 0, 0}) == point<int>{-2, 0, 0, -1});
static_assert(wedge(direction<int>{1, 2, 3}, point<int>{0, 0, 0}) == line<int>{-1, -2, -3, 0, 0, 0});
static_assert(rotor<int>{0, 0, 1, 1} * rotor<int>{0, 0, 1, 1} == rotor<int>{0, 0, 2, 0});
static_assert(wedge(Vec4{1, 0, 0, 1}, Vec4{0, 1, 0, 1}) == line<float>{-1, 1, 0, 0, 0, 1});

// ---- conversions -------------------------------------------------------------------------------
// To a named type holding all the blades: the rest is zero.
constexpr point<int> p_from_blades = 2 * e1 + 3 * e4;
static_assert(p_from_blades.x == 2 && p_from_blades.y == 0 && p_from_blades.z == 0 && p_from_blades.w == 3);
constexpr motor<int> m_from_line = line<int>{1, 2, 3, 4, 5, 6};
static_assert(m_from_line == motor<int>{1, 2, 3, 0, 4, 5, 6, 0});
constexpr motor<int> m_from_rotor = rotor<int>{1, 2, 3, 4};
static_assert(m_from_rotor.vw == 4 && m_from_rotor.mw == 0);
constexpr Vec4 v_from_point = value_cast<Vec4>(point<float>{1, 2, 3});
static_assert(v_from_point.x == 1 && v_from_point.y == 2 && v_from_point.z == 3 && v_from_point.w == 1);
constexpr point<int> p_from_direction = direction<int>{4, 5, 6};
static_assert(p_from_direction == point<int>{4, 5, 6, 0});

// (A conversion that would lose a blade is a compile error: tests/fail/named_conversion_lacks_blade.cpp.)
static_assert(std::is_convertible_v<line<double>, motor<double>>);
static_assert(std::is_convertible_v<rotor<double>, motor<double>>);

// ---- for_each_component at compile time --------------------------------------------------------
constexpr int weighted_sum(const motor<int>& m) {
  int sum = 0, k = 0;
  for_each_component(m, [&](std::string_view, std::string_view, int c) { sum += ++k * c; });
  return sum;
}
static_assert(weighted_sum(motor<int>{1, 0, 0, 0, 0, 0, 0, 1}) == 1 + 8);  // declaration order: vx first, mw last

}  // namespace static_reflect
