// The unit precondition of the 3D fast transforms (rigid3/transform.hpp, rigid3/batch.hpp): a motor
// Q = (v, vw, m, mw) or flector is unit when ‖X‖○² = |v|² + vw² = 1 and it satisfies its
// constraint v·m + vw mw = 0 (flector: g·p + pw gw = 0, the motor numbers of rigid3/transform.hpp).
// Tolerance and where it is checked: core/tolerance.hpp.
#pragma once

#include "../core/precondition.hpp"
#include "../core/tolerance.hpp"
#include "algebra.hpp"

RGA_BEGIN_NAMESPACE

namespace precondition {
struct transform_needs_unit_operator {
  static constexpr const char* what =
      "rga::transform: the motor or flector is not unit (weight norm not 1, or off its constraint): "
      "unitize or constrain it first";
};
}  // namespace precondition

namespace detail {
// The check of core/tolerance.hpp on X's motor numbers, where unit_check_active says (its test
// written out: one function template fewer for g++ to lower in every TU that transforms).
template <class Reason = precondition::transform_needs_unit_operator, class T>
constexpr void expects_unit_operator(const motor<T>& q) {
  if constexpr (unit_checked<T>)
    if (RGA_CONSTANT_EVALUATED() || runtime_unit_checks)
      expects_unit<Reason>(T(q.vx * q.vx + q.vy * q.vy + q.vz * q.vz + q.vw * q.vw),
                           T(q.vx * q.mx + q.vy * q.my + q.vz * q.mz + q.vw * q.mw),
                           T(q.mx * q.mx + q.my * q.my + q.mz * q.mz + q.mw * q.mw));
}
template <class Reason = precondition::transform_needs_unit_operator, class T>
constexpr void expects_unit_operator(const flector<T>& f) {
  if constexpr (unit_checked<T>)
    if (RGA_CONSTANT_EVALUATED() || runtime_unit_checks)
      expects_unit<Reason>(T(f.gx * f.gx + f.gy * f.gy + f.gz * f.gz + f.pw * f.pw),
                           T(f.gx * f.px + f.gy * f.py + f.gz * f.pz + f.pw * f.gw),
                           T(f.px * f.px + f.py * f.py + f.pz * f.pz + f.gw * f.gw));
}
}  // namespace detail

RGA_END_NAMESPACE
