// rga::fuse: a generic lambda traced at compile time into one minimal straight-line kernel.
//
// For each set of argument shapes the lambda runs once on placeholders, which builds an
// expression tree (expression.hpp). The tree is expanded into one polynomial per blade over
// numbered variables (expand.hpp: argument i, slot k is one variable; an argument used twice is
// the same variable), so like terms combine and terms that cancel are gone; blades whose
// polynomial vanishes leave the result shape. The kernel then evaluates:
//   nodes:  distinct products of the variables (shared prefixes), one multiply each;
//   cells:  Σ coef · node for each (result blade, variable of the linear argument);
//   result: Σ cell · u_j.
// The "linear argument" is the last argument that appears exactly once in every term (u in
// X ⟇ u ⟇ ~X); factoring it out is what turns a sandwich into a matrix times a vector. Without
// one, every cell stands alone. The lambda must be captureless (it is default-constructed).
//
// Compile time: a plan is three constant evaluations, each done once. (1) trace: the expansion,
// into a fixed-capacity list of the result's terms (the capacity is a bound on the raw term count
// computed from the shapes alone; a body may instead give its trace itself, as rga::sandwich's
// does, computed from the tables without a tree). (2) emit: nodes, terms and cells from that list, into arrays
// sized by its term count. (3) the same tables copied to their exact sizes, which the kernel
// reads. Combining like terms and finding shared nodes use hash tables, monomials are 64-bit
// keys, and the kernel is emitted with braced-list pack expansions (no fold expression grows
// with the kernel, so clang's nesting limit of 256 does not apply).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

#include "../core/bits.hpp"
#include "../core/kernel.hpp"
#include "../core/lane_kernel.hpp"
#include "../core/multivector.hpp"
#include "expand.hpp"
#include "polynomial.hpp"
#include "quadratic_lanes.hpp"

RGA_BEGIN_NAMESPACE

namespace detail {

inline constexpr std::uint32_t no_node = 0xFFFFFFFF;
inline constexpr std::uint8_t no_linear = 0xFF;
// The most result terms a trace holds (its capacity is the smaller of this and the raw bound).
inline constexpr std::size_t max_fused_terms = 8192;

// Reaching this in constant evaluation means that a fused expression has more than
// max_fused_terms distinct terms after combining like terms.
inline void fused_expression_has_too_many_terms() {}

struct traced_term {
  monomial key = 0;
  long long coef = 0;
  std::uint8_t blade = 0;
};
template <std::size_t Cap, std::size_t Groups>
struct trace_result {
  std::array<traced_term, Cap> terms{};  // by blade, then by monomial
  std::size_t count = 0;
  std::array<std::uint16_t, Groups + 1> group_begin{};
  shape_t shape = 0;
};

// A node is the product of its parent node (none: 1) and a variable (an index into the
// gathered variables); a term |coef| · node; a cell Σ ± terms, times operand slot `in`.
struct fuse_node {
  std::uint32_t parent = no_node;
  std::uint16_t var = 0;
};
struct fuse_term {
  std::uint32_t node = no_node;  // no_node: the constant 1
  std::uint32_t cell = 0;        // the cell it is summed into
  long long coef = 1;            // the magnitude; inside a negative cell the cell carries the sign
  bool negative = false;
  bool first = false;            // the cell's first term (positive unless all are negative)
};
struct fuse_cell {
  std::uint8_t out = 0;          // result slot
  std::uint8_t in = no_linear;   // slot of the linear argument, or none
  bool negative = false;         // every term is negative: the cell holds the magnitude
  bool first = false;            // the first cell of its result slot (positive unless all are negative)
  std::uint32_t begin = 0, end = 0;  // its terms
};
struct fuse_variable {
  std::uint16_t group = 0;  // argument, or body leaf
  std::uint8_t slot = 0;
};
struct fuse_sizes {
  std::size_t nodes = 0, terms = 0, cells = 0, vars = 0;
};

template <std::size_t Nodes, std::size_t Terms, std::size_t Cells, std::size_t Vars, std::size_t Size>
struct fuse_tables {
  std::array<fuse_node, Nodes> nodes{};
  std::array<fuse_term, Terms> terms{};
  std::array<fuse_cell, Cells> cells{};         // by result slot; in each, positive cells first
  std::array<fuse_variable, Vars> vars{};       // the variables the nodes use, by id
  std::array<std::uint32_t, Size + 1> out_begin{};  // the cells of each result slot
  fuse_sizes n{};
};

// The traced form of a body F for argument shapes S: its expression tree (the lambda run on
// placeholders), expanded. What a plan needs from a body: the degree of its terms, its number
// of groups (arguments, then leaves of the body) and trace() (a trace_result of some capacity).
template <class F, class Alg, shape_t... S>
struct expanded_body {
  static constexpr std::size_t nargs = sizeof...(S);
  static constexpr std::size_t nb = blade_count<Alg>;

  using tree = decltype(as_expression([]<std::size_t... I>(std::index_sequence<I...>) {
    return F{}(placeholder<Alg, S, I>{}...);
  }(std::make_index_sequence<nargs>{})));
  static_assert(std::is_same_v<typename expr_traits<tree>::algebra_type, Alg>,
                "rga::fuse: the lambda must return a value of its arguments' algebra");
  static_assert(expand<tree>::degree <= max_degree,
                "rga::fuse: the expanded expression has terms of degree above 8 (max_degree): fuse a "
                "smaller part of it and compose the rest");

  static constexpr std::size_t degree = expand<tree>::degree;
  static constexpr std::size_t groups = nargs + expand<tree>::leaves;
  static constexpr std::size_t capacity = [] {
    const term_bound b = expand<tree>::bound();
    std::uint64_t total = 0;
    for (std::size_t k = 0; k < nb; ++k) total = saturated(total + b[k]);
    return total < max_fused_terms ? static_cast<std::size_t>(total) : max_fused_terms;
  }();

  [[nodiscard]] static constexpr trace_result<capacity, groups> trace() {
    constexpr std::array<shape_t, nargs> arg_shapes{S...};
    trace_context ctx(groups);
    for (std::size_t a = 0; a < nargs; ++a) ctx.open_group(shape_size(arg_shapes[a]));
    poly_set p = expand<tree>::run(ctx);
    sort_terms(p);
    trace_result<capacity, groups> r{};
    if (p.terms.size() > capacity) fused_expression_has_too_many_terms();
    const poly_term* const pt = p.terms.data();
    for (std::size_t b = 0; b < nb; ++b) {
      if (p.count(b) != 0) r.shape |= shape_t{1} << b;
      for (std::uint32_t i = p.begin[b]; i < p.begin[b + 1]; ++i)
        r.terms[r.count++] = {pt[i].key, pt[i].coef, static_cast<std::uint8_t>(b)};
    }
    for (std::size_t g = 0; g <= groups; ++g) r.group_begin[g] = ctx.group_begin[g];
    return r;
  }
};

// A body may give its traced form itself, as F::traced_body<Alg, S...> with degree, groups and
// trace() of the same values as expanded_body's (the sandwich: expr/sandwich.hpp); then no tree
// is built for the plan.
template <class F, class Alg, shape_t... S>
struct traced_body_of {
  using type = expanded_body<F, Alg, S...>;
};
template <class F, class Alg, shape_t... S>
  requires requires { typename F::template traced_body<Alg, S...>; }
struct traced_body_of<F, Alg, S...> {
  using type = typename F::template traced_body<Alg, S...>;
};

template <class F, class Alg, shape_t... S>
struct fuse_plan {
  static constexpr std::size_t nargs = sizeof...(S);
  static constexpr std::size_t nb = blade_count<Alg>;

  // ---- (1) trace ----
  using body = typename traced_body_of<F, Alg, S...>::type;
  static constexpr std::size_t groups = body::groups;
  static constexpr auto traced = body::trace();
  static constexpr shape_t shape = traced.shape;
  static constexpr std::size_t size = shape_size(shape);

  // The last argument that occurs exactly once in every term, or no_linear.
  [[nodiscard]] static constexpr std::size_t find_linear() {
    for (std::size_t a = nargs; a-- > 0;) {
      const std::size_t lo = traced.group_begin[a], hi = traced.group_begin[a + 1];
      bool ok = traced.count > 0;
      for (std::size_t t = 0; ok && t < traced.count; ++t) {
        std::size_t n = 0;
        const monomial m = traced.terms[t].key;
        for (std::size_t v = 0; v < degree_of(m); ++v) n += variable_at(m, v) >= lo && variable_at(m, v) < hi;
        ok = n == 1;
      }
      if (ok) return a;
    }
    return no_linear;
  }
  static constexpr std::size_t linear_arg = find_linear();

  // ---- (2) emit ----
  // A term's nodes are the prefixes of its monomial without the linear variable: at most its
  // degree, less one with a linear argument. (The bound sizes the node arrays and hash table,
  // which the constant evaluator fills element by element: an overestimate costs time.)
  static constexpr std::size_t node_degree =
      body::degree - (linear_arg != no_linear && body::degree > 0 ? 1 : 0);
  static constexpr std::size_t max_nodes = traced.count * (node_degree == 0 ? 1 : node_degree);
  static constexpr std::size_t variable_count = traced.group_begin[groups] - 1;
  using emitted_tables = fuse_tables<max_nodes, traced.count, traced.count, variable_count, size>;

  // Prefix monomials to node indices (shared prefixes are one node): a hash table.
  struct node_builder {
    emitted_tables& k;
    buffer<monomial> keys;
    buffer<std::uint32_t> index;  // node + 1; 0: empty
    std::size_t mask;
    int shift;

    constexpr explicit node_builder(emitted_tables& tables) : k(tables) {
      std::size_t n = 16;
      while (n < max_nodes + max_nodes / 2) n *= 2;  // load at most 2/3
      keys = buffer<monomial>(n, uninitialized);  // read only where index is non-zero
      index = buffer<std::uint32_t>(n);
      mask = n - 1;
      shift = 64 - detail::countr_zero(n);
    }

    [[nodiscard]] constexpr std::uint32_t node_of(monomial m) {
      if (m == 0) return no_node;
      monomial* const key = keys.data();
      std::uint32_t* const at = index.data();
      auto h = static_cast<std::size_t>((m * 0x9E3779B97F4A7C15ULL) >> shift);
      while (at[h] != 0 && key[h] != m) h = (h + 1) & mask;
      if (at[h] != 0) return at[h] - 1;
      const std::size_t d = degree_of(m);
      const std::uint32_t parent = node_of(monomial_prefix(m, d - 1));
      while (at[h] != 0) h = (h + 1) & mask;  // the parent may have taken slot h
      const auto id = static_cast<std::uint32_t>(k.n.nodes++);
      k.nodes[id] = {parent, variable_at(m, d - 1)};
      key[h] = m;
      at[h] = id + 1;
      return id;
    }
  };

  struct split_term {
    monomial rest = 0;  // the term without its linear variable
    long long coef = 0;
    std::uint8_t slot = 0;
  };

  [[nodiscard]] static constexpr emitted_tables emit() {
    emitted_tables k{};
    node_builder nodes(k);
    constexpr std::array<shape_t, nargs> arg_shapes{S...};
    constexpr bool has_linear = linear_arg != no_linear;
    constexpr std::size_t lo = has_linear ? traced.group_begin[linear_arg] : 0;
    constexpr std::size_t nlin = has_linear ? shape_size(arg_shapes[linear_arg]) : 1;

    buffer<split_term> split_buffer(traced.count, uninitialized);
    buffer<std::uint32_t> start_buffer(nlin + 1, uninitialized), next_buffer(nlin, uninitialized),
        order_buffer(traced.count, uninitialized);
    split_term* const split = split_buffer.data();
    std::uint32_t *const start = start_buffer.data(), *const next = next_buffer.data(), *const order = order_buffer.data();
    const traced_term* const terms = traced.terms.data();
    std::size_t first = 0;
    for (std::size_t s = 0; s < size; ++s) {
      k.out_begin[s] = static_cast<std::uint32_t>(k.n.cells);
      const std::size_t blade = blade_at(shape, s);
      std::size_t last = first;
      while (last < traced.count && terms[last].blade == blade) ++last;
      // this blade's terms by linear slot (a stable counting sort)
      for (std::size_t j = 0; j <= nlin; ++j) start[j] = 0;
      for (std::size_t t = first; t < last; ++t) {
        split_term x{terms[t].key, terms[t].coef, 0};
        if constexpr (has_linear)
          for (std::size_t v = 0; v < degree_of(x.rest); ++v)
            if (const std::size_t id = variable_at(x.rest, v); id >= lo && id < lo + nlin) {
              x.slot = static_cast<std::uint8_t>(id - lo);
              x.rest = remove_variable(x.rest, v);
              break;
            }
        split[t] = x;
        ++start[x.slot + 1];
      }
      for (std::size_t j = 0; j < nlin; ++j) start[j + 1] += start[j];
      for (std::size_t j = 0; j < nlin; ++j) next[j] = start[j];
      for (std::size_t t = first; t < last; ++t) order[next[split[t].slot]++] = static_cast<std::uint32_t>(t);
      // positive cells first, then the all-negative ones (which carry their sign outside)
      for (int want_negative = 0; want_negative <= 1; ++want_negative)
        for (std::size_t j = 0; j < nlin; ++j) {
          if (start[j] == start[j + 1]) continue;
          bool all_negative = true;
          for (std::size_t i = start[j]; i < start[j + 1]; ++i) all_negative = all_negative && split[order[i]].coef < 0;
          if (all_negative != (want_negative == 1)) continue;
          fuse_cell c;
          c.out = static_cast<std::uint8_t>(s);
          c.in = has_linear ? static_cast<std::uint8_t>(j) : no_linear;
          c.negative = all_negative;
          c.first = k.n.cells == k.out_begin[s];
          c.begin = static_cast<std::uint32_t>(k.n.terms);
          for (int positive = 1; positive >= 0; --positive)
            for (std::size_t i = start[j]; i < start[j + 1]; ++i) {
              const split_term& x = split[order[i]];
              const bool negative = x.coef < 0 && !all_negative;
              if (negative == (positive == 1)) continue;
              k.terms[k.n.terms] = {nodes.node_of(x.rest), static_cast<std::uint32_t>(k.n.cells),
                                    x.coef < 0 ? -x.coef : x.coef, negative, k.n.terms == c.begin};
              ++k.n.terms;
            }
          c.end = static_cast<std::uint32_t>(k.n.terms);
          k.cells[k.n.cells++] = c;
        }
      first = last;
    }
    k.out_begin[size] = static_cast<std::uint32_t>(k.n.cells);
    // the variables the nodes use, numbered in id order; node.var becomes that number
    buffer<std::uint16_t> number(variable_count + 1);
    for (std::size_t i = 0; i < k.n.nodes; ++i) number[k.nodes[i].var] = 1;
    for (std::size_t id = 1, g = 0; id <= variable_count; ++id) {
      while (traced.group_begin[g + 1] <= id) ++g;
      if (number[id] == 0) continue;
      number[id] = static_cast<std::uint16_t>(k.n.vars);
      k.vars[k.n.vars++] = {static_cast<std::uint16_t>(g), static_cast<std::uint8_t>(id - traced.group_begin[g])};
    }
    for (std::size_t i = 0; i < k.n.nodes; ++i) k.nodes[i].var = number[k.nodes[i].var];
    return k;
  }
  static constexpr emitted_tables emitted = emit();

  // ---- (3) the tables at their exact sizes ----
  static constexpr fuse_sizes n = emitted.n;
  using tables = fuse_tables<n.nodes, n.terms, n.cells, n.vars, size>;
  static constexpr tables data = [] {
    tables t{};
    for (std::size_t i = 0; i < n.nodes; ++i) t.nodes[i] = emitted.nodes[i];
    for (std::size_t i = 0; i < n.terms; ++i) t.terms[i] = emitted.terms[i];
    for (std::size_t i = 0; i < n.cells; ++i) t.cells[i] = emitted.cells[i];
    for (std::size_t i = 0; i < n.vars; ++i) t.vars[i] = emitted.vars[i];
    for (std::size_t i = 0; i <= size; ++i) t.out_begin[i] = emitted.out_begin[i];
    t.n = n;
    return t;
  }();

  // ---- (4) the three stages as kernel term lists (core/kernel.hpp) ----
  // nodes: q[N] = q[parent] · v[var] (or v[var]); cells: cell (+|−)= |coef| · q[node] (or the
  // constant |coef|), a negative cell holding its magnitude; result: out (+|−)= cell · u[in]
  // (or ± cell without a linear argument), the sign of a negative cell applied here.
  template <std::size_t N, class F2>
  struct term_list {
    static constexpr std::array<kernel_term, N> list = F2{}();
    static constexpr const kernel_term* terms = list.data();
  };
  struct node_terms_of {
    constexpr std::array<kernel_term, n.nodes> operator()() const {
      std::array<kernel_term, n.nodes> t{};
      for (std::size_t i = 0; i < n.nodes; ++i)
        t[i] = {data.nodes[i].parent, data.nodes[i].var, static_cast<std::uint32_t>(i), true, 1};
      return t;
    }
  };
  struct cell_terms_of {
    constexpr std::array<kernel_term, n.terms> operator()() const {
      std::array<kernel_term, n.terms> t{};
      for (std::size_t i = 0; i < n.terms; ++i) {
        const fuse_term& x = data.terms[i];
        t[i] = {x.node, no_operand, x.cell, x.first, x.negative ? -x.coef : x.coef};
      }
      return t;
    }
  };
  struct result_terms_of {
    constexpr std::array<kernel_term, n.cells> operator()() const {
      std::array<kernel_term, n.cells> t{};
      for (std::size_t i = 0; i < n.cells; ++i) {
        const fuse_cell& c = data.cells[i];
        t[i] = {static_cast<std::uint32_t>(i), c.in == no_linear ? no_operand : std::uint32_t(c.in), c.out, c.first,
                c.negative ? -1 : 1};
      }
      return t;
    }
  };
  using node_terms = term_list<n.nodes, node_terms_of>;
  using cell_terms = term_list<n.terms, cell_terms_of>;
  using result_terms = term_list<n.cells, result_terms_of>;

  // What the fused kernel costs per call, both stages (the eager form's cost: eager_of).
  static constexpr op_cost cost = cost_of_terms(node_terms::terms, n.nodes) +
                                  cost_of_terms(cell_terms::terms, n.terms) +
                                  cost_of_terms(result_terms::terms, n.cells);

  // ---- evaluation ----
  // Each stage is one function with one pack expansion over its items; the per-item helpers
  // (below the plan) depend on the scalar type and the item's constants alone, so kernels share
  // their instantiations (compile time grows with the number of functions, not of terms).

  // Variable V of the tables from the tuple of arguments and body leaves (indexed by group).
  template <class T, std::size_t V, class Tuple>
  [[nodiscard]] static constexpr T variable(const Tuple& args) {
    constexpr fuse_variable var = data.vars[V];
    const auto& x = std::get<var.group>(args);
    using X = std::remove_cvref_t<decltype(x)>;
    if constexpr (value<X>)
      return T(*slot_pointers(x).p[var.slot]);
    else if constexpr (requires { x.s; typename X::reciprocal_tag; }) {
      static_assert(!(std::numeric_limits<T>::is_specialized && std::numeric_limits<T>::is_integer),
                    "rga: fuse: a division in a fused body needs a non-integer kernel scalar (it "
                    "multiplies by 1 / s, which is 0 in integers); divide outside the kernel or "
                    "pass floating-point arguments");
      return T(T(1) / T(x.s));
    }
    else
      return T(x);  // a scalar leaf
  }

  // Stage 1: every cell, from all arguments but the linear one (which `args` may lack). Each pack
  // is expanded in a braced list (evaluated in order), not a fold expression, so clang's nesting
  // limit of 256 does not bound the number of variables, nodes or terms.
  template <class T, class Tuple, class Cells, std::size_t... V, std::size_t... N, std::size_t... K>
  static constexpr void eval_cells(const Tuple& args, Cells& cells, std::index_sequence<V...>, std::index_sequence<N...>,
                                   std::index_sequence<K...>) {
    std::array<T, n.vars> v{};
    std::array<T, n.nodes> q{};
    T* const vp = v.data();
    T* const qp = q.data();
    T* const cp = cells.data();
    (void)args, (void)vp, (void)qp, (void)cp;
    [[maybe_unused]] const int gathered[] = {0, (void(vp[V] = variable<T, V>(args)), 0)...};
    detail::emit<T, node_terms>(qp, qp, vp, std::index_sequence<N...>{});
    detail::emit<T, cell_terms>(cp, qp, no_second_operand{}, std::index_sequence<K...>{});
  }
  template <class T, class Tuple, class Cells>
  static constexpr void eval_cells(const Tuple& args, Cells& cells) {
    eval_cells<T>(args, cells, std::make_index_sequence<n.vars>{}, std::make_index_sequence<n.nodes>{},
                  std::make_index_sequence<n.terms>{});
  }

  // Stage 2: the result, Σ ± cell · u_in (or ± cell, without a linear argument) per result slot,
  // in R (the cells' scalar combined with u's).
  template <class R, class Cells, class U, std::size_t... C>
  [[nodiscard]] static constexpr auto eval_result(const Cells& cells, const U& u, std::index_sequence<C...>) {
    std::array<R, size> r;  // every slot is assigned by its first cell
    if constexpr (linear_arg == no_linear)
      detail::emit<R, result_terms>(r.data(), cells.data(), no_second_operand{}, std::index_sequence<C...>{});
    else
      detail::emit<R, result_terms>(r.data(), cells.data(), slot_pointers(u), std::index_sequence<C...>{});
    return make_result<Alg, R, shape>(r);
  }
  // u: the linear argument (any value when there is none).
  template <class R, class Cells, class U>
  [[nodiscard]] static constexpr auto eval_result(const Cells& cells, const U& u) {
    return eval_result<R>(cells, u, std::make_index_sequence<n.cells>{});
  }

  // ---- the lane form (core/lane_kernel.hpp), for a kernel with a linear argument ----
  // The result stage on lanes reads its cells as registers, one per column of its lane plan, so
  // the cells are computed into those positions (cell_positions) and every column takes its
  // register as it is: per item one shuffle of u, one multiply and one add per column.
  template <class T>
  struct lane_form {
    static constexpr std::size_t nu = linear_arg == no_linear ? 0 : shape_size(std::array<shape_t, nargs>{S...}[linear_arg]);
    static constexpr std::size_t W = lanes::kernel_width<T>(size > nu ? size : nu);
    using natural = lanes::lane_kernel<T, result_terms, n.cells, size, n.cells, nu, void, void, W, true>;
    static constexpr std::size_t positions = natural::lp.columns * W;
    struct cell_positions {
      static constexpr std::array<std::uint32_t, n.cells> pos = [] {
        std::array<std::uint32_t, n.cells> r{};
        for (std::size_t c = 0; c < natural::lp.columns; ++c)
          for (std::size_t l = 0; l < W; ++l)
            if (natural::lp.cols[c].term[l] != no_operand) r[natural::lp.cols[c].term[l]] = static_cast<std::uint32_t>(c * W + l);
        return r;
      }();
    };
    using result = lanes::lane_kernel<T, result_terms, n.cells, size, positions, nu, void, cell_positions, W>;
    using cells = lanes::lane_kernel<T, cell_terms, n.terms, positions, n.nodes, 0, cell_positions, void, W>;
    using scalar_cells = lanes::remapped_terms<cell_terms, n.terms, cell_positions>;
    // Lanes when the result stage takes them by the cost rule (the cells follow their own rule,
    // planned only when the nodes fit in two registers: else some column reads a third, and the
    // plan would be compile time spent for nothing).
    static constexpr bool chosen = linear_arg != no_linear && natural::lp.ok && result::chosen;
    [[nodiscard]] static constexpr bool cells_take_lanes() {
      if constexpr (n.nodes <= 2 * W)
        return cells::chosen;
      else
        return false;
    }

  };

  // ---- the quadratic lane form (expr/quadratic_lanes.hpp), for a kernel with a linear argument ----
  // The argument whose quadratic forms the cells are (every cell term c · x_a x_b, both variables
  // of that argument, which is not the linear one), or no_linear.
  static constexpr std::size_t quadratic_arg = [] {
    if (linear_arg == no_linear || n.vars == 0) return std::size_t(no_linear);
    const std::size_t g = data.vars[0].group;
    if (g >= nargs || g == linear_arg) return std::size_t(no_linear);
    for (std::size_t v = 0; v < n.vars; ++v)
      if (data.vars[v].group != g) return std::size_t(no_linear);
    for (std::size_t i = 0; i < n.terms; ++i) {
      const std::uint32_t node = data.terms[i].node;
      if (node == no_node || data.nodes[node].parent == no_node || data.nodes[data.nodes[node].parent].parent != no_node)
        return std::size_t(no_linear);
    }
    return g;
  }();
  // The two stages on lanes of T: the cells from the quadratic argument's registers (XPos::pos:
  // its slots' memory positions), the result from the cell registers and u's. The cells are laid
  // out as the result stage reads them: cell j of slot s (register g = s / W, lane s % W) at
  // column base_g + (cols_g − count_s) + j, right-aligned as plan_columns lays out every stage.
  template <class T, class XPos>
  struct quadratic_form {
    static constexpr bool quadratic = quadratic_arg != no_linear;
    static constexpr std::array<shape_t, nargs> shapes{S...};
    static constexpr std::size_t nx = quadratic ? shape_size(shapes[quadratic_arg]) : 0;
    static constexpr std::size_t nu = quadratic ? shape_size(shapes[linear_arg]) : 0;
    static constexpr std::size_t W = lanes::kernel_width<T>(size > nu ? size : nu);
    struct layout_t {
      std::array<std::uint32_t, n.cells> cell_pos{};
      std::size_t positions = 0;
    };
    static constexpr layout_t layout = [] {
      layout_t r{};
      std::size_t base = 0;
      for (std::size_t g = 0; g * W < size; ++g) {
        std::size_t cols = 0;
        for (std::size_t s = g * W; s < size && s < (g + 1) * W; ++s)
          cols = data.out_begin[s + 1] - data.out_begin[s] > cols ? data.out_begin[s + 1] - data.out_begin[s] : cols;
        for (std::size_t s = g * W; s < size && s < (g + 1) * W; ++s) {
          const std::size_t count = data.out_begin[s + 1] - data.out_begin[s];
          for (std::size_t j = 0; j < count; ++j)
            r.cell_pos[data.out_begin[s] + j] = static_cast<std::uint32_t>((base + cols - count + j) * W + s % W);
        }
        base += cols;
      }
      r.positions = base * W;
      return r;
    }();
    static constexpr std::size_t positions = layout.positions;
    // the result stage: slot s's terms cell · u_in in order
    static constexpr std::array<lanes::quad_term, n.cells> result_terms_list = [] {
      std::array<lanes::quad_term, n.cells> r{};
      for (std::size_t c = 0; c < n.cells; ++c)
        r[c] = {layout.cell_pos[c], data.cells[c].in, data.cells[c].negative};
      return r;
    }();
    static constexpr std::array<std::uint32_t, size + 1> result_begin = [] {
      std::array<std::uint32_t, size + 1> r{};
      for (std::size_t s = 0; s <= size; ++s) r[s] = data.out_begin[s];
      return r;
    }();
    // the cells: position q's terms in order, both variables as memory positions; the factor
    // every term of a cell has in common (0 in `scale`: the cell's terms differ in it)
    struct cell_terms_t {
      std::array<lanes::quad_term, n.terms> terms{};
      std::array<std::uint32_t, positions + 1> begin{};
      std::array<long long, positions> scale{};
      bool ok = true;
    };
    static constexpr cell_terms_t cell_stage = [] {
      cell_terms_t r{};
      std::array<std::int32_t, positions> cell_at{};
      for (auto& c : cell_at) c = -1;
      for (std::size_t c = 0; c < n.cells; ++c) cell_at[layout.cell_pos[c]] = static_cast<std::int32_t>(c);
      std::size_t k = 0;
      for (std::size_t q = 0; q < positions; ++q) {
        r.begin[q] = static_cast<std::uint32_t>(k);
        r.scale[q] = 1;
        if (cell_at[q] < 0) continue;
        const fuse_cell& c = data.cells[cell_at[q]];
        r.scale[q] = data.terms[c.begin].coef;
        for (std::uint32_t i = c.begin; i < c.end; ++i) {
          const fuse_term& x = data.terms[i];
          if (x.coef != r.scale[q]) r.ok = false;
          const fuse_node& nd = data.nodes[x.node];
          r.terms[k++] = {XPos::pos[data.vars[data.nodes[nd.parent].var].slot], XPos::pos[data.vars[nd.var].slot], x.negative};
        }
      }
      r.begin[positions] = static_cast<std::uint32_t>(k);
      return r;
    }();
    static constexpr std::array<long long, positions> scale = cell_stage.scale;
    static constexpr lanes::quad_plan<n.terms> cells_plan =
        lanes::plan_columns<n.terms>(cell_stage.terms.data(), cell_stage.begin.data(), positions, nx, nx, W, true);
    static constexpr lanes::quad_plan<n.cells> result_plan =
        lanes::plan_columns<n.cells>(result_terms_list.data(), result_begin.data(), size, positions, nu, W, false);
    using cells_kernel = lanes::quad_kernel<T, W, n.terms, cells_plan>;
    using result_kernel = lanes::quad_kernel<T, W, n.cells, result_plan>;
    // register position to X's slot (no_operand: padding)
    static constexpr std::array<std::uint32_t, cells_kernel::a_regs * W> slot_at = [] {
      std::array<std::uint32_t, cells_kernel::a_regs * W> r{};
      for (auto& x : r) x = no_operand;
      for (std::size_t k = 0; k < nx; ++k) r[XPos::pos[k]] = static_cast<std::uint32_t>(k);
      return r;
    }();
    static constexpr bool ok = quadratic && lanes::lane_kernel_scalar<T> && cell_stage.ok && cells_plan.ok && result_plan.ok;
    // Both stages' vector operations (the result stage reads the cell registers as they are).
    static constexpr std::size_t scalings = [] {
      std::size_t c = 0;
      for (std::size_t g = 0; g * W < positions; ++g) {
        bool any = false;
        for (std::size_t l = 0; l < W; ++l) any = any || scale[g * W + l] != 1;
        c += any ? 1 : 0;
      }
      return c;
    }();
    static constexpr std::size_t registers =
        cells_kernel::a_regs + cells_kernel::out_regs + result_kernel::b_regs + result_kernel::out_regs;
    static constexpr std::size_t shuffles = cells_plan.shuffles + result_plan.shuffles;
    static constexpr std::size_t others = cells_plan.others - cells_plan.out_regs + scalings + result_plan.others - result_plan.a_regs;
  };

  // The result stage on lanes, the tail of both lane forms: u (Nu slots) into RK's registers, the
  // result columns from the cell registers (Quadratic: RK is a quad_kernel, its plan's columns;
  // else a lane_kernel, its lane plan's), then out of the registers into the result's slots in R.
  template <class T, class R, class RK, bool Quadratic, std::size_t Nu, class U>
  [[nodiscard]] RGA_ALWAYS_INLINE static auto result_on_lanes(const typename RK::V* cell_regs, const U& u) {
    using Vec = typename RK::V;
    Vec u_regs[RK::b_regs];
    lanes::load_registers<RK, Nu>(u_regs, slot_pointers(u), std::make_index_sequence<RK::b_regs>{});
    Vec acc[RK::out_regs];
    if constexpr (Quadratic)
      lanes::quad_emit<RK>(acc, cell_regs, u_regs, std::make_index_sequence<RK::plan.columns>{});
    else
      lanes::lane_emit_registers<RK>(acc, cell_regs, u_regs, std::make_index_sequence<RK::lp.columns>{});
    T out[RK::out_regs * RK::W];
    __builtin_memcpy(out, static_cast<const void*>(acc), sizeof out);
    std::array<R, size> r;
    for (std::size_t s = 0; s < size; ++s) r[s] = out[s];
    return make_result<Alg, R, shape>(r);
  }

  // The whole kernel on one item in the quadratic lane form: x the quadratic argument, u the
  // linear one, R the result scalar.
  template <class T, class R, class XPos, class X, class U>
  [[nodiscard]] RGA_ALWAYS_INLINE static auto eval_quadratic_lanes(const X& x, const U& u) {
    using form = quadratic_form<T, XPos>;
    using cells_k = typename form::cells_kernel;
    using result_k = typename form::result_kernel;
    using Vec = typename cells_k::V;
    Vec x_regs[cells_k::a_regs];
    lanes::load_positioned<cells_k, form::slot_at>(x_regs, slot_pointers(x), std::make_index_sequence<cells_k::a_regs>{});
    Vec cell_regs[cells_k::out_regs];
    lanes::quad_emit<cells_k>(cell_regs, x_regs, x_regs, std::make_index_sequence<cells_k::plan.columns>{});
    lanes::scale_registers<cells_k, form::scale>(cell_regs, std::make_index_sequence<cells_k::out_regs>{});
    return result_on_lanes<T, R, result_k, true, form::nu>(cell_regs, u);
  }

  // The whole kernel on one item in the lane form: nodes (scalar), cells (lanes or scalar, by
  // the cost rule) into the result stage's registers, the result on lanes. R: the result scalar.
  template <class T, class R, class Tuple, class U, std::size_t... V, std::size_t... N, std::size_t... K>
  [[nodiscard]] RGA_ALWAYS_INLINE static auto eval_lanes(const Tuple& args, const U& u, std::index_sequence<V...>,
                                                         std::index_sequence<N...>, std::index_sequence<K...>) {
    using form = lane_form<T>;
    using cells_k = typename form::cells;
    using result_k = typename form::result;
    using Vec = typename result_k::V;
    std::array<T, n.vars> v{};
    std::array<T, n.nodes> q{};
    T* const vp = v.data();
    T* const qp = q.data();
    (void)args, (void)vp, (void)qp;
    [[maybe_unused]] const int gathered[] = {0, (void(vp[V] = variable<T, V>(args)), 0)...};
    detail::emit<T, node_terms>(qp, qp, vp, std::index_sequence<N...>{});
    Vec cell_regs[form::natural::lp.columns];
    if constexpr (form::cells_take_lanes()) {
      Vec node_regs[cells_k::a_regs];
      lanes::load_registers<cells_k, n.nodes>(node_regs, static_cast<const T*>(qp), std::make_index_sequence<cells_k::a_regs>{});
      const Vec none[1] = {};
      lanes::lane_emit_registers<cells_k>(cell_regs, node_regs, none, std::make_index_sequence<cells_k::lp.columns>{});
    } else {
      T c[form::positions] = {};
      detail::emit<T, typename form::scalar_cells>(c, qp, no_second_operand{}, std::index_sequence<K...>{});
      lanes::load_registers<result_k, form::positions>(cell_regs, static_cast<const T*>(c),
                                                       std::make_index_sequence<form::natural::lp.columns>{});
    }
    return result_on_lanes<T, R, result_k, false, form::nu>(cell_regs, u);
  }
  template <class T, class R, class Tuple, class U>
  [[nodiscard]] RGA_ALWAYS_INLINE static auto eval_lanes(const Tuple& args, const U& u) {
    return eval_lanes<T, R>(args, u, std::make_index_sequence<n.vars>{}, std::make_index_sequence<n.nodes>{},
                            std::make_index_sequence<n.terms>{});
  }
};

template <class... A>
struct common_scalar_of_all;
template <class A>
struct common_scalar_of_all<A> {
  using type = scalar_of<A>;
};
template <class A, class B, class... R>
struct common_scalar_of_all<A, B, R...> {
  using type = typename common_scalar_of_all<basic_multivector<algebra_of<A>, common_scalar_t<scalar_of<A>, scalar_of<B>>, 0>, R...>::type;
};

}  // namespace detail

namespace detail {
// The body is default-constructed to be traced: only a captureless lambda (an empty class) can be.
template <class F>
[[nodiscard]] consteval bool check_traceable() {
  static_assert(std::is_empty_v<F> && std::is_default_constructible_v<F>,
                "rga::fuse needs a captureless lambda: its body is traced at compile time");
  return std::is_empty_v<F> && std::is_default_constructible_v<F>;
}
}  // namespace detail

namespace detail {
// Whether evaluating a kernel's body eagerly (Tree: the body on lazy arguments) onto the fused
// result's blades costs fewer operations than the fused kernel. Only where the eager result has
// exactly the fused blades (it always has when the body is a product chain).
template <class Plan, class Tree>
[[nodiscard]] consteval bool eager_is_cheaper() {
  if constexpr (!expression<Tree>) {
    return false;
  } else {
    constexpr eager_estimate e = eager_of<Plan::shape, Tree>::value;
    return e.shape == Plan::shape && e.cost.total() < Plan::cost.total();
  }
}
}  // namespace detail

template <class F>
struct fused {
  static_assert(detail::check_traceable<F>());
  using body_type = F;

  // F(args...) by the fused kernel (F traced once per operand shapes; terms that cancel are gone).
  template <value... Args>
  [[nodiscard]] constexpr auto operator()(const Args&... args) const {
    static_assert(sizeof...(Args) > 0, "rga::fuse: a fused kernel takes at least one value");
    using Alg = algebra_of<std::tuple_element_t<0, std::tuple<Args...>>>;
    static_assert((std::is_same_v<Alg, algebra_of<Args>> && ...),
                  "rga: the operands belong to different algebras (e.g. a rigid3 value and a rigid2 value)");
    using Plan = detail::fuse_plan<F, Alg, shape_of<Args>...>;
    // The cheaper form by total operations: the fused kernel, or the body evaluated eagerly onto
    // the fused result's blades (when expansion multiplies more than the factored products).
    using eager_tree = decltype(F{}(lazy(args)...));
    if constexpr (detail::eager_is_cheaper<Plan, eager_tree>()) {
      return eval_keep<Plan::shape>(F{}(lazy(args)...));
    } else {
    // Values and scalars met in the lambda's body are leaves too: collect them from a run of the
    // lambda on placeholders (which builds the tree and computes nothing).
    const auto tree = detail::as_expression([]<std::size_t... I>(std::index_sequence<I...>) {
      return F{}(placeholder<Alg, shape_of<Args>, I>{}...);
    }(std::index_sequence_for<Args...>{}));
    using T = common_scalar_t<typename detail::common_scalar_of_all<Args...>::type,
                              typename expr_traits<std::remove_cvref_t<decltype(tree)>>::scalar_type>;
    const auto all = std::tuple_cat(std::tie(args...), detail::collect_leaves(tree));
    std::array<T, Plan::n.cells> cells{};
    Plan::template eval_cells<T>(all, cells);
    if constexpr (Plan::linear_arg == detail::no_linear)
      return Plan::template eval_result<T>(cells, 0);
    else
      return Plan::template eval_result<T>(cells, std::get<Plan::linear_arg>(all));
    }
  }
};

// Traces f once per set of argument shapes; see the header comment.
template <class F>
[[nodiscard]] constexpr fused<F> fuse(F) {
  return {};
}

// The result shape of a fused kernel for the given argument types.
namespace detail {
template <class F, class... Args>
[[nodiscard]] consteval shape_t fused_shape_of() {
  if constexpr (check_traceable<F>())
    return fuse_plan<F, algebra_of<std::tuple_element_t<0, std::tuple<Args...>>>, shape_of<Args>...>::shape;
  else
    return 0;  // the static_assert above has said why
}
}  // namespace detail
template <class F, value... Args>
inline constexpr shape_t fused_shape = detail::fused_shape_of<F, Args...>();

RGA_END_NAMESPACE
