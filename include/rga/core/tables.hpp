// Consteval Cayley tables, derived from the metric and the blade names of an algebra.
//
// A table entry says: blade a (op) blade b = coef * blade index. coef is an integer because
// non-unit metrics scale products; coef == 0 means the product vanishes.
#pragma once

#include <bit>

#include "algebra.hpp"

RGA_BEGIN_NAMESPACE namespace detail {

struct table_entry {
  int coef = 0;
  std::uint8_t index = 0;
};

template <algebra_descriptor A>
using binary_table = std::array<table_entry, blade_count<A> * blade_count<A>>;
template <algebra_descriptor A>
using unary_table = std::array<table_entry, blade_count<A>>;

// The tables are built in constant evaluation, once per algebra and operation; the code below is
// written for the compilers' evaluators, which pay for every call and every std::array subscript:
// the basis is read once into plain arrays, bit loops run over set bits only, results are written
// through a pointer. (A product table of rigid3 took a few hundred thousand evaluation steps
// before; the umbrella header builds about a dozen tables.)

// Sign of reordering canonical(a) canonical(b) into ascending order: each vector of b passes
// every vector of a with a larger index, so the parity of the swaps is that of the vectors of a
// above an odd number of vectors of b: the bits of a in the prefix parity of b shifted up by one
// (no loop: n <= 6 needs shifts up to 4).
[[nodiscard]] constexpr int reorder_sign(std::uint32_t a, std::uint32_t b) {
  std::uint32_t above = b << 1;  // bit m: the parity of b's vectors below m
  above ^= above << 1;
  above ^= above << 2;
  above ^= above << 4;
  return (std::popcount(a & above) & 1) ? -1 : 1;
}

// The basis of A in plain arrays: mask, sign and (by mask) index of each blade, and the product
// of the metric entries of each set of vectors (by mask).
template <algebra_descriptor A>
struct flat_basis {
  std::uint32_t mask[blade_count<A>];
  int sign[blade_count<A>];
  std::uint8_t index_of_mask[blade_count<A>];
  int metric_of_mask[blade_count<A>];

  constexpr flat_basis() : mask{}, sign{}, index_of_mask{}, metric_of_mask{} {
    metric_of_mask[0] = 1;
    for (std::size_t i = 0; i < blade_count<A>; ++i) {
      mask[i] = A::basis.blades[i].mask;
      sign[i] = A::basis.blades[i].sign;
      index_of_mask[i] = A::basis.index_of_mask[i];
      // a set of vectors: its lowest vector's entry times the rest's product (already computed)
      if (i != 0) metric_of_mask[i] = A::metric[static_cast<std::size_t>(std::countr_zero(i))] * metric_of_mask[i & (i - 1)];
    }
  }

  // Product of named blades i and j under the geometric product (or, with exterior = true, the
  // wedge product, which keeps only disjoint blades).
  [[nodiscard]] constexpr table_entry product(std::size_t i, std::size_t j, bool exterior) const {
    const std::uint32_t common = mask[i] & mask[j];
    if (exterior && common) return {};
    const int coef = metric_of_mask[common];
    if (coef == 0) return {};
    const std::uint8_t k = index_of_mask[mask[i] ^ mask[j]];
    // canonical(result) = sign * named(result)
    return {sign[i] * sign[j] * reorder_sign(mask[i], mask[j]) * coef * sign[k], k};
  }
};

// The products of every pair of blades with masks ma[i], mb[j] and signs sa[i], sb[j] (named =
// sign · canonical): entry (i, j) is blade index_of_mask[m] with coefficient sa sb · (the
// reordering sign) · (the metric of the common vectors) · rs[m], m = ma ^ mb, into out[i · NB
// + j] (rs and ri: the result's sign and index by mask, so that the antiproducts map the product
// back through the left complement). The pair's work is inline, with the prefix parity of each
// b hoisted out of the loop: g++'s constant evaluator pays for every call and every step, and
// the small TU builds the ⟇ table (docs/compile_time.md).
template <std::size_t NB>
constexpr void fill_products(const std::uint32_t* ma, const int* sa, const std::uint32_t* mb, const int* sb,
                             const int* metric_of_mask, const int* rs, const std::uint8_t* ri, bool exterior,
                             table_entry* out) {
  std::uint32_t above[NB];  // bit m: the parity of b's vectors below m (see reorder_sign)
  for (std::size_t j = 0; j < NB; ++j) {
    std::uint32_t x = mb[j] << 1;
    x ^= x << 1;
    x ^= x << 2;
    x ^= x << 4;
    above[j] = x;
  }
  for (std::size_t i = 0; i < NB; ++i) {
    const std::uint32_t a = ma[i];
    for (std::size_t j = 0; j < NB; ++j) {
      const std::uint32_t common = a & mb[j];
      if (exterior && common) continue;
      const int coef = metric_of_mask[common];
      if (coef == 0) continue;
      const std::uint32_t m = a ^ mb[j];
      const int sign = (std::popcount(a & above[j]) & 1) ? -sa[i] : sa[i];
      out[i * NB + j] = {sign * sb[j] * coef * rs[m], ri[m]};
    }
  }
}

template <algebra_descriptor A>
[[nodiscard]] constexpr binary_table<A> make_product_table(bool exterior) {
  constexpr std::size_t nb = blade_count<A>;
  const flat_basis<A> basis{};
  int rs[nb] = {};  // by mask: canonical = sign · named
  for (std::size_t i = 0; i < nb; ++i) rs[basis.mask[i]] = basis.sign[i];
  binary_table<A> t{};
  fill_products<nb>(basis.mask, basis.sign, basis.mask, basis.sign, basis.metric_of_mask, rs, basis.index_of_mask,
                    exterior, t.data());
  return t;
}

// Complements: u ^ right(u) = antiscalar, left(u) ^ u = antiscalar.
template <algebra_descriptor A>
constexpr void fill_complement_table(const flat_basis<A>& basis, bool right, table_entry* out) {
  constexpr std::uint32_t all = blade_count<A> - 1;
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    const std::uint8_t k = basis.index_of_mask[all ^ basis.mask[i]];
    const table_entry w = right ? basis.product(i, k, true) : basis.product(k, i, true);
    // w.coef is +-1 times the antiscalar; the complement is (1/w.coef) blade k = w.coef blade k.
    out[i] = {w.coef, k};
  }
}
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_complement_table(bool right) {
  const flat_basis<A> basis{};
  unary_table<A> t{};
  fill_complement_table<A>(basis, right, t.data());
  return t;
}

// Composition of unary maps: (f after g)(u).
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> compose(const unary_table<A>& f, const unary_table<A>& g) {
  unary_table<A> t{};
  table_entry* const out = t.data();
  const table_entry* const fs = f.data();
  const table_entry* const gs = g.data();
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    if (gs[i].coef == 0) continue;
    const table_entry h = fs[gs[i].index];
    if (h.coef != 0) out[i] = {gs[i].coef * h.coef, h.index};
  }
  return t;
}

// De Morgan: left(op(right(a), right(b))), the anti-operation of the geometric (or, exterior =
// true, the wedge) product, computed directly rather than from that product's table, which a
// TU using only the antiproduct then never builds.
template <algebra_descriptor A>
[[nodiscard]] constexpr binary_table<A> make_anti_product_table(bool exterior) {
  constexpr std::size_t nb = blade_count<A>;
  const flat_basis<A> basis{};
  table_entry r[nb], l[nb];
  fill_complement_table<A>(basis, true, r);
  fill_complement_table<A>(basis, false, l);
  // operand i as its right complement: mask and sign (complement coefficient · named sign);
  // the product's blade by mask back through the left complement
  std::uint32_t cm[nb] = {};
  int cs[nb] = {}, rs[nb] = {};
  std::uint8_t ri[nb] = {};
  for (std::size_t i = 0; i < nb; ++i) {
    cm[i] = basis.mask[r[i].index];
    cs[i] = r[i].coef * basis.sign[r[i].index];
    rs[basis.mask[i]] = basis.sign[i] * l[i].coef;
    ri[basis.mask[i]] = l[i].index;
  }
  binary_table<A> t{};
  fill_products<nb>(cm, cs, cm, cs, basis.metric_of_mask, rs, ri, exterior, t.data());
  return t;
}

// Reverse (sign by grade) and antireverse (sign by antigrade).
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_reverse_table(bool anti) {
  const flat_basis<A> basis{};
  unary_table<A> t{};
  table_entry* const out = t.data();
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    const int grade_i = std::popcount(basis.mask[i]);
    const int g = anti ? static_cast<int>(A::dim) - grade_i : grade_i;
    out[i] = {((g * (g - 1) / 2) % 2) ? -1 : 1, static_cast<std::uint8_t>(i)};
  }
  return t;
}

// Metric exomorphism G (bulk): scales a blade by the product of its vectors' metric entries.
// Antimetric exomorphism (weight): by the product over the vectors it lacks. So G * antiG = det.
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_metric_table(bool anti) {
  const flat_basis<A> basis{};
  unary_table<A> t{};
  table_entry* const out = t.data();
  constexpr std::uint32_t all = blade_count<A> - 1;
  for (std::size_t i = 0; i < blade_count<A>; ++i)
    out[i] = {basis.metric_of_mask[anti ? all ^ basis.mask[i] : basis.mask[i]], static_cast<std::uint8_t>(i)};
  return t;
}

// Dot (a^T G b, scalar) and antidot (a^T antiG b, antiscalar): only equal blades pair up.
template <algebra_descriptor A>
[[nodiscard]] constexpr binary_table<A> make_dot_table(bool anti) {
  const auto metric = make_metric_table<A>(anti);
  const table_entry* const g = metric.data();
  binary_table<A> t{};
  table_entry* const out = t.data();
  const auto index = static_cast<std::uint8_t>(anti ? antiscalar_index<A> : scalar_index<A>);
  for (std::size_t i = 0; i < blade_count<A>; ++i)
    if (g[i].coef != 0) out[i * blade_count<A> + i] = {g[i].coef, index};
  return t;
}

}  // namespace detail
RGA_END_NAMESPACE

RGA_BEGIN_NAMESPACE

// The operations, each a type naming its table. A binary op has binary_table<A> table<A>, a
// unary op unary_table<A> table<A>. Users can add their own the same way.
namespace ops {
struct wedge {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_product_table<A>(true);
};
struct geometric_product {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_product_table<A>(false);
};
struct antiwedge {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_anti_product_table<A>(true);
};
struct geometric_antiproduct {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_anti_product_table<A>(false);
};
struct dot {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_dot_table<A>(false);
};
struct antidot {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_dot_table<A>(true);
};

struct right_complement {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_complement_table<A>(true);
};
struct left_complement {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_complement_table<A>(false);
};
struct reverse {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_reverse_table<A>(false);
};
struct antireverse {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_reverse_table<A>(true);
};
struct bulk {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_metric_table<A>(false);
};
struct weight {
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_metric_table<A>(true);
};
struct bulk_dual {
  template <algebra_descriptor A>
  static constexpr auto table = detail::compose<A>(right_complement::table<A>, bulk::table<A>);
};
struct weight_dual {
  template <algebra_descriptor A>
  static constexpr auto table = detail::compose<A>(right_complement::table<A>, weight::table<A>);
};
struct left_bulk_dual {
  template <algebra_descriptor A>
  static constexpr auto table = detail::compose<A>(left_complement::table<A>, bulk::table<A>);
};
struct left_weight_dual {
  template <algebra_descriptor A>
  static constexpr auto table = detail::compose<A>(left_complement::table<A>, weight::table<A>);
};
}  // namespace ops

// The horizon: the right complement of the last (projective) basis vector; e321 in rigid3.
template <algebra_descriptor A>
inline constexpr std::size_t horizon_index =
    ops::right_complement::table<A>[A::basis.index_of_mask[1u << (A::dim - 1)]].index;
template <algebra_descriptor A>
inline constexpr int horizon_sign =
    ops::right_complement::table<A>[A::basis.index_of_mask[1u << (A::dim - 1)]].coef;

// attitude(a) = antiwedge(a, horizon): a unary map, one column of the antiwedge table (a direct
// call, not a lambda: g++ evaluates a lambda initializer about twice, docs/compile_time.md).
namespace detail {
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_column_table(const table_entry* binary, std::size_t column, int sign) {
  unary_table<A> t{};
  table_entry* const out = t.data();
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    const table_entry e = binary[i * blade_count<A> + column];
    out[i] = {e.coef * sign, e.index};
  }
  return t;
}
}  // namespace detail
namespace ops {
struct attitude {
  template <algebra_descriptor A>
  static constexpr auto table =
      detail::make_column_table<A>(antiwedge::table<A>.data(), horizon_index<A>, horizon_sign<A>);
};
}  // namespace ops

RGA_END_NAMESPACE
