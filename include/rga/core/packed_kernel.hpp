// The packed lane kernel of a product of two values (issue 17): the operands' and the result's
// registers hold the values' members in memory order (a motor: [vx vy vz vw], [mx my mz mw]), so
// each register is one load or store, and each multiply reads one register of each operand
// through a one-source shuffle (none where the operand is used as it is, and one per distinct
// shuffle of a register: the compiler computes it once).
//
// The plan (plan_packed) groups the terms once, per result register and per pair of operand
// registers (ra, rb) they read: the W x W lane pattern of the group (result lane, b's lane) ->
// the term, and (result lane, a's lane) -> the term. A product of basis blades fixes a's blade
// from the result's and b's (and b's from the result's and a's), so each pattern holds at most one
// term per cell, and the group is covered by at most W multiplies in one of two ways: multiply j
// broadcasts b's lane j and shuffles a (the lanes of a's slots paired with b's lane j), or the
// same with the roles of a and b exchanged, or with each lane's terms sorted by sign: the positive
// ones into the first multiplies, the negative ones into the last (within a sign, b's lanes from
// the lane's own on, so that the first multiply can read b as it is). The planner takes the way
// with the fewer operations (new shuffles, masks, coefficient vectors, and the xors its sign flips
// add), the earlier way on a tie; a pattern with two terms in a cell (a term list not from a blade
// table) is covered lane by lane instead. A lane whose slot has no term in a multiply is masked to
// +0. The signs go into partial sums: the multiplies of a result register whose lanes need the
// same sign flips are added (those needing the opposite flips subtracted) before one xor of the
// sign bits; a coefficient other than ±1 goes into a coefficient vector on a's shuffle. Broadcasts
// give each multiply of a motor product its own flips (three xors per result register); sorted by
// sign its multiplies need none or all flips but two that need the same one (one xor), which is
// the hand-SIMD form's quaternion product. Where the target broadcasts a scalar from memory without
// a shuffle (AVX), a fourth way: b's lane j broadcast from memory against a's shuffle with the
// multiply's sign flips xored into it, a signed shuffle made once and shared by every group that
// reads it; in 8 or more lanes a multiply whose terms lie in one half reads the other half of a
// signed shuffle made already, into a partial sum whose halves are exchanged once. So the motor
// product in one 8-lane register [v m] is 3 shuffles, 3 xors, 8 multiplies and the exchange.
// No search over candidates and no rescan of the terms
// per multiply: g++'s constant evaluator is slow per step, and this plan is evaluated by every TU
// that composes two motors (docs/compile_time.md).
//
// Per slot the terms are summed in the order of the multiplies, not of the term list: another
// rounding than the scalar kernel's (tests/test_lanes.cpp bounds it). packed_eval renders the
// same plan in scalar code for constant evaluation: the same multiplies, negations and sums per
// lane in the same order, so a product of floats is bit for bit the same whether constant
// evaluated or run (where the compiler does not contract a multiply and an add into an fma).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "kernel.hpp"
#include "lane_kernel.hpp"
#include "lanes.hpp"
#include "multivector.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::lanes {

// A multiply of a packed plan: lane l is (a[ra][ai[l]] · coef[l] if coef_vec) · b[rb][bi[l]] into
// partial sum `part`; coef[l] = 0: no term in lane l (masked to +0 where the lane's slot is live).
// b_bcast: b's operand is its lane bi[0] broadcast from memory (way 4 below), not a shuffle of its
// register; a_flips: the lanes of a's shuffle whose sign is flipped (an xor on the shuffle, shared
// by every multiply that reads the same signed shuffle).
// swap: the terms lie in one half of the lanes, and the other half of a's (signed) shuffle
// ai/a_flips holds what they need: computed there, in a partial sum whose halves are exchanged
// when it is added (way 4); lane l's term reads a's lane ai[l ^ W/2]. Without AVX (no way 4) these
// are constants: fewer members to initialize in the plan (compile time).
template <std::size_t W>
struct packed_column {
  std::uint32_t part = 0, ra = 0, rb = 0;
  bool starts = false, sub = false, masked = false, coef_vec = false, a_same = false, b_same = false;
#if defined(__AVX__)
  std::uint32_t a_flips = 0;
  bool b_bcast = false, swap = false;
#else
  static constexpr std::uint32_t a_flips = 0;
  static constexpr bool b_bcast = false, swap = false;
#endif
  int ai[W] = {}, bi[W] = {};
  long long coef[W] = {};
};

// A partial sum: the multiplies of result register `reg` that need the sign flips `flip`.
template <std::size_t W>
struct packed_part {
  std::uint32_t reg = 0;
  bool first_of_reg = false, flip_any = false;
#if defined(__AVX__)
  bool swap = false;       // its halves exchanged (way 4)
  std::uint32_t live = 0;  // a swapped sum's lanes with terms
#else
  static constexpr bool swap = false;
  static constexpr std::uint32_t live = 0;
#endif
  bool flip[W] = {};
};

// Whether the target broadcasts a scalar from memory without a shuffle (AVX's vbroadcastss is a
// load; SSE2 needs a load and a shuffle): way 4 of plan_packed is tried only there.
#if defined(__AVX__)
inline constexpr bool packed_broadcast_loads = true;
#else
inline constexpr bool packed_broadcast_loads = false;
#endif

template <std::size_t Cols, std::size_t W>
struct packed_plan {
  bool ok = true;
  std::size_t columns = 0, parts = 0, out_regs = 0, a_regs = 0, b_regs = 0;
  std::size_t lane_cost = 0, scalar_cost = 0, shuffles = 0, xors = 0;  // shuffles, xors: included in lane_cost
  std::size_t broadcasts = 0;  // b's lanes broadcast from memory (way 4): loads, not in lane_cost
  packed_column<W> cols[Cols == 0 ? 1 : Cols] = {};
  packed_part<W> part[Cols == 0 ? 1 : Cols] = {};
};

// The packed plan of nt terms (every term binary) into out_count positions, operands of na and nb
// positions (slot s of the result, a, b at opos[s], apos[s], bpos[s]), W lanes (see the header
// comment). The cost counts what packed_emit emits: per operand and result register a load or
// store; per multiply its new shuffles, the coefficient vector, the mask, the multiply and the add
// into its partial sum; per partial sum its xor and its add into the register.
// Way 4 is compiled only with AVX (#if: without it SSE2 builds would parse and evaluate its code).
// Only4: way 4 alone (packed_kernel's wide plan: the other ways measured slower in 8 lanes, and
// each way tried costs compile time).
#if defined(__AVX__)
template <std::size_t Cols, std::size_t W, std::size_t Terms, bool Only4 = false>
#else
template <std::size_t Cols, std::size_t W, std::size_t Terms>
#endif
[[nodiscard]] constexpr packed_plan<Cols, W> plan_packed(const kernel_term* terms, std::size_t nt, std::size_t out_count,
                                                        std::size_t na, std::size_t nb, const std::uint32_t* opos,
                                                        const std::uint32_t* apos, const std::uint32_t* bpos) {
  constexpr std::size_t C = Terms == 0 ? 1 : Terms;
  packed_plan<Cols, W> p{};
  if (nt == 0 || W > max_kernel_lanes || nt > C) {
    p.ok = false;
    return p;
  }
  // the terms at their positions (local arrays: no calls in the loops below), the positions with
  // terms, and the scalar kernel's cost in the same pass (cost_of_terms, every term binary: its
  // multiply, one more multiply or an add for |coef| > 2 or = 2, its add into the slot or the
  // negation of a slot's first negative term)
  struct positioned_term {
    std::uint32_t sa, sb, slot;
    long long coef;
  };
  positioned_term t[C];
  bool live[C + W] = {};
  std::size_t scalar_cost = 0;
  p.out_regs = (out_count + W - 1) / W;
  p.a_regs = (na + W - 1) / W;
  p.b_regs = (nb + W - 1) / W;
  for (std::size_t k = 0; k < nt; ++k) {
    const kernel_term& x = terms[k];
    if (x.sa == no_operand || x.sb == no_operand) {
      p.ok = false;
      return p;
    }
    const std::uint32_t sa = apos[x.sa], sb = bpos[x.sb], slot = opos[x.slot];
    t[k] = {sa, sb, slot, x.coef};
    live[slot] = true;
    scalar_cost += 1 + (x.coef >= 2 || x.coef <= -2 ? 1 : 0) + (!x.first || x.coef < 0 ? 1 : 0);
  }
  std::size_t cost = p.a_regs + p.b_regs + p.out_regs;
  bool used[C] = {};
  // A shuffle as 4 bits per lane; the shuffles made so far, tagged 2 reg + (0: a, 1: b), with the
  // lanes whose sign they flip (way 4's signed shuffles of a; 0: the shuffle itself).
  std::uint64_t identity = 0;
  for (std::size_t l = 0; l < W; ++l) identity |= std::uint64_t(l) << (4 * l);
#if defined(__AVX__)
  std::uint64_t pool_code[3 * C];  // read below `pooled` only
  std::uint32_t pool_tag[3 * C], pool_flip[3 * C];
#else
  std::uint64_t pool_code[2 * C];  // read below `pooled` only
  std::uint32_t pool_tag[2 * C];
#endif
  std::size_t pooled = 0;
  // the partial sums' sign flips as lane bits (p.part[k]'s flips; above p.parts: a way's trial)
  std::uint32_t part_flips[2 * C];
#if defined(__AVX__)
  bool part_swap[2 * C];
#endif
  for (std::size_t g = 0; g < p.out_regs; ++g) {
    bool first_of_reg = true;
    const std::size_t reg_part0 = p.parts;  // register g's partial sums start here
    for (std::size_t k0 = 0; k0 < nt; ++k0) {
      if (used[k0] || t[k0].slot / W != g) continue;
      // the group (g, ra, rb) of term k0: its lane patterns, one pass over the terms
      const std::uint32_t ra = t[k0].sa / static_cast<std::uint32_t>(W), rb = t[k0].sb / static_cast<std::uint32_t>(W);
      // [result lane · W + b's lane, a's lane, or the term's rank in its lane]: the term + 1, 0: none
      // (zero-filled: one step of the evaluator, where filling with −1 is one per element)
      int by_b[W * W] = {}, by_a[W * W] = {}, by_rank[W * W] = {};
      std::size_t rank[W] = {}, most = 0;  // most: the largest rank, the fewest multiplies possible
      std::size_t negatives[W] = {};       // per lane: its negative terms
      bool clash_a = false, clash_b = false;
      for (std::size_t k = k0; k < nt; ++k) {
        const positioned_term& x = t[k];
        if (used[k] || x.slot / W != g || x.sa / W != ra || x.sb / W != rb) continue;
        used[k] = true;  // every way below covers the whole group
        const std::size_t l = x.slot % W;
        int& cb = by_b[l * W + x.sb % W];
        int& ca = by_a[l * W + x.sa % W];
        clash_b = clash_b || cb > 0, clash_a = clash_a || ca > 0;
        if (cb == 0) cb = static_cast<int>(k) + 1;
        if (ca == 0) ca = static_cast<int>(k) + 1;
        if (rank[l] == W) {  // more than W terms in a lane: not from a blade table
          p.ok = false;
          return p;
        }
        by_rank[l * W + rank[l]++] = static_cast<int>(k) + 1;
        negatives[l] += x.coef < 0 ? 1 : 0;
        most = rank[l] > most ? rank[l] : most;
      }
      // Way 3 sorts each lane's terms by sign, the positive ones into the first multiplies and the
      // negative ones into the last, so that the group's multiplies need few distinct sign flips
      // (each set of flips other than none or all costs an xor, a partial sum of its own); within a
      // sign lane l takes b's lanes (a's where b's pattern has two terms in a cell) in the order
      // l, l + 1, ... (mod W), so that the first multiply reads the operand as it is where the
      // signs allow (no shuffle).
      int by_sign[W * W] = {};
#if defined(__AVX__)
      if (!Only4 && !(clash_a && clash_b)) {
#else
      if (!(clash_a && clash_b)) {
#endif
        const int* const src = clash_b ? by_a : by_b;
        for (std::size_t l = 0; l < W; ++l) {
          std::size_t pos = 0, neg = most - negatives[l];
          for (std::size_t r = 0, j = l; r < W; ++r, j = j + 1 == W ? 0 : j + 1)
            if (const int k = src[l * W + j]; k > 0) by_sign[l * W + (t[k - 1].coef < 0 ? neg++ : pos++)] = k;
        }
      }
      // way 0: broadcasts of b, 1: broadcasts of a, 2: each lane's terms in list order (counted
      // only where neither broadcast way reaches the fewest multiplies), 3: sorted by sign (above),
      // 4 (where the target broadcasts from memory without a shuffle): b's lanes broadcast from
      // memory (loads, not counted), each against a's shuffle with its multiply's signs flipped in
      // it, so that a signed shuffle is made once and shared by every group that reads it (the
      // motor product: 6 signed shuffles of a's two registers serve its three quaternion-like
      // products, the v·v, v·m and m·v groups); passes 0-4 count a way's operations with the xors
      // its sign flips add, pass 5 emits the cheapest
      int best = -1;
      std::size_t best_cost = 0, best_multiplies = 0;
#if defined(__AVX__)
      const std::size_t group_part0 = p.parts;
      constexpr int trials = 5;
#else
      constexpr int trials = 4;
#endif
      for (int pass = 0; pass <= trials; ++pass) {
        const int way = pass < trials ? pass : best;
#if defined(__AVX__)
        if (pass < trials && ((Only4 && way != 4) || (way == 0   ? clash_b
                                                       : way == 1 ? clash_a
                                                       : way == 2 ? best >= 0 && best_multiplies == most
                                                                  : clash_a && clash_b)))  // way 3 or 4
          continue;
#else
        if (pass < trials && (way == 0   ? clash_b
                              : way == 1 ? clash_a
                              : way == 2 ? best >= 0 && best_multiplies == most
                                         : clash_a && clash_b))
          continue;
#endif
        std::size_t multiplies = 0;
        const std::size_t base = pooled;
        std::size_t way_cost = 0, trial_parts = p.parts;
        const int* const by = way == 0 || way == 4 ? by_b : way == 1 ? by_a : way == 2 ? by_rank : by_sign;
        // way 4 in 8 or more lanes takes the multiplies in two rounds: first those with terms in
        // both halves, then those in one half, which may then read the shuffles the first made
#if defined(__AVX__)
        const std::size_t end = way == 4 && W >= 8 ? 2 * W : W;
        for (std::size_t mm = 0; mm < end; ++mm) {
          const std::size_t m = mm % W;
#else
        for (std::size_t m = 0; m < W; ++m) {
#endif
          // the multiply's terms (lane bits: the lanes with a term, with a negative one); a lane
          // without a term reads the index the others share (a broadcast stays one), else its own
          int term[W], ia[W], ib[W];
          int fa = -2, fb = -2;
          std::uint32_t live_lanes = 0, negative = 0;
          std::uint64_t code_a = 0, code_b = 0;
          bool masked = false, unit = true;
          for (std::size_t l = 0; l < W; ++l) {
            const int k = by[l * W + m] - 1;
            term[l] = k;
            if (k < 0) continue;
            const positioned_term& x = t[k];
            const int xa = static_cast<int>(x.sa % W), xb = static_cast<int>(x.sb % W);
            fa = fa == -2 || fa == xa ? xa : -1;
            fb = fb == -2 || fb == xb ? xb : -1;
            ia[l] = xa, ib[l] = xb;
            code_a |= std::uint64_t(xa) << (4 * l);
            code_b |= std::uint64_t(xb) << (4 * l);
            live_lanes |= 1u << l;
            negative |= x.coef < 0 ? 1u << l : 0u;
            unit = unit && (x.coef == 1 || x.coef == -1);
          }
          if (live_lanes == 0) continue;
#if defined(__AVX__)
          if (end == 2 * W && (mm < W) != ((live_lanes & ((1u << W / 2) - 1)) != 0 && (live_lanes >> W / 2) != 0)) continue;
#endif
          ++multiplies;
          if (live_lanes + 1 != 1u << W)
            for (std::size_t l = 0; l < W; ++l) {
              if (term[l] >= 0) continue;
              ia[l] = fa >= 0 ? fa : static_cast<int>(l), ib[l] = fb >= 0 ? fb : static_cast<int>(l);
              masked = masked || live[g * W + l];
              code_a |= std::uint64_t(ia[l]) << (4 * l);
              code_b |= std::uint64_t(ib[l]) << (4 * l);
            }
          // way 4: the signs on a's shuffle (an all-negative multiply subtracted instead), b broadcast
#if defined(__AVX__)
          std::uint32_t a_flips = way == 4 && unit && negative != live_lanes ? negative : 0u;
          bool swap = false;
#else
          constexpr std::uint32_t a_flips = 0;
          constexpr bool swap = false, new_x = false, new_bcast = false;
#endif
          // Way 4 in 8 or more lanes: a multiply whose terms lie in one half of the lanes, and
          // whose a lanes the other half of a signed shuffle made already (or of the register)
          // holds, is computed there, into a partial sum whose halves are exchanged once when it is
          // added (one shuffle for the sum, none per multiply): the motor product in one register
          // [v m] computes m's a.v · b.m terms from the shuffles of [v m] that its other terms
          // made (8 multiplies, 3 shuffles, 3 xors, 1 exchange).
#if defined(__AVX__)
          if (W >= 8 && way == 4) {
            const std::uint32_t lo = (1u << W / 2) - 1, hi = lo << W / 2;
            const std::uint64_t lo_code = (std::uint64_t(1) << (2 * W)) - 1;
            const std::uint32_t target = (live_lanes & lo) == 0 ? hi : lo;
            bool gaps = false;  // a lane of the target half with terms, but none in this multiply
            for (std::size_t l = 0; l < W; ++l) gaps = gaps || ((target >> l & 1u) != 0 && term[l] < 0 && live[g * W + l]);
            if (((live_lanes & lo) == 0 || (live_lanes & hi) == 0) && !gaps) {
              // the shuffle it needs with its halves exchanged, compared on the half it is computed in
              const std::uint64_t want = (code_a >> (2 * W)) | ((code_a & lo_code) << (2 * W));
              const std::uint32_t want_flips = ((a_flips >> W / 2) | (a_flips << W / 2)) & (lo | hi);
              const std::uint64_t cm = (live_lanes & lo) == 0 ? lo_code : lo_code << (2 * W);
              const std::uint32_t fm = (live_lanes & lo) == 0 ? lo : hi;
              bool direct = code_a == identity && a_flips == 0;  // no shuffle needed as it is
              for (std::size_t q = 0; q < pooled && !direct; ++q)
                direct = pool_tag[q] == 2 * ra && pool_code[q] == code_a && pool_flip[q] == a_flips;
              if (!direct || masked) {
                if ((want & cm) == (identity & cm) && (want_flips & fm) == 0) {
                  swap = true, code_a = identity, a_flips = 0;
                } else {
                  for (std::size_t q = 0; q < pooled && !swap; ++q)
                    if (pool_tag[q] == 2 * ra && pool_flip[q] != ~0u && (pool_code[q] & cm) == (want & cm) &&
                        (pool_flip[q] & fm) == (want_flips & fm))
                      swap = true, code_a = pool_code[q], a_flips = pool_flip[q];
                }
              }
            }
            if (swap) {
              masked = false;  // the other half is dropped by the exchange
              for (std::size_t l = 0; l < W; ++l) ia[l] = static_cast<int>(code_a >> (4 * l) & 15u);
            }
          }
#endif
          bool new_a = code_a != identity, new_b = code_b != identity;
#if defined(__AVX__)
          bool new_x = false, new_bcast = false;
          {
            // (a broadcast from memory is pooled with flips ~0: shared, as the shuffles, but no shuffle)
            const std::uint32_t b_kind = way == 4 ? ~0u : 0u;
            new_x = a_flips != 0, new_b = new_b || way == 4;
            for (std::size_t q = 0; q < pooled; ++q) {
              if (pool_code[q] == code_a && pool_tag[q] == 2 * ra) {
                new_a = new_a && pool_flip[q] != 0;
                new_x = new_x && pool_flip[q] != a_flips;
              }
              if (pool_code[q] == code_b && pool_tag[q] == 2 * rb + 1 && pool_flip[q] == b_kind) new_b = false;
            }
            if (new_a) pool_code[pooled] = code_a, pool_tag[pooled] = 2 * ra, pool_flip[pooled++] = 0;
            if (new_x) pool_code[pooled] = code_a, pool_tag[pooled] = 2 * ra, pool_flip[pooled++] = a_flips;
            if (new_b) pool_code[pooled] = code_b, pool_tag[pooled] = 2 * rb + 1, pool_flip[pooled++] = b_kind;
            new_bcast = new_b && way == 4;  // a load: not counted
            new_b = new_b && way != 4;
          }
#else
          for (std::size_t q = 0; q < pooled; ++q) {
            if (pool_code[q] == code_a && pool_tag[q] == 2 * ra) new_a = false;
            if (pool_code[q] == code_b && pool_tag[q] == 2 * rb + 1) new_b = false;
          }
          if (new_a) pool_code[pooled] = code_a, pool_tag[pooled++] = 2 * ra;
          if (new_b) pool_code[pooled] = code_b, pool_tag[pooled++] = 2 * rb + 1;
#endif
          const std::size_t ops =
              (new_a ? 1 : 0) + (new_x ? 1 : 0) + (new_b ? 1 : 0) + (masked ? 1 : 0) + (unit ? 0 : 1) + 1;
          way_cost += ops;
          // the sign flips (none with a coefficient vector, none left where way 4 flips a's
          // shuffle) and the partial sum of register g that takes them, one with the same or the
          // opposite flips on the lanes with a term, else a new one
          const std::uint32_t flips = unit && a_flips == 0 ? negative : 0u;
          std::size_t part = trial_parts;
          // (way 4: a partial sum of the group's own, one chain of multiply-adds per group: the
          // motor product's m register as one chain of 8 measured slower than two of 4)
#if defined(__AVX__)
          for (std::size_t k = way == 4 ? group_part0 : reg_part0; k < trial_parts && part == trial_parts; ++k) {
            const std::uint32_t d = (flips ^ part_flips[k]) & live_lanes;
            if ((d == 0 || d == live_lanes) && part_swap[k] == swap) part = k;
          }
          if (part == trial_parts) part_swap[trial_parts] = swap;
#else
          for (std::size_t k = reg_part0; k < trial_parts && part == trial_parts; ++k) {
            const std::uint32_t d = (flips ^ part_flips[k]) & live_lanes;
            if (d == 0 || d == live_lanes) part = k;
          }
#endif
          if (part == trial_parts) part_flips[trial_parts++] = flips;
          if (pass < trials) {
            way_cost += part + 1 == trial_parts ? (flips != 0 ? 1 : 0) + (swap ? 1 : 0) : 0;  // its xor, its exchange
            continue;
          }
          // the multiply, and the partial sum that takes its sign flips (none with a coefficient vector)
          packed_column<W> c{};
          c.ra = ra, c.rb = rb, c.masked = masked, c.coef_vec = !unit;
          c.a_same = code_a == identity, c.b_same = code_b == identity;
#if defined(__AVX__)
          c.b_bcast = way == 4, c.a_flips = a_flips, c.swap = swap;
#endif
          for (std::size_t l = 0; l < W; ++l) {
            c.ai[l] = ia[l], c.bi[l] = ib[l];
            c.coef[l] = term[l] >= 0 ? t[term[l]].coef : 0;
          }
          c.starts = part == p.parts;
          if (c.starts) {
            packed_part<W>& x = p.part[p.parts++];
            x.reg = static_cast<std::uint32_t>(g);
            x.first_of_reg = first_of_reg;
            first_of_reg = false;
            for (std::size_t l = 0; l < W; ++l) x.flip[l] = (flips >> l & 1u) != 0;
            x.flip_any = flips != 0;
#if defined(__AVX__)
            x.swap = swap, x.live = live_lanes;
#endif
            p.xors += x.flip_any ? 1 : 0;
            p.shuffles += swap ? 1 : 0;  // the exchange
            cost += (x.flip_any ? 1 : 0) + (x.first_of_reg ? 0 : 1) + (swap ? 1 : 0);
          }
          c.sub = ((flips ^ part_flips[part]) & live_lanes) != 0;
          c.part = static_cast<std::uint32_t>(part);
          p.shuffles += (new_a ? 1 : 0) + (new_b ? 1 : 0);
          p.xors += new_x ? 1 : 0;
          p.broadcasts += new_bcast ? 1 : 0;
          cost += ops + (c.starts ? 0 : 1);
          if (p.columns == Cols) {  // never with Cols = the number of terms
            p.ok = false;
            return p;
          }
          p.cols[p.columns++] = c;
        }
        if (pass < trials) {
          pooled = base;
          if (best < 0 || way_cost < best_cost) best = way, best_cost = way_cost, best_multiplies = multiplies;
        }
      }
    }
  }
  p.lane_cost = cost;
  p.scalar_cost = scalar_cost;
  return p;
}

// The packed form of a product: term list L (NT terms) with its operands' and its result's slots
// at the register positions APos::pos, BPos::pos, OPos::pos (types with a constant array `pos`,
// slot to position: the members' order in memory for a named type, so that a register is one
// load or store of consecutive members). The width: four lanes (16 bytes of float, also where the
// target has wider registers), or the smallest width of at least 16 bytes that holds the largest
// of the three if that is fewer, at most the target's lanes (kernel_width); for float where the
// target broadcasts from memory (AVX) also twice that, taken where its plan pays and weighs less
// (shuffles twice); ForceW: this width alone. Four lanes are the halves of a 3D motor (the
// hand-SIMD form's registers). Eight lanes with the sign-sorted way measured slower with AVX-512
// (3.4 ns against 2.5 per motor product in a loop); with way 4's broadcasts and exchanged halves
// they are the fastest form (bench/lanes.cpp, rows lanes_motor/packed16 and packed32;
// docs/benchmarks.md).
template <class T, class L, std::size_t NT, std::size_t NOut, std::size_t NA, std::size_t NB, class APos, class BPos,
          class OPos, std::size_t ForceW = 0>
struct packed_kernel {
  static constexpr std::size_t largest = NOut > NA ? (NOut > NB ? NOut : NB) : (NA > NB ? NA : NB);
  // Planned for at most 64 terms (every product of two named types; a dense product's 256 terms
  // would cost more compile time than its lanes could pay back).
  static constexpr std::size_t max_packed_terms = 64;
  // A direct call, not a lambda: g++ pays a lambda initializer's evaluation about twice (0.04 G
  // instructions for the motor product's plan, docs/compile_time.md). nt = 0: not ok.
#if defined(__AVX__)
  static constexpr std::size_t narrow = ForceW != 0 ? ForceW : kernel_width<T>(largest < 4 ? largest : 4);
  static constexpr std::size_t planned = NT <= max_packed_terms ? NT : 0;
  static constexpr packed_plan<NT, narrow> lp_narrow = plan_packed<NT, narrow, planned>(
      L::terms, planned, NOut, NA, NB, OPos::pos.data(), APos::pos.data(), BPos::pos.data());
  // Twice the lanes where the target has them and broadcasts from memory (float with AVX): one
  // register for a motor, whose way-4 plan needs two thirds of the multiplies of two registers.
  static constexpr std::size_t wide_w = ForceW == 0 && packed_broadcast_loads && sizeof(T) == 4 && largest > narrow &&
                                                2 * narrow * sizeof(T) <= lane_bytes
                                            ? 2 * narrow
                                            : 0;
  // (not planned, nor its planner instantiated, where it cannot be taken: compile time)
  static constexpr auto plan_wide() {
    if constexpr (wide_w == 0) {
      packed_plan<1, 1> none{};
      none.ok = false;
      return none;
    } else {
      return plan_packed<NT, wide_w, planned, true>(L::terms, planned, NOut, NA, NB, OPos::pos.data(), APos::pos.data(),
                                              BPos::pos.data());
    }
  }
  static constexpr auto lp_wide = plan_wide();
  // The per-item rule (per_item_lanes_pay, core/lanes.hpp) for registers of w lanes; lane_cost
  // counts the shuffles once.
  template <class P>
  static constexpr bool pays(const P& p, std::size_t w) {
    return lane_kernel_scalar<T> && p.ok && per_item_lanes_pay(p.shuffles, p.lane_cost - p.shuffles, p.scalar_cost, w * sizeof(T));
  }
  // the wide plan where it pays and weighs less (shuffles twice, as the rule)
  static constexpr bool wide = wide_w != 0 && pays(lp_wide, wide_w) &&
                               (!pays(lp_narrow, narrow) || lp_wide.lane_cost + lp_wide.shuffles < lp_narrow.lane_cost + lp_narrow.shuffles);
  static constexpr std::size_t W = wide ? wide_w : narrow;
  template <bool Wide, class N, class X>
  static constexpr const auto& pick(const N& n, const X& x) {
    if constexpr (Wide)
      return x;
    else
      return n;
  }
  static constexpr const packed_plan<NT, W>& lp = pick<wide>(lp_narrow, lp_wide);
#else
  static constexpr std::size_t W = ForceW != 0 ? ForceW : kernel_width<T>(largest < 4 ? largest : 4);
  static constexpr packed_plan<NT, W> lp = plan_packed<NT, W, (NT <= max_packed_terms ? NT : 0)>(
      L::terms, NT <= max_packed_terms ? NT : 0, NOut, NA, NB, OPos::pos.data(), APos::pos.data(), BPos::pos.data());
#endif
  static constexpr bool chosen_per_item =
      lane_kernel_scalar<T> && lp.ok &&
      per_item_lanes_pay(lp.shuffles, lp.lane_cost - lp.shuffles, lp.scalar_cost, W * sizeof(T));
  using V = typename vector_of<T, W>::type;
  using M = typename vector_of<T, W>::mask_type;
  static constexpr std::size_t out_regs = lp.out_regs, a_regs = lp.a_regs, b_regs = lp.b_regs;
  // position to slot (no_operand: none)
  template <class Pos, std::size_t N>
  static constexpr std::array<std::uint32_t, (N + W - 1) / W * W> slot_at = [] {
    std::array<std::uint32_t, (N + W - 1) / W * W> r{};
    for (auto& x : r) x = no_operand;
    for (std::size_t k = 0; k < N; ++k) r[Pos::pos[k]] = static_cast<std::uint32_t>(k);
    return r;
  }();
};

// Register R of an operand from its slots (SlotAt: position to slot; +0 in a lane without one).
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

// The sizes packed_emit folds over, as index sequences: the operands' registers, the multiplies,
// the partial sums, the lanes.
template <class RA, class RB, class C, class P, class I>
struct packed_shape {};
template <class K, std::size_t C>
inline constexpr const packed_column<K::W>& packed_col = K::lp.cols[C];
template <class K, std::size_t P>
inline constexpr const packed_part<K::W>& packed_sum = K::lp.part[P];
template <class K>
using packed_emit_shape =
    packed_shape<std::make_index_sequence<K::a_regs>, std::make_index_sequence<K::b_regs>,
                 std::make_index_sequence<K::lp.columns>, std::make_index_sequence<K::lp.parts>,
                 std::make_index_sequence<K::W>>;

// An operand given as slot pointers (slot_pointers) or a pointer to contiguous scalars, not as
// the value itself; the slots of x (x itself, or its slot_pointers).
template <class X>
inline constexpr bool packed_slot_source = std::is_pointer_v<X> || requires(const X& x) { x.p[0]; };
template <class X>
RGA_ALWAYS_INLINE constexpr decltype(auto) packed_source(const X& x) {
  if constexpr (packed_slot_source<X>)
    return (x);
  else
    return slot_pointers(x);
}

// The plan's lane patterns as constants, per multiply C (or partial sum): a shuffle as a code of
// 8 bits per lane (lo: lanes 0-7, hi: 8-15), so that packed_emit names a shuffle by two numbers
// and one function serves every multiply with the same shuffle; the masks and coefficient vectors
// as vector constants (evaluated, never emitted).
enum class packed_lanes { a, b, a_wide, b_wide, swap };
template <class K>
[[nodiscard]] constexpr std::uint64_t packed_code(packed_lanes what, std::size_t i, bool hi) {
  constexpr std::size_t W = K::W;
  std::uint64_t r = 0;
  for (std::size_t l = hi ? 8 : 0; l < W && l < (hi ? 16u : 8u); ++l) {
    std::size_t x = 0;
    if (what == packed_lanes::swap)
      x = (K::lp.part[i].live >> l & 1u) != 0 ? l ^ (W / 2) : W + l;
    else
      x = static_cast<std::size_t>(what == packed_lanes::a || what == packed_lanes::a_wide ? K::lp.cols[i].ai[l]
                                                                                          : K::lp.cols[i].bi[l]) +
          ((what == packed_lanes::a_wide || what == packed_lanes::b_wide) && l % 2 == 1 ? W : 0);
    r |= std::uint64_t(x) << (8 * (l % 8));
  }
  return r;
}
template <class K, packed_lanes What, std::size_t N>
inline constexpr std::uint64_t packed_lo = packed_code<K>(What, N, false);
template <class K, packed_lanes What, std::size_t N>
inline constexpr std::uint64_t packed_hi = K::W > 8 ? packed_code<K>(What, N, true) : 0;
// 0: multiply C's mask (a lane without a term), 1: its sign flips on a's shuffle, 2: partial sum
// C's sign flips
template <class K, std::size_t... I>
[[nodiscard]] constexpr typename K::M packed_bits(int what, std::size_t c, std::index_sequence<I...>) {
  using M = typename K::M;
  using S = std::remove_cvref_t<decltype(M{}[0])>;
  constexpr S sign_bit = S(std::make_unsigned_t<S>(1) << (8 * sizeof(S) - 1));
  if (what == 0) return M{(K::lp.cols[c].coef[I] == 0 ? S(0) : S(-1))...};
  if (what == 1) return M{((K::lp.cols[c].a_flips >> I & 1u) != 0 ? sign_bit : S(0))...};
  return M{(K::lp.part[c].flip[I] ? sign_bit : S(0))...};
}
template <class K, int What, std::size_t C>
inline constexpr typename K::M packed_bits_of =
    (What == 0 ? K::lp.cols[C].masked : What == 1 ? K::lp.cols[C].a_flips != 0 : K::lp.part[C].flip_any)
        ? packed_bits<K>(What, C, std::make_index_sequence<K::W>{})
        : typename K::M{};  // (not read: no constant evaluated)
// multiply C's coefficient vector (a swapped multiply computes its lanes in the other half: the
// coefficient of lane l ^ W/2)
template <class K, std::size_t... I>
[[nodiscard]] constexpr typename K::V packed_coefs(std::size_t c, std::index_sequence<I...>) {
  using T = std::remove_cvref_t<decltype(typename K::V{}[0])>;
  return typename K::V{T(K::lp.cols[c].coef[K::lp.cols[c].swap ? I ^ (K::W / 2) : I])...};
}
template <class K, std::size_t C>
inline constexpr typename K::V packed_coefs_of =
    K::lp.cols[C].coef_vec ? packed_coefs<K>(C, std::make_index_sequence<K::W>{}) : typename K::V{};

// The shuffle of codes Lo, Hi of a and b (kept as written: keep_shuffle).
template <std::uint64_t Lo, std::uint64_t Hi, class V, std::size_t... I>
RGA_ALWAYS_INLINE V packed_shuffle(const V& a, const V& b, std::index_sequence<I...>) {
  V x = __builtin_shufflevector(a, b, static_cast<int>(((I < 8 ? Lo : Hi) >> (8 * (I % 8))) & 255u)...);
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
  keep_shuffle(x);
#endif
  return x;
}

// Operand register r[reg] of multiply C through its shuffle (What: a or b), the identity read as
// it is; with AVX-512 (g++) a one-source shuffle of 8 doubles has two sources (lane_kernel.hpp).
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
template <class V>
RGA_ALWAYS_INLINE V kept_register(V v) {
  keep_register(v);
  return v;
}
#define RGA_DETAIL_PACKED_OPERAND(r, reg, same, idx, what)                                                     \
  (same ? r[reg]                                                                                             \
   : one_source_of_wide_doubles<K>(true, idx)                                                                \
       ? packed_shuffle<packed_lo<K, packed_lanes::what##_wide, C>, packed_hi<K, packed_lanes::what##_wide, C>>( \
             r[reg], kept_register(r[reg]), lanes)                                                           \
       : packed_shuffle<packed_lo<K, packed_lanes::what, C>, packed_hi<K, packed_lanes::what, C>>(r[reg], zero, lanes))
#else
#define RGA_DETAIL_PACKED_OPERAND(r, reg, same, idx, what)                                                     \
  (same ? r[reg]                                                                                             \
        : packed_shuffle<packed_lo<K, packed_lanes::what, C>, packed_hi<K, packed_lanes::what, C>>(r[reg], zero, lanes))
#endif

// The packed back end: K's kernel from operands a and b into the NOut scalars at dst in position
// order (for a named result type whose positions are its memory order, dst is the object itself
// and each register one store). An operand is the value itself (each register one load where its
// positions are its memory order, APos::direct), its slot_pointers, or a pointer to contiguous
// scalars. One function: the multiplies and the partial sums are folds over the plan's constant
// entries with constant conditions, not a function per multiply or sum (each function a kernel
// instantiates is gimplified and optimized before it is inlined away: compile time,
// docs/compile_time.md); a shuffle is a function per distinct shuffle. Per multiply, as
// packed_eval: a's shuffle, its sign flips xored in (shared: the compiler makes each signed
// shuffle once), times the coefficient vector, times b's shuffle or b's lane broadcast from
// memory, a lane without a term masked to +0, into its partial sum; per partial sum its halves
// exchanged (way 4, +0 where it has no term), its sign flips, the add into its result register.
template <class K, class APos, class BPos, std::size_t NOut, std::size_t NA, std::size_t NB, class A, class B,
          std::size_t... RA, std::size_t... RB, std::size_t... C, std::size_t... P, std::size_t... I>
RGA_ALWAYS_INLINE void packed_emit(void* dst, const A& a, const B& b,
                                   packed_shape<std::index_sequence<RA...>, std::index_sequence<RB...>,
                                                std::index_sequence<C...>, std::index_sequence<P...>,
                                                std::index_sequence<I...>>) {
  using V = typename K::V;
  using M = typename K::M;
  using T = std::remove_cvref_t<decltype(V{}[0])>;
  constexpr std::size_t W = K::W;
  constexpr std::index_sequence<I...> lanes{};
  constexpr bool a_memory = !packed_slot_source<A> && APos::direct, b_memory = !packed_slot_source<B> && BPos::direct;
  V ra[K::a_regs], rb[K::b_regs], acc[K::out_regs], part[K::lp.parts];
  // the operands' registers: one load each where the positions are the memory order (the bytes
  // past the value's end +0), else lane by lane from the slots
#define RGA_DETAIL_PACKED_LOAD(r, R, x, n)                                                                     \
  ((r[R] = V{},                                                                                                \
    __builtin_memcpy(&r[R], static_cast<const unsigned char*>(static_cast<const void*>(&x)) + R * sizeof(V),  \
                     (R * W + W <= n ? W : n - R * W) * sizeof(T)),                                           \
    keep_register(r[R])),                                                                                     \
   ...)
  if constexpr (a_memory) {
    RGA_DETAIL_PACKED_LOAD(ra, RA, a, NA);
  } else {
    const auto& pa = packed_source(a);
    ((ra[RA] = positioned_register<K, K::template slot_at<APos, NA>, RA>(pa, lanes)), ...);
  }
  if constexpr (b_memory) {
    RGA_DETAIL_PACKED_LOAD(rb, RB, b, NB);
  } else {
    const auto& pb = packed_source(b);
    ((rb[RB] = positioned_register<K, K::template slot_at<BPos, NB>, RB>(pb, lanes)), ...);
  }
#undef RGA_DETAIL_PACKED_LOAD
  const V zero{};
  V x, y;
#if defined(__AVX__)
  // b's lane broadcast from memory (way 4): the scalar at its position
  T s = T(0);
#define RGA_DETAIL_PACKED_B(c)                                                                                 \
  (c.b_bcast ? (b_memory ? (void)__builtin_memcpy(&s,                                                          \
                                                  static_cast<const unsigned char*>(static_cast<const void*>(&b)) + \
                                                      (c.rb * W + static_cast<std::size_t>(c.bi[0])) * sizeof(T), \
                                                  sizeof(T))                                                 \
                         : (void)(s = T(*operand_ptr(packed_source(b), K::template slot_at<BPos, NB>[c.rb * W + static_cast<std::size_t>(c.bi[0])])))) \
             : (void)0),                                                                                     \
      y = c.b_bcast ? V{((void)I, s)...} : RGA_DETAIL_PACKED_OPERAND(rb, c.rb, c.b_same, c.bi, b)
#define RGA_DETAIL_PACKED_FLIPS(c) x = c.a_flips != 0 ? (V)((M)x ^ packed_bits_of<K, 1, C>) : x,
#else
#define RGA_DETAIL_PACKED_B(c) y = RGA_DETAIL_PACKED_OPERAND(rb, c.rb, c.b_same, c.bi, b)
#define RGA_DETAIL_PACKED_FLIPS(c)
#endif
  // the multiplies, in the plan's order
  ((x = RGA_DETAIL_PACKED_OPERAND(ra, (packed_col<K, C>.ra), (packed_col<K, C>.a_same), (packed_col<K, C>.ai), a),
    RGA_DETAIL_PACKED_FLIPS((packed_col<K, C>)) x = packed_col<K, C>.coef_vec ? x * packed_coefs_of<K, C> : x,
    RGA_DETAIL_PACKED_B((packed_col<K, C>)), x = x * y,
    x = packed_col<K, C>.masked ? (V)((M)x & packed_bits_of<K, 0, C>) : x,
    part[packed_col<K, C>.part] = packed_col<K, C>.starts ? x
                                  : packed_col<K, C>.sub  ? part[packed_col<K, C>.part] - x
                                                          : part[packed_col<K, C>.part] + x),
   ...);
#undef RGA_DETAIL_PACKED_B
#undef RGA_DETAIL_PACKED_FLIPS
  // the partial sums into their registers
  ((x = packed_sum<K, P>.swap ? packed_shuffle<packed_lo<K, packed_lanes::swap, P>, packed_hi<K, packed_lanes::swap, P>>(
                                    part[P], zero, lanes)
                              : part[P],
    x = packed_sum<K, P>.flip_any ? (V)((M)x ^ packed_bits_of<K, 2, P>) : x,
    acc[packed_sum<K, P>.reg] = packed_sum<K, P>.first_of_reg ? x : acc[packed_sum<K, P>.reg] + x),
   ...);
  if constexpr (K::out_regs == 2 && 2 * sizeof(V) <= lane_bytes) {
    // two registers narrower than the target's: joined into one (one insert) and stored at once,
    // else the caller's copy of the result reads both stores as one wide load, which store
    // forwarding does not serve (at -O3 -march=native the motor product in a loop took 2.4 times as long)
    using V2 = typename vector_of<T, 2 * W>::type;
    const V2 both = __builtin_shufflevector(acc[0], acc[1], static_cast<int>(I)..., static_cast<int>(W + I)...);
    __builtin_memcpy(dst, static_cast<const void*>(&both), NOut * sizeof(T));
  } else {
    __builtin_memcpy(dst, static_cast<const void*>(acc), NOut * sizeof(T));
  }
}
#undef RGA_DETAIL_PACKED_OPERAND

// packed_emit with K's shape (for callers that do not name it).
template <class K, class APos, class BPos, std::size_t NOut, std::size_t NA, std::size_t NB, class A, class B>
RGA_ALWAYS_INLINE void packed_emit(void* dst, const A& a, const B& b) {
  packed_emit<K, APos, BPos, NOut, NA, NB>(dst, a, b, packed_emit_shape<K>{});
}

// packed_emit's arithmetic in scalar code, for constant evaluation (and any caller that wants the
// packed kernel's values without vectors): per lane the same multiplies, masks to +0, sign flips
// (negations: exact, as the xor) and sums, in the same order, so the same bits. Into out[0 ..
// NOut) in position order. Loops over the plan, not a pack: nothing per term is instantiated.
template <class K, class APos, class BPos, std::size_t NOut, std::size_t NA, std::size_t NB, class T, class A, class B>
constexpr void packed_eval(T* out, const A& a, const B& b) {
  constexpr std::size_t W = K::W;
  constexpr auto& at_a = K::template slot_at<APos, NA>;
  constexpr auto& at_b = K::template slot_at<BPos, NB>;
  T ra[K::a_regs * W] = {}, rb[K::b_regs * W] = {}, part[K::lp.parts * W] = {}, acc[K::out_regs * W] = {};
  for (std::size_t q = 0; q < K::a_regs * W; ++q)
    if (at_a[q] != no_operand) ra[q] = T(*operand_ptr(a, at_a[q]));
  for (std::size_t q = 0; q < K::b_regs * W; ++q)
    if (at_b[q] != no_operand) rb[q] = T(*operand_ptr(b, at_b[q]));
  for (std::size_t m = 0; m < K::lp.columns; ++m) {
    const packed_column<W>& c = K::lp.cols[m];
    for (std::size_t l = 0; l < W; ++l) {
      T v = T(0);  // a masked lane (or a dead one, never stored)
      if (c.coef[l] != 0) {
        const std::size_t la = c.swap ? l ^ (W / 2) : l;  // a swapped multiply: the other half's lane
        T x = ra[c.ra * W + static_cast<std::size_t>(c.ai[la])];
        if ((c.a_flips >> la & 1u) != 0) x = -x;  // exact, as the xor
        if (c.coef_vec) x = T(x * T(c.coef[l]));
        v = T(x * rb[c.rb * W + static_cast<std::size_t>(c.bi[l])]);
      }
      T& s = part[c.part * W + l];
      s = c.starts ? v : c.sub ? T(s - v) : T(s + v);
    }
  }
  for (std::size_t k = 0; k < K::lp.parts; ++k) {
    const packed_part<W>& x = K::lp.part[k];
    for (std::size_t l = 0; l < W; ++l) {
      const T v = x.flip[l] ? T(-part[k * W + l]) : part[k * W + l];
      T& s = acc[x.reg * W + l];
      s = x.first_of_reg ? v : T(s + v);
    }
  }
  for (std::size_t q = 0; q < NOut; ++q) out[q] = acc[q];
}

}  // namespace detail::lanes

RGA_END_NAMESPACE
