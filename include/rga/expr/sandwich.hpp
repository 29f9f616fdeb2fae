// The fused sandwich X ⟇ u ⟇ ~X: an rga::fuse plan (fuse.hpp) of that expression, whose trace
// is computed from the tables directly (sandwich_body) rather than by expanding a tree.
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
#include <limits>
#include <type_traits>
#include <utility>

#include "../core/multivector.hpp"
#include "expression.hpp"
#include "fuse.hpp"

RGA_BEGIN_NAMESPACE

namespace detail {
// The traced body of the sandwich: X ⟇ u ⟇ antireverse(X).
//
// Its trace is computed straight from the tables instead of by fuse's general expansion (which
// builds the polynomials of x ⟇ u, multiplies them by those of ~x and combines like terms in a
// hash table): the term x_a u_j x_b lands on the blade of e_a ⟇ e_j ⟇ e_b with the product of
// the two table signs and ~x's sign for b, and x_a x_b = x_b x_a makes (a, b) and (b, a) one
// monomial. So the terms are one dense array over (a <= b, j), visited in key order: no hashing
// and no sorting. The result is the general expansion's, term for term and in the same order
// (tests/test_fuse.cpp compares the two on every pair of named shapes); only the constant
// evaluation is cheaper (a sandwich is the most used traced kernel).
struct sandwich_body {
  template <class X, class U>
  [[nodiscard]] constexpr auto operator()(const X& x, const U& u) const {
    return x * u * ~x;
  }

  // The traced form for fuse_plan: degree, groups and trace(), as fuse.hpp's expanded_body has.
  template <class Alg, shape_t SX, shape_t SU>
  struct traced_body {
    static constexpr std::size_t degree = 3, groups = 2;
    static constexpr std::size_t nb = blade_count<Alg>, nx = shape_size(SX), nu = shape_size(SU);
    static constexpr std::size_t pairs = nx * (nx + 1) / 2, entries = pairs * nu == 0 ? 1 : pairs * nu;
    // one term at most per entry (a <= b, j)
    static constexpr std::size_t capacity = pairs * nu < max_fused_terms ? pairs * nu : max_fused_terms;

    // ~x only changes signs: the antireverse table maps every blade to itself.
    static constexpr bool antireverse_keeps_blades = [] {
      for (std::size_t b = 0; b < nb; ++b)
        if (ops::antireverse::table<Alg>[b].index != b) return false;
      return true;
    }();
    static_assert(antireverse_keeps_blades, "rga: the sandwich's direct trace assumes ~x keeps every blade");

    [[nodiscard]] static constexpr trace_result<capacity, groups> trace() {
      // Variables numbered as the expansion numbers them (expand.hpp): X's slots, then u's.
      trace_context ctx(groups);
      const std::size_t x_first = ctx.open_group(nx), u_first = ctx.open_group(nu);
      const table_entry* const product = ops::geometric_antiproduct::table<Alg>.data();
      const table_entry* const antireverse = ops::antireverse::table<Alg>.data();
      std::uint8_t bx[nx == 0 ? 1 : nx] = {}, bu[nu == 0 ? 1 : nu] = {};
      for (std::size_t a = 0; a < nx; ++a) bx[a] = static_cast<std::uint8_t>(blade_at(SX, a));
      for (std::size_t j = 0; j < nu; ++j) bu[j] = static_cast<std::uint8_t>(blade_at(SU, j));
      // entry (a <= b, j) at (pair_begin[a] + b - a) * nu + j: pairs in lexicographic order
      std::size_t pair_begin[nx == 0 ? 1 : nx] = {};
      for (std::size_t a = 1; a < nx; ++a) pair_begin[a] = pair_begin[a - 1] + (nx - (a - 1));
      long long coef[entries] = {};
      std::uint8_t blade[entries] = {};
      for (std::size_t a = 0; a < nx; ++a)
        for (std::size_t j = 0; j < nu; ++j) {
          const table_entry first = product[bx[a] * nb + bu[j]];
          if (first.coef == 0) continue;
          for (std::size_t b = 0; b < nx; ++b) {
            const table_entry second = product[first.index * nb + bx[b]];
            if (second.coef == 0) continue;
            const std::size_t lo = a < b ? a : b, hi = a < b ? b : a;
            const std::size_t c = (pair_begin[lo] + hi - lo) * nu + j;
            coef[c] += static_cast<long long>(first.coef) * second.coef * antireverse[bx[b]].coef;
            blade[c] = second.index;
          }
        }
      // By blade, each blade's terms in key order (a stable counting sort of the entries, which are
      // in key order: every u_j is numbered above every x_a).
      trace_result<capacity, groups> r{};
      std::uint32_t begin[nb + 1] = {};
      for (std::size_t c = 0; c < pairs * nu; ++c)
        if (coef[c] != 0) ++begin[blade[c] + 1];
      for (std::size_t k = 0; k < nb; ++k) {
        if (begin[k + 1] != 0) r.shape |= shape_t{1} << k;
        begin[k + 1] += begin[k];
      }
      r.count = begin[nb];
      if (r.count > capacity) fused_expression_has_too_many_terms();
      for (std::size_t lo = 0; lo < nx; ++lo)
        for (std::size_t hi = lo; hi < nx; ++hi)
          for (std::size_t j = 0; j < nu; ++j) {
            const std::size_t c = (pair_begin[lo] + hi - lo) * nu + j;
            if (coef[c] == 0) continue;
            const monomial key = multiply(multiply(variable_monomial(x_first + lo), variable_monomial(x_first + hi)),
                                          variable_monomial(u_first + j));
            r.terms[begin[blade[c]]++] = {key, coef[c], blade[c]};
          }
      for (std::size_t g = 0; g <= groups; ++g) r.group_begin[g] = ctx.group_begin[g];
      return r;
    }
  };
};
template <class Alg, shape_t SX, shape_t SU>
using sandwich_plan = fuse_plan<sandwich_body, Alg, SX, SU>;

// The forms of X ⟇ u ⟇ X̰. A float program takes the quadratic lane form (expr/quadratic_lanes.hpp:
// the cells from X's registers, then the result from theirs; both stages per call, nothing left to
// hoisting), whose values are the scalar fused kernel's bit for bit. So that a float program and
// the same program in double, in a multiprecision type or in shadow<float> (its working values:
// float's; its references: the program in H) compute the same sums, every inexact floating scalar
// takes the fused kernel wherever float has the lane form, whatever the count of the eager chain
// (which also sends its intermediate through memory: the motor on a plane at -O2, 14.8 ns per call
// out of line, 48–90 inlined, the fused kernel 8.5–11.3); the lanes run where the scalar takes
// them and their cost rule holds (sandwich_runs_lanes). Other scalars (counting, intervals, dual
// numbers, symbolic, exact): the form of fewer operations, as before.
enum class sandwich_form { by_count, fused };
template <class T>
inline constexpr bool inexact_floating =
    std::numeric_limits<T>::is_specialized && !std::numeric_limits<T>::is_integer && !std::numeric_limits<T>::is_exact;

template <class X, class U>
[[nodiscard]] consteval sandwich_form sandwich_form_of() {
  using T = common_scalar_t<scalar_of<X>, scalar_of<U>>;
  // (by the common scalar alone: a float motor on a double plane sums as a double motor does)
  if constexpr (!std::is_same_v<algebra_of<X>, algebra_of<U>> || !inexact_floating<T> || !lanes::lane_kernel_scalar<float>) {
    return sandwich_form::by_count;
  } else {
    using plan = sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>;
    return plan::template quadratic_form<float, memory_positions<X>>::ok ? sandwich_form::fused : sandwich_form::by_count;
  }
}

// Whether the lanes run for scalar T (which takes the fused form): where its quadratic lane form's
// vector operations, shuffles included, are fewer than the scalar fused kernel's operations (what
// runs otherwise) and its registers fit the target's.
template <class X, class U>
[[nodiscard]] consteval bool sandwich_runs_lanes() {
  using T = scalar_of<X>;
  if constexpr (!lanes::lane_kernel_scalar<T> || !std::is_same_v<scalar_of<U>, T>) {
    return false;
  } else {
    using plan = sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>;
    using form = typename plan::template quadratic_form<T, memory_positions<X>>;
    if constexpr (!form::ok)
      return false;
    else
      return form::registers <= lanes::vector_registers && form::shuffles + form::others < plan::cost.total();
  }
}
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

  // The cells of X ⟇ u ⟇ X̰ as a linear map of u: the products of X's components, once.
  template <value X>
  constexpr explicit sandwich_operator(const X& x) {
    static_assert(std::is_same_v<algebra_of<X>, Alg>, "rga: sandwich_operator built from a value of another algebra");
    if constexpr (shape_of<X> != SX)
      static_assert(detail::shape_mismatch_report<Alg, SX, shape_of<X>>::value,
                    "rga: sandwich_operator built from an operator of another shape (the blades in shape_mismatch<...>)");
    plan::template eval_cells<T>(std::tie(x), cells);
  }

  // X ⟇ u ⟇ ~X for one operand of shape SU: the kernel's second stage.
  template <value U>
  [[nodiscard]] constexpr auto operator()(const U& u) const {
    if constexpr (shape_of<U> != SU)
      static_assert(detail::shape_mismatch_report<Alg, SU, shape_of<U>>::value,
                    "rga: sandwich_operator applied to an operand of another shape (the blades in shape_mismatch<...>)");
    return plan::template eval_result<common_scalar_t<T, scalar_of<U>>>(cells, u);
  }
};

// u ↦ X ⟇ u ⟇ X̰ for operands of shape SU, X's products computed here once.
template <shape_t SU, value X>
[[nodiscard]] constexpr auto make_sandwich_operator(const X& x) {
  return sandwich_operator<algebra_of<X>, scalar_of<X>, shape_of<X>, SU>(x);
}

// X ⟇ u ⟇ antireverse(X), holding only the blades that do not cancel.
//
// For inexact floating scalars where float has the lane form (detail::sandwich_form_of) the
// function is inlined whole: the lane form is a few dozen vector operations, whose call would pass
// the result through memory.
template <value X, value U>
  requires(detail::sandwich_form_of<X, U>() != detail::sandwich_form::by_count)
[[nodiscard]] RGA_ALWAYS_INLINE constexpr auto sandwich(const X& x, const U& u) {
  using T = common_scalar_t<scalar_of<X>, scalar_of<U>>;
  using plan = detail::sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>;
  // The lanes at run time where they pay; the scalar fused kernel, the same values bit for bit,
  // in constant evaluation and elsewhere (the positive test: core/config.hpp).
  if constexpr (detail::sandwich_runs_lanes<X, U>()) {
    if (RGA_CONSTANT_EVALUATED())
      return sandwich_operator<algebra_of<X>, T, shape_of<X>, shape_of<U>>(x)(u);
    else
      return plan::template eval_quadratic_lanes<T, T, detail::memory_positions<X>>(x, u);
  } else {
    return sandwich_operator<algebra_of<X>, T, shape_of<X>, shape_of<U>>(x)(u);
  }
}
template <value X, value U>
  requires(detail::sandwich_form_of<X, U>() == detail::sandwich_form::by_count)
[[nodiscard]] constexpr auto sandwich(const X& x, const U& u) {
  check_same_algebra<X, U>();
  // The cells in the common scalar type, as fuse computes them (a float motor on a double point
  // keeps double cells).
  using T = common_scalar_t<scalar_of<X>, scalar_of<U>>;
  // The cheaper form by total operations (for a motor on a line the eager chain, 152 operations
  // against the fused kernel's 191); either way exactly the blades that do not cancel.
  using plan = detail::sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>;
  if constexpr (detail::eager_is_cheaper<plan, decltype(detail::sandwich_body{}(lazy(x), lazy(u)))>())
    return eval_keep<plan::shape>(detail::sandwich_body{}(lazy(x), lazy(u)));
  else
    return sandwich_operator<algebra_of<X>, T, shape_of<X>, shape_of<U>>(x)(u);
}

// The result shape of a sandwich, for static checks.
template <value X, value U>
inline constexpr shape_t sandwich_shape = detail::sandwich_plan<algebra_of<X>, shape_of<X>, shape_of<U>>::shape;

RGA_END_NAMESPACE
