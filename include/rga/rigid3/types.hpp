// The named types of rigid3 (API.md), declared with the reflection DSL like any user type.
#pragma once

#include "../reflect/describe.hpp"
#include "descriptor.hpp"

RGA_BEGIN_NAMESPACE

// x e1 + y e2 + z e3 + w e4; point{x, y, z} is the unit point (w = 1).
template <class T = double>
struct point {
  RGA_COMPONENTS(point, rigid3, T, (x, e1), (y, e2), (z, e3), (w, e4))
  // The unit point (x, y, z, 1).
  constexpr point(T x_, T y_, T z_) : x(x_), y(y_), z(z_), w(T(1)) {}
};

// Direction v (e41 e42 e43) and moment m (e23 e31 e12).
template <class T = double>
struct line {
  RGA_COMPONENTS(line, rigid3, T, (vx, e41), (vy, e42), (vz, e43), (mx, e23), (my, e31), (mz, e12))
};

// Normal (x, y, z) and offset w: the plane x·p + w = 0 for unit-weight points p.
template <class T = double>
struct plane {
  RGA_COMPONENTS(plane, rigid3, T, (x, e423), (y, e431), (z, e412), (w, e321))
};

template <class T = double>
struct motor {
  RGA_COMPONENTS(motor, rigid3, T, (vx, e41), (vy, e42), (vz, e43), (vw, e1234), (mx, e23), (my, e31), (mz, e12),
                 (mw, 1))
  // The identity motion: e1234.
  [[nodiscard]] static constexpr motor identity() { return motor(T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0)); }
  // Defined in rigid3/motion.hpp (included by rga.hpp); full angles and displacements.
  [[nodiscard]] static constexpr motor rotation(const line<T>& axis, T angle);
  [[nodiscard]] static constexpr motor translation(T x, T y, T z);
  [[nodiscard]] static constexpr motor screw(const line<T>& axis, T angle, T displacement);
};

template <class T = double>
struct flector {
  RGA_COMPONENTS(flector, rigid3, T, (px, e1), (py, e2), (pz, e3), (pw, e4), (gx, e423), (gy, e431), (gz, e412),
                 (gw, e321))
  // Defined in rigid3/motion.hpp (included by rga.hpp); full angles and displacements.
  [[nodiscard]] static constexpr flector reflection(const plane<T>& g);
  [[nodiscard]] static constexpr flector rotoreflection(const line<T>& axis, T angle, const plane<T>& g);
  [[nodiscard]] static constexpr flector transflection(const plane<T>& g, T x, T y, T z);
  [[nodiscard]] static constexpr flector inversion(const point<T>& p);
};

// scalar·1 + antiscalar·e1234: a homogeneous magnitude, value() = scalar / antiscalar.
template <class T = double>
struct magnitude {
  RGA_COMPONENTS(magnitude, rigid3, T, (scalar, 1), (antiscalar, e1234))
  // scalar / antiscalar (a distance, an angle's cosine, ...).
  [[nodiscard]] constexpr T value() const { return scalar / antiscalar; }
};

// CTAD for point{x, y, z} and the component constructors.
template <class T>
point(T, T, T) -> point<T>;
template <class T>
point(T, T, T, T) -> point<T>;
template <class T>
line(T, T, T, T, T, T) -> line<T>;
template <class T>
plane(T, T, T, T) -> plane<T>;
template <class T>
magnitude(T, T) -> magnitude<T>;

RGA_END_NAMESPACE

// The result types by shape (basis indices of API.md's order; tests/static/shapes.cpp checks them
// against the descriptions above).
RGA_RESULT_TYPE_SHAPE(rga::rigid3, rga::point, rga::blade_shape(1, 2, 3, 4))  // e1 e2 e3 e4
RGA_RESULT_TYPE_SHAPE(rga::rigid3, rga::line, rga::blade_shape(5, 6, 7, 8, 9, 10))  // e41 e42 e43 e23 e31 e12
RGA_RESULT_TYPE_SHAPE(rga::rigid3, rga::plane, rga::blade_shape(11, 12, 13, 14))  // e423 e431 e412 e321
RGA_RESULT_TYPE_SHAPE(rga::rigid3, rga::motor, rga::blade_shape(0, 5, 6, 7, 8, 9, 10, 15))  // 1 e41 e42 e43 e23 e31 e12 e1234
RGA_RESULT_TYPE_SHAPE(rga::rigid3, rga::flector, rga::blade_shape(1, 2, 3, 4, 11, 12, 13, 14))  // e1 e2 e3 e4 e423 e431 e412 e321
RGA_RESULT_TYPE_SHAPE(rga::rigid3, rga::magnitude, rga::blade_shape(0, 15))  // 1 e1234
