// Products and unary maps for any shapes: a consteval term list per (op, shapes), expanded by
// index sequences into straight-line code with one multiply per non-zero term.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "bits.hpp"
#include "kernel.hpp"
#include "lane_kernel.hpp"
#include "multivector.hpp"
#include "packed_kernel.hpp"
#include "split_scalar.hpp"
#include "tables.hpp"

RGA_BEGIN_NAMESPACE

namespace detail {

// A product's terms are kernel terms (core/kernel.hpp): coef * a[sa] * b[sb] (binary) or
// coef * a[sa] (unary) into result slot `slot`.
using term = kernel_term;

// A plan: the result shape, the operand blades that reach it, and its terms grouped by result
// slot (positive terms first within a slot, so a slot starts with a product and never with a
// negation unless all its terms are negative). Capacity: the number of operand blade pairs.
// The fixed part is a base, so that the placement of the terms (place_terms, the larger part of
// a plan's code) depends on the algebra's blade count only, not on the capacity: one
// instantiation serves plans of every size (each function template instantiated costs g++ about
// as much as evaluating a small plan, docs/compile_time.md).
struct plan_head {
  shape_t shape = 0, needed_a = 0, needed_b = 0;
  std::size_t count = 0;
};
template <std::size_t Cap>
struct plan_data : plan_head {
  term terms[Cap == 0 ? 1 : Cap] = {};
};

// The blades of a shape, ascending, into out; returns their count.
constexpr std::size_t blades_in(shape_t s, std::uint8_t* out) {
  std::size_t n = 0;
  for (; s != 0; s &= s - 1) out[n++] = static_cast<std::uint8_t>(detail::countr_zero(s));
  return n;
}

// A plan from its non-zero entries (records as fill_pairs writes them: coef, the operands'
// positions i and j in their lists ia and ib, the result blade), in the order the pairs were
// visited, keeping only the result blades in keep: counted by result blade, then placed by slot.
template <std::size_t NB>
constexpr void place_terms(const long long* rec, std::size_t n, const std::uint8_t* ia, const std::uint8_t* ib, bool binary,
                           shape_t keep, plan_head& p, term* terms) {
  std::uint16_t positives[NB] = {}, totals[NB] = {};
  const bool keep_all = keep == ~shape_t{0};
  for (std::size_t k = 0; k < n; ++k) {
    const long long e = rec[k];
    const std::size_t index = static_cast<std::size_t>(e & 255);
    if (!keep_all && !((keep >> index) & 1u)) continue;
    ++totals[index];
    if (e > 0) ++positives[index];
  }
  std::uint16_t begin[NB], next_positive[NB], next_negative[NB];
  std::uint8_t slot[NB];
  std::uint16_t at = 0, s = 0;
  for (std::size_t b = 0; b < NB; ++b) {
    if (totals[b] == 0) continue;
    p.shape |= shape_t{1} << b;
    begin[b] = next_positive[b] = at;
    next_negative[b] = static_cast<std::uint16_t>(at + positives[b]);
    at = static_cast<std::uint16_t>(at + totals[b]);
    slot[b] = static_cast<std::uint8_t>(s++);
  }
  p.count = at;
  // a slot's first term is the one at its beginning (its first positive one, if any)
  for (std::size_t k = 0; k < n; ++k) {
    const long long e = rec[k];
    const std::size_t index = static_cast<std::size_t>(e & 255);
    if (!keep_all && !((keep >> index) & 1u)) continue;
    const std::uint16_t t = e > 0 ? next_positive[index]++ : next_negative[index]++;
    const std::uint32_t i = static_cast<std::uint32_t>((e >> 16) & 255), j = static_cast<std::uint32_t>((e >> 8) & 255);
    terms[t] = {i, binary ? j : no_operand, slot[index], t == begin[index], entry_coef(e)};
    p.needed_a |= shape_t{1} << ia[i];
    if (binary) p.needed_b |= shape_t{1} << ib[j];
  }
}

// The plan of one product (binary) or unary map from its table (NB blades; a binary table has
// rows of NB entries, a unary table one entry per blade) for operand shapes sa (and sb), keeping
// only the result blades in keep: the path of the unary maps and of user operations. The shapes
// are arguments, not template parameters, so a new pair of shapes costs one constant evaluation
// and no instantiation. Written for the compilers' constant evaluators: plain arrays (no
// operator[] calls), builtins for the bit scans.
template <std::size_t Cap, std::size_t NB>
[[nodiscard]] constexpr plan_data<Cap> compute_plan(const table_entry* table, const shape_t* rows, shape_t sa, shape_t sb, bool binary,
                                                    shape_t keep) {
  std::uint8_t ia[NB], ib[NB];
  const std::size_t na = blades_in(sa, ia);
  blades_in(sb, ib);
  long long rec[Cap == 0 ? 1 : Cap];
  std::size_t n = 0;
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t a = ia[i];
    const long long at = static_cast<long long>(i << 16);
    if (!binary) {
      const table_entry e = table[a];
      if (e.coef != 0) rec[n++] = e.coef * (1ll << 24) + at + e.index;
      continue;
    }
    // The blades b of sb whose product with a is non-zero (rows[a], from the table). No helper
    // lambda: a call is a step of the evaluator.
    for (shape_t y = rows[a] & sb; y != 0; y &= y - 1) {
      const std::size_t b = static_cast<std::size_t>(detail::countr_zero(y));
      const long long j = detail::popcount(sb & ((shape_t{2} << b) - 1)) - 1;
      const table_entry e = table[a * NB + b];
      rec[n++] = e.coef * (1ll << 24) + at + j * 256 + e.index;
    }
  }
  plan_data<Cap> p{};
  place_terms<NB>(rec, n, ia, ib, binary, keep, p, p.terms);
  return p;
}

// The plan of a built-in binary operation for operand shapes sa, sb: the entries of just the pairs
// of sa x sb, from the algebra's flat basis and the operation's rule (fill_pairs, the function
// its table is made by), without the table: the same terms in the same order as compute_plan
// gives from the table (tests/static/tables.cpp).
template <std::size_t Cap, std::size_t NB>
[[nodiscard]] constexpr plan_data<Cap> compute_rule_plan(const flat_algebra<NB>& f, pair_rule r, shape_t sa, shape_t sb,
                                                         shape_t keep) {
  std::uint8_t ia[NB], ib[NB];
  const std::size_t na = blades_in(sa, ia), nb = blades_in(sb, ib);
  long long rec[Cap == 0 ? 1 : Cap];
  const std::size_t n = fill_pairs<NB>(f, r, ia, na, ib, nb, rec);
  plan_data<Cap> p{};
  place_terms<NB>(rec, n, ia, ib, true, keep, p, p.terms);
  return p;
}

// For a binary table: rows[a] = the blades b with a non-zero product a (op) b, so that a plan
// (and expr/expand.hpp) visits only the pairs that give a term (a dot product of two motors: 8
// pairs of 64). The variables below are initialized by direct calls, not lambdas: g++ evaluates
// a lambda initializer about twice (docs/compile_time.md).
template <std::size_t NB>
[[nodiscard]] constexpr std::array<shape_t, NB> make_nonzero_rows(const table_entry* t, std::size_t size) {
  std::array<shape_t, NB> r{};
  shape_t* const out = r.data();
  if (size == NB * NB)
    for (std::size_t a = 0; a < NB; ++a)
      for (std::size_t b = 0; b < NB; ++b)
        if (t[a * NB + b].coef != 0) out[a] |= shape_t{1} << b;
  return r;
}
template <class Op, class Alg>
inline constexpr std::array<shape_t, blade_count<Alg>> nonzero_rows =
    make_nonzero_rows<blade_count<Alg>>(Op::template table<Alg>.data(), Op::template table<Alg>.size());

// A binary operation that names a pair_rule (the built-in ones): its plans are computed pair by
// pair (compute_rule_plan), any other operation's from its table.
template <class Op>
concept has_pair_rule = requires {
  { Op::rule } -> std::convertible_to<pair_rule>;
};

// The plan's data: from the table (unary maps, user operations) or by the rule. A class per
// source, so that a rule's plan never names, and so never builds, the operation's table.
template <class Alg, class Op, std::size_t Cap, shape_t SA, shape_t SB, shape_t Keep, bool Binary, bool Rule>
struct plan_source {
  static constexpr plan_data<Cap> data = compute_plan<Cap, blade_count<Alg>>(
      Op::template table<Alg>.data(), nonzero_rows<Op, Alg>.data(), SA, SB, Binary, Keep);
};
template <class Alg, class Op, std::size_t Cap, shape_t SA, shape_t SB, shape_t Keep>
struct plan_source<Alg, Op, Cap, SA, SB, Keep, true, true> {
  static constexpr plan_data<Cap> data = compute_rule_plan<Cap, blade_count<Alg>>(flat<Alg>, Op::rule, SA, SB, Keep);
};

// The terms of one product (Binary) or unary map for operand shapes SA (and SB). Keep: the
// result blades wanted (an enclosing projection or target); the others are not computed.
template <class Alg, class Op, shape_t SA, shape_t SB, shape_t Keep, bool Binary>
struct product_plan {
  static constexpr const plan_data<shape_size(SA) * (Binary ? shape_size(SB) : 1)>& data =
      plan_source<Alg, Op, shape_size(SA) * (Binary ? shape_size(SB) : 1), SA, SB, Keep, Binary,
                  Binary && has_pair_rule<Op>>::data;
  static constexpr shape_t shape = data.shape;
  static constexpr std::size_t size = shape_size(shape);
  // The operand blades that reach a kept result blade (what a lazy operand must compute).
  static constexpr shape_t needed_a = data.needed_a, needed_b = data.needed_b;
  static constexpr std::size_t term_count = data.count;
  static constexpr const kernel_term* terms = data.terms;  // the term list (core/kernel.hpp)
};

template <class Alg, class Op, shape_t SA, shape_t SB, shape_t Keep = ~shape_t{0}>
using binary_plan = product_plan<Alg, Op, SA, SB, Keep, true>;
template <class Alg, class Op, shape_t SA, shape_t Keep = ~shape_t{0}>
using unary_plan = product_plan<Alg, Op, SA, 0, Keep, false>;

// The index sequence over a plan's terms.
template <class Op, shape_t Keep, class A, class B>
using binary_terms =
    std::make_index_sequence<binary_plan<algebra_of<A>, Op, shape_of<A>, shape_of<B>, Keep>::term_count>;
template <class Op, shape_t Keep, class A>
using unary_terms = std::make_index_sequence<unary_plan<algebra_of<A>, Op, shape_of<A>, Keep>::term_count>;

// Where each slot of V sits in memory, for the packed lane kernel's registers: the declaration
// (so memory) order of a named type's members, slot order for anything else.
// Named: whether member_of_slot is given (a flag, not a null test: g++ with -fsanitize=undefined
// does not fold the comparison of a static array's address with null in a constant expression).
template <std::size_t N, bool Named>
[[nodiscard]] constexpr std::array<std::uint32_t, N> make_memory_positions(const std::size_t* member_of_slot) {
  std::array<std::uint32_t, N> r{};
  std::uint32_t* const out = r.data();
  for (std::size_t k = 0; k < N; ++k) out[k] = static_cast<std::uint32_t>(Named ? member_of_slot[k] : k);
  return r;
}
// A named type's member (declaration order) of each storage slot, null for any other value.
template <class V>
inline constexpr bool has_member_order = requires {
  value_traits<V>::member_of_slot;
  V::rga_description::members();
};
template <class V>
inline constexpr const std::size_t* member_order = nullptr;
template <class V>
  requires has_member_order<V>
inline constexpr const std::size_t* member_order<V> = value_traits<V>::member_of_slot.data();
template <class V>
struct memory_positions {
  static constexpr std::array<std::uint32_t, shape_size(shape_of<V>)> pos =
      make_memory_positions<shape_size(shape_of<V>), has_member_order<V>>(member_order<V>);
  // V's object is its scalars in that order, with no padding (a packed kernel stores into it).
  static constexpr bool direct =
      requires { V::rga_description::members(); } && std::is_standard_layout_v<V> && std::is_trivially_copyable_v<V> &&
      sizeof(V) == shape_size(shape_of<V>) * sizeof(scalar_of<V>);
};

// V with scalar U: the same template (the float program's motor<float> for a motor<shadow<float>>),
// else the type a computation of V's shape in U gives.
template <class V, class U>
struct with_scalar {
  using type = result_type_t<algebra_of<V>, U, shape_of<V>>;
};
template <template <class> class X, class S, class U>
  requires value<X<U>> && (shape_of<X<U>> == shape_of<X<S>>)
struct with_scalar<X<S>, U> {
  using type = X<U>;
};
template <class Alg, class S, shape_t Shape, class U>
struct with_scalar<basic_multivector<Alg, S, Shape>, U> {
  using type = basic_multivector<Alg, U, Shape>;
};

template <class Op, shape_t Keep, class A, class B>
[[nodiscard]] constexpr auto split_product(const A& a, const B& b);

// The whole product in one function: one pack expansion over the plan's terms, in slot order
// (positive terms first within a slot, as the plan lists them). No function per slot or per term,
// and no inner lambda: the number of functions per product is what compile time grows with (each
// is a function the optimizer processes and inlines), far more than the number of terms.
// float (and double with 256-bit lanes): the packed lane kernel where the per-item rule picks it
// (core/packed_kernel.hpp; in constant evaluation its scalar rendering, the same values), else
// the column lane kernel where its rule picks it, else the scalar one; a split scalar (a shadow):
// each part by its own type's product (split_product).
template <class Op, shape_t Keep, class A, class B, std::size_t... K>
[[nodiscard]] constexpr auto binary_product(const A& a, const B& b, std::index_sequence<K...> terms) {
  using Alg = algebra_of<A>;
  using T = common_scalar_t<scalar_of<A>, scalar_of<B>>;
  using Plan = binary_plan<Alg, Op, shape_of<A>, shape_of<B>, Keep>;
  if constexpr (split_scalar<T>::split) {
    return split_product<Op, Keep>(a, b);
  } else {
    std::array<T, Plan::size> r;  // every slot is assigned by its first term
    if constexpr (lanes::lane_kernel_scalar<T>) {
      constexpr std::size_t na = shape_size(shape_of<A>), nb = shape_size(shape_of<B>);
      using R = result_type_t<Alg, T, Plan::shape>;
      using PA = memory_positions<A>;
      using PB = memory_positions<B>;
      using PR = memory_positions<R>;
      using PK = lanes::packed_kernel<T, Plan, Plan::term_count, Plan::size, na, nb, PA, PB, PR>;
      using LK = lanes::lane_kernel<T, Plan, Plan::term_count, Plan::size, na, nb>;
      if constexpr (PK::chosen_per_item) {
        T buf[Plan::size];  // in the result's memory order
        if (RGA_CONSTANT_EVALUATED()) {
          lanes::packed_eval<PK, PA, PB, Plan::size, na, nb>(buf, slot_pointers(a), slot_pointers(b));
        } else if constexpr (PR::direct) {
          R res;
          lanes::packed_emit<PK, PA, PB, Plan::size, na, nb>(static_cast<void*>(&res), a, b, lanes::packed_emit_shape<PK>{});
          return res;
        } else {
          lanes::packed_emit<PK, PA, PB, Plan::size, na, nb>(static_cast<void*>(buf), a, b, lanes::packed_emit_shape<PK>{});
        }
        [&]<std::size_t... S>(std::index_sequence<S...>) { ((r[S] = buf[PR::pos[S]]), ...); }(
            std::make_index_sequence<Plan::size>{});
        return make_result<Alg, T, Plan::shape>(r);
      } else {
        if constexpr (LK::chosen_per_item) {
          if (RGA_CONSTANT_EVALUATED())  // the positive test: core/config.hpp
            emit<T, Plan>(r.data(), slot_pointers(a), slot_pointers(b), terms);
          else
            lanes::lane_emit<LK, Plan::size, na, nb>(r.data(), slot_pointers(a), slot_pointers(b));
        } else {
          emit<T, Plan>(r.data(), slot_pointers(a), slot_pointers(b), terms);
        }
        return make_result<Alg, T, Plan::shape>(r);
      }
    } else {
      emit<T, Plan>(r.data(), slot_pointers(a), slot_pointers(b), terms);
      return make_result<Alg, T, Plan::shape>(r);
    }
  }
}

// The product of values of a split scalar (core/split_scalar.hpp): the working parts as values of
// the working type (the same named types), multiplied by that type's product, the reference parts
// by the reference type's, joined slot by slot.
template <class Op, shape_t Keep, class A, class B>
[[nodiscard]] constexpr auto split_product(const A& a, const B& b) {
  using Alg = algebra_of<A>;
  using T = common_scalar_t<scalar_of<A>, scalar_of<B>>;
  using S = split_scalar<T>;
  using AW = typename with_scalar<A, typename S::working_type>::type;
  using AH = typename with_scalar<A, typename S::reference_type>::type;
  using BW = typename with_scalar<B, typename S::working_type>::type;
  using BH = typename with_scalar<B, typename S::reference_type>::type;
  AW aw{};
  AH ah{};
  BW bw{};
  BH bh{};
  const auto split = [](const auto& x, auto& w, auto& h) {
    const auto px = slot_pointers(x);
    const auto pw = slot_pointers(w);
    const auto ph = slot_pointers(h);
    for (std::size_t k = 0; k < shape_size(shape_of<std::remove_cvref_t<decltype(x)>>); ++k) {
      const T s = convert_scalar<T>(*px.p[k]);
      *pw.p[k] = S::working(s);
      *ph.p[k] = S::reference(s);
    }
  };
  split(a, aw, ah);
  split(b, bw, bh);
  const auto w = binary_product<Op, Keep>(aw, bw, binary_terms<Op, Keep, AW, BW>{});
  const auto h = binary_product<Op, Keep>(ah, bh, binary_terms<Op, Keep, AH, BH>{});
  using Plan = binary_plan<Alg, Op, shape_of<A>, shape_of<B>, Keep>;
  std::array<T, Plan::size> r;
  const auto pw = slot_pointers(w);
  const auto ph = slot_pointers(h);
  for (std::size_t k = 0; k < Plan::size; ++k) r[k] = S::join(*pw.p[k], *ph.p[k]);
  return make_result<Alg, T, Plan::shape>(r);
}

template <class Op, shape_t Keep, class A, std::size_t... K>
[[nodiscard]] constexpr auto unary_product(const A& a, std::index_sequence<K...> terms) {
  using Alg = algebra_of<A>;
  using T = scalar_of<A>;
  using Plan = unary_plan<Alg, Op, shape_of<A>, Keep>;
  std::array<T, Plan::size> r;  // every slot is assigned by its first term
  emit<T, Plan>(r.data(), slot_pointers(a), no_second_operand{}, terms);
  return make_result<Alg, T, Plan::shape>(r);
}

}  // namespace detail

// The product Op of two values of one algebra: result shape = the blades a non-zero table entry
// reaches; an identically zero product has the empty shape.
// Keep restricts the result to those blades (the rest are not computed).
template <class Op, shape_t Keep = ~shape_t{0}, value A, value B>
[[nodiscard]] constexpr auto apply_binary(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<Op, Keep>(a, b, detail::binary_terms<Op, Keep, A, B>{});
}

// The unary map Op of a value (one table entry per blade); Keep as for apply_binary.
template <class Op, shape_t Keep = ~shape_t{0}, value A>
[[nodiscard]] constexpr auto apply_unary(const A& a) {
  return detail::unary_product<Op, Keep>(a, detail::unary_terms<Op, Keep, A>{});
}

// The result shape of a product, for static checks.
template <class Op, value A, value B>
inline constexpr shape_t product_shape = detail::binary_plan<algebra_of<A>, Op, shape_of<A>, shape_of<B>>::shape;

// The named products and maps call the kernels directly rather than through apply_binary /
// apply_unary: one function fewer per kernel to instantiate (compile time: bench/compile_time,
// every_product.cpp).
// a ∧ b, the wedge (exterior) product: join.
template <value A, value B>
[[nodiscard]] constexpr auto wedge(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<ops::wedge, ~shape_t{0}>(a, b, detail::binary_terms<ops::wedge, ~shape_t{0}, A, B>{});
}
// a ∨ b, the antiwedge product (the complement of ā ∧ b̄): meet.
template <value A, value B>
[[nodiscard]] constexpr auto antiwedge(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<ops::antiwedge, ~shape_t{0}>(a, b, detail::binary_terms<ops::antiwedge, ~shape_t{0}, A, B>{});
}
// a ⟑ b, the geometric product.
template <value A, value B>
[[nodiscard]] constexpr auto geometric_product(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<ops::geometric_product, ~shape_t{0}>(a, b, detail::binary_terms<ops::geometric_product, ~shape_t{0}, A, B>{});
}
// a ⟇ b, the geometric antiproduct (the complement of ā ⟑ b̄): composes motions.
template <value A, value B>
[[nodiscard]] constexpr auto geometric_antiproduct(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<ops::geometric_antiproduct, ~shape_t{0}>(a, b, detail::binary_terms<ops::geometric_antiproduct, ~shape_t{0}, A, B>{});
}
// a • b, the dot product: (Σ of the common blades' products times the metric) 1.
template <value A, value B>
[[nodiscard]] constexpr auto dot(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<ops::dot, ~shape_t{0}>(a, b, detail::binary_terms<ops::dot, ~shape_t{0}, A, B>{});
}
// a ∘ b, the antidot product: the complement of ā • b̄, a multiple of 𝟙.
template <value A, value B>
[[nodiscard]] constexpr auto antidot(const A& a, const B& b) {
  check_same_algebra<A, B>();
  return detail::binary_product<ops::antidot, ~shape_t{0}>(a, b, detail::binary_terms<ops::antidot, ~shape_t{0}, A, B>{});
}

// ā, the right complement: u ∧ ū = 𝟙 for every basis blade u.
template <value A>
[[nodiscard]] constexpr auto right_complement(const A& a) {
  return detail::unary_product<ops::right_complement, ~shape_t{0}>(a, detail::unary_terms<ops::right_complement, ~shape_t{0}, A>{});
}
// a̲, the left complement: u̲ ∧ u = 𝟙 for every basis blade u (the inverse of ā).
template <value A>
[[nodiscard]] constexpr auto left_complement(const A& a) {
  return detail::unary_product<ops::left_complement, ~shape_t{0}>(a, detail::unary_terms<ops::left_complement, ~shape_t{0}, A>{});
}
// ã, the reverse: each blade's vectors in reverse order, (−1)^(g(g−1)/2) for grade g.
template <value A>
[[nodiscard]] constexpr auto reverse(const A& a) {
  return detail::unary_product<ops::reverse, ~shape_t{0}>(a, detail::unary_terms<ops::reverse, ~shape_t{0}, A>{});
}
// a̰, the antireverse: (−1)^(h(h−1)/2) for antigrade h = n − g.
template <value A>
[[nodiscard]] constexpr auto antireverse(const A& a) {
  return detail::unary_product<ops::antireverse, ~shape_t{0}>(a, detail::unary_terms<ops::antireverse, ~shape_t{0}, A>{});
}
// a●, the bulk: G a (the blades without the projective vector, in a rigid algebra).
template <value A>
[[nodiscard]] constexpr auto bulk(const A& a) {
  return detail::unary_product<ops::bulk, ~shape_t{0}>(a, detail::unary_terms<ops::bulk, ~shape_t{0}, A>{});
}
// a○, the weight: 𝔾 a (the blades with the projective vector, in a rigid algebra).
template <value A>
[[nodiscard]] constexpr auto weight(const A& a) {
  return detail::unary_product<ops::weight, ~shape_t{0}>(a, detail::unary_terms<ops::weight, ~shape_t{0}, A>{});
}
// a★, the bulk dual: the right complement of a●.
template <value A>
[[nodiscard]] constexpr auto bulk_dual(const A& a) {
  return detail::unary_product<ops::bulk_dual, ~shape_t{0}>(a, detail::unary_terms<ops::bulk_dual, ~shape_t{0}, A>{});
}
// a☆, the weight dual: the right complement of a○.
template <value A>
[[nodiscard]] constexpr auto weight_dual(const A& a) {
  return detail::unary_product<ops::weight_dual, ~shape_t{0}>(a, detail::unary_terms<ops::weight_dual, ~shape_t{0}, A>{});
}
// The left bulk dual: the left complement of a●.
template <value A>
[[nodiscard]] constexpr auto left_bulk_dual(const A& a) {
  return detail::unary_product<ops::left_bulk_dual, ~shape_t{0}>(a, detail::unary_terms<ops::left_bulk_dual, ~shape_t{0}, A>{});
}
// The left weight dual: the left complement of a○.
template <value A>
[[nodiscard]] constexpr auto left_weight_dual(const A& a) {
  return detail::unary_product<ops::left_weight_dual, ~shape_t{0}>(a, detail::unary_terms<ops::left_weight_dual, ~shape_t{0}, A>{});
}
// The attitude a ∨ ē_n (ē_n the horizon: e321 in rigid3, e12 in rigid2): a flat's direction.
template <value A>
[[nodiscard]] constexpr auto attitude(const A& a) {
  return detail::unary_product<ops::attitude, ~shape_t{0}>(a, detail::unary_terms<ops::attitude, ~shape_t{0}, A>{});
}

RGA_END_NAMESPACE
