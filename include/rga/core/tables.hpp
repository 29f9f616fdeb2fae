// Consteval Cayley tables, derived from the metric and the blade names of an algebra.
//
// A table entry says: blade a (op) blade b = coef * blade index. coef is an integer because
// non-unit metrics scale products; coef == 0 means the product vanishes.
#pragma once

#include "bits.hpp"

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
// written for the compilers' evaluators, which pay for every call, every std::array subscript and
// every aggregate element store: the basis is read once per algebra into plain arrays
// (flat_algebra), shared by every table and product plan, bit loops run over set bits only,
// results are written through a pointer.

// Sign of reordering canonical(a) canonical(b) into ascending order: each vector of b passes
// every vector of a with a larger index, so the parity of the swaps is that of the vectors of a
// above an odd number of vectors of b: the bits of a in the prefix parity of b shifted up by one
// (no loop: n <= 6 needs shifts up to 4).
[[nodiscard]] constexpr std::uint32_t prefix_parity_above(std::uint32_t b) {
  std::uint32_t above = b << 1;  // bit m: the parity of b's vectors below m
  above ^= above << 1;
  above ^= above << 2;
  above ^= above << 4;
  return above;
}
[[nodiscard]] constexpr int reorder_sign(std::uint32_t a, std::uint32_t b) {
  return (detail::popcount(a & prefix_parity_above(b)) & 1) ? -1 : 1;
}

// The basis of an algebra of NB blades in plain arrays: one constant per algebra (flat<A>),
// which every table and every product plan of it reads.
template <std::size_t NB>
struct flat_algebra {
  std::uint32_t mask[NB];           // blade i's vectors
  int sign[NB];                     // named blade i = sign · canonical
  std::uint8_t index_of_mask[NB];   // canonical mask -> blade
  int metric_of_mask[NB];           // the product of the metric entries of a set of vectors
  int sign_of_mask[NB];             // sign[index_of_mask[m]]
  // For the antiproducts (left(op(right a, right b))): operand i as its right complement (mask,
  // sign · complement coefficient), the product's canonical blade by mask back through the left
  // complement (coefficient, blade). The complement tables are read from these too.
  std::uint32_t anti_mask[NB];
  int anti_sign[NB], anti_sign_of_mask[NB];
  std::uint8_t anti_index_of_mask[NB];
};

template <algebra_descriptor A>
[[nodiscard]] constexpr flat_algebra<blade_count<A>> make_flat_algebra() {
  constexpr std::size_t nb = blade_count<A>;
  constexpr std::uint32_t all = nb - 1;
  flat_algebra<nb> f{};
  for (std::size_t i = 0; i < nb; ++i) {
    const std::uint32_t m = A::basis.blades[i].mask;
    f.mask[i] = m;
    f.sign[i] = A::basis.blades[i].sign;
    f.index_of_mask[i] = A::basis.index_of_mask[i];
    f.sign_of_mask[m] = f.sign[i];
  }
  f.metric_of_mask[0] = 1;
  // a set of vectors: its lowest vector's entry times the rest's product (already computed)
  for (std::size_t i = 1; i < nb; ++i)
    f.metric_of_mask[i] = A::metric[static_cast<std::size_t>(detail::countr_zero(static_cast<unsigned>(i)))] * f.metric_of_mask[i & (i - 1)];
  // u ^ right(u) = antiscalar = left(u) ^ u: the wedge of i and the complementary blade k is
  // sign_i sign_k (reordering sign) times the named antiscalar's sign, and the complement is that
  // coefficient (+-1) times blade k.
  const int antiscalar_sign = f.sign_of_mask[all];
  for (std::size_t i = 0; i < nb; ++i) {
    const std::uint32_t m = f.mask[i], c = all ^ m;
    const std::uint8_t k = f.index_of_mask[c];
    const int s = f.sign[i] * f.sign[k] * antiscalar_sign;
    f.anti_mask[i] = c;
    f.anti_sign[i] = s * reorder_sign(m, c) * f.sign[k];      // right(i) · sign of blade k
    f.anti_sign_of_mask[m] = f.sign[i] * s * reorder_sign(c, m);  // sign_i · left(i)
    f.anti_index_of_mask[m] = k;
  }
  return f;
}
template <algebra_descriptor A>
inline constexpr flat_algebra<blade_count<A>> flat = make_flat_algebra<A>();

// How a built-in binary operation's entries follow from the flat basis: the geometric product
// (exterior: the wedge, which keeps only disjoint blades), their anti-operations (De Morgan:
// left(op(right a, right b))), and the dot and antidot (only equal blades pair up, scaled by the
// metric (antidot: the antimetric) into the scalar (antiscalar)).
enum class pair_rule : std::uint8_t { geometric, exterior, anti_geometric, anti_exterior, dot, antidot };

// A non-zero entry as one integer, in the order the pairs were visited: coef · 2^24 + i · 2^16 +
// j · 2^8 + the result blade (i, j: the positions in the two operand lists).
[[nodiscard]] constexpr long long entry_coef(long long e) { return e >> 24; }

// The entries of blades ia[0..na) (op) blades ib[0..nb) under rule r: the non-zero ones, as
// records in (i, j) order into out; returns their count. The one entry function: the tables
// (every pair of blades) and the product plans (the pairs of two shapes) are both made by it.
// The pair's work is inline, with each b's mask, sign and prefix parity hoisted out of the loop.
template <std::size_t NB>
constexpr std::size_t fill_pairs(const flat_algebra<NB>& f, pair_rule r, const std::uint8_t* ia, std::size_t na,
                                 const std::uint8_t* ib, std::size_t nb, long long* out) {
  std::size_t n = 0;
  if (r == pair_rule::dot || r == pair_rule::antidot) {
    const std::uint32_t flip = r == pair_rule::dot ? 0u : static_cast<std::uint32_t>(NB - 1);
    const long long index = f.index_of_mask[flip];
    for (std::size_t i = 0; i < na; ++i)
      for (std::size_t j = 0; j < nb; ++j) {
        if (ia[i] != ib[j]) continue;
        const long long coef = f.metric_of_mask[flip ^ f.mask[ia[i]]];
        if (coef != 0) out[n++] = coef * (1ll << 24) + static_cast<long long>((i << 16) | (j << 8)) + index;
      }
    return n;
  }
  const bool anti = r == pair_rule::anti_geometric || r == pair_rule::anti_exterior;
  const bool exterior = r == pair_rule::exterior || r == pair_rule::anti_exterior;
  const std::uint32_t* const masks = anti ? f.anti_mask : f.mask;
  const int* const signs = anti ? f.anti_sign : f.sign;
  const int* const rs = anti ? f.anti_sign_of_mask : f.sign_of_mask;
  const std::uint8_t* const ri = anti ? f.anti_index_of_mask : f.index_of_mask;
  const int* const metric = f.metric_of_mask;
  std::uint32_t mb[NB], above[NB];
  int sb[NB];
  for (std::size_t j = 0; j < nb; ++j) {
    mb[j] = masks[ib[j]];
    sb[j] = signs[ib[j]];
    above[j] = prefix_parity_above(mb[j]);
  }
  for (std::size_t i = 0; i < na; ++i) {
    const std::uint32_t a = masks[ia[i]];
    const int sa = signs[ia[i]];
    const long long at = static_cast<long long>(i << 16);
    for (std::size_t j = 0; j < nb; ++j) {
      const std::uint32_t common = a & mb[j];
      if (exterior && common) continue;
      const int coef = metric[common];
      if (coef == 0) continue;
      const std::uint32_t m = a ^ mb[j];
      const int sign = (detail::popcount(a & above[j]) & 1) ? -sa : sa;
      out[n++] = static_cast<long long>(sign * sb[j] * coef * rs[m]) * (1ll << 24) + at + static_cast<long long>(j << 8) + ri[m];
    }
  }
  return n;
}

// The table of a rule: every pair of blades.
template <algebra_descriptor A>
[[nodiscard]] constexpr binary_table<A> make_rule_table(pair_rule r) {
  constexpr std::size_t nb = blade_count<A>;
  std::uint8_t blades[nb];
  for (std::size_t i = 0; i < nb; ++i) blades[i] = static_cast<std::uint8_t>(i);
  long long rec[nb * nb];
  const std::size_t n = fill_pairs<nb>(flat<A>, r, blades, nb, blades, nb, rec);
  binary_table<A> t{};
  table_entry* const out = t.data();
  for (std::size_t k = 0; k < n; ++k) {
    const long long e = rec[k];
    out[((e >> 16) & 255) * nb + ((e >> 8) & 255)] = {static_cast<int>(entry_coef(e)), static_cast<std::uint8_t>(e & 255)};
  }
  return t;
}

// Complements: u ^ right(u) = antiscalar, left(u) ^ u = antiscalar.
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_complement_table(bool right) {
  // from the antiproducts' arrays: blade k = index_of_mask[anti_mask[i]], right(i) = anti_sign[i]
  // · sign_k blade k, left(i) = sign_i · anti_sign_of_mask[mask_i] blade k (signs are +-1)
  const flat_algebra<blade_count<A>>& f = flat<A>;
  unary_table<A> t{};
  table_entry* const out = t.data();
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    const std::uint8_t k = f.index_of_mask[f.anti_mask[i]];
    out[i] = {right ? f.anti_sign[i] * f.sign[k] : f.sign[i] * f.anti_sign_of_mask[f.mask[i]], k};
  }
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

// Reverse (sign by grade) and antireverse (sign by antigrade).
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_reverse_table(bool anti) {
  const std::uint32_t* const mask = flat<A>.mask;
  unary_table<A> t{};
  table_entry* const out = t.data();
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    const int grade_i = detail::popcount(mask[i]);
    const int g = anti ? static_cast<int>(A::dim) - grade_i : grade_i;
    out[i] = {((g * (g - 1) / 2) % 2) ? -1 : 1, static_cast<std::uint8_t>(i)};
  }
  return t;
}

// Metric exomorphism G (bulk): scales a blade by the product of its vectors' metric entries.
// Antimetric exomorphism (weight): by the product over the vectors it lacks. So G * antiG = det.
template <algebra_descriptor A>
[[nodiscard]] constexpr unary_table<A> make_metric_table(bool anti) {
  const flat_algebra<blade_count<A>>& f = flat<A>;
  unary_table<A> t{};
  table_entry* const out = t.data();
  const std::uint32_t flip = anti ? static_cast<std::uint32_t>(blade_count<A> - 1) : 0u;
  for (std::size_t i = 0; i < blade_count<A>; ++i)
    out[i] = {f.metric_of_mask[flip ^ f.mask[i]], static_cast<std::uint8_t>(i)};
  return t;
}

}  // namespace detail
RGA_END_NAMESPACE

RGA_BEGIN_NAMESPACE

// The operations, each a type naming its table. A binary op has binary_table<A> table<A>, a
// unary op unary_table<A> table<A>. Users can add their own the same way (a table is all an
// operation needs). The built-in binary ones also name their pair_rule, from which their tables
// and, pair by pair for just the operands' blades, their product plans are computed.
namespace ops {
struct wedge {
  static constexpr detail::pair_rule rule = detail::pair_rule::exterior;
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_rule_table<A>(rule);
};
struct geometric_product {
  static constexpr detail::pair_rule rule = detail::pair_rule::geometric;
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_rule_table<A>(rule);
};
struct antiwedge {
  static constexpr detail::pair_rule rule = detail::pair_rule::anti_exterior;
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_rule_table<A>(rule);
};
struct geometric_antiproduct {
  static constexpr detail::pair_rule rule = detail::pair_rule::anti_geometric;
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_rule_table<A>(rule);
};
struct dot {
  static constexpr detail::pair_rule rule = detail::pair_rule::dot;
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_rule_table<A>(rule);
};
struct antidot {
  static constexpr detail::pair_rule rule = detail::pair_rule::antidot;
  template <algebra_descriptor A>
  static constexpr auto table = detail::make_rule_table<A>(rule);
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
