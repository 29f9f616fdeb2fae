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
// Products of two values take a second plan, the packed one (plan_packed, packed_kernel, below):
// registers in the values' memory order and each multiply reading one register of each operand,
// the terms of a slot summed in another order (issue 17; the per-item rule there picks it).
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
  // How the sign is applied (both planners set these): the coefficient vector times a's shuffle;
  // the product's sign bit flipped in the lanes `flip` (an xor, exact); a subtraction.
  bool coef_vec = false, flip_any = false, sub = false;
  bool flip[max_kernel_lanes] = {};
};

// A partial sum of a packed plan: the multiplies of one result register whose lanes need the same
// sign flips, summed (or subtracted, those needing the opposite flips) before one xor.
struct lane_part {
  std::uint32_t reg = 0;
  bool first_of_reg = false, flip_any = false;
  bool flip[max_kernel_lanes] = {};
};

template <std::size_t Cols>
struct lane_plan_data {
  bool ok = true, binary = true;
  std::size_t columns = 0, out_regs = 0, a_regs = 0, b_regs = 0, parts = 0;
  lane_column cols[Cols == 0 ? 1 : Cols] = {};
  lane_part part[Cols == 0 ? 1 : Cols] = {};  // packed plans: a column's out_reg is its part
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

// The packed lane plan of a product (every term binary, slots unmapped): per result register,
// its terms partitioned into multiplies in which every lane reads a from one register and b from
// one register, so each multiply costs a one-source shuffle of each operand at most, and none
// where the operand is used as it is or where an earlier multiply made the same shuffle of the
// same register (the compiler computes it once). Greedy, per result register and per pair of
// operand registers (ra, rb) that its terms read: while terms remain, the multiply covering the
// most lanes, fewest new shuffles first, among those whose a (or b) index vector is the identity,
// a broadcast or a shuffle already made, its other operand's indices then following from the
// table (at most one term per lane reads a given slot of a), or else the first remaining term of
// each lane. A lane whose slot has no term left in the multiply is masked to +0. The sign of a
// lane goes into an xor of the product's sign bit (or a subtraction when every lane is negative);
// a coefficient other than ±1 into a coefficient vector on a's shuffle, as in the column plan.
// Per slot the terms are summed in the order of the multiplies, not of the term list: the same
// terms, rounded in another order (tests/test_lanes.cpp bounds the difference).
// W is a template parameter so that the planner's per-step arrays have W lanes, not
// max_kernel_lanes (g++'s evaluator pays for every element it initializes).
template <std::size_t Cols, std::size_t W>
[[nodiscard]] constexpr lane_plan_data<Cols> plan_packed(const kernel_term* t, std::size_t nt, std::size_t out_count,
                                                         std::size_t na, std::size_t nb) {
  constexpr std::size_t C = Cols == 0 ? 1 : Cols;
  lane_plan_data<Cols> p{};
  for (std::size_t k = 0; k < nt; ++k)
    if (t[k].sa == no_operand || t[k].sb == no_operand) p.ok = false;
  if (nt == 0 || W > max_kernel_lanes) p.ok = false;
  if (!p.ok) return p;
  p.binary = true;
  p.out_regs = (out_count + W - 1) / W;
  p.a_regs = (na + W - 1) / W;
  p.b_regs = (nb + W - 1) / W;
  std::size_t cost = p.a_regs + p.b_regs + p.out_regs;
  bool used[C] = {};
  bool has_terms[C + max_kernel_lanes] = {};  // positions out_count .. stay false
  for (std::size_t k = 0; k < nt; ++k) has_terms[t[k].slot] = true;
  // the shuffles made so far: operand (0: a, 1: b), register, indices
  struct shuffle {
    int side = 0;
    std::uint32_t reg = 0;
    int idx[W] = {};
  };
  shuffle pool[2 * C] = {};
  std::size_t pooled = 0;
  const auto identity = [&](const int* idx) {
    for (std::size_t l = 0; l < W; ++l)
      if (idx[l] != static_cast<int>(l)) return false;
    return true;
  };
  const auto known = [&](int side, std::uint32_t reg, const int* idx) {
    if (identity(idx)) return true;
    for (std::size_t k = 0; k < pooled; ++k) {
      bool same = pool[k].side == side && pool[k].reg == reg;
      for (std::size_t l = 0; same && l < W; ++l) same = pool[k].idx[l] == idx[l];
      if (same) return true;
    }
    return false;
  };
  for (std::size_t g = 0; g < p.out_regs; ++g) {
    bool first_of_reg = true;
    for (std::size_t k0 = 0; k0 < nt; ++k0) {
      // the next operand pair (ra, rb) with terms left in register g
      if (used[k0] || t[k0].slot / W != g) continue;
      const std::uint32_t ra = t[k0].sa / static_cast<std::uint32_t>(W), rb = t[k0].sb / static_cast<std::uint32_t>(W);
      const auto in_group = [&](std::size_t k) {
        return !used[k] && t[k].slot / W == g && t[k].sa / W == ra && t[k].sb / W == rb;
      };
      for (;;) {
        // each lane's terms left in the group, in list order
        std::uint32_t left[W][C];  // read only below n_left
        std::size_t n_left[W] = {};
        bool live[W] = {};  // lanes with terms left in the group
        std::size_t want = 0;
        for (std::size_t k = 0; k < nt; ++k)
          if (in_group(k)) {
            const std::size_t l = t[k].slot % W;
            left[l][n_left[l]++] = static_cast<std::uint32_t>(k);
            if (!live[l]) live[l] = true, ++want;
          }
        if (want == 0) break;
        // a candidate: from a given index vector of one operand (side), or the first terms
        int best_term[W] = {};
        std::size_t best_cover = 0, best_cost = 0;
        bool have = false;
        const auto consider = [&](int side, const int* idx, bool firsts) {
          int term[W] = {}, ia[W] = {}, ib[W] = {};
          std::size_t cover = 0;
          for (std::size_t l = 0; l < W; ++l) {
            term[l] = -1;
            ia[l] = ib[l] = static_cast<int>(l);
            if (!live[l]) continue;
            for (std::size_t j = 0; j < n_left[l]; ++j) {
              const std::size_t k = left[l][j];
              const int xa = static_cast<int>(t[k].sa % W), xb = static_cast<int>(t[k].sb % W);
              if (firsts || (side == 0 ? xa : xb) == idx[l]) {
                term[l] = static_cast<int>(k), ia[l] = xa, ib[l] = xb, ++cover;
                break;
              }
            }
            if (term[l] < 0 && !firsts) (side == 0 ? ia : ib)[l] = idx[l];
          }
          // a candidate covering fewer lanes than the best one loses whatever it costs (and the
          // cost below is most of the planner's constant-evaluation time)
          if (cover == 0 || (have && cover < best_cover)) return;
          // new shuffles, and an xor where the signs fit no partial sum of the register yet
          bool flips = false, fits = false;
          for (std::size_t l = 0; l < W; ++l) flips = flips || (term[l] >= 0 && t[term[l]].coef < 0);
          for (std::size_t k = 0; flips && !fits && k < p.parts; ++k) {
            if (p.part[k].reg != g) continue;
            bool same = true, other = true;
            for (std::size_t l = 0; l < W; ++l)
              if (term[l] >= 0) {
                const bool f = t[term[l]].coef < 0;
                same = same && p.part[k].flip[l] == f, other = other && p.part[k].flip[l] != f;
              }
            fits = same || other;
          }
          const std::size_t c = (known(0, ra, ia) ? 0 : 1) + (known(1, rb, ib) ? 0 : 1) + (flips && !fits ? 1 : 0);
          if (cover > 0 && (!have || cover > best_cover || (cover == best_cover && c < best_cost))) {
            have = true, best_cover = cover, best_cost = c;
            for (std::size_t l = 0; l < W; ++l) best_term[l] = term[l];
          }
        };
        int idx[W] = {};
        for (int side = 0; side < 2; ++side) {
          for (std::size_t l = 0; l < W; ++l) idx[l] = static_cast<int>(l);
          consider(side, idx, false);
          for (std::size_t k = 0; k < pooled; ++k)
            if (pool[k].side == side && pool[k].reg == (side == 0 ? ra : rb)) consider(side, pool[k].idx, false);
          for (std::size_t j = 0; j < W; ++j) {
            for (std::size_t l = 0; l < W; ++l) idx[l] = static_cast<int>(j);
            consider(side, idx, false);
          }
        }
        if (best_cover < want) consider(0, idx, true);
        // the multiply
        lane_column c{};
        c.a0 = c.a1 = ra, c.b0 = c.b1 = rb;
        c.a_one = c.b_one = true;
        std::size_t neg = 0, pos = 0;
        bool unit = true;
        for (std::size_t l = 0; l < max_kernel_lanes; ++l) c.term[l] = no_operand;
        for (std::size_t l = 0; l < W; ++l) {
          c.ai[l] = c.bi[l] = static_cast<int>(l);
          if (best_term[l] < 0) {
            // padding: a live slot of the register without a term here is masked to +0
            const std::size_t q = g * W + l;
            c.masked = c.masked || (q < out_count && has_terms[q]);
            continue;
          }
          const kernel_term& x = t[best_term[l]];
          used[best_term[l]] = true;
          c.term[l] = static_cast<std::uint32_t>(best_term[l]);
          c.ai[l] = static_cast<int>(x.sa % W), c.bi[l] = static_cast<int>(x.sb % W);
          c.coef[l] = x.coef;
          unit = unit && abs_coef(x.coef) == 1;
          (x.coef < 0 ? neg : pos) += 1;
        }
        c.a_same = identity(c.ai), c.b_same = identity(c.bi);
        const std::size_t sa = known(0, ra, c.ai) ? 0 : 1, sb = known(1, rb, c.bi) ? 0 : 1;
        if (!c.a_same && sa == 1) {
          pool[pooled].side = 0, pool[pooled].reg = ra;
          for (std::size_t l = 0; l < W; ++l) pool[pooled].idx[l] = c.ai[l];
          ++pooled;
        }
        if (!c.b_same && sb == 1) {
          pool[pooled].side = 1, pool[pooled].reg = rb;
          for (std::size_t l = 0; l < W; ++l) pool[pooled].idx[l] = c.bi[l];
          ++pooled;
        }
        c.sign = neg == 0 && unit ? 1 : pos == 0 && unit ? -1 : 0;
        c.coef_vec = !unit;
        // the lanes to flip (none with a coefficient vector), and the part that takes them
        bool flip[W] = {};
        for (std::size_t l = 0; l < W; ++l) flip[l] = unit && c.term[l] != no_operand && c.coef[l] < 0;
        std::size_t part = p.parts;
        bool opposite = false;
        for (std::size_t k = 0; k < p.parts && part == p.parts; ++k) {
          if (p.part[k].reg != g) continue;
          bool same = true, other = true;
          for (std::size_t l = 0; l < W; ++l)
            if (c.term[l] != no_operand) same = same && p.part[k].flip[l] == flip[l], other = other && p.part[k].flip[l] != flip[l];
          if (same || other) part = k, opposite = !same;
        }
        c.starts = part == p.parts;
        if (c.starts) {
          lane_part& x = p.part[p.parts++];
          x.reg = static_cast<std::uint32_t>(g);
          x.first_of_reg = first_of_reg;
          first_of_reg = false;
          for (std::size_t l = 0; l < W; ++l) x.flip[l] = flip[l], x.flip_any = x.flip_any || flip[l];
          cost += (x.flip_any ? 1 : 0) + (x.first_of_reg ? 0 : 1);
        }
        c.sub = opposite;
        c.out_reg = static_cast<std::uint32_t>(part);
        p.shuffles += sa + sb;
        cost += sa + sb + 1 + (c.coef_vec ? 1 : 0) + (c.masked ? 1 : 0) + (c.starts ? 0 : 1);
        if (p.columns == C) {
          p.ok = false;
          return p;
        }
        p.cols[p.columns++] = c;
      }
    }
  }
  p.lane_cost = cost;
  p.scalar_cost = cost_of_terms(t, nt).total();
  return p;
}

// Whether binary_product runs a packed kernel its per-item rule picks: not yet. The packed kernel
// sums each slot's terms in the order of its multiplies, so a float program's products would round
// otherwise than the scalar kernel's, and rga::shadow<float>'s working values (the scalar kernel on
// its float parts) would stop being the float program's bit for bit (docs/verification.md;
// tests/test_shadow.cpp caught it). The packed kernels stay tested and measured (test_lanes,
// bench/lanes.cpp). PK::chosen_per_item is read only in the branch that needs it: its plan costs
// g++ 0.47 G instructions of constant evaluation for the motor product.
inline constexpr bool packed_products_ship = false;
template <class PK>
[[nodiscard]] consteval bool packed_product_runs() {
  if constexpr (packed_products_ship)
    return PK::chosen_per_item;
  else
    return false;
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
  if constexpr (c.flip_any) {
    using S = std::remove_cvref_t<decltype(M{}[0])>;
    constexpr S sign_bit = S(std::make_unsigned_t<S>(1) << (8 * sizeof(S) - 1));
    prod = (V)((M)prod ^ M{(c.flip[I] ? sign_bit : S(0))...});
  }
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

// The packed form of a product (plan_packed): term list L (NT terms) with its operands' and its
// result's slots at the register positions APos::pos, BPos::pos, OPos::pos (types with a constant
// array `pos`, slot to position: the members' order in memory for a named type, so that a
// register is one load or store of consecutive members). The width as for lane_kernel.
template <class T, class L, std::size_t NT, std::size_t NOut, std::size_t NA, std::size_t NB, class APos, class BPos,
          class OPos>
struct packed_kernel {
  static constexpr std::size_t W = kernel_width<T>(NOut > NA ? (NOut > NB ? NOut : NB) : (NA > NB ? NA : NB));
  static constexpr std::array<kernel_term, NT == 0 ? 1 : NT> positioned = [] {
    std::array<kernel_term, NT == 0 ? 1 : NT> r{};
    for (std::size_t k = 0; k < NT; ++k) {
      r[k] = L::terms[k];
      r[k].sa = r[k].sa == no_operand ? no_operand : APos::pos[r[k].sa];
      r[k].sb = r[k].sb == no_operand ? no_operand : BPos::pos[r[k].sb];
      r[k].slot = OPos::pos[r[k].slot];
    }
    return r;
  }();
  // Planned for at most 64 terms (every product of two named types; a greedy over a dense
  // product's 256 would cost more compile time than its lanes could pay back).
  static constexpr std::size_t max_packed_terms = 64;
  static constexpr lane_plan_data<NT> lp = [] {
    if constexpr (NT <= max_packed_terms)
      return plan_packed<NT, W>(positioned.data(), NT, NOut, NA, NB);
    else
      return lane_plan_data<NT>{false};
  }();
  // The per-item rule (per_item_lanes_pay, core/lanes.hpp); lane_cost counts the shuffles once.
  static constexpr bool chosen_per_item =
      lane_kernel_scalar<T> && lp.ok && per_item_lanes_pay(lp.shuffles, lp.lane_cost - lp.shuffles, lp.scalar_cost);
  using V = typename vector_of<T, W>::type;
  using M = typename vector_of<T, W>::mask_type;
  static constexpr std::size_t out_regs = lp.out_regs, a_regs = lp.a_regs, b_regs = lp.b_regs == 0 ? 1 : lp.b_regs;
  // position to slot (n: none)
  template <class Pos, std::size_t N>
  static constexpr std::array<std::uint32_t, (N + W - 1) / W * W> slot_at = [] {
    std::array<std::uint32_t, (N + W - 1) / W * W> r{};
    for (auto& x : r) x = no_operand;
    for (std::size_t k = 0; k < N; ++k) r[Pos::pos[k]] = static_cast<std::uint32_t>(k);
    return r;
  }();
};

// Register R of an operand of N slots from its positions (slot_at: position to slot).
template <class K, const auto& SlotAt, std::size_t R, class P, std::size_t... I>
RGA_ALWAYS_INLINE typename K::V positioned_register(const P& p, std::index_sequence<I...>) {
  using V = typename K::V;
  using T = std::remove_cvref_t<decltype(V{}[0])>;
  V v{(SlotAt[R * K::W + I] != no_operand ? T(*operand_ptr(p, SlotAt[R * K::W + I])) : T(0))...};
  keep_register(v);
  return v;
}
template <class K, const auto& SlotAt, class P, std::size_t... R>
RGA_ALWAYS_INLINE void load_positioned(typename K::V* regs, const P& p, std::index_sequence<R...>) {
  ((regs[R] = positioned_register<K, SlotAt, R>(p, std::make_index_sequence<K::W>{})), ...);
}

// The parts of a packed plan into their result registers: each part's sign flips (an xor), summed.
template <class K, std::size_t P, std::size_t... I>
RGA_ALWAYS_INLINE void combine_part(typename K::V* acc, const typename K::V* part, std::index_sequence<I...>) {
  using V = typename K::V;
  using M = typename K::M;
  using S = std::remove_cvref_t<decltype(M{}[0])>;
  constexpr lane_part x = K::lp.part[P];
  constexpr S sign_bit = S(std::make_unsigned_t<S>(1) << (8 * sizeof(S) - 1));
  V v = part[P];
  if constexpr (x.flip_any) v = (V)((M)v ^ M{(x.flip[I] ? sign_bit : S(0))...});
  if constexpr (x.first_of_reg)
    acc[x.reg] = v;
  else
    acc[x.reg] = acc[x.reg] + v;
}
template <class K, std::size_t... P>
RGA_ALWAYS_INLINE void combine_parts(typename K::V* acc, const typename K::V* part, std::index_sequence<P...>) {
  (combine_part<K, P>(acc, part, std::make_index_sequence<K::W>{}), ...);
}

// The packed back end: K's kernel from operands a and b (as for emit) into the NOut scalars at
// dst in position order (OPos: for a named result type whose positions are its memory order, dst
// is the object itself, and each result register is one store).
template <class K, class APos, class BPos, std::size_t NOut, std::size_t NA, std::size_t NB, class A, class B>
RGA_ALWAYS_INLINE void packed_emit(void* dst, const A& a, const B& b) {
  using V = typename K::V;
  V ra[K::a_regs], rb[K::b_regs], acc[K::out_regs];
  load_positioned<K, K::template slot_at<APos, NA>>(ra, a, std::make_index_sequence<K::a_regs>{});
  load_positioned<K, K::template slot_at<BPos, NB>>(rb, b, std::make_index_sequence<K::b_regs>{});
  V part[K::lp.parts];
  lane_emit_registers<K>(part, ra, rb, std::make_index_sequence<K::lp.columns>{});
  combine_parts<K>(acc, part, std::make_index_sequence<K::lp.parts>{});
  __builtin_memcpy(dst, static_cast<const void*>(acc), NOut * sizeof(acc[0][0]));
}

}  // namespace detail::lanes

RGA_END_NAMESPACE
