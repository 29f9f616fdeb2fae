// A fused kernel whose cells are quadratic forms of one value X, on vector lanes from X's registers
// (the sandwich X ⟇ u ⟇ X̰, issue 17): cells M = Σ ± c · x_a x_b, result out_s = Σ ± M · u_j.
//
// The scalar kernel (expr/fuse.hpp) runs three stages: the nodes x_a x_b, the cells Σ ± c · node,
// the result Σ ± cell · u_j. Here the first two are one stage: X's members are loaded in memory
// order (a motor: [vx vy vz vw], [mx my mz mw]) and every column is one shuffle of each register and
// one multiply, straight into the cell registers; then the result stage multiplies each cell
// register by a shuffle of u. Both stages lay out their columns the same way (plan_columns): per
// result register, lane l holds the sum of one slot's terms in the scalar kernel's order, its
// terms in the last columns (right-aligned), so a lane with fewer terms than its register's
// columns starts late: the columns before read whatever is cheapest (no zero padding, which costs
// SSE two or three instructions per shuffle) and the sum is cleared there once, by an and, when
// the lane starts. Signs go into an xor of the product (exact) or a subtraction; a cell's common
// |c| (2 in the sandwich's off-diagonal cells) multiplies its sum once, at the end: 2 · Σ ±q =
// Σ ±2q exactly (a power of two). So, without contraction into multiply-adds, each slot is the
// scalar kernel's sum, term by term in the same order: bit for bit its value (outside overflow and
// subnormal range, up to the sign of a zero), which is what shadow<float> computes.
//
// Cost (the per-item rule, core/lanes.hpp): shuffles, each counted once however many columns make
// it (the compiler computes it once), and the other vector operations: loads, multiplies, adds,
// xors, ands, the scaling, the stores. With SSE2 a two-source shuffle is the one or two shufps
// the emitter writes (split_two_source). The fullest registers are planned first and a shuffle
// serves every later operand that reads the same members in its live lanes, so that sparse
// registers (the plane's w row) cost multiplies but few new shuffles.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "../core/config.hpp"
#include "../core/kernel.hpp"
#include "../core/lane_kernel.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::lanes {

// One term of a stage: ± a[pa] · b[pb], the product symmetric (pa and pb may swap) or not.
struct quad_term {
  std::uint32_t pa = 0, pb = 0;
  bool negative = false;
};

// A column: one product of a shuffle of a (registers a0, a1) and of b into result register out.
struct quad_column {
  std::uint32_t out = 0;
  bool starts = false;   // the register's first column: assigns
  bool clear = false;    // lanes starting here: the sum is anded with `keep` first
  bool sub = false, flip_any = false;
  bool a_same = false, b_same = false;  // the register as it is
  std::uint32_t a0 = 0, a1 = 0, b0 = 0, b1 = 0;  // a1 = a0: one source
  int ai[max_kernel_lanes] = {}, bi[max_kernel_lanes] = {};
  bool flip[max_kernel_lanes] = {}, keep[max_kernel_lanes] = {};
  std::uint32_t a_live = 0, b_live = 0;  // bit l: lane l of the shuffle must be right (in the column it was made for)
};

template <std::size_t Cols>
struct quad_plan {
  bool ok = false;
  std::size_t columns = 0, out_regs = 0, a_regs = 0, b_regs = 0;
  quad_column cols[Cols == 0 ? 1 : Cols] = {};
  std::size_t shuffles = 0, others = 0;
};

[[nodiscard]] constexpr bool same_indices(const int* x, const int* y, std::size_t W) {
  for (std::size_t l = 0; l < W; ++l)
    if (x[l] != y[l]) return false;
  return true;
}

// The target's vector registers: a plan whose live registers exceed them spills (the motor on a
// line with SSE: 18 registers, measured 1.6 times the scalar kernel at -O2).
#if defined(__AVX512F__) || defined(__aarch64__)
inline constexpr std::size_t vector_registers = 32;
#else
inline constexpr std::size_t vector_registers = 16;
#endif

inline constexpr int identity_lanes[max_kernel_lanes] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};

// A two-source shuffle of 4 floats in SSE2's own terms (shufps takes lanes 0-1 from its first
// source, 2-3 from its second), so that the cost rule counts what runs and the emitter writes it
// (GCC lowers a general two-source shuffle for SSE2 to three or four instructions, some through a
// general register). Shaped: the live lanes 0-1 read one source and 2-3 one source, one shufps.
// Else two: (1) t = the needed members, at most two of each source (or, with three of one source,
// the single other member and one of the three in the half where it lies), (2) the result from t
// (and the source of three). idx: lanes 0-3, values 0-7 (4-7: the second source).
struct sse_two_step {
  bool one = false;  // one shufps: first = (s0, s1, lanes)
  int s0 = 0, s1 = 0, first[4] = {};      // step 1: shufps(src s0, src s1, first) (values 0-3 each)
  bool second_t_first = true;             // step 2: shufps(t, src, ..) or shufps(src, t, ..)
  int src = 0, second[4] = {};            // values 0-3: lanes of the step's first operand / second
};
[[nodiscard]] constexpr sse_two_step split_two_source(const int* idx, std::uint32_t live_bits) {
  sse_two_step r{};
  const bool live[4] = {(live_bits & 1u) != 0, (live_bits & 2u) != 0, (live_bits & 4u) != 0, (live_bits & 8u) != 0};
  const auto source = [&](int l) { return idx[l] >= 4 ? 1 : 0; };
  const auto member = [&](int l) { return idx[l] % 4; };
  int lo = -1, hi = -1;
  bool shaped = true;
  for (int l = 0; l < 4; ++l) {
    if (!live[l]) continue;
    int& half = l < 2 ? lo : hi;
    if (half < 0) half = source(l);
    shaped = shaped && half == source(l);
  }
  if (shaped) {
    r.one = true;
    r.s0 = lo < 0 ? 0 : lo, r.s1 = hi < 0 ? 0 : hi;
    for (int l = 0; l < 4; ++l) r.first[l] = live[l] ? member(l) : l;
    return r;
  }
  // distinct members per source
  int m[2][4] = {}, n[2] = {};
  for (int l = 0; l < 4; ++l) {
    if (!live[l]) continue;
    const int s = source(l);
    bool seen = false;
    for (int k = 0; k < n[s]; ++k) seen = seen || m[s][k] == member(l);
    if (!seen) m[s][n[s]++] = member(l);
  }
  if (n[0] <= 2 && n[1] <= 2) {
    // t = [x_a x_b y_c y_d], then a one-source shuffle of t
    r.s0 = 0, r.s1 = 1;
    for (int k = 0; k < 2; ++k) r.first[k] = m[0][k < n[0] ? k : 0], r.first[2 + k] = m[1][k < n[1] ? k : 0];
    r.src = -1;  // step 2 reads t alone
    for (int l = 0; l < 4; ++l) {
      if (!live[l]) {
        r.second[l] = 0;
        continue;
      }
      const int s = source(l);
      int k = 0;
      while (m[s][k] != member(l)) ++k;
      r.second[l] = 2 * s + k;
    }
    return r;
  }
  // three members of source P, one of Q at lane L: its half holds L and another lane O (live and
  // of P, else the half would be shaped); t = [p_O p_O q q] (L high) or [q q p_O p_O] (L low)
  const int P = n[0] == 3 ? 0 : 1, Q = 1 - P;
  int L = 0;
  for (int l = 0; l < 4; ++l)
    if (live[l] && source(l) == Q) L = l;
  const int O = L ^ 1;
  const int pO = live[O] ? member(O) : 0, q = member(L);
  r.src = P;
  if (L >= 2) {
    r.s0 = P, r.s1 = Q;
    r.first[0] = r.first[1] = pO, r.first[2] = r.first[3] = q;
    r.second_t_first = false;  // shufps(P, t): lanes 0-1 from P, 2-3 from t
    r.second[0] = live[0] ? member(0) : 0, r.second[1] = live[1] ? member(1) : 1;
    r.second[L] = 2, r.second[O] = 0;
  } else {
    r.s0 = Q, r.s1 = P;
    r.first[0] = r.first[1] = q, r.first[2] = r.first[3] = pO;
    r.second_t_first = true;  // shufps(t, P): lanes 0-1 from t, 2-3 from P
    r.second[L] = 0, r.second[O] = 2;
    r.second[2] = live[2] ? member(2) : 2, r.second[3] = live[3] ? member(3) : 3;
  }
  return r;
}

// Whether the target's two-source shuffles of W lanes are split as above (SSE2 without AVX,
// 16-byte registers of floats: W = 4).
#if (defined(__x86_64__) || defined(__i386__)) && !defined(__AVX__)
inline constexpr bool sse_shuffles = true;
#else
inline constexpr bool sse_shuffles = false;
#endif

// The cost of a two-source shuffle of b's registers (idx on the live lanes).
[[nodiscard]] constexpr std::size_t two_source_cost(const int* idx, std::uint32_t live_bits, std::size_t W) {
  if (sse_shuffles && W == 4) return split_two_source(idx, live_bits).one ? 1 : 2;
  bool live[max_kernel_lanes] = {};
  for (std::size_t l = 0; l < W; ++l) live[l] = (live_bits >> l & 1u) != 0;
  return shuffle_cost(false, false, false, idx, live, W);
}

// The shuffle of one operand of column k for its live lanes (idx: set in the live lanes; the others
// are chosen here): one that an earlier operand made of the same registers (set: which register
// set they are, a's or b's; a symmetric stage has one) agreeing on the live lanes, else the
// register as it is or a broadcast where the live lanes allow, else the identity in the other
// lanes. Returns whether it is a new shuffle (its cost counts).
template <std::size_t Cols>
constexpr bool choose_shuffle(quad_plan<Cols>& p, std::size_t k, bool b, bool symmetric, std::uint32_t r0,
                              std::uint32_t r1, int* idx, const bool* live, std::size_t W) {
  const int set = symmetric ? 0 : b ? 1 : 0;
  const int w = static_cast<int>(W);
  quad_column& c = p.cols[k];
  for (std::size_t j = 0; j <= k; ++j)
    for (int side = 0; side < 2; ++side) {
      if (j == k && (!b || side == 1)) continue;  // in column k itself only b may reuse a's
      const quad_column& d = p.cols[j];
      const bool db = side == 1;
      if ((symmetric ? 0 : db ? 1 : 0) != set) continue;
      // the same member of the same register in every live lane, whatever registers it reads
      const std::uint32_t e0 = db ? d.b0 : d.a0, e1 = db ? d.b1 : d.a1;
      const int* o = db ? d.bi : d.ai;
      const std::uint32_t made_for = db ? d.b_live : d.a_live;  // a two-source shuffle is right only there
      bool fits = true;
      for (std::size_t l = 0; l < W && fits; ++l)
        fits = !live[l] || ((o[l] < w ? e0 : e1) == (idx[l] < w ? r0 : r1) && o[l] % w == idx[l] % w &&
                            (e0 == e1 || (made_for >> l & 1u) != 0));
      if (fits) {
        for (std::size_t l = 0; l < W; ++l) idx[l] = o[l];
        (b ? c.b0 : c.a0) = e0, (b ? c.b1 : c.a1) = e1;
        (b ? c.b_live : c.a_live) = made_for;
        return false;
      }
    }
  bool identity = r0 == r1, broadcast = r0 == r1;
  int first = -1;
  for (std::size_t l = 0; l < W; ++l)
    if (live[l]) {
      identity = identity && idx[l] == static_cast<int>(l);
      if (first < 0) first = idx[l];
      broadcast = broadcast && idx[l] == first;
    }
  for (std::size_t l = 0; l < W; ++l)
    if (!live[l]) idx[l] = identity || !broadcast || first < 0 ? static_cast<int>(l) : first;
  return !identity;
}

// The columns of a stage: terms[begin[q] .. begin[q + 1]) are position q's terms in order (q = g ·
// W + l: register g, lane l), both operands' positions W to a register. symmetric: a term may read
// its operands either way round (a and b are the same registers). ok = false where some column
// would read three registers of an operand.
template <std::size_t Cols>
[[nodiscard]] constexpr quad_plan<Cols> plan_columns(const quad_term* terms, const std::uint32_t* begin,
                                                     std::size_t positions, std::size_t na, std::size_t nb,
                                                     std::size_t W, bool symmetric) {
  quad_plan<Cols> p{};
  p.out_regs = (positions + W - 1) / W;
  p.a_regs = (na + W - 1) / W;
  p.b_regs = (nb + W - 1) / W;
  p.others = p.a_regs + (symmetric ? 0 : p.b_regs) + p.out_regs;
  // The registers with the most terms first, so that the sparser ones (the plane's register of
  // one cell) find their lanes in shuffles already made.
  constexpr std::size_t max_regs = 64;
  if (p.out_regs > max_regs) return p;
  std::size_t order[max_regs] = {}, load[max_regs] = {};
  for (std::size_t g = 0; g < p.out_regs; ++g) {
    order[g] = g;
    for (std::size_t l = 0; l < W; ++l)
      if (g * W + l < positions) load[g] += begin[g * W + l + 1] - begin[g * W + l];
  }
  for (std::size_t i = 1; i < p.out_regs; ++i)
    for (std::size_t j = i; j > 0 && load[order[j]] > load[order[j - 1]]; --j) {
      const std::size_t t = order[j];
      order[j] = order[j - 1], order[j - 1] = t;
    }
  for (std::size_t gi = 0; gi < p.out_regs; ++gi) {
    const std::size_t g = order[gi];
    std::size_t cols = 0, count[max_kernel_lanes] = {};
    for (std::size_t l = 0; l < W; ++l) {
      const std::size_t q = g * W + l;
      count[l] = q < positions ? begin[q + 1] - begin[q] : 0;
      cols = count[l] > cols ? count[l] : cols;
    }
    for (std::size_t k = 0; k < cols; ++k) {
      if (p.columns == Cols) return p;
      quad_column c{};
      c.out = static_cast<std::uint32_t>(g);
      c.starts = k == 0;
      bool live[max_kernel_lanes] = {}, neg = false, pos = false;
      std::uint32_t pa[max_kernel_lanes] = {}, pb[max_kernel_lanes] = {};
      for (std::size_t l = 0; l < W; ++l) {
        const std::size_t pad = cols - count[l];
        c.keep[l] = k > pad;
        if (count[l] == 0 || k < pad) continue;
        if (k == pad && k > 0) c.clear = true;
        const quad_term& t = terms[begin[g * W + l] + (k - pad)];
        live[l] = true;
        pa[l] = t.pa, pb[l] = t.pb;
        (t.negative ? neg : pos) = true;
        c.flip[l] = t.negative;
      }
      // a from one register: the first live lane's (either of its operands' when symmetric)
      bool placed = false;
      for (int tryb = 0; tryb < (symmetric ? 2 : 1) && !placed; ++tryb) {
        std::uint32_t ra = 0;
        bool found = false;
        for (std::size_t l = 0; l < W && !found; ++l)
          if (live[l]) ra = static_cast<std::uint32_t>((tryb == 0 ? pa[l] : pb[l]) / W), found = true;
        bool fits = true;
        std::uint32_t xa[max_kernel_lanes] = {}, xb[max_kernel_lanes] = {};
        for (std::size_t l = 0; l < W && fits; ++l) {
          if (!live[l]) continue;
          if (pa[l] / W == ra)
            xa[l] = pa[l], xb[l] = pb[l];
          else if (symmetric && pb[l] / W == ra)
            xa[l] = pb[l], xb[l] = pa[l];
          else
            fits = false;
        }
        // b from at most two registers
        int rb[2] = {-1, -1};
        for (std::size_t l = 0; l < W && fits; ++l) {
          if (!live[l]) continue;
          const int r = static_cast<int>(xb[l] / W);
          if (rb[0] < 0 || rb[0] == r)
            rb[0] = r;
          else if (rb[1] < 0 || rb[1] == r)
            rb[1] = r;
          else
            fits = false;
        }
        if (!fits) continue;
        placed = true;
        c.a0 = c.a1 = ra;
        c.b0 = static_cast<std::uint32_t>(rb[0] < 0 ? 0 : rb[0]);
        c.b1 = static_cast<std::uint32_t>(rb[1] < 0 ? c.b0 : rb[1]);
        for (std::size_t l = 0; l < W; ++l) {
          c.ai[l] = static_cast<int>(xa[l] % W);
          c.bi[l] = static_cast<int>(xb[l] % W) + (live[l] && xb[l] / W == c.b1 && c.b1 != c.b0 ? static_cast<int>(W) : 0);
        }
      }
      if (!placed) return p;
      c.sub = !c.starts && neg && !pos;
      c.flip_any = neg && !c.sub;
      for (std::size_t l = 0; l < W; ++l) c.flip[l] = c.flip[l] && c.flip_any && live[l];
      for (std::size_t l = 0; l < W; ++l) c.a_live |= live[l] ? 1u << l : 0u;
      c.b_live = c.a_live;
      p.cols[p.columns] = c;
      quad_column& d = p.cols[p.columns];
      const bool new_a = choose_shuffle(p, p.columns, false, symmetric, d.a0, d.a1, d.ai, live, W);
      const bool new_b = choose_shuffle(p, p.columns, true, symmetric, d.b0, d.b1, d.bi, live, W);
      d.a_same = d.a0 == d.a1 && same_indices(d.ai, identity_lanes, W);
      d.b_same = d.b0 == d.b1 && same_indices(d.bi, identity_lanes, W);
      bool none[max_kernel_lanes] = {};
      if (new_a) p.shuffles += shuffle_cost(false, false, true, d.ai, none, W);
      if (new_b) p.shuffles += d.b0 == d.b1 ? 1 : two_source_cost(d.bi, d.b_live, W);
      p.others += 1 + (c.starts ? 0 : 1) + (c.flip_any ? 1 : 0) + (c.clear ? 2 : 0);
      ++p.columns;
    }
  }
  p.ok = true;
  return p;
}

// The kernel type the column emitter reads: its plan, width and vectors.
template <class T, std::size_t Width, std::size_t Cols, const quad_plan<Cols>& Plan>
struct quad_kernel {
  static constexpr std::size_t W = Width;
  static constexpr quad_plan<Cols> plan = Plan;
  using V = typename vector_of<T, W>::type;
  using M = typename vector_of<T, W>::mask_type;
  static constexpr std::size_t a_regs = Plan.a_regs == 0 ? 1 : Plan.a_regs, b_regs = Plan.b_regs == 0 ? 1 : Plan.b_regs,
                               out_regs = Plan.out_regs;
};

// A two-source shuffle of 4 floats (x: source 0, y: source 1) as split_two_source wrote it. GCC
// would fold the two steps back into one shuffle and lower that its own way: an empty asm keeps t.
template <class V, sse_two_step S>
RGA_ALWAYS_INLINE V sse_shuffle(const V& x, const V& y) {
  const V& a = S.s0 == 0 ? x : y;
  const V& b = S.s1 == 0 ? x : y;
  V t = __builtin_shufflevector(a, b, S.first[0], S.first[1], S.first[2] + 4, S.first[3] + 4);
  if constexpr (S.one) {
    return t;
  } else {
#if defined(__GNUC__) && !defined(__clang__)
    asm("" : "+x"(t));
#endif
    if constexpr (S.src < 0) {
      return __builtin_shufflevector(t, t, S.second[0], S.second[1], S.second[2], S.second[3]);
    } else {
      const V& p = S.src == 0 ? x : y;
      if constexpr (S.second_t_first)
        return __builtin_shufflevector(t, p, S.second[0], S.second[1], S.second[2] + 4, S.second[3] + 4);
      else
        return __builtin_shufflevector(p, t, S.second[0], S.second[1], S.second[2] + 4, S.second[3] + 4);
    }
  }
}

template <class K, bool B, std::size_t C, std::size_t... I>
RGA_ALWAYS_INLINE typename K::V quad_shuffle(const typename K::V* r, std::index_sequence<I...>) {
  constexpr quad_column c = K::plan.cols[C];
  constexpr std::uint32_t r0 = B ? c.b0 : c.a0, r1 = B ? c.b1 : c.a1;
  if constexpr (B ? c.b_same : c.a_same) {
    return r[r0];
  } else if constexpr (one_source_of_wide_doubles<K>(r0 == r1, B ? c.bi : c.ai)) {
    typename K::V y = r[r0];
    keep_register(y);  // a second source the compiler cannot see is the first (see core/lanes.hpp)
    typename K::V x = __builtin_shufflevector(r[r0], y, ((B ? c.bi : c.ai)[I] + (I % 2 == 1 ? static_cast<int>(K::W) : 0))...);
    keep_shuffle(x);
    return x;
  } else if constexpr (r0 != r1 && sse_shuffles && K::W == 4) {
    return sse_shuffle<typename K::V, split_two_source(B ? c.bi : c.ai, B ? c.b_live : c.a_live)>(r[r0], r[r1]);
  } else {
    typename K::V x = B ? __builtin_shufflevector(r[c.b0], r[c.b1], c.bi[I]...)
                        : __builtin_shufflevector(r[c.a0], r[c.a1], c.ai[I]...);
    keep_shuffle(x);
    return x;
  }
}

// Column C into its result register.
template <class K, std::size_t C, std::size_t... I>
RGA_ALWAYS_INLINE void quad_column_emit(typename K::V* acc, const typename K::V* a, const typename K::V* b,
                                        std::index_sequence<I...> lanes) {
  using V = typename K::V;
  using M = typename K::M;
  using S = std::remove_cvref_t<decltype(M{}[0])>;
  constexpr quad_column c = K::plan.cols[C];
  V prod = quad_shuffle<K, false, C>(a, lanes) * quad_shuffle<K, true, C>(b, lanes);
  if constexpr (c.flip_any) {
    constexpr S sign_bit = S(std::make_unsigned_t<S>(1) << (8 * sizeof(S) - 1));
    prod = (V)((M)prod ^ M{(c.flip[I] ? sign_bit : S(0))...});
  }
  if constexpr (c.starts) {
    acc[c.out] = prod;
  } else {
    V s = acc[c.out];
    if constexpr (c.clear) {
      // −0 in the lanes starting here: −0 + p = p and −0 − p = −p exactly, zeros' signs included
      constexpr S sign_bit = S(std::make_unsigned_t<S>(1) << (8 * sizeof(S) - 1));
      s = (V)(((M)s & M{(c.keep[I] ? S(-1) : S(0))...}) | M{(c.keep[I] ? S(0) : sign_bit)...});
    }
    if constexpr (c.sub)
      acc[c.out] = s - prod;
    else
      acc[c.out] = s + prod;
  }
}
template <class K, std::size_t... C>
RGA_ALWAYS_INLINE void quad_emit(typename K::V* acc, const typename K::V* a, const typename K::V* b,
                                 std::index_sequence<C...>) {
  (void)acc, (void)a, (void)b;
  [[maybe_unused]] const bool in_order[] = {true, (quad_column_emit<K, C>(acc, a, b, std::make_index_sequence<K::W>{}), true)...};
}

// Each register times its lanes' factors (Scale: one per position; an add where all are 2).
template <class K, const auto& Scale, std::size_t G, std::size_t... I>
RGA_ALWAYS_INLINE void scale_register(typename K::V* regs, std::index_sequence<I...>) {
  using V = typename K::V;
  using T = std::remove_cvref_t<decltype(V{}[0])>;
  if constexpr (((Scale[G * K::W + I] == 1) && ...)) {
  } else if constexpr (((Scale[G * K::W + I] == 2) && ...)) {
    regs[G] = regs[G] + regs[G];
  } else {
    regs[G] = regs[G] * V{T(Scale[G * K::W + I])...};
  }
}
template <class K, const auto& Scale, std::size_t... G>
RGA_ALWAYS_INLINE void scale_registers(typename K::V* regs, std::index_sequence<G...>) {
  (scale_register<K, Scale, G>(regs, std::make_index_sequence<K::W>{}), ...);
}

}  // namespace detail::lanes

RGA_END_NAMESPACE
