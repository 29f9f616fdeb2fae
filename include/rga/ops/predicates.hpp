// Exact geometric predicates (API.md "Predicates"), written once over shapes for every algebra:
// the sign that exact arithmetic on the float or double inputs gives, from a floating-point
// evaluation filtered by an error bound the compiler derives from the products' term tables, and
// an exact evaluation (core/exact_sign.hpp) only where the filter cannot decide.
//
//   side(p, g)             sign of p ∧ g        point and antivector (3D plane, 2D line)
//   orientation(p, …)      sign of p ∧ q ∧ …    n points of an n-dimensional algebra (4 in 3D, 3 in 2D)
//   passing(k, l)          sign of k ∨ l        two lines of the 3D algebra (0 iff coplanar)
//   incident(a, b)         a ∧ b = 0 or a ∨ b = 0: the flat a lies in the flat b
//   collinear(p, q, r)     p ∧ q ∧ r = 0
//   coplanar(p, q, r, s)   p ∧ q ∧ r ∧ s = 0
//
// Each predicate is a chain of products ((x1 op x2) op x3) …, multilinear in its operands. At
// compile time the chain's product plans give (1) the flat polynomial of each result blade (its
// terms: coefficient and one coordinate of each operand), for the exact evaluation, and (2) a
// forward error bound of the engine's own floating-point evaluation of the chain, as a constant
// C per result blade: |computed − exact| ≤ C · M^D where M is the largest |coordinate| of the
// operands, measured at run time (a semi-static filter), and the same for a double-double
// evaluation. docs/predicates.md derives C and the range of M in which it holds; outside that
// range (about 1e-66 … 1e76 for degree 4) the exact sum decides. Stages, in order: orientation of
// unit-weight points on the translated chain (q − p) ∧ (r − p) ∧ …; the chain in double; "was
// the double evaluation exact?" from the inputs' exponents; double-double; the exact sum.
#pragma once

#include <array>
#include <bit>
#include <cfloat>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "../core/bits.hpp"
#include "../core/exact_sign.hpp"
#include "../core/config.hpp"
#include "../core/precondition.hpp"
#include "../core/products.hpp"

RGA_BEGIN_NAMESPACE

namespace precondition {
struct predicate_needs_finite_input {
  static constexpr const char* what = "rga predicates (side, orientation, passing, incident, collinear, coplanar): "
                                      "an input coordinate is infinite or NaN";
};
}  // namespace precondition

namespace detail::predicate {

// One product of the chain: the value so far (op) the next operand, of shape S.
template <class Op, shape_t S>
struct step {
  using op = Op;
  static constexpr shape_t shape = S;
};

// The plans of a chain, visited in order: f(plan data, shape of the next operand).
template <class Alg, shape_t Cur, class... Steps>
struct chain {
  static constexpr shape_t shape = Cur;
  template <class F>
  static constexpr void each(F&) {}
};
template <class Alg, shape_t Cur, class S, class... Rest>
struct chain<Alg, Cur, S, Rest...> {
  using plan = binary_plan<Alg, typename S::op, Cur, S::shape>;
  using next = chain<Alg, plan::shape, Rest...>;
  static constexpr shape_t shape = next::shape;
  template <class F>
  static constexpr void each(F& f) {
    f(plan::data, S::shape);
    next::each(f);
  }
};

// The compile-time table of a predicate of D operands (N flat terms at most, R result blades).
// (M below: the largest |coordinate| over all operands; bounds are in units of M^D.)
template <std::size_t D, std::size_t N, std::size_t R>
struct table {
  std::size_t count = 0;
  int coef[N] = {};
  std::uint8_t var[N][D] = {};        // variable = operand's offset + its storage slot
  std::uint16_t begin[R + 1] = {};    // the terms of result slot r: [begin[r], begin[r + 1])
  double bound[R] = {};               // C of result slot r
  double bound2[R] = {};              // the same for the double-double evaluation
  double magnitude[R] = {};           // a bound on |computed| / M^D, for the docs and tests
  double exact_magnitude = 0;         // a bound on every exact product and partial sum / M^k
  int min_exponent = 0, max_exponent = 0;  // the filter holds for 2^min ≤ M ≤ 2^max
  int log_largest = 0;                // 2^this ≥ 2 · every computed |value| / M^k
  std::size_t products = 0;           // multiplications of the evaluation (each may underflow)
};

// The filters' bounds assume IEEE double arithmetic rounded to nearest, evaluated as written (an
// FMA contraction only removes roundings); -ffast-math reorders and drops what they rely on.
#if defined(__FAST_MATH__)
inline constexpr bool ieee_arithmetic = false;
#else
inline constexpr bool ieee_arithmetic = FLT_EVAL_METHOD == 0;
#endif

inline constexpr double unit_roundoff = 1.0 / 9007199254740992.0;  // 2^-53, double
// 2^-190: the absolute error of an underflowing product (≤ 2^-1075), relative to the slot's
// scale M^k ≥ 2^-880 that the range check guarantees, is below 2^-195: counted as 2^-190.
inline constexpr double underflow_slack = 1.0 / 1569275433846670190958947355801916604025588861116008628224.0;

// Double-double: 16u² per operation, over twice the published bounds (≤ 7u², core/exact_sign.hpp),
// and an underflow slack per operation for its ten or so primitive roundings.
inline constexpr double dd_roundoff = 16 * unit_roundoff * unit_roundoff;
inline constexpr double dd_underflow_slack = 32 * underflow_slack;
// Roundings per slot: one per term's product, the n − 1 sums, one more for a coefficient ≠ ±1.
[[nodiscard]] constexpr double m_of(std::size_t n, bool scaled) { return static_cast<double>(n + (scaled ? 1 : 0)); }

[[nodiscard]] constexpr double pow2(int e) {
  double r = 1;
  for (; e > 0; --e) r *= 2;
  for (; e < 0; ++e) r /= 2;
  return r;
}

template <class Alg, shape_t S0, class... Steps>
[[nodiscard]] constexpr auto make_table(double input_error = 0) {
  constexpr std::size_t D = 1 + sizeof...(Steps);
  constexpr std::size_t N = (shape_size(S0) * ... * shape_size(Steps::shape));
  constexpr std::size_t R = shape_size(chain<Alg, S0, Steps...>::shape);
  constexpr std::size_t NB = blade_count<Alg>;
  // The value so far: per slot, its flat terms, a bound on |computed| and on |computed − exact|,
  // both in units of the product of the maxima of the operands multiplied in so far.
  struct state {
    std::size_t slots = 0, count = 0, degree = 0, offset = 0;
    int coef[N] = {};
    std::uint8_t var[N][D] = {};
    std::uint16_t begin[NB + 1] = {};
    double mag[NB] = {}, err[NB] = {}, exact[NB] = {}, mag2[NB] = {}, err2[NB] = {};
  };
  state cur{};
  cur.slots = shape_size(S0);
  for (std::size_t i = 0; i < cur.slots; ++i) {
    cur.coef[i] = 1;
    cur.var[i][0] = static_cast<std::uint8_t>(i);
    cur.begin[i] = static_cast<std::uint16_t>(i);
    cur.mag[i] = 1;  // |xi| ≤ M1, exact
    cur.exact[i] = 1;
    cur.mag2[i] = 1;
    cur.err[i] = input_error;  // |x̂i − xi| ≤ input_error · M (differences: u/(1 − u))
    cur.err2[i] = input_error;
  }
  cur.begin[cur.slots] = static_cast<std::uint16_t>(cur.slots);
  cur.count = cur.slots;
  cur.degree = 1;
  cur.offset = cur.slots;
  double largest = 1, exact_largest = 1;
  std::size_t products = 0;
  auto apply = [&](const auto& plan, shape_t operand) {
    state next{};
    next.degree = cur.degree + 1;
    next.offset = cur.offset + shape_size(operand);
    for (std::size_t t = 0; t < plan.count; ++t) {
      const term& pt = plan.terms[t];
      if (pt.first) next.begin[next.slots++] = static_cast<std::uint16_t>(next.count);
      for (std::size_t k = cur.begin[pt.sa]; k < cur.begin[pt.sa + 1]; ++k) {
        next.coef[next.count] = cur.coef[k] * pt.coef;
        for (std::size_t f = 0; f < cur.degree; ++f) next.var[next.count][f] = cur.var[k][f];
        next.var[next.count][cur.degree] = static_cast<std::uint8_t>(cur.offset + pt.sb);
        ++next.count;
      }
    }
    next.begin[next.slots] = static_cast<std::uint16_t>(next.count);
    // Error of slot s = sum of n terms c·x·y (x computed so far, y an exact coordinate, |y| ≤ 1
    // in units of the new operand's maximum): the sum's rounding ≤ γ_m Σ|c||x̂||y| with m = n, plus
    // one for a coefficient |c| ≠ 1 (Higham, Accuracy and Stability, §3.1), and the propagated
    // error Σ|c| err(x)|y|, and m underflow slacks.
    for (std::size_t s = 0; s < next.slots; ++s) {
      double p = 0, e = 0;
      std::size_t n = 0;
      bool scaled = false;
      double p2 = 0, e2 = 0;  // the same in double-double arithmetic
      for (std::size_t t = 0; t < plan.count; ++t) {
        const term& pt = plan.terms[t];
        if (pt.slot != s) continue;
        const double c = pt.coef < 0 ? -pt.coef : pt.coef;
        p += c * cur.mag[pt.sa];
        // |x̂ŷ − xy| ≤ |x̂||ŷ − y| + |y||x̂ − x| with |x̂| ≤ mag, |ŷ| ≤ 1, |ŷ − y| ≤ input_error
        e += c * (cur.err[pt.sa] * (1 + input_error) + cur.mag[pt.sa] * input_error);
        p2 += c * cur.mag2[pt.sa];
        e2 += c * (cur.err2[pt.sa] * (1 + input_error) + cur.mag2[pt.sa] * input_error);
        ++n;
        scaled = scaled || c != 1;
      }
      const double gamma2 = m_of(n, scaled) * dd_roundoff / (1 - m_of(n, scaled) * dd_roundoff);
      next.err2[s] = gamma2 * p2 + e2 + m_of(n, scaled) * dd_underflow_slack;
      next.mag2[s] = (1 + gamma2) * p2;
      const double m = static_cast<double>(n + (scaled ? 1 : 0));
      const double gamma = m * unit_roundoff / (1 - m * unit_roundoff);
      next.err[s] = gamma * p + e + m * underflow_slack;
      products += n + (scaled ? 1 : 0);
      next.mag[s] = (1 + gamma) * p;
      largest = next.mag[s] > largest ? next.mag[s] : largest;
      double q = 0;  // the same sum without rounding: Σ|c| · (bound on the exact inputs)
      for (std::size_t t = 0; t < plan.count; ++t)
        if (plan.terms[t].slot == s)
          q += (plan.terms[t].coef < 0 ? -plan.terms[t].coef : plan.terms[t].coef) * cur.exact[plan.terms[t].sa];
      next.exact[s] = q;
      exact_largest = q > exact_largest ? q : exact_largest;
    }
    cur = next;
  };
  chain<Alg, S0, Steps...>::each(apply);

  table<D, N, R> out{};
  out.count = cur.count;
  for (std::size_t k = 0; k < cur.count; ++k) {
    out.coef[k] = cur.coef[k];
    for (std::size_t f = 0; f < D; ++f) out.var[k][f] = cur.var[k][f];
  }
  for (std::size_t r = 0; r <= R; ++r) out.begin[r] = cur.begin[r];
  for (std::size_t r = 0; r < R; ++r) {
    // 1 + 2^-40 covers the rounding of this constant evaluation and the D roundings of
    // C ⊗ M1 ⊗ … ⊗ MD at run time (each ≤ 2^-53 relative; no underflow in the range below).
    out.bound[r] = cur.err[r] * (1 + pow2(-40));
    out.bound2[r] = cur.err2[r] * (1 + pow2(-40));
    out.magnitude[r] = cur.mag[r];
  }
  // Range: every partial product of maxima ≥ 2^-880 (the underflow slack), and every computed
  // value and C·M1…MD below 2^1020 (no overflow).
  int log_largest = 0;
  while (pow2(log_largest) < largest * 2) ++log_largest;
  out.exact_magnitude = exact_largest;
  out.min_exponent = -static_cast<int>(880 / D);
  out.max_exponent = static_cast<int>((1020 - log_largest) / static_cast<int>(D));
  out.log_largest = log_largest;
  out.products = products;
  return out;
}

// The engine's evaluation of a chain: ((x0 op1 x1) op2 x2) …
template <class V>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr auto fold(const V& v) {
  return v;
}
template <class S, class... Rest, class V, class X, class... Xs>
[[nodiscard]] RGA_ALWAYS_INLINE constexpr auto fold(const V& v, const X& x, const Xs&... xs) {
  return fold<Rest...>(apply_binary<typename S::op>(v, x), xs...);
}

// A predicate: the chain S0 (op1) S1 (op2) S2 … of the engine's products.
template <class Alg, shape_t S0, class... Steps>
struct polynomial {
  static constexpr std::size_t degree = 1 + sizeof...(Steps);
  static constexpr shape_t result_shape = chain<Alg, S0, Steps...>::shape;
  static constexpr std::size_t result_size = shape_size(result_shape);
  static constexpr std::size_t variables = (shape_size(S0) + ... + shape_size(Steps::shape));
  static constexpr auto data = make_table<Alg, S0, Steps...>();
  static constexpr double low = pow2(data.min_exponent), high = pow2(data.max_exponent);
  // ceil(log2(exact_magnitude)): every exact partial sum is below 2^this · M1 … Mk.
  static constexpr int exact_magnitude_log2 = [] {
    int e = 0;
    while (pow2(e) < data.exact_magnitude) ++e;
    return e;
  }();
  static_assert(result_size > 0, "rga predicate: the product chain is identically zero for these shapes");
  static_assert(variables <= 255, "rga predicate: too many operand coordinates");
  template <class... X>
  [[nodiscard]] static auto evaluate(const X&... x) {
    return fold<Steps...>(x...);
  }
  // Where each operand's coordinates start among the variables.
  static constexpr std::array<std::size_t, degree + 1> offsets = [] {
    std::array<std::size_t, degree + 1> o{};
    const std::size_t sizes[] = {shape_size(S0), shape_size(Steps::shape)...};
    for (std::size_t i = 0; i < degree; ++i) o[i + 1] = o[i] + sizes[i];
    return o;
  }();
};

// Unit-weight points: p ∧ q ∧ r ∧ … = p ∧ (q − p) ∧ (r − p) ∧ … (p ∧ p = 0), and with every
// weight 1 the differences are directions (no projective blade), so only their wedge is left:
// p ∧ q ∧ r ∧ s = e4 ∧ D with D = (q − p) ∧ (r − p) ∧ (s − p), a single blade. Its chain has
// fewer terms (the 3×3 determinant: 6 terms of degree 3, 9 subtractions before) and its bound,
// derived the same way with each difference's rounding as an input error u/(1 − u), is measured
// against the differences' largest |coordinate|: points close together far from the origin keep
// a tight bound. The first, fastest filter of orientation; when it cannot decide, the general
// chain (with its slow stages) does.
template <class Alg, shape_t S0, class... Steps>
struct translated {
  static constexpr std::size_t degree = 1 + sizeof...(Steps);
  static constexpr shape_t result_shape = chain<Alg, S0, Steps...>::shape;
  static_assert(shape_size(result_shape) == 1, "rga: the wedge of n − 1 directions is one blade");
  static constexpr auto data = make_table<Alg, S0, Steps...>(unit_roundoff / (1 - unit_roundoff));
  static constexpr double low = pow2(data.min_exponent), high = pow2(data.max_exponent);
  // e_n ∧ D = sign · antiscalar: the sign the result blade takes to the antiscalar.
  static constexpr int to_antiscalar = [] {
    constexpr std::size_t n = blade_count<Alg>;
    constexpr std::size_t projective = Alg::basis.index_of_mask[1u << (Alg::dim - 1)];
    std::size_t blade = 0;
    while (!has_blade(result_shape, blade)) ++blade;
    return ops::wedge::table<Alg>[projective * n + blade].coef;
  }();
  template <class... X>
  [[nodiscard]] static auto evaluate(const X&... x) {
    return fold<Steps...>(x...);
  }
};

// Operand i of a predicate in doubles: a double operand as it is, a float one converted (exactly).
template <class X>
using as_double = basic_multivector<algebra_of<X>, double, shape_of<X>>;
template <class X>
RGA_ALWAYS_INLINE decltype(auto) to_double(const X& x) {
  if constexpr (std::is_same_v<scalar_of<X>, double>)
    return (x);
  else
    return as_double<X>(x);
}

// The largest |coordinate| of all operands. Where an operand's coordinates are adjacent in
// memory (named types and basic_multivector; the compiler folds the test), two at a time with
// SSE2 (andpd, maxpd): half the instructions of a scalar max chain.
[[nodiscard]] RGA_ALWAYS_INLINE double larger(double a, double b) { return a > b ? a : b; }
#if defined(__SSE2__)
// Pairs of doubles in SSE2 registers through the compilers' vector extensions and maxpd builtin
// (GCC and clang), so that no intrinsics header is parsed by every includer of rga.hpp.
typedef double double_pair __attribute__((vector_size(16)));
typedef long long bits_pair __attribute__((vector_size(16)));
[[nodiscard]] RGA_ALWAYS_INLINE double_pair abs_pair(double_pair v) {
  const bits_pair mask = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  return reinterpret_cast<double_pair>(reinterpret_cast<bits_pair>(v) & mask);
}
[[nodiscard]] RGA_ALWAYS_INLINE double_pair max_pair(double_pair a, double_pair b) { return __builtin_ia32_maxpd(a, b); }
template <class X>
[[nodiscard]] RGA_ALWAYS_INLINE double_pair max_abs_pair(const X& x) {
  constexpr std::size_t n = shape_size(shape_of<X>);
  const auto p = slot_pointers(x);
  bool adjacent = true;
  for (std::size_t k = 1; k < n; ++k) adjacent = adjacent && p.p[k] == p.p[0] + k;
  double_pair acc = {0, 0};
  if (adjacent) {
    for (std::size_t k = 0; k + 1 < n; k += 2) {
      double_pair v;
      __builtin_memcpy(&v, p.p[0] + k, sizeof v);
      acc = max_pair(acc, abs_pair(v));
    }
    if constexpr (n % 2 == 1) acc = max_pair(acc, abs_pair(double_pair{*p.p[n - 1], 0}));
  } else {
    for (std::size_t k = 0; k < n; ++k) acc = max_pair(acc, abs_pair(double_pair{*p.p[k], 0}));
  }
  return acc;
}
// Pairwise, so the maxima of the operands run in parallel rather than in one chain.
RGA_ALWAYS_INLINE double_pair max_tree(double_pair a) { return a; }
template <class... R>
RGA_ALWAYS_INLINE double_pair max_tree(double_pair a, double_pair b, R... rest) {
  if constexpr (sizeof...(R) % 2 == 0 && sizeof...(R) > 0)
    return max_pair(max_pair(a, b), max_tree(rest...));
  else
    return max_tree(max_pair(a, b), rest...);
}
template <class... X>
[[nodiscard]] RGA_ALWAYS_INLINE double max_abs(const X&... x) {
  const double_pair acc = max_tree(max_abs_pair(x)...);
  // A NaN may be dropped here; the evaluation carries it to the slow path, which rejects it.
  return larger(acc[0], acc[1]);
}
// The same over operands held in registers (the translated filter's differences): all
// coordinates paired in order, odd ones out included, so no lane is padded with 0.
template <class... X>
[[nodiscard]] RGA_ALWAYS_INLINE double max_abs_packed(const X&... x) {
  constexpr std::size_t n = (shape_size(shape_of<X>) + ...);
  double c[n];
  std::size_t at = 0;
  const auto put = [&](const auto& op) {
    for (const auto* v : slot_pointers(op).p) c[at++] = *v;
  };
  (put(x), ...);
  double_pair acc = abs_pair(double_pair{c[0], c[n > 1 ? 1 : 0]});
  for (std::size_t k = 2; k < n; k += 2) acc = max_pair(acc, abs_pair(double_pair{c[k], c[k + 1 < n ? k + 1 : k]}));
  return larger(acc[0], acc[1]);
}
#else
template <class... X>
[[nodiscard]] RGA_ALWAYS_INLINE double max_abs_packed(const X&... x) {
  return max_abs(x...);
}
template <class... X>
[[nodiscard]] RGA_ALWAYS_INLINE double max_abs(const X&... x) {
  double m = 0;
  const auto put = [&](const auto& op) {
    const auto p = slot_pointers(op);
    for (const auto* c : p.p) m = larger(m, __builtin_fabs(*c));
  };
  (put(x), ...);
  return m;
}
#endif

// What the filter sees: the engine's double evaluation, its bound, and whether the bound holds.
template <std::size_t R>
struct filtered {
  std::array<double, R> value;
  std::array<double, R> bound;
  bool in_range;
  double m;  // the largest |coordinate|
};

template <class P, class... Steps, class X0, class... Xs>
[[nodiscard]] RGA_ALWAYS_INLINE filtered<P::result_size> filter(const X0& x0, const Xs&... xs) {
  const auto v = fold<Steps...>(x0, xs...);
  filtered<P::result_size> f;
  const auto pv = slot_pointers(v);
  for (std::size_t r = 0; r < P::result_size; ++r) f.value[r] = *pv.p[r];
  // One M for all operands (an upper bound of each operand's maximum, so the bound C·M^D holds).
  const double m = max_abs(x0, xs...);
  double prod = m;
  for (std::size_t i = 1; i < P::degree; ++i) prod *= m;
  for (std::size_t r = 0; r < P::result_size; ++r) f.bound[r] = P::data.bound[r] * prod;
  f.in_range = (m >= P::low) & (m <= P::high);
  f.m = m;
  return f;
}

// Stage 2 of the slow path: was the double evaluation exact? It was when every coordinate of
// operand i is a multiple of 2^Li (its lowest set bit) below 2^Hi, and the largest exact partial
// sum of the chain, below exact_magnitude · 2^(H1 + … + HD), stays below 2^53 · 2^(L1 + … + LD):
// then every product and sum is an integer multiple of its 2^(ΣL) below 2^53 of them, so nothing
// rounds (integer and other short-mantissa inputs, which the filter's bound cannot tell from
// rounded ones). An operand of zeros makes every term zero. Exponents only: no ldexp, no rounding.
template <class P>
[[nodiscard]] bool exact_in_double(const double* v, bool in_range) {
  int spread = 0, lsum = 0, lmin = 0;  // lmin: the smallest 2^(L1 + … + Lk) of the partial chains
  for (std::size_t i = 0; i < P::degree; ++i) {
    int low = 1 << 20, high = -(1 << 20);
    for (std::size_t j = P::offsets[i]; j < P::offsets[i + 1]; ++j) {
      const dyadic d = to_dyadic(v[j]);
      if (d.mantissa == 0) continue;
      low = d.exponent < low ? d.exponent : low;
      const int top = d.exponent + 64 - std::countl_zero(d.mantissa);  // |v[j]| < 2^top
      high = top > high ? top : high;
    }
    if (high == -(1 << 20)) return true;
    spread += high - low;
    lsum += low;
    lmin = i == 0 || lsum < lmin ? lsum : lmin;
  }
  return in_range && lmin >= -1074 && P::exact_magnitude_log2 + spread <= 53;
}

// The slow path of a sign: stage 2 (exact in double?), else the exact evaluation.
// Stage 3: the chain in double-double arithmetic (the engine's products on double_double), with
// the bound of make_table: decides signs the double filter could not, unless they are 0.
template <class X>
using as_double_double = basic_multivector<algebra_of<X>, double_double, shape_of<X>>;
template <class P, class... X>
[[nodiscard]] std::array<double_double, P::result_size> evaluate_double_double(const X&... x) {
  const auto v = P::evaluate(as_double_double<X>(x)...);
  const auto pv = slot_pointers(v);
  std::array<double_double, P::result_size> r;
  for (std::size_t k = 0; k < P::result_size; ++k) r[k] = *pv.p[k];
  return r;
}
// The sign of a double-double value if its bound decides it, else 2. |hi + lo| ≥ |hi|(1 − u), so
// |hi| > 2·bound decides.
[[nodiscard]] inline int decided_sign(const double_double& v, double bound) {
  return __builtin_fabs(v.hi) > 2 * bound ? (v.hi > 0) - (v.hi < 0) : 2;
}

template <class P, class... X>
[[gnu::noinline]] int slow_sign(double value, bool in_range, double m, const X&... x) {
  double vars[P::variables];
  std::size_t at = 0;
  bool finite = true;
  const auto gather = [&](const auto& op) {
    const auto p = slot_pointers(op);
    for (const auto* c : p.p) {
      finite = finite && is_finite_bits(*c);
      vars[at++] = *c;
    }
  };
  (gather(x), ...);
  expects<precondition::predicate_needs_finite_input>(finite);
  if (!finite) return 0;
  if (exact_in_double<P>(vars, in_range)) return (value > 0) - (value < 0);
  if (in_range) {
    double prod = m;
    for (std::size_t i = 1; i < P::degree; ++i) prod *= m;
    const int s = decided_sign(evaluate_double_double<P>(x...)[0], P::data.bound2[0] * prod);
    if (s != 2) return s;
  }
  return exact_polynomial_sign<P::degree>(P::data.coef, P::data.var, P::data.begin[1], vars, P::variables);
}

// The slow path of a zero test of every result blade.
template <class P, class... X>
[[gnu::noinline]] bool slow_vanishes(const filtered<P::result_size>& f, const X&... x) {
  double vars[P::variables];
  std::size_t at = 0;
  bool finite = true;
  const auto gather = [&](const auto& op) {
    const auto p = slot_pointers(op);
    for (const auto* c : p.p) {
      finite = finite && is_finite_bits(*c);
      vars[at++] = *c;
    }
  };
  (gather(x), ...);
  expects<precondition::predicate_needs_finite_input>(finite);
  if (!finite) return false;
  const bool exact = exact_in_double<P>(vars, f.in_range);
  if (!exact && f.in_range) {
    double prod = f.m;
    for (std::size_t i = 1; i < P::degree; ++i) prod *= f.m;
    const auto v = evaluate_double_double<P>(x...);
    for (std::size_t r = 0; r < P::result_size; ++r)
      if (decided_sign(v[r], P::data.bound2[r] * prod) != 2) return false;  // certainly non-zero
  }
  for (std::size_t r = 0; r < P::result_size; ++r) {
    if (exact) {
      if (f.value[r] != 0) return false;
      continue;
    }
    const std::size_t b = P::data.begin[r];
    if (exact_polynomial_sign<P::degree>(P::data.coef + b, P::data.var + b, P::data.begin[r + 1] - b, vars,
                                         P::variables) != 0)
      return false;
  }
  return true;
}

template <class P, class... Steps, class... X>
[[nodiscard]] RGA_ALWAYS_INLINE int sign_of(const X&... x) {
  static_assert(P::result_size == 1, "rga predicate: the chain's result must be one blade");
  const auto f = filter<P, Steps...>(x...);
  // Branch-free sign; the one branch (decided or not) is predictable where the signs are not.
  const double v = f.value[0];
  const bool decided = f.in_range & (__builtin_fabs(v) > f.bound[0]);
  if (decided) [[likely]]
    return (v > 0) - (v < 0);
  return slow_sign<P>(v, f.in_range, f.m, x...);
}

template <class P, class... Steps, class... X>
[[nodiscard]] RGA_ALWAYS_INLINE bool vanishes(const X&... x) {
  const auto f = filter<P, Steps...>(x...);
  if (f.in_range)
    for (std::size_t r = 0; r < P::result_size; ++r)
      if (f.value[r] > f.bound[r] || f.value[r] < -f.bound[r]) return false;
  return slow_vanishes<P>(f, x...);
}

// The sign of the single result blade of the chain x0 (op1) x1 (op2) …
template <class Alg, class... Steps, class X0, class... Xs>
[[nodiscard]] RGA_ALWAYS_INLINE int chain_sign(const X0& x0, const Xs&... xs) {
  static_assert(ieee_arithmetic, "rga predicates need IEEE double arithmetic: not -ffast-math, FLT_EVAL_METHOD 0");
  using P = polynomial<Alg, shape_of<X0>, Steps...>;
  return sign_of<P, Steps...>(to_double(x0), to_double(xs)...);
}

// Whether every result blade of the chain is exactly zero.
template <class Alg, class... Steps, class X0, class... Xs>
[[nodiscard]] RGA_ALWAYS_INLINE bool chain_vanishes(const X0& x0, const Xs&... xs) {
  static_assert(ieee_arithmetic, "rga predicates need IEEE double arithmetic: not -ffast-math, FLT_EVAL_METHOD 0");
  using P = polynomial<Alg, shape_of<X0>, Steps...>;
  return vanishes<P, Steps...>(to_double(x0), to_double(xs)...);
}

// The translated first filter of orientation (see translated): the sign, or 2 when it cannot decide.
template <std::size_t, class S>
using repeat = S;
template <class P>
inline constexpr std::size_t projective_blade =
    algebra_of<P>::basis.index_of_mask[1u << (algebra_of<P>::dim - 1)];
template <class P>
inline constexpr shape_t direction_shape = shape_of<P> & ~(shape_t{1} << projective_blade<P>);

// q − p over the directions' blades, in double (rounded: the input error of the bound).
template <class P, class Q>
[[nodiscard]] RGA_ALWAYS_INLINE auto difference(const Q& q, const P& p) {
  constexpr shape_t sd = direction_shape<P>;
  using D = basic_multivector<algebra_of<P>, double, sd>;
  const auto pp = slot_pointers(p);
  const auto pq = slot_pointers(q);
  return [&]<std::size_t... K>(std::index_sequence<K...>) {
    return D(std::array<double, sizeof...(K)>{
        (double(*pq.p[slot_of(shape_of<Q>, blades_of<sd>.b[K])]) - double(*pp.p[slot_of(shape_of<P>, blades_of<sd>.b[K])]))...});
  }(std::make_index_sequence<shape_size(sd)>{});
}

// The translated filter's value (in the result blade's orientation), M and whether it decided.
struct translated_filter {
  double value, m;
  bool decided;
};
// Its bound with no range test (docs/predicates.md, "The translated filter's bound"):
//   fl(fl(fl(K·M) · fl(M·M·…)) · C/K) + S,   K = 2^log_largest, S = 2^-1060.
// Overflow: a finite bound means K·M^D < 2^1024, so no computed value (≤ K/2 · M^D) overflowed,
// and an overflowing difference makes M and the bound infinite; |value| > inf is false. Underflow:
// for M ≥ 2^min_exponent, C covers it; below, M < 1 and each of the ≤ 2^10 products adds at most
// 2^-1075 (times factors ≤ 1), less than S.
template <class T, class V = double>
[[nodiscard]] RGA_ALWAYS_INLINE V translated_bound(V m) {
  static_assert(T::data.products <= 1024 && T::data.min_exponent < 0);
  constexpr double k = pow2(T::data.log_largest);
  constexpr double c = T::data.bound[0] / k;  // exact: a division by a power of two, no underflow
  constexpr double slack = pow2(-1060);
  V prod = m;
  for (std::size_t i = 2; i < T::degree; ++i) prod *= m;
  return (m * k) * prod * c + slack;
}
template <class T, class... D>
[[nodiscard]] RGA_ALWAYS_INLINE translated_filter translated_filter_of(const D&... d) {
  const auto v = T::evaluate(d...);
  const double value = *slot_pointers(v).p[0];
  const double m = max_abs_packed(d...);
  return {value, m, __builtin_fabs(value) > translated_bound<T>(m)};
}
// The sign of a value the filter decided (non-zero: |value| > S > 0), in the antiscalar.
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE int decided_translated_sign(double value) {
  const int negative = static_cast<int>(std::bit_cast<std::uint64_t>(value) >> 63);
  return T::to_antiscalar * (1 - 2 * negative);
}

// The translated chain of the points p, q0, q…: (q0 − p) ∧ (q − p) ∧ …
template <class P, class... Q>
struct translated_for;
template <class P, class Q0, class... Q>
struct translated_for<P, Q0, Q...> {
  using type = translated<algebra_of<P>, direction_shape<P>, repeat<0 * sizeof(Q), step<ops::wedge, direction_shape<P>>>...>;
};
template <class P, class... Q>
using translated_of = typename translated_for<P, Q...>::type;

template <class P, class Q0, class... Q>
[[nodiscard]] RGA_ALWAYS_INLINE translated_filter filter_translated(const P& p, const Q0& q0, const Q&... q) {
  return translated_filter_of<translated_of<P, Q0, Q...>>(difference(q0, p), difference(q, p)...);
}

// The translated filter on points stored as [x y (z) w] (named points, basic_multivector of the
// point shape): the same chain as translated_of (the 3×3 or 2×2 determinant of the differences,
// each minor a sum of two terms, then a sum of three), written on vector registers: whole points
// subtracted at once, |·| and max over all lanes, in 3D the cross product by lane permutes (AVX)
// or in scalars (SSE2). Its roundings are the ones translated_of's bound counts (the same terms
// per slot, sums of the same length in another order: the γ_m bound holds for any order of a
// recursive sum, and FMA contraction only removes roundings), so translated_bound applies; the
// w lanes are 1 − 1 = 0 on unit-weight points and change neither M nor the value. The value is
// in the antiscalar's orientation (its sign is orientation's: det[p; q; r; s] = −det[q − p; …]
// in 3D, det[p; q; r] = det[q − p; r − p] in 2D).
// Value (in the antiscalar's orientation: its sign is orientation's), the bound it was tested
// against, and whether |value| > bound.
struct oriented_filter {
  double value, bound;
  bool decided;
};
template <class P>
[[nodiscard]] consteval bool packed_layout() {
  using A = algebra_of<P>;
  if constexpr (!std::is_same_v<scalar_of<P>, double> || (A::dim != 3 && A::dim != 4)) {
    return false;
  } else {
    constexpr shape_t s = shape_of<P>;
    if (shape_size(s) != A::dim) return false;
    for (std::size_t k = 0; k < A::dim; ++k)
      if (A::basis.blades[blades_of<s>.b[k]].mask != (1u << k)) return false;  // e1 e2 (e3) e_n, in order
    return true;
  }
}
// Whether the coordinates of p are adjacent in slot order (folded at compile time for named types).
template <class P>
[[nodiscard]] RGA_ALWAYS_INLINE bool adjacent_slots(const P& p) {
  const auto s = slot_pointers(p);
  bool adjacent = true;
  for (std::size_t k = 1; k < shape_size(shape_of<P>); ++k) adjacent = adjacent && s.p[k] == s.p[0] + k;
  return adjacent;
}
#if defined(__SSE2__)
inline constexpr bool packed_kernels = true;
[[nodiscard]] RGA_ALWAYS_INLINE double_pair load_pair(const double* p) {
  double_pair v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
[[nodiscard]] RGA_ALWAYS_INLINE double max_lanes(double_pair v) { return larger(v[0], v[1]); }
#if defined(__AVX__)
typedef double double_quad __attribute__((vector_size(32)));
[[nodiscard]] RGA_ALWAYS_INLINE double_quad load_quad(const double* p) {
  double_quad v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
[[nodiscard]] RGA_ALWAYS_INLINE double_quad abs_quad(double_quad v) {
  typedef long long bits_quad __attribute__((vector_size(32)));
  const bits_quad mask = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL, 0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  return reinterpret_cast<double_quad>(reinterpret_cast<bits_quad>(v) & mask);
}
[[nodiscard]] RGA_ALWAYS_INLINE double_quad max_quad(double_quad a, double_quad b) {
  return __builtin_ia32_maxpd256(a, b);
}
#endif
// 3D: p, q, r, s point to [x y z w] each.
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE oriented_filter packed_filter(const double* p, const double* q, const double* r,
                                                              const double* s) {
#if defined(__AVX__)
  const double_quad o = load_quad(p), a = load_quad(q) - o, b = load_quad(r) - o, c = load_quad(s) - o;
  const double_quad mq = max_quad(max_quad(abs_quad(a), abs_quad(b)), abs_quad(c));
  // c × b = c.yzx b.zxy − c.zxy b.yzx, then a · (c × b) = −det[a; b; c] = det[p; q; r; s].
  const double_quad x = __builtin_shufflevector(c, c, 1, 2, 0, 3) * __builtin_shufflevector(b, b, 2, 0, 1, 3) -
                        __builtin_shufflevector(c, c, 2, 0, 1, 3) * __builtin_shufflevector(b, b, 1, 2, 0, 3);
  const double_quad t = a * x;
  const double det = (t[0] + t[1]) + t[2];
  // No horizontal max: the computed bound is non-decreasing in M (each rounded operation is), so
  // |det| > bound(max of the lanes) iff |det| > bound(lane) in every lane of mq (a NaN lane: no).
  // The bound returned, the largest lane (= the bound of M), is for the tests: orientation reads
  // value and decided only, and the compiler drops it.
  const double_quad bq = translated_bound<T>(mq), dq = abs_quad(double_quad{det, det, det, det});
  const bool decided = __builtin_ia32_movmskpd256(reinterpret_cast<double_quad>(dq > bq)) == 15;
  return {det, max_lanes(max_pair(__builtin_shufflevector(bq, bq, 0, 1), __builtin_shufflevector(bq, bq, 2, 3))),
          decided};
#else
  const double_pair oxy = load_pair(p), ozw = load_pair(p + 2);
  const double_pair axy = load_pair(q) - oxy, azw = load_pair(q + 2) - ozw, bxy = load_pair(r) - oxy,
                    bzw = load_pair(r + 2) - ozw, cxy = load_pair(s) - oxy, czw = load_pair(s + 2) - ozw;
  const double m = max_lanes(max_pair(max_pair(max_pair(abs_pair(axy), abs_pair(bxy)), abs_pair(cxy)),
                                      max_pair(max_pair(abs_pair(azw), abs_pair(bzw)), abs_pair(czw))));
  const double det = axy[0] * (cxy[1] * bzw[0] - czw[0] * bxy[1]) + axy[1] * (czw[0] * bxy[0] - cxy[0] * bzw[0]) +
                     azw[0] * (cxy[0] * bxy[1] - cxy[1] * bxy[0]);
  const double bound = translated_bound<T>(m);
  return {det, bound, __builtin_fabs(det) > bound};
#endif
}
// 2D: p, q, r point to [x y w] each. The value fl(c0 − c1), c = fl(a.x b.y), fl(a.y b.x) of the
// rounded differences a, b; its bound is relative to the products themselves (docs/predicates.md,
// "The packed kernels"): |value − exact| ≤ 4u(1 + 5u) (|c0| + |c1|) plus 2^-1073 of underflow, so
// fl(fl(|c0| + |c1|) · 4u(1 + 2^-40)) + S with S = 2^-1060. No K: an overflowing difference,
// product or sum makes the bound infinite or NaN (not decided), and a finite bound means a finite
// value (|fl(c0 − c1)| ≤ fl(|c0| + |c1|)).
inline constexpr double planar_product_bound = 4 * unit_roundoff * (1 + 1.0 / 1099511627776.0);  // 2^-40
template <class T>
[[nodiscard]] RGA_ALWAYS_INLINE oriented_filter packed_filter(const double* p, const double* q, const double* r) {
  static_assert(T::degree == 2);
  const double_pair o = load_pair(p), a = load_pair(q) - o, b = load_pair(r) - o;
  const double_pair c = a * __builtin_shufflevector(b, b, 1, 0);  // [a.x b.y, a.y b.x]
  const double_pair e = abs_pair(c);
  const double det = c[0] - c[1];
  constexpr double slack = pow2(-1060);  // constexpr: clang -O3 evaluated the call at run time (1060 products)
  const double bound = (e[0] + e[1]) * planar_product_bound + slack;
  return {det, bound, __builtin_fabs(det) > bound};
}
#else
inline constexpr bool packed_kernels = false;
#endif
// The translated filter of unit-weight points p, q…, in the antiscalar's orientation.
template <class P, class... Q>
[[nodiscard]] RGA_ALWAYS_INLINE oriented_filter orientation_filter(const P& p, const Q&... q) {
  using T = translated_of<P, Q...>;
  if constexpr (packed_kernels && packed_layout<P>() && (packed_layout<Q>() && ...)) {
    if ((adjacent_slots(p) && ... && adjacent_slots(q)))
      return packed_filter<T>(slot_pointers(p).p[0], slot_pointers(q).p[0]...);
  }
  const auto t = filter_translated(p, q...);
  return {T::to_antiscalar * t.value, translated_bound<T>(t.m), t.decided};
}

// Whether x is an integer, for |x| ≤ 2^50 (else false): x + 1.5·2^52 lies in [2^52, 2^53), where
// the doubles are the integers, so it rounds to n + 1.5·2^52 with n the nearest integer to x, and
// subtracting 1.5·2^52 again gives n exactly (round to nearest; no multiplication to contract).
[[nodiscard]] RGA_ALWAYS_INLINE bool is_small_integer(double x) {
  constexpr double shift = 6755399441055744.0;  // 1.5 · 2^52
  return (__builtin_fabs(x) <= 1125899906842624.0) & ((x + shift) - shift == x);  // 2^50
}

// Integer points, unit weights: the translated evaluation was exact when every coordinate is an
// integer and M (the largest |difference|) is at most integer_limit. Then each difference, an
// integer below 2^53, is exact, and every exact product and partial sum of the chain is an
// integer of magnitude ≤ exact_magnitude · M^k ≤ exact_magnitude · M^D ≤ 2^53 (M ≥ 1, or M = 0 and
// every difference is 0), so no operation rounds (an FMA rounds an exact value: no change either).
template <class T>
inline constexpr double integer_limit = [] {
  // The largest integer t with exact_magnitude · t^D ≤ 2^53, in integers (exact_magnitude is a
  // sum of products of |coefficients|: an integer).
  static_assert(T::data.exact_magnitude == static_cast<double>(static_cast<std::uint64_t>(T::data.exact_magnitude)));
  constexpr std::uint64_t limit = std::uint64_t{1} << 53;
  const auto fits = [](std::uint64_t x) {
    std::uint64_t p = static_cast<std::uint64_t>(T::data.exact_magnitude);
    for (std::size_t i = 0; i < T::degree; ++i) {
      if (p > limit / x) return false;
      p *= x;
    }
    return true;
  };
  std::uint64_t t = 1;
  for (std::uint64_t step = std::uint64_t{1} << 40; step >= 1; step /= 2)
    while (fits(t + step)) t += step;
  return static_cast<double>(t);
}();

template <class P, class... Q>
[[nodiscard]] RGA_ALWAYS_INLINE bool integer_points(double m, const P& p, const Q&... q) {
  bool all = m <= integer_limit<translated_of<P, Q...>>;
  const auto put = [&](const auto& x) {
    for (const auto* c : slot_pointers(x).p) all = all & is_small_integer(*c);
  };
  put(p), (put(q), ...);
  return all;
}

// The bits of a point's weight XOR those of 1.0: zero iff the weight is exactly 1 (integer
// compares, one for all points: the translated filter applies).
template <class P>
[[nodiscard]] RGA_ALWAYS_INLINE std::uint64_t weight_not_one(const P& p) {
  if constexpr (has_blade(shape_of<P>, projective_blade<P>)) {
    const double w = *slot_pointers(p).p[slot_of(shape_of<P>, projective_blade<P>)];
    return std::bit_cast<std::uint64_t>(w) ^ std::bit_cast<std::uint64_t>(1.0);
  } else {
    return 1;
  }
}

// Operand requirements: float or double coordinates, and a shape inside one grade.
template <class X>
inline constexpr bool ieee_scalar = std::is_same_v<scalar_of<X>, float> || std::is_same_v<scalar_of<X>, double>;

template <class X>
[[nodiscard]] consteval int grade_of_shape() {
  using A = algebra_of<X>;
  constexpr shape_t s = shape_of<X>;
  int g = -1;
  for (std::size_t i = 0; i < blade_count<A>; ++i) {
    if (!has_blade(s, i)) continue;
    const int gi = grade<A>(i);
    if (g != -1 && gi != g) return -1;
    g = gi;
  }
  return g;
}

template <class X, int G>
concept flat_of_grade = value<X> && ieee_scalar<X> && grade_of_shape<X>() == G;

template <class X>
inline constexpr int dim_of = static_cast<int>(algebra_of<X>::dim);

// orientation when the translated filter could not decide: integer points (unit weights) whose
// translated evaluation was exact, else the general chain with its stages.
template <class P, class... Q>
[[gnu::noinline]] int orientation_slow(bool unit, const P& p, const Q&... q) {
  if (unit) {
    const auto t = filter_translated(p, q...);
    if (integer_points(t.m, p, q...)) return translated_of<P, Q...>::to_antiscalar * ((t.value > 0) - (0 > t.value));
  }
  return chain_sign<algebra_of<P>, step<ops::wedge, shape_of<Q>>...>(p, q...);
}
// Its call from orientation, cold: the compiler then keeps the call's setup (argument addresses,
// constants reloaded after a call) off the fast path, and orientation_slow itself is still
// optimized for speed (a cold function is optimized for size: slower degenerate inputs).
template <class P, class... Q>
[[gnu::noinline, gnu::cold]] int orientation_cold(bool unit, const P& p, const Q&... q) {
  return orientation_slow(unit, p, q...);
}

}  // namespace detail::predicate

// side(p, g): the sign of p ∧ g (antiscalar): +1 when p is on the side g's normal points to
// (g·p > 0), 0 on g, −1 beyond. A point at infinity (w = 0) gives the sign of its direction against
// the normal. In 2D, g is a line and +1 is the left of a line p ∧ q running from p to q.
template <class P, class G>
  requires detail::predicate::flat_of_grade<P, 1> &&
           detail::predicate::flat_of_grade<G, detail::predicate::dim_of<P> - 1>
[[nodiscard]] int side(const P& p, const G& g) {
  check_same_algebra<P, G>();
  using namespace detail::predicate;
  return chain_sign<algebra_of<P>, step<ops::wedge, shape_of<G>>>(p, g);
}

// orientation(p, q, r, s) in 3D (orientation(p, q, r) in 2D): the sign of p ∧ q ∧ r ∧ s
// (p ∧ q ∧ r). 3D: −1 for the right-handed tetrahedron (origin, e1, e2, e3), i.e. the sign of
// Shewchuk's orient3d and the opposite of CGAL::orientation and of det[q − p, r − p, s − p];
// equal to −side(s, p ∧ q ∧ r). 2D: +1 for a counterclockwise triangle (CGAL's LEFT_TURN,
// orient2d), equal to side(r, p ∧ q). 0 iff the points are coplanar (collinear).
template <class P, class... Q>
  requires detail::predicate::flat_of_grade<P, 1> && (detail::predicate::flat_of_grade<Q, 1> && ...) &&
           (sizeof...(Q) + 1 == algebra_of<P>::dim)
[[nodiscard]] RGA_ALWAYS_INLINE int orientation(const P& p, const Q&... q) {
  (check_same_algebra<P, Q>(), ...);
  using namespace detail::predicate;
  // Inline: the translated filter (unit weights); out of line: everything else.
  const bool unit = ((weight_not_one(to_double(p)) == 0) && ... && (weight_not_one(to_double(q)) == 0));
  if (unit) [[likely]] {
    const auto t = orientation_filter(to_double(p), to_double(q)...);
    if (t.decided) [[likely]]
      return static_cast<int>(2 * (std::bit_cast<std::int64_t>(t.value) >> 63) + 1);
  }
  // One call site for both fallbacks, of a cold function: the fast path computes none of its arguments.
  return orientation_cold(unit, to_double(p), to_double(q)...);
}

// passing(k, l): the sign of the scalar k ∨ l of two lines of the 3D algebra: 0 iff they are
// coplanar (they meet, possibly at infinity), else which way l passes k; for k = p ∧ q and
// l = r ∧ s it equals orientation(p, q, r, s).
template <class K, class L>
  requires detail::predicate::flat_of_grade<K, 2> && detail::predicate::flat_of_grade<L, 2> &&
           (algebra_of<K>::dim == 4)
[[nodiscard]] int passing(const K& k, const L& l) {
  check_same_algebra<K, L>();
  using namespace detail::predicate;
  return chain_sign<algebra_of<K>, step<ops::antiwedge, shape_of<L>>>(k, l);
}

// incident(a, b): true iff the flat a lies in the flat b (grade a < grade b): a ∧ b = 0 when the
// grades sum to at most n (a point on a line or plane), else a ∨ b = 0 (a line in a plane).
// Exact. Flats of zero weight take part as the algebra says (a point at infinity lies in a plane
// whose normal is orthogonal to its direction).
template <class A, class B>
  requires detail::predicate::flat_of_grade<A, detail::predicate::grade_of_shape<A>()> &&
           detail::predicate::flat_of_grade<B, detail::predicate::grade_of_shape<B>()> &&
           (detail::predicate::grade_of_shape<A>() >= 1) &&
           (detail::predicate::grade_of_shape<A>() < detail::predicate::grade_of_shape<B>()) &&
           (detail::predicate::grade_of_shape<B>() < detail::predicate::dim_of<A>)
[[nodiscard]] bool incident(const A& a, const B& b) {
  check_same_algebra<A, B>();
  using namespace detail::predicate;
  if constexpr (grade_of_shape<A>() + grade_of_shape<B>() <= dim_of<A>)
    return chain_vanishes<algebra_of<A>, step<ops::wedge, shape_of<B>>>(a, b);
  else
    return chain_vanishes<algebra_of<A>, step<ops::antiwedge, shape_of<B>>>(a, b);
}

// collinear(p, q, r): true iff p ∧ q ∧ r = 0 exactly (3D: the plane through them vanishes; 2D:
// orientation(p, q, r) = 0). Two equal points, or a point at infinity along the line, count.
template <class P, class Q, class R>
  requires detail::predicate::flat_of_grade<P, 1> && detail::predicate::flat_of_grade<Q, 1> &&
           detail::predicate::flat_of_grade<R, 1> && (algebra_of<P>::dim >= 3)
[[nodiscard]] bool collinear(const P& p, const Q& q, const R& r) {
  check_same_algebra<P, Q>(), check_same_algebra<P, R>();
  using namespace detail::predicate;
  return chain_vanishes<algebra_of<P>, step<ops::wedge, shape_of<Q>>, step<ops::wedge, shape_of<R>>>(p, q, r);
}

// coplanar(p, q, r, s): true iff p ∧ q ∧ r ∧ s = 0 exactly (orientation(p, q, r, s) == 0).
template <class P, class Q, class R, class S>
  requires detail::predicate::flat_of_grade<P, 1> && detail::predicate::flat_of_grade<Q, 1> &&
           detail::predicate::flat_of_grade<R, 1> && detail::predicate::flat_of_grade<S, 1> &&
           (algebra_of<P>::dim >= 4)
[[nodiscard]] bool coplanar(const P& p, const Q& q, const R& r, const S& s) {
  check_same_algebra<P, Q>(), check_same_algebra<P, R>(), check_same_algebra<P, S>();
  using namespace detail::predicate;
  return chain_vanishes<algebra_of<P>, step<ops::wedge, shape_of<Q>>, step<ops::wedge, shape_of<R>>,
                        step<ops::wedge, shape_of<S>>>(p, q, r, s);
}

RGA_END_NAMESPACE
