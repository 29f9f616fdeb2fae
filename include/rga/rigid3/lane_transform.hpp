// The lane form of the per-item transforms (issue 17): measured, tested (tests/test_lanes.cpp,
// bench/lanes.cpp) and not what rga::transform runs (rigid3/lane_formulas.hpp: the point formula on
// lanes; rigid3/two_stage.hpp: lines and planes in two stages).
#pragma once

#include <tuple>
#include <type_traits>

#include "../core/lane_kernel.hpp"
#include "../expr/sandwich.hpp"
#include "transform.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::motion {

// The lane form (core/lane_kernel.hpp) of a motor on a point, line or plane of one scalar type
// that takes lanes, where the cost rule of the sandwich's lane form chooses it: the sandwich's
// cells (its matrix, from X alone) in the registers of its result stage, then one shuffle of u,
// one multiply and one add per column. Not for constant evaluation.
//
// Not what transform() runs: per call the lane form costs more than the formula whenever the
// compiler cannot hoist the cells out of the caller's loop (the motor read through a pointer that the stores may alias, or
// a motor per item): 7.10 against 3.77 ns per point at -O3 -march=native, 9.62 against 4.99 at
// -O2 (bench/lanes.cpp, "large" rows), though 1.00 against 4.14 ns at -O2 when they are hoisted.
// A transform must not get twice slower by where it is called from; the batch (rigid3/batch.hpp)
// is the fast path for many items. tests/test_lanes.cpp keeps the lane form tested.
template <class X, class U>
[[nodiscard]] consteval bool lane_form_chosen() {
  using T = scalar_of<X>;
  if constexpr (std::is_same_v<T, scalar_of<U>> && lanes::lane_kernel_scalar<T>)
    return sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>::template lane_form<T>::chosen;
  else
    return false;
}
template <class X, class U>
[[nodiscard]] RGA_ALWAYS_INLINE U lane_transform(const X& x, const U& u) {
  return U(sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>::template eval_lanes<scalar_of<X>, scalar_of<X>>(std::tie(x), u));
}

}  // namespace detail::motion

RGA_END_NAMESPACE
