// The product plans of the built-in binary operations, computed pair by pair from the flat basis
// (detail::compute_rule_plan, without the table), against the plans the same operations get from
// their tables (detail::compute_plan, the path of unary maps and user operations): for every
// pair of blades and for pairs of multi-blade shapes, in rigid3 and rigid2, the same shape, the
// same operand blades and the same terms in the same order. The tables themselves are checked
// against the talk's tables (test_seed_tables) and here, for the antiproducts, against De Morgan
// from the product tables and the complements. And an operation given only by its table.
// If it builds, it passes.
#include <rga/core.hpp>
#include <rga/rigid2/algebra.hpp>
#include <rga/rigid3/algebra.hpp>
#include <rga/rigid3/blades.hpp>

#include <cstddef>

namespace {

using rga::shape_t;
using rga::detail::plan_data;

template <std::size_t Cap>
constexpr bool same_plan(const plan_data<Cap>& x, const plan_data<Cap>& y) {
  if (x.shape != y.shape || x.needed_a != y.needed_a || x.needed_b != y.needed_b || x.count != y.count) return false;
  for (std::size_t k = 0; k < x.count; ++k) {
    const auto &s = x.terms[k], &t = y.terms[k];
    if (s.sa != t.sa || s.sb != t.sb || s.slot != t.slot || s.first != t.first || s.coef != t.coef) return false;
  }
  return true;
}

// Every pair of single blades: the rule's plan is the table's entry (one term, or none).
template <class A, class Op>
constexpr bool every_blade_pair() {
  constexpr std::size_t nb = rga::blade_count<A>;
  const auto& table = Op::template table<A>;
  const shape_t* const rows = rga::detail::nonzero_rows<Op, A>.data();
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = 0; b < nb; ++b) {
      const shape_t sa = shape_t{1} << a, sb = shape_t{1} << b;
      const auto rule = rga::detail::compute_rule_plan<1, nb>(rga::detail::flat<A>, Op::rule, sa, sb, ~shape_t{0});
      const auto from_table = rga::detail::compute_plan<1, nb>(table.data(), rows, sa, sb, true, ~shape_t{0});
      if (!same_plan(rule, from_table)) return false;
      const auto e = table[a * nb + b];
      if (rule.count != (e.coef != 0 ? 1u : 0u)) return false;
      if (e.coef != 0 && (rule.terms[0].coef != e.coef || rule.shape != shape_t{1} << e.index)) return false;
    }
  return true;
}

// Pairs of multi-blade shapes (the named types' shapes, every blade, a few odd sets), every
// blade kept and a Keep that drops some: the terms' order within and across slots is the
// table plan's.
template <class A, class Op, std::size_t N>
constexpr bool shape_pairs(const shape_t (&shapes)[N], shape_t keep) {
  constexpr std::size_t nb = rga::blade_count<A>;
  constexpr std::size_t cap = nb * nb;
  const shape_t* const rows = rga::detail::nonzero_rows<Op, A>.data();
  for (std::size_t x = 0; x < N; ++x)
    for (std::size_t y = 0; y < N; ++y) {
      const auto rule = rga::detail::compute_rule_plan<cap, nb>(rga::detail::flat<A>, Op::rule, shapes[x], shapes[y], keep);
      const auto from_table =
          rga::detail::compute_plan<cap, nb>(Op::template table<A>.data(), rows, shapes[x], shapes[y], true, keep);
      if (!same_plan(rule, from_table)) return false;
    }
  return true;
}

// rigid3: scalar; point; line; plane; motor; flector; every blade; two odd sets.
constexpr shape_t shapes3[] = {0x0001, 0x001E, 0x07E0, 0x7800, 0x87E1, 0x781E, 0xFFFF, 0x8421, 0x3C5A};
// rigid2 (1 e1 e2 e3 e23 e31 e12 e123): scalar; point; line; motor; flector; magnitude; every
// blade; an odd set.
constexpr shape_t shapes2[] = {0x01, 0x0E, 0x70, 0x8E, 0x71, 0x81, 0xFF, 0x96};

template <class A, class Op, std::size_t N>
constexpr bool plans_agree(const shape_t (&shapes)[N]) {
  return every_blade_pair<A, Op>() && shape_pairs<A, Op>(shapes, ~shape_t{0}) && shape_pairs<A, Op>(shapes, 0x5A5A5A5A);
}

static_assert(plans_agree<rga::rigid3, rga::ops::wedge>(shapes3));
static_assert(plans_agree<rga::rigid3, rga::ops::antiwedge>(shapes3));
static_assert(plans_agree<rga::rigid3, rga::ops::geometric_product>(shapes3));
static_assert(plans_agree<rga::rigid3, rga::ops::geometric_antiproduct>(shapes3));
static_assert(plans_agree<rga::rigid3, rga::ops::dot>(shapes3));
static_assert(plans_agree<rga::rigid3, rga::ops::antidot>(shapes3));
static_assert(plans_agree<rga::rigid2, rga::ops::wedge>(shapes2));
static_assert(plans_agree<rga::rigid2, rga::ops::antiwedge>(shapes2));
static_assert(plans_agree<rga::rigid2, rga::ops::geometric_product>(shapes2));
static_assert(plans_agree<rga::rigid2, rga::ops::geometric_antiproduct>(shapes2));
static_assert(plans_agree<rga::rigid2, rga::ops::dot>(shapes2));
static_assert(plans_agree<rga::rigid2, rga::ops::antidot>(shapes2));

// The antiproducts' tables against De Morgan, left(op(right a, right b)), from the product tables
// and the complement tables; the dot and antidot against the metric maps.
template <class A, class Anti, class Op>
constexpr bool de_morgan() {
  constexpr std::size_t nb = rga::blade_count<A>;
  const auto& right = rga::ops::right_complement::table<A>;
  const auto& left = rga::ops::left_complement::table<A>;
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = 0; b < nb; ++b) {
      const auto ra = right[a], rb = right[b];
      const auto p = Op::template table<A>[ra.index * nb + rb.index];
      const auto l = left[p.index];
      const auto anti = Anti::template table<A>[a * nb + b];
      const int coef = ra.coef * rb.coef * p.coef * l.coef;
      if (anti.coef != coef || (coef != 0 && anti.index != l.index)) return false;
    }
  return true;
}
template <class A, class Dot, class Metric, std::size_t Result>
constexpr bool dot_is_metric() {
  constexpr std::size_t nb = rga::blade_count<A>;
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = 0; b < nb; ++b) {
      const auto e = Dot::template table<A>[a * nb + b];
      const int coef = a == b ? Metric::template table<A>[a].coef : 0;
      if (e.coef != coef || (coef != 0 && e.index != Result)) return false;
    }
  return true;
}
static_assert(de_morgan<rga::rigid3, rga::ops::geometric_antiproduct, rga::ops::geometric_product>());
static_assert(de_morgan<rga::rigid3, rga::ops::antiwedge, rga::ops::wedge>());
static_assert(de_morgan<rga::rigid2, rga::ops::geometric_antiproduct, rga::ops::geometric_product>());
static_assert(de_morgan<rga::rigid2, rga::ops::antiwedge, rga::ops::wedge>());
static_assert(dot_is_metric<rga::rigid3, rga::ops::dot, rga::ops::bulk, rga::scalar_index<rga::rigid3>>());
static_assert(dot_is_metric<rga::rigid3, rga::ops::antidot, rga::ops::weight, rga::antiscalar_index<rga::rigid3>>());
static_assert(dot_is_metric<rga::rigid2, rga::ops::dot, rga::ops::bulk, rga::scalar_index<rga::rigid2>>());
static_assert(dot_is_metric<rga::rigid2, rga::ops::antidot, rga::ops::weight, rga::antiscalar_index<rga::rigid2>>());

// A user operation given only by its table (no pair rule): the wedge with its operands swapped,
// b ∧ a. Its products go through the table path.
template <rga::algebra_descriptor A>
constexpr rga::detail::binary_table<A> swapped_wedge_table() {
  constexpr std::size_t nb = rga::blade_count<A>;
  rga::detail::binary_table<A> t{};
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = 0; b < nb; ++b) t[a * nb + b] = rga::ops::wedge::table<A>[b * nb + a];
  return t;
}
struct swapped_wedge {
  template <rga::algebra_descriptor A>
  static constexpr auto table = swapped_wedge_table<A>();
};
static_assert(!rga::detail::has_pair_rule<swapped_wedge> && rga::detail::has_pair_rule<rga::ops::wedge>);

// e1 (swapped ∧) e2 = e2 ∧ e1 = −e12 (index 10); e3 (swapped ∧) e12 = e12 ∧ e3 = e123 = −e321
// (index 15 is e1234; e321 is index 14, named e321 = −e123).
constexpr auto e21 = rga::apply_binary<swapped_wedge>(rga::e1, rga::e2);
static_assert(rga::shape_of<decltype(e21)> == shape_t{1} << 10);
static_assert(rga::to_dense(e21)[10] == -1);
constexpr auto e123 = rga::apply_binary<swapped_wedge>(rga::e3, rga::e12);
static_assert(rga::shape_of<decltype(e123)> == shape_t{1} << 14);
static_assert(rga::to_dense(e123)[14] == -1);
// A point (swapped ∧) a point: the built-in wedge's terms with the operands exchanged (entry
// (a, b) is the wedge's (b, a)), slot by slot.
using p3 = rga::detail::binary_plan<rga::rigid3, swapped_wedge, 0x001E, 0x001E>;
using w3 = rga::detail::binary_plan<rga::rigid3, rga::ops::wedge, 0x001E, 0x001E>;
static_assert(p3::shape == 0x07E0 && w3::shape == 0x07E0 && p3::term_count == 12 && w3::term_count == 12);
constexpr bool swapped_terms() {
  // each term of one is a term of the other with sa and sb exchanged, in the same slot
  for (std::size_t k = 0; k < 12; ++k) {
    const auto t = p3::terms[k];
    bool found = false;
    for (std::size_t m = 0; m < 12; ++m) {
      const auto w = w3::terms[m];
      found = found || (w.sa == t.sb && w.sb == t.sa && w.slot == t.slot && w.coef == t.coef);
    }
    if (!found || t.sa == t.sb) return false;
  }
  return true;
}
static_assert(swapped_terms());

}  // namespace
