// Your own types in rga: adapt a struct of an existing code base without touching it, and declare
// a new named type. Both then work with every rga operation, mix with rga's own types, convert,
// print, and expose their members to Boost.Hana.
//
// Output (checked at the end; the example fails if any line differs):
//   a ^ b             = -e41 + e42 + e12
//   a ^ b ^ c         = e423 + e431 + e412 - e321
//   meet with y = 1/2 = -0.5 e1 - 0.5 e2 - e4
//   as a Vec4         = 0.5 e1 + 0.5 e2 + e4 (x = 0.5, w = 1)
//   o ^ d             = 2 e43
//   d as a point      = 2 e3
//   members of a      = x:1 y:0 z:0 w:1
#include <rga/rga.hpp>

#include <iostream>
#include <sstream>
#include <string>
#include <string_view>

// ---- 1. An existing struct of your code base ------------------------------------------------
// It stays as it is; RGA_ADAPT (at global namespace scope) says which blade each member holds.
struct Vec4 {
  float x, y, z, w;
};
RGA_ADAPT(Vec4, rga::rigid3, (x, e1), (y, e2), (z, e3), (w, e4))

// ---- 2. A new type -------------------------------------------------------------------------
// RGA_COMPONENTS declares the members (zero-initialized), a constructor from them in order, and
// an implicit conversion from any value whose blades the type holds.
namespace geo {
template <class T = double>
struct direction {
  RGA_COMPONENTS(direction, rga::rigid3, T, (x, e1), (y, e2), (z, e3))
};
}  // namespace geo

int main() {
  // rga's operators live in namespace rga: ADL finds them when an operand is an rga type, and the
  // using-directive when all operands are your types (a ^ b with two Vec4).
  using namespace rga;
  std::ostringstream out;

  const Vec4 a{1, 0, 0, 1};
  const Vec4 b{0, 1, 0, 1};
  const point<float> c{0, 0, 1};

  // Joins: a Vec4 with a Vec4 is a line<float>, with a point a plane<float>.
  const line<float> ab = a ^ b;
  const plane<float> abc = ab ^ c;  // the plane x + y + z = 1
  out << "a ^ b             = " << ab << '\n';
  out << "a ^ b ^ c         = " << abc << '\n';

  // Meet with the plane y = 1/2: a point<float>; back into a Vec4 with value_cast (an adapted
  // struct has no converting constructor of its own), with weight +1 by euclidean. A Vec4 prints like any value.
  const point<float> m = antiwedge(plane<float>{0, 1, 0, -0.5f}, ab);
  out << "meet with y = 1/2 = " << m << '\n';
  const Vec4 mv = value_cast<Vec4>(euclidean(m));
  out << "as a Vec4         = " << mv << " (x = " << mv.x << ", w = " << mv.w << ")\n";

  // The new type: the line through the origin in direction d is o ^ d, and a direction is a point
  // at infinity (a point holds all of its blades).
  const geo::direction<double> d{0, 0, 2};
  out << "o ^ d             = " << (point<double>{0, 0, 0} ^ d) << '\n';
  const point<double> at_infinity = d;
  out << "d as a point      = " << at_infinity << '\n';

  // Reflection: the members by name (for_each_component; Boost.Hana's keys/accessors work too).
  out << "members of a      =";
  for_each_component(a, [&](std::string_view name, std::string_view, float v) { out << ' ' << name << ':' << v; });
  out << '\n';

  std::cout << out.str();

  const std::string expected =
      "a ^ b             = -e41 + e42 + e12\n"
      "a ^ b ^ c         = e423 + e431 + e412 - e321\n"
      "meet with y = 1/2 = -0.5 e1 - 0.5 e2 - e4\n"
      "as a Vec4         = 0.5 e1 + 0.5 e2 + e4 (x = 0.5, w = 1)\n"
      "o ^ d             = 2 e43\n"
      "d as a point      = 2 e3\n"
      "members of a      = x:1 y:0 z:0 w:1\n";
  if (out.str() != expected) {
    std::cerr << "own_types: unexpected output; expected\n" << expected;
    return 1;
  }
  return 0;
}
