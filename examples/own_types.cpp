// Your own types in rga: adapt a struct of an existing code base without touching it, and declare
// a new named type. Both then work with every rga operation, mix with rga's own types, convert,
// print, and expose their members to Boost.Hana. Types whose storage is not one member per blade
// (a struct of x, y, z meaning a point, a pose of quaternion + translation) are adapted too, and
// rga's functions return them where the result is of their kind.
//
// Output (checked at the end; the example fails if any line differs):
//   a ^ b             = -e41 + e42 + e12
//   a ^ b ^ c         = e423 + e431 + e412 - e321
//   meet with y = 1/2 = -0.5 e1 - 0.5 e2 - e4
//   as a Vec4         = 0.5 e1 + 0.5 e2 + e4 (x = 0.5, w = 1)
//   o ^ d             = 2 e43
//   d as a point      = 2 e3
//   members of a      = x:1 y:0 z:0 w:1
//   Vec3 moved        = (11, 2, 3)
//   Dir3 moved        = (1, 0, 0)
//   body moved        = drone (0.5, 2, 0)
//   pose on Vec3      = (2, 4, 3)
//   half the pose     = Pose, twice on Vec3 = (2, 4, 3)
//   pose at t = 1/2   = Pose, on Vec3 = (2.82843, 2, 3)
//   poses moved       = 2 Vec3s, the second (2, 4, 3)
#include <rga/rga.hpp>

#include <cmath>
#include <iostream>
#include <numbers>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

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

// ---- 3. A struct of x, y, z: a point of weight 1 ------------------------------------------------
// Plain RGA_ADAPT of x, y, z alone does not compile: it would be a direction (w = 0), which no
// translation moves. RGA_ADAPT_POINT says w = 1 (and results are written back as x/w, y/w, z/w);
// RGA_ADAPT_DIRECTION says w = 0, explicitly.
struct Vec3 {
  double x, y, z;
};
RGA_ADAPT_POINT(Vec3, rga::rigid3, (x, e1), (y, e2), (z, e3))
struct Dir3 {
  double x, y, z;
};
RGA_ADAPT_DIRECTION(Dir3, rga::rigid3, (x, e1), (y, e2), (z, e3))

// ---- 4. Nested members ----------------------------------------------------------------------
struct Body {
  std::string name;
  struct {
    struct {
      double x, y, z;
    } position;
  } pose;
};
RGA_ADAPT_POINT(Body, rga::rigid3, (pose.position.x, e1), (pose.position.y, e2), (pose.position.z, e3))

// ---- 5. A pose of quaternion + translation: adapted by two conversion functions ---------------
// rga::adapt<Pose>::to_rga gives the motor, from_rga takes one back. Lengyel's rotation motor
// u sin(a/2) + e1234 cos(a/2) has the four numbers of the unit quaternion (cos(a/2), u sin(a/2));
// the pose is the rotation, then the translation: T ⟇ R.
struct Pose {
  double qw, qx, qy, qz;  // unit quaternion (w, x, y, z)
  double tx, ty, tz;
};
template <>
struct rga::adapt<Pose> {
  static constexpr rga::motor<double> to_rga(const Pose& p) {
    return rga::geometric_antiproduct(rga::motor<double>::translation(p.tx, p.ty, p.tz),
                                      rga::motor<double>(p.qx, p.qy, p.qz, p.qw, 0, 0, 0, 0));
  }
  static constexpr Pose from_rga(const rga::motor<double>& q) {
    const auto m = rga::to_matrix(q);  // the translation is the last column
    return {q.vw, q.vx, q.vy, q.vz, m[0][3] / m[3][3], m[1][3] / m[3][3], m[2][3] / m[3][3]};
  }
};

template <class V>
std::string coordinates(const V& v) {
  std::ostringstream os;
  const auto r = [](double c) { return std::abs(c) < 1e-12 ? 0.0 : c; };  // no "-0"
  os << '(' << r(v.x) << ", " << r(v.y) << ", " << r(v.z) << ')';
  return os.str();
}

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


  // The x, y, z struct: a translation moves it, and the result is a Vec3; a Dir3 only turns.
  const motor<double> shift = motor<double>::translation(10, 0, 0);
  const Vec3 moved = transform(shift, Vec3{1, 2, 3});
  out << "Vec3 moved        = " << coordinates(moved) << '\n';
  const point<double> dir = transform(shift, Dir3{1, 0, 0});  // w = 0: unmoved
  out << "Dir3 moved        = " << coordinates(dir) << '\n';

  // Nested members; the moved body keeps its other members.
  const Body drone{"drone", {{0.5, 2, -3}}};
  const Body lifted = transform(motor<double>::translation(0, 0, 3), drone);
  out << "body moved        = " << lifted.name << ' ' << coordinates(lifted.pose.position) << '\n';

  // The pose: a quarter turn about z, then a shift by (2, 2, 0), i.e. a quarter turn about the
  // vertical line through (0, 2). transform, sqrt, interpolate take it and return a Pose where
  // the result is a motion (a Vec3 where it is a point): halfway is an eighth turn about that line.
  const double ch = std::cos(std::numbers::pi / 4), sh = std::sin(std::numbers::pi / 4);
  const Pose pose{ch, 0, 0, sh, 2, 2, 0};
  const Vec3 r = transform(pose, Vec3{2, 0, 3});
  out << "pose on Vec3      = " << coordinates(r) << '\n';
  const Pose half = rga::sqrt(pose);
  out << "half the pose     = Pose, twice on Vec3 = " << coordinates(transform(half, transform(half, Vec3{2, 0, 3}))) << '\n';
  const Pose mid = interpolate(Pose{1, 0, 0, 0, 0, 0, 0}, pose, 0.5);
  out << "pose at t = 1/2   = Pose, on Vec3 = " << coordinates(transform(mid, Vec3{2, 0, 3})) << '\n';
  // Many at once: the batch transform over spans of Vec3.
  std::vector<Vec3> many{{1, 1, 1}, {2, 0, 3}};
  transform(to_rga(pose), std::span<const Vec3>(many), std::span<Vec3>(many));
  out << "poses moved       = " << many.size() << " Vec3s, the second " << coordinates(many[1]) << '\n';

  std::cout << out.str();

  const std::string expected =
      "a ^ b             = -e41 + e42 + e12\n"
      "a ^ b ^ c         = e423 + e431 + e412 - e321\n"
      "meet with y = 1/2 = -0.5 e1 - 0.5 e2 - e4\n"
      "as a Vec4         = 0.5 e1 + 0.5 e2 + e4 (x = 0.5, w = 1)\n"
      "o ^ d             = 2 e43\n"
      "d as a point      = 2 e3\n"
      "members of a      = x:1 y:0 z:0 w:1\n"
      "Vec3 moved        = (11, 2, 3)\n"
      "Dir3 moved        = (1, 0, 0)\n"
      "body moved        = drone (0.5, 2, 0)\n"
      "pose on Vec3      = (2, 4, 3)\n"
      "half the pose     = Pose, twice on Vec3 = (2, 4, 3)\n"
      "pose at t = 1/2   = Pose, on Vec3 = (2.82843, 2, 3)\n"
      "poses moved       = 2 Vec3s, the second (2, 4, 3)\n";
  if (out.str() != expected) {
    std::cerr << "own_types: unexpected output; expected\n" << expected;
    return 1;
  }
  return 0;
}
