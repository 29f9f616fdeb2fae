// The fused sandwich X ⟇ u ⟇ ~X: rga::fuse (fuse.hpp) of that expression, nothing else.
//
// The trace expands X ⟇ u ⟇ ~X with X's slots as variables that occur twice (x_a x_b and x_b x_a
// are one monomial), so terms that cancel vanish from the result shape: a motor moving a point
// gives exactly a point. u occurs once in every term, so it is the kernel's linear argument and
// the kernel runs in two stages: the linear map u -> X ⟇ u ⟇ ~X as cells M_rj = Σ c · x_a x_b
// (the products x_a x_b are shared between cells), then out_r = Σ_j M_rj u_j.
// sandwich_operator keeps the first stage, so a batch applies one operator to many operands at
// the cost of the second stage alone.
#pragma once

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "../core/multivector.hpp"
#include "expression.hpp"
#include "fuse.hpp"

namespace rga {

namespace detail {
// The traced body of the sandwich: X ⟇ u ⟇ antireverse(X).
struct sandwich_body {
  template <class X, class U>
  constexpr auto operator()(const X& x, const U& u) const {
    return x * u * ~x;
  }
};
template <class Alg, shape_t SX, shape_t SU>
using sandwich_plan = fuse_plan<sandwich_body, Alg, SX, SU>;
}  // namespace detail

// The linear map u -> X ⟇ u ⟇ ~X for operands of shape SU, with its cells evaluated once.
//
// plan is the fused kernel's plan: plan::shape (= result_shape) and plan::size, plan::n.cells,
// and for each cell c, plan::data.cells[c].out (result slot), .in (operand slot) and .negative
// (cells[c] holds the magnitude of a cell whose terms are all negative). The cells of result slot
// s are plan::data.out_begin[s] … plan::data.out_begin[s + 1] - 1, positive cells first (.first
// marks the first).
template <class Alg, class T, shape_t SX, shape_t SU>
struct sandwich_operator {
  using plan = detail::sandwich_plan<Alg, SX, SU>;
  static_assert(plan::n.cells == 0 || plan::linear_arg == 1, "rga: the sandwich is linear in its operand");
  static constexpr shape_t result_shape = plan::shape;
  std::array<T, plan::n.cells> cells{};

  template <value X>
  constexpr explicit sandwich_operator(const X& x) {
    static_assert(std::is_same_v<algebra_of<X>, Alg>, "rga: sandwich_operator built from a value of another algebra");
    static_assert(shape_of<X> == SX, "rga: sandwich_operator built from an operator of another shape");
    plan::template eval_cells<T>(std::tie(x), cells);
  }

  // X ⟇ u ⟇ ~X for one operand of shape SU: the kernel's second stage.
  template <value U>
  constexpr auto operator()(const U& u) const {
    static_assert(shape_of<U> == SU, "rga: sandwich_operator applied to an operand of another shape");
    return plan::template eval_result<common_scalar_t<T, scalar_of<U>>>(cells, u);
  }
};

template <shape_t SU, value X>
constexpr auto make_sandwich_operator(const X& x) {
  return sandwich_operator<algebra_of<X>, scalar_of<X>, shape_of<X>, SU>(x);
}

// X ⟇ u ⟇ antireverse(X), holding only the blades that do not cancel.
template <value X, value U>
constexpr auto sandwich(const X& x, const U& u) {
  check_same_algebra<X, U>();
  // The cells in the common scalar type, as fuse computes them (a float motor on a double point
  // keeps double cells).
  using T = common_scalar_t<scalar_of<X>, scalar_of<U>>;
  return sandwich_operator<algebra_of<X>, T, shape_of<X>, shape_of<U>>(x)(u);
}

// The result shape of a sandwich, for static checks.
template <value X, value U>
inline constexpr shape_t sandwich_shape = detail::sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>::shape;

}  // namespace rga
