// The vector-lane back end of the kernel emitter (core/kernel.hpp): the same term lists, emitted
// on GCC/Clang vector lanes for float (and double where the target has 256-bit or wider lanes).
//
// Output slots are grouped W to a lane vector (slot s: vector s / W, lane s % W). A slot's terms
// are taken in the order of the term list, which is the scalar back end's order, so column k of a
// vector holds the k-th term of each of its slots: one compile-time shuffle of each operand (its
// registers are the operand's slots W to a vector, zero-padded), the sign and |coef| folded into
// a constant vector (dropped when every lane is +1, a subtraction when every lane is −1), one
// multiply and one add, which compilers contract into a multiply-add where the flags allow it. A
// lane whose slot has fewer terms than the column count reads the zero lane of the shuffle's
// second source (or is masked to +0 after the multiply, when the shuffle already has two sources),
// so inf or NaN in an operand never reaches another slot.
//
// Same values as the scalar back end: per slot the same operations in the same order, and the
// sign or a coefficient of 2 is applied exactly (a product by ±1 or ±2), so without contraction
// into multiply-adds the lanes are bit for bit the scalar results; a coefficient above 2 is
// applied to one factor instead of to the product (one rounding more or less, an ulp).
//
// The cost rule (lanes_chosen): a kernel takes lanes when every column reads each operand from at
// most two registers and its vector operations (per column: a shuffle of each operand unless it
// is the register as it is, the sign vector, the mask, the multiply, the add; one per operand
// register loaded and per result register stored) are fewer than its scalar operations
// (cost_of_terms). A term list mixing binary and unary terms, or with constant terms, stays
// scalar. The decision is a constant of the term list, not a choice per type.
//
// Products of two values take a second plan, the packed one (core/packed_kernel.hpp): registers
// in the values' memory order and each multiply reading one register of each operand.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "kernel.hpp"
#include "lanes.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::lanes {

// The scalars that take lanes: float, and double where a vector holds four or more.
#if RGA_HAVE_LANES
template <class T>
inline constexpr bool lane_kernel_scalar = std::is_same_v<T, float> || (std::is_same_v<T, double> && lane_bytes >= 32);
#else
template <class T>
inline constexpr bool lane_kernel_scalar = false;
#endif

inline constexpr std::size_t max_kernel_lanes = 16;

// The vector width of a kernel: the smallest power of two of at least 16 bytes that holds n
// scalars, at most the target's lanes.
template <class T>
[[nodiscard]] constexpr std::size_t kernel_width(std::size_t n) {
#if RGA_HAVE_LANES
  std::size_t w = 16 / sizeof(T);
  while (w < n && w * sizeof(T) < lane_bytes) w *= 2;
  return w;
#else
  (void)n;
  return 1;
#endif
}

struct lane_column {
  std::uint32_t out_reg = 0;  // the result register (group of W slots)
  bool starts = false;        // column 0 of its register: assigns instead of adding
  std::uint32_t a0 = 0, a1 = 0, b0 = 0, b1 = 0;  // source registers (a1 = a0: one source + zeros)
  bool a_one = true, b_one = true, a_same = false, b_same = false;  // one source; used as it is
  bool a_keep = false, b_keep = false;  // the register with its padding lanes zeroed (an and)
  int ai[max_kernel_lanes] = {}, bi[max_kernel_lanes] = {};
  long long coef[max_kernel_lanes] = {};  // signed; 0 in a padding lane
  std::uint32_t term[max_kernel_lanes] = {};  // the term of each lane, no_operand in padding
  bool masked = false;                    // a live lane is padding and its product is masked
  int sign = 0;                           // +1: all lanes +1, −1: all −1, 0: the coefficient vector
  // How the sign is applied: the coefficient vector times a's shuffle; a subtraction.
  bool coef_vec = false, sub = false;
};

template <std::size_t Cols>
struct lane_plan_data {
  bool ok = true, binary = true;
  std::size_t columns = 0, out_regs = 0, a_regs = 0, b_regs = 0;
  lane_column cols[Cols == 0 ? 1 : Cols] = {};
  std::size_t lane_cost = 0, scalar_cost = 0, shuffles = 0;  // shuffles: included in lane_cost
};

// What a shuffle costs in instructions: none for the register as it is, one for an and with a
// constant (lanes kept or zeroed), a broadcast or any permutation of one register (shufps,
// vpermps); two sources: one with AVX-512 (vpermt2ps), two with AVX2 (two permutes and a blend
// count two: the blend pairs with a later operation), three with SSE alone.
[[nodiscard]] constexpr std::size_t shuffle_cost(bool same, bool keep, bool one, const int* idx, const bool* live,
                                                 std::size_t W) {
  if (same) return 0;
  if (keep) return 1;
  int first = -1;
  bool broadcast = one;
  for (std::size_t l = 0; l < W; ++l)
    if (live[l]) {
      if (first < 0) first = idx[l];
      broadcast = broadcast && idx[l] == first;
    }
  if (broadcast) return 1;
#if defined(__AVX512F__)
  return 1;
#elif defined(__AVX2__)
  return one ? 1 : 2;
#else
  return one ? 1 : 3;
#endif
}

// The lane plan of nt terms into out_count result positions (slot s at slot_pos[s] if
// remap_slots, else s), operand a of na positions (slot i at a_pos[i] if remap_a, else i), b of
// nb, W lanes. Pos bounds out_count. (Flags, not null pointers: GCC with -fsanitize=undefined
// does not take a pointer's comparison with null as a constant.) Store = false: the costs and the
// column count only, in a plan without columns (Cols = 0), which is what the cost rule reads; the
// columns of a kernel that stays scalar are never built (in g++'s evaluator a plan of 64 columns
// costs more to fill than to decide).
template <std::size_t Cols, std::size_t Pos, bool Store = true, std::size_t Terms = Cols>
[[nodiscard]] constexpr lane_plan_data<Cols> plan_lanes(const kernel_term* t, std::size_t nt, std::size_t out_count,
                                                        std::size_t na, std::size_t nb, std::size_t W,
                                                        const std::uint32_t* slot_pos, bool remap_slots,
                                                        const std::uint32_t* a_pos, bool remap_a, bool a_free) {
  lane_plan_data<Cols> p{};
  bool any_b = false, all_b = true;
  for (std::size_t k = 0; k < nt; ++k) {
    if (t[k].sa == no_operand) p.ok = false;
    if (t[k].sb == no_operand)
      all_b = false;
    else
      any_b = true;
  }
  if (nt == 0 || W > max_kernel_lanes || (any_b && !all_b)) p.ok = false;
  p.binary = any_b;
  if (!p.ok) return p;
  // each position's terms, in list order
  std::size_t count[Pos == 0 ? 1 : Pos] = {}, start[Pos == 0 ? 1 : Pos] = {};
  std::uint32_t order[Terms == 0 ? 1 : Terms] = {};
  const auto pos_of = [&](std::size_t k) -> std::size_t { return remap_slots ? slot_pos[t[k].slot] : t[k].slot; };
  for (std::size_t k = 0; k < nt; ++k) ++count[pos_of(k)];
  for (std::size_t q = 1; q < out_count; ++q) start[q] = start[q - 1] + count[q - 1];
  {
    std::size_t fill[Pos == 0 ? 1 : Pos] = {};
    for (std::size_t k = 0; k < nt; ++k) {
      const std::size_t q = pos_of(k);
      order[start[q] + fill[q]++] = static_cast<std::uint32_t>(k);
    }
  }
  p.out_regs = (out_count + W - 1) / W;
  p.a_regs = (na + W - 1) / W;
  p.b_regs = p.binary ? (nb + W - 1) / W : 0;
  std::size_t cost = p.a_regs + p.b_regs + p.out_regs;
  for (std::size_t g = 0; g < p.out_regs; ++g) {
    std::size_t cols = 0;
    for (std::size_t l = 0; l < W && g * W + l < out_count; ++l) cols = count[g * W + l] > cols ? count[g * W + l] : cols;
    for (std::size_t k = 0; k < cols; ++k) {
      lane_column c{};
      for (std::size_t l = 0; l < max_kernel_lanes; ++l) c.term[l] = no_operand;
      c.out_reg = static_cast<std::uint32_t>(g);
      c.starts = k == 0;
      bool pad_live = false, all_plus = true, all_minus = true;
      int regs_a[2] = {-1, -1}, regs_b[2] = {-1, -1};
      const auto place = [&](int* regs, std::size_t i) -> int {  // register slot 0 or 1, or -1: a third
        const int r = static_cast<int>(i / W);
        if (regs[0] < 0 || regs[0] == r) {
          regs[0] = r;
          return 0;
        }
        if (regs[1] < 0 || regs[1] == r) {
          regs[1] = r;
          return 1;
        }
        return -1;
      };
      int which_a[max_kernel_lanes] = {}, which_b[max_kernel_lanes] = {};
      bool term_lane[max_kernel_lanes] = {};
      for (std::size_t l = 0; l < W; ++l) {
        const std::size_t q = g * W + l;
        if (q >= out_count || count[q] == 0) continue;  // a dead lane: never read
        if (count[q] <= k) {
          pad_live = true;
          continue;
        }
        const kernel_term& x = t[order[start[q] + k]];
        term_lane[l] = true;
        c.term[l] = order[start[q] + k];
        const std::size_t ia = remap_a ? a_pos[x.sa] : x.sa;
        which_a[l] = a_free ? 0 : place(regs_a, ia);
        c.ai[l] = static_cast<int>(ia % W);
        if (p.binary) {
          which_b[l] = place(regs_b, x.sb);
          c.bi[l] = static_cast<int>(x.sb % W);
        }
        if (which_a[l] < 0 || which_b[l] < 0) p.ok = false;
        c.coef[l] = x.coef;
        all_plus = all_plus && x.coef == 1;
        all_minus = all_minus && x.coef == -1;
      }
      if (!p.ok) return p;
      c.a0 = static_cast<std::uint32_t>(regs_a[0]);
      c.a1 = static_cast<std::uint32_t>(regs_a[1] < 0 ? regs_a[0] : regs_a[1]);
      c.a_one = regs_a[1] < 0;
      c.b0 = static_cast<std::uint32_t>(regs_b[0] < 0 ? 0 : regs_b[0]);
      c.b1 = static_cast<std::uint32_t>(regs_b[1] < 0 ? c.b0 : regs_b[1]);
      c.b_one = regs_b[1] < 0;
      // second-source lanes; padding lanes read the zero vector when a shuffle has one source
      c.a_same = c.a_one && !pad_live;
      c.b_same = c.b_one && !pad_live;
      for (std::size_t l = 0; l < W; ++l) {
        if (term_lane[l]) {
          c.ai[l] += which_a[l] == 1 ? static_cast<int>(W) : 0;
          c.bi[l] += which_b[l] == 1 ? static_cast<int>(W) : 0;
        } else {
          c.ai[l] = c.a_one ? static_cast<int>(W) : 0;
          c.bi[l] = c.b_one ? static_cast<int>(W) : 0;
        }
        if (term_lane[l] && c.ai[l] != static_cast<int>(l)) c.a_same = false;
        if (term_lane[l] && c.bi[l] != static_cast<int>(l)) c.b_same = false;
      }
      c.a_keep = c.a_one && !c.a_same;
      c.b_keep = c.b_one && !c.b_same;
      for (std::size_t l = 0; l < W; ++l) {
        if (term_lane[l] && c.ai[l] != static_cast<int>(l)) c.a_keep = false;
        if (term_lane[l] && c.bi[l] != static_cast<int>(l)) c.b_keep = false;
      }
      c.masked = pad_live && !(c.a_one && (!p.binary || c.b_one));
      c.sign = all_plus ? 1 : all_minus ? -1 : 0;
      c.coef_vec = c.sign == 0 || (c.sign == -1 && c.starts);
      c.sub = c.sign == -1 && !c.starts;
      const std::size_t sa = c.a_keep ? 0 : shuffle_cost(c.a_same, c.a_keep, c.a_one, c.ai, term_lane, W),
                        sb = !p.binary || c.b_keep ? 0 : shuffle_cost(c.b_same, c.b_keep, c.b_one, c.bi, term_lane, W);
      p.shuffles += sa + sb;
      cost += sa + sb + (c.a_keep ? 1 : 0) + (p.binary && c.b_keep ? 1 : 0) + (c.masked ? 1 : 0) +
              (p.binary ? 1 : 0) + (c.starts ? 0 : 1) + (c.sign == 1 || (c.sign == -1 && !c.starts) ? 0 : 1);
      if constexpr (Store)
        p.cols[p.columns++] = c;
      else
        ++p.columns;
    }
  }
  p.lane_cost = cost;
  p.scalar_cost = cost_of_terms(t, nt).total();
  return p;
}

template <class T, std::size_t W>
struct vector_of {
  typedef T type __attribute__((vector_size(W * sizeof(T))));
  typedef std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t> mask_type
      __attribute__((vector_size(W * sizeof(T))));
};

// The lane form of term list L (L::terms, NT terms) for scalar T: NOut result positions, operands
// of NA and NB positions; SlotPos, APos: a type with a constant array `pos` remapping result
// slots or a's slots to positions, or void; ForceW: the width (0: from the sizes); AFree: the
// columns only (a's registers not checked, for laying out a's positions).
template <class T, class L, std::size_t NT, std::size_t NOut, std::size_t NA, std::size_t NB, class SlotPos = void,
          class APos = void, std::size_t ForceW = 0, bool AFree = false>
struct lane_kernel {
  static constexpr std::size_t W =
      ForceW != 0 ? ForceW : kernel_width<T>(NOut > NA ? (NOut > NB ? NOut : NB) : (NA > NB ? NA : NB));
  static constexpr std::uint32_t identity[1] = {0};  // never read: the flags below are false
  [[nodiscard]] static constexpr const std::uint32_t* slot_pos() {
    if constexpr (std::is_void_v<SlotPos>)
      return identity;
    else
      return SlotPos::pos.data();
  }
  [[nodiscard]] static constexpr const std::uint32_t* a_pos() {
    if constexpr (std::is_void_v<APos>)
      return identity;
    else
      return APos::pos.data();
  }
  // The costs alone (what the rules below read), and the whole plan with its columns, built only
  // where a kernel is emitted on lanes or laid out by them.
  static constexpr lane_plan_data<0> cost = plan_lanes<0, NOut, false, NT>(L::terms, NT, NOut, NA, NB, W, slot_pos(),
                                                                       !std::is_void_v<SlotPos>, a_pos(), !std::is_void_v<APos>, AFree);
  static constexpr lane_plan_data<NT> lp = plan_lanes<NT, NOut>(L::terms, NT, NOut, NA, NB, W, slot_pos(),
                                                                !std::is_void_v<SlotPos>, a_pos(), !std::is_void_v<APos>, AFree);
  // The cost rule (see the header comment): fewer operations than the scalar form.
  static constexpr bool chosen = lane_kernel_scalar<T> && cost.ok && cost.lane_cost < cost.scalar_cost;
  // The rule for a kernel called once per item in the caller's loop (the products): at most half
  // the scalar operations with shuffles counted twice. Compilers vectorize a loop of scalar
  // kernels across items (four to sixteen per vector), which lanes within one item do not; and x86
  // cores have half as many shuffle ports as floating-point ones (measured in bench/lanes.cpp:
  // the motor product on lanes, 45 instructions per item with 16 shuffles, took 1.7 times the
  // scalar kernel in a plain loop at -O3 -march=native and 0.65 times it where the loop was not
  // vectorized).
  static constexpr bool chosen_per_item =
      lane_kernel_scalar<T> && cost.ok && 2 * (cost.lane_cost + cost.shuffles) <= cost.scalar_cost;
  using V = typename vector_of<T, W>::type;
  using M = typename vector_of<T, W>::mask_type;
  static constexpr std::size_t out_regs = cost.out_regs, a_regs = cost.a_regs, b_regs = cost.b_regs == 0 ? 1 : cost.b_regs;
};

// Term list L (N terms) with its result slots moved to Pos::pos[slot]: the scalar back end's form
// of a stage whose results go to lane positions.
template <class L, std::size_t N, class Pos>
struct remapped_terms {
  static constexpr std::array<kernel_term, N> list = [] {
    std::array<kernel_term, N> r{};
    for (std::size_t k = 0; k < N; ++k) {
      r[k] = L::terms[k];
      r[k].slot = Pos::pos[r[k].slot];
    }
    return r;
  }();
  static constexpr const kernel_term* terms = list.data();
};

// GCC sees through a vector built from scalars and builds every shuffle of it from the scalars
// instead (an insert per lane): an empty asm makes the register opaque, so each shuffle is one
// instruction. Not volatile: a register of loop-invariant scalars is still hoisted.
template <class V>
RGA_ALWAYS_INLINE void keep_register([[maybe_unused]] V& v) {
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
#if defined(__AVX512F__)
  asm("" : "+v"(v));
#else
  asm("" : "+x"(v));
#endif
#endif
}

// A shuffle of 8 doubles from one register with AVX-512: GCC 12 miscompiles some (lanes.hpp), so
// it is written with two sources that the compiler cannot prove equal (odd lanes from the copy).
template <class K>
[[nodiscard]] constexpr bool one_source_of_wide_doubles(bool one, const int* idx) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
  if (!(one && K::W == 8 && sizeof(typename K::V) == 64)) return false;
  for (std::size_t l = 0; l < K::W; ++l)
    if (idx[l] >= static_cast<int>(K::W)) return false;
  return true;
#else
  (void)one, (void)idx;
  return false;
#endif
}
// One operand's side of a column (B: operand b), so that one shuffle routine serves both.
struct lane_operand {
  bool same, keep, one;
  std::uint32_t r0, r1;
  int idx[max_kernel_lanes];
};
[[nodiscard]] constexpr lane_operand operand_of(const lane_column& c, bool b) {
  lane_operand o{b ? c.b_same : c.a_same, b ? c.b_keep : c.a_keep, b ? c.b_one : c.a_one, b ? c.b0 : c.a0,
                 b ? c.b1 : c.a1, {}};
  for (std::size_t l = 0; l < max_kernel_lanes; ++l) o.idx[l] = b ? c.bi[l] : c.ai[l];
  return o;
}
template <class K, std::size_t C, bool B, std::size_t... I>
RGA_ALWAYS_INLINE typename K::V shuffle_operand(const typename K::V* r, const typename K::V& zero, std::index_sequence<I...>) {
  constexpr lane_operand o = operand_of(K::lp.cols[C], B);
  if constexpr (o.same) {
    return r[o.r0];
  } else if constexpr (o.keep) {
    using M = typename K::M;
    return (typename K::V)((M)r[o.r0] & M{(o.idx[I] == static_cast<int>(I) ? -1 : 0)...});
  } else if constexpr (one_source_of_wide_doubles<K>(o.one, o.idx)) {
    typename K::V y = r[o.r0];
    keep_register(y);  // a second source the compiler cannot see is the first (see lanes.hpp)
    typename K::V x = __builtin_shufflevector(r[o.r0], y, (o.idx[I] + (I % 2 == 1 ? static_cast<int>(K::W) : 0))...);
    keep_shuffle(x);
    return x;
  } else {
    typename K::V x = __builtin_shufflevector(r[o.r0], o.one ? zero : r[o.r1], o.idx[I]...);
    keep_shuffle(x);
    return x;
  }
}

// Column C into its result register.
template <class K, std::size_t C, std::size_t... I>
RGA_ALWAYS_INLINE void lane_column_emit(typename K::V* acc, const typename K::V* a, const typename K::V* b,
                                        const typename K::V& zero, std::index_sequence<I...> lanes) {
  using V = typename K::V;
  using T = std::remove_cvref_t<decltype(zero[0])>;
  constexpr lane_column c = K::lp.cols[C];
  using M = typename K::M;
  V x = shuffle_operand<K, C, false>(a, zero, lanes);
  if constexpr (c.coef_vec) x = x * V{T(c.coef[I])...};
  V prod = x;
  if constexpr (K::lp.binary) prod = x * shuffle_operand<K, C, true>(b, zero, lanes);
  if constexpr (c.masked) prod = (V)((M)prod & M{(c.coef[I] == 0 ? 0 : -1)...});
  if constexpr (c.starts)
    acc[c.out_reg] = prod;
  else if constexpr (c.sub)
    acc[c.out_reg] = acc[c.out_reg] - prod;
  else
    acc[c.out_reg] = acc[c.out_reg] + prod;
}

// Every column, in order, on operand registers a and b into result registers acc.
template <class K, std::size_t... C>
RGA_ALWAYS_INLINE void lane_emit_registers(typename K::V* acc, const typename K::V* a, const typename K::V* b,
                                           std::index_sequence<C...>) {
  const typename K::V zero{};
  (void)acc, (void)a, (void)b, (void)zero;
  [[maybe_unused]] const bool in_order[] = {
      true, (lane_column_emit<K, C>(acc, a, b, zero, std::make_index_sequence<K::W>{}), true)...};
}

// An operand's N slots (slot_pointers or a pointer to contiguous scalars) into zero-padded
// registers, each built as a vector from its scalars (not stored to memory and reloaded as a
// vector: a store-forwarding stall per register, and nothing left to hoist out of a loop).
template <class K, std::size_t N, std::size_t R, class P, std::size_t... I>
RGA_ALWAYS_INLINE typename K::V operand_register(const P& p, std::index_sequence<I...>) {
  using V = typename K::V;
  using T = std::remove_cvref_t<decltype(V{}[0])>;
  V v{(R * K::W + I < N ? T(*operand_ptr(p, static_cast<std::uint32_t>(R * K::W + I < N ? R * K::W + I : 0)))
                        : T(0))...};
  keep_register(v);
  return v;
}
template <class K, std::size_t N, class P, std::size_t... R>
RGA_ALWAYS_INLINE void load_registers(typename K::V* regs, const P& p, std::index_sequence<R...>) {
  ((regs[R] = operand_register<K, N, R>(p, std::make_index_sequence<K::W>{})), ...);
}

// The lane back end: term list K's kernel from operands a and b (as for emit) into out[0 .. NOut).
template <class K, std::size_t NOut, std::size_t NA, std::size_t NB, class T, class A, class B>
RGA_ALWAYS_INLINE void lane_emit(T* out, const A& a, const B& b) {
  using V = typename K::V;
  V ra[K::a_regs], rb[K::b_regs], acc[K::out_regs];
  load_registers<K, NA>(ra, a, std::make_index_sequence<K::a_regs>{});
  if constexpr (K::lp.binary)
    load_registers<K, NB>(rb, b, std::make_index_sequence<K::b_regs>{});
  else
    rb[0] = V{};
  lane_emit_registers<K>(acc, ra, rb, std::make_index_sequence<K::lp.columns>{});
  T buf[K::out_regs * K::W];
  __builtin_memcpy(buf, static_cast<const void*>(acc), sizeof buf);
  for (std::size_t s = 0; s < NOut; ++s) out[s] = buf[s];
}

}  // namespace detail::lanes

RGA_END_NAMESPACE
