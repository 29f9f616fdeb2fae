// Full symbolic expansion of an expression tree at compile time, for rga::fuse.
//
// Groups: argument i of a fused kernel (placeholder<.., i>) is group i; every other leaf of the
// tree (a value or a scalar met in the lambda's body) gets the next group, in depth-first order.
// Variables are numbered 1, 2, … across the groups in that order, each group's storage slots in
// turn (so a group's variables follow its slots and the basis order). The result is one
// polynomial per basis blade (a poly_set).
//
// Besides run(), each node type gives, without tracing: its number of body leaves, the highest
// degree of its terms (checked against max_degree before anything is traced) and an upper bound
// on the number of raw terms per blade (which sizes the fixed-capacity result of the trace).
#pragma once

#include <array>
#include <cstdint>
#include <tuple>

#include "../core/bits.hpp"
#include "../core/products.hpp"
#include "expression.hpp"
#include "polynomial.hpp"

RGA_BEGIN_NAMESPACE namespace detail {

template <class E>
struct expand;

// A divisor met in a fused body: its variable is 1 / s, computed in the kernel's scalar type
// (not in the divisor's own, which may be int).
template <class S>
struct reciprocal_of {
  using reciprocal_tag = void;
  S s;
};

// Reaching this in constant evaluation means that a fused expression has more than 255 scalar
// variables (argument slots plus body leaves).
inline void fused_expression_has_too_many_variables() {}

// The variables of the groups traced so far: group g holds ids group_begin[g] … group_begin[g + 1] - 1.
// (A buffer sized by the group count, which the plan knows: no <vector> in every TU.)
struct trace_context {
  buffer<std::uint16_t> group_begin;  // groups + 1 entries; ids start at 1
  std::size_t opened = 0;

  constexpr explicit trace_context(std::size_t groups) : group_begin(groups + 1) { group_begin[0] = 1; }

  // Opens the next group with n variables; returns its first id.
  constexpr std::size_t open_group(std::size_t n) {
    const std::size_t first = group_begin[opened];
    if (first + n > max_variables + 1) fused_expression_has_too_many_variables();
    group_begin[++opened] = static_cast<std::uint16_t>(first + n);
    return first;
  }
};

// The raw (uncombined) term counts per blade, saturated: a bound on what a node can produce.
using term_bound = std::array<std::uint64_t, 64>;
inline constexpr std::uint64_t bound_cap = std::uint64_t{1} << 40;
[[nodiscard]] constexpr std::uint64_t saturated(std::uint64_t x) { return x < bound_cap ? x : bound_cap; }
// x · y for two saturated bounds, saturated without wrapping (x, y ≤ bound_cap).
[[nodiscard]] constexpr std::uint64_t saturated_product(std::uint64_t x, std::uint64_t y) {
  return (y != 0 && x > bound_cap / y) ? bound_cap : x * y;
}

template <class Alg, shape_t S>
[[nodiscard]] constexpr term_bound shape_bound() {
  term_bound b{};
  for (std::size_t k = 0; k < blade_count<Alg>; ++k) b[k] = has_blade(S, k) ? 1 : 0;
  return b;
}

// Variables first, …, first + size(S) - 1 on the blades of S.
template <class Alg, shape_t S>
[[nodiscard]] constexpr poly_set variables_poly_set(std::size_t first) {
  poly_set p{buffer<poly_term>(shape_size(S), uninitialized), buffer<std::uint32_t>(blade_count<Alg> + 1)};
  for (std::size_t k = 0, slot = 0; k < blade_count<Alg>; ++k) {
    if (has_blade(S, k)) p.terms[slot] = {variable_monomial(first + slot), 1}, ++slot;
    p.begin[k + 1] = static_cast<std::uint32_t>(slot);
  }
  return p;
}

template <value V>
struct expand<leaf<V>> {
  using algebra = algebra_of<V>;
  [[nodiscard]] static constexpr auto collect(const leaf<V>& n) { return std::tuple<V>(n.v); }

  static constexpr std::size_t leaves = 1;
  static constexpr std::size_t degree = 1;
  [[nodiscard]] static constexpr term_bound bound() { return shape_bound<algebra, shape_of<V>>(); }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) {
    return variables_poly_set<algebra, shape_of<V>>(ctx.open_group(shape_size(shape_of<V>)));
  }
};
template <class Alg, shape_t S, std::size_t I>
struct expand<placeholder<Alg, S, I>> {
  using algebra = Alg;
  [[nodiscard]] static constexpr auto collect(const placeholder<Alg, S, I>&) { return std::tuple<>(); }

  static constexpr std::size_t leaves = 0;
  static constexpr std::size_t degree = 1;
  [[nodiscard]] static constexpr term_bound bound() { return shape_bound<Alg, S>(); }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) { return variables_poly_set<Alg, S>(ctx.group_begin[I]); }
};
template <class Op, class L, class R>
struct expand<binary_node<Op, L, R>> {
  using algebra = typename expand<L>::algebra;
  static constexpr std::size_t nb = blade_count<algebra>;
  [[nodiscard]] static constexpr auto collect(const binary_node<Op, L, R>& n) {
    return std::tuple_cat(expand<L>::collect(n.l), expand<R>::collect(n.r));
  }

  static constexpr std::size_t leaves = expand<L>::leaves + expand<R>::leaves;
  static constexpr std::size_t degree = expand<L>::degree + expand<R>::degree;
  [[nodiscard]] static constexpr term_bound bound() {
    const term_bound l = expand<L>::bound(), r = expand<R>::bound();
    const table_entry* const table = Op::template table<algebra>.data();
    const shape_t* const rows = nonzero_rows<Op, algebra>.data();
    shape_t rs = 0;
    for (std::size_t b = 0; b < nb; ++b)
      if (r[b] != 0) rs |= shape_t{1} << b;
    term_bound out{};
    for (std::size_t a = 0; a < nb; ++a) {
      if (l[a] == 0) continue;
      for (shape_t y = rows[a] & rs; y != 0; y &= y - 1) {
        const std::size_t b = static_cast<std::size_t>(detail::countr_zero(y));
        const table_entry e = table[a * nb + b];
        out[e.index] = saturated(out[e.index] + saturated_product(l[a], r[b]));
      }
    }
    return out;
  }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) {
    const poly_set l = expand<L>::run(ctx);
    const poly_set r = expand<R>::run(ctx);
    const table_entry* const table = Op::template table<algebra>.data();
    const poly_term *const lt = l.terms.data(), *const rt = r.terms.data();
    const std::uint32_t *const lb = l.begin.data(), *const rb = r.begin.data();
    const shape_t* const rows = nonzero_rows<Op, algebra>.data();
    // Only the blade pairs with terms on both sides and a non-zero product (the shapes' masks).
    shape_t ls = 0, rs = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      if (lb[b] != lb[b + 1]) ls |= shape_t{1} << b;
      if (rb[b] != rb[b + 1]) rs |= shape_t{1} << b;
    }
    std::size_t raw = 0;
    for (shape_t x = ls; x != 0; x &= x - 1) {
      const std::size_t a = static_cast<std::size_t>(detail::countr_zero(x));
      for (shape_t y = rows[a] & rs; y != 0; y &= y - 1) {
        const std::size_t b = static_cast<std::size_t>(detail::countr_zero(y));
        raw += std::size_t(lb[a + 1] - lb[a]) * std::size_t(rb[b + 1] - rb[b]);
      }
    }
    term_accumulator acc(raw);
    for (shape_t x = ls; x != 0; x &= x - 1) {
      const std::size_t a = static_cast<std::size_t>(detail::countr_zero(x));
      for (shape_t y = rows[a] & rs; y != 0; y &= y - 1) {
        const std::size_t b = static_cast<std::size_t>(detail::countr_zero(y));
        const table_entry e = table[a * nb + b];
        for (std::uint32_t i = lb[a]; i < lb[a + 1]; ++i) {
          const monomial x = lt[i].key;
          const long long c = e.coef * lt[i].coef;
          for (std::uint32_t j = rb[b]; j < rb[b + 1]; ++j) acc.add(e.index, multiply(x, rt[j].key), c * rt[j].coef);
        }
      }
    }
    return acc.finish(nb);
  }
};
template <class Op, class E>
struct expand<unary_node<Op, E>> {
  using algebra = typename expand<E>::algebra;
  static constexpr std::size_t nb = blade_count<algebra>;
  [[nodiscard]] static constexpr auto collect(const unary_node<Op, E>& n) { return expand<E>::collect(n.e); }

  static constexpr std::size_t leaves = expand<E>::leaves;
  static constexpr std::size_t degree = expand<E>::degree;
  [[nodiscard]] static constexpr term_bound bound() {
    const term_bound x = expand<E>::bound();
    const auto& table = Op::template table<algebra>;
    term_bound out{};
    for (std::size_t a = 0; a < nb; ++a)
      if (table[a].coef != 0) out[table[a].index] = saturated(out[table[a].index] + x[a]);
    return out;
  }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) {
    const poly_set x = expand<E>::run(ctx);
    const auto& table = Op::template table<algebra>;
    term_accumulator acc(x.terms.size());
    const poly_term* const xt = x.terms.data();
    for (std::size_t a = 0; a < nb; ++a)
      if (const auto e = table[a]; e.coef != 0)
        for (std::uint32_t i = x.begin[a]; i < x.begin[a + 1]; ++i) acc.add(e.index, xt[i].key, e.coef * xt[i].coef);
    return acc.finish(nb);
  }
};
template <bool Sub, class L, class R>
struct expand<sum_node<Sub, L, R>> {
  using algebra = typename expand<L>::algebra;
  static constexpr std::size_t nb = blade_count<algebra>;
  [[nodiscard]] static constexpr auto collect(const sum_node<Sub, L, R>& n) {
    return std::tuple_cat(expand<L>::collect(n.l), expand<R>::collect(n.r));
  }

  static constexpr std::size_t leaves = expand<L>::leaves + expand<R>::leaves;
  static constexpr std::size_t degree = expand<L>::degree > expand<R>::degree ? expand<L>::degree : expand<R>::degree;
  [[nodiscard]] static constexpr term_bound bound() {
    term_bound l = expand<L>::bound();
    const term_bound r = expand<R>::bound();
    for (std::size_t b = 0; b < nb; ++b) l[b] = saturated(l[b] + r[b]);
    return l;
  }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) {
    const poly_set l = expand<L>::run(ctx);
    const poly_set r = expand<R>::run(ctx);
    term_accumulator acc(l.terms.size() + r.terms.size());
    const poly_term *const lt = l.terms.data(), *const rt = r.terms.data();
    for (std::size_t b = 0; b < nb; ++b) {
      for (std::uint32_t i = l.begin[b]; i < l.begin[b + 1]; ++i) acc.add(b, lt[i].key, lt[i].coef);
      for (std::uint32_t i = r.begin[b]; i < r.begin[b + 1]; ++i) acc.add(b, rt[i].key, Sub ? -rt[i].coef : rt[i].coef);
    }
    return acc.finish(nb);
  }
};
template <class E>
struct expand<negate_node<E>> {
  using algebra = typename expand<E>::algebra;
  [[nodiscard]] static constexpr auto collect(const negate_node<E>& n) { return expand<E>::collect(n.e); }

  static constexpr std::size_t leaves = expand<E>::leaves;
  static constexpr std::size_t degree = expand<E>::degree;
  [[nodiscard]] static constexpr term_bound bound() { return expand<E>::bound(); }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) {
    poly_set x = expand<E>::run(ctx);
    for (std::size_t i = 0; i < x.terms.size(); ++i) x.terms[i].coef = -x.terms[i].coef;
    return x;
  }
};
// The scalar (or its reciprocal, for a division) is one more variable: multiplying every term
// by it keeps the terms distinct, so nothing is combined.
template <class E, class S, bool Div>
struct expand<scaled_node<E, S, Div>> {
  using algebra = typename expand<E>::algebra;
  [[nodiscard]] static constexpr auto collect(const scaled_node<E, S, Div>& n) {
    if constexpr (Div)
      return std::tuple_cat(expand<E>::collect(n.e), std::tuple<reciprocal_of<S>>(reciprocal_of<S>{n.s}));
    else
      return std::tuple_cat(expand<E>::collect(n.e), std::tuple<S>(n.s));
  }

  static constexpr std::size_t leaves = expand<E>::leaves + 1;
  static constexpr std::size_t degree = expand<E>::degree + 1;
  [[nodiscard]] static constexpr term_bound bound() { return expand<E>::bound(); }
  [[nodiscard]] static constexpr poly_set run(trace_context& ctx) {
    poly_set x = expand<E>::run(ctx);
    const monomial s = variable_monomial(ctx.open_group(1));
    for (std::size_t i = 0; i < x.terms.size(); ++i) x.terms[i].key = multiply(x.terms[i].key, s);
    return x;
  }
};

// The leaf values in the same depth-first order, by value (a division's leaf is 1 / s).
template <class E>
[[nodiscard]] constexpr auto collect_leaves(const E& e) {
  return expand<E>::collect(e);
}

}  // namespace detail
RGA_END_NAMESPACE
