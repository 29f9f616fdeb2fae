// The named types of the 2D rigid algebra (rga::rigid2: metric (1, 1, 0), basis 1 e1 e2 e3 e23 e31
// e12 e123, antiscalar e123 = e1 ∧ e2 ∧ e3), in namespace rga::planar, declared with the
// reflection DSL like any user type.
//
// Which blades each type holds is read off the algebra (docs/planar.md has the tables):
//   point     x e1 + y e2 + w e3            vectors (antigrade 2); (x/w, y/w) for w ≠ 0
//   line      x e23 + y e31 + z e12         bivectors (antigrade 1); the line x X + y Y + z = 0:
//                                           p ∧ l = (x px + y py + z pw) e123
//   motor     x e1 + y e2 + z e3 + w e123   line ⟇ line: the antiproduct of two antivectors has
//                                           antigrades 0 and 2, i.e. e123 and the vectors
//   flector   x e23 + y e31 + z e12 + w 1   line ⟇ line ⟇ line: antigrades 1 and 3
//   magnitude scalar 1 + antiscalar e123
// Motors and flectors have no geometric constraint in 2D: every value of non-zero weight
// (z² + w² for a motor, x² + y² for a flector) is a rigid motion, resp. a reflection or glide.
#pragma once

#include "../reflect/describe.hpp"
#include "descriptor.hpp"

RGA_BEGIN_NAMESPACE namespace planar {

// x e1 + y e2 + w e3; point{x, y} is the unit point (w = 1). The origin is e3.
template <class T = double>
struct point {
  RGA_COMPONENTS(point, rigid2, T, (x, e1), (y, e2), (w, e3))
  // The unit point (x, y, 1).
  constexpr point(T x_, T y_) : x(x_), y(y_), w(T(1)) {}
};

// Normal (x, y) and offset z: the line x X + y Y + z = 0 for unit-weight points (X, Y). Its
// direction (attitude) is (y, −x): p ∧ q runs from p to q and has the normal rotated clockwise.
template <class T = double>
struct line {
  RGA_COMPONENTS(line, rigid2, T, (x, e23), (y, e31), (z, e12))
};

// x e1 + y e2 + z e3 + w e123: weight z e3 + w e123, bulk x e1 + y e2.
template <class T = double>
struct motor {
  RGA_COMPONENTS(motor, rigid2, T, (x, e1), (y, e2), (z, e3), (w, e123))
  // The identity motion: e123.
  [[nodiscard]] static constexpr motor identity() { return motor(T(0), T(0), T(0), T(1)); }
  // Defined in rigid2/motion.hpp (included by rga/planar.hpp); full angles, counterclockwise.
  [[nodiscard]] static constexpr motor rotation(const point<T>& center, T angle);
  [[nodiscard]] static constexpr motor translation(T x, T y);
};

// x e23 + y e31 + z e12 + w 1: a (unit) line for a reflection, plus w for a glide along it.
template <class T = double>
struct flector {
  RGA_COMPONENTS(flector, rigid2, T, (x, e23), (y, e31), (z, e12), (w, 1))
  // Defined in rigid2/motion.hpp (included by rga/planar.hpp).
  [[nodiscard]] static constexpr flector reflection(const line<T>& mirror);
  [[nodiscard]] static constexpr flector transflection(const line<T>& mirror, T distance);
};

// scalar·1 + antiscalar·e123: a homogeneous magnitude, value() = scalar / antiscalar.
template <class T = double>
struct magnitude {
  RGA_COMPONENTS(magnitude, rigid2, T, (scalar, 1), (antiscalar, e123))
  // scalar / antiscalar (a distance, an angle's cosine, ...).
  [[nodiscard]] constexpr T value() const { return scalar / antiscalar; }
};

// CTAD for point{x, y} and the component constructors.
template <class T>
point(T, T) -> point<T>;
template <class T>
point(T, T, T) -> point<T>;
template <class T>
line(T, T, T) -> line<T>;
template <class T>
motor(T, T, T, T) -> motor<T>;
template <class T>
flector(T, T, T, T) -> flector<T>;
template <class T>
magnitude(T, T) -> magnitude<T>;

}  // namespace planar
RGA_END_NAMESPACE

// The result types by shape (basis indices; tests/static/shapes.cpp checks them against the
// descriptions above).
RGA_RESULT_TYPE_SHAPE(rga::rigid2, rga::planar::point, rga::blade_shape(1, 2, 3))  // e1 e2 e3
RGA_RESULT_TYPE_SHAPE(rga::rigid2, rga::planar::line, rga::blade_shape(4, 5, 6))  // e23 e31 e12
RGA_RESULT_TYPE_SHAPE(rga::rigid2, rga::planar::motor, rga::blade_shape(1, 2, 3, 7))  // e1 e2 e3 e123
RGA_RESULT_TYPE_SHAPE(rga::rigid2, rga::planar::flector, rga::blade_shape(0, 4, 5, 6))  // 1 e23 e31 e12
RGA_RESULT_TYPE_SHAPE(rga::rigid2, rga::planar::magnitude, rga::blade_shape(0, 7))  // 1 e123
