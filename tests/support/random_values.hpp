// Inputs shared by the value tests of lazy expressions and fused kernels: random values drawn slot
// by slot, the same value on the counting scalar, and a fixed-seed LCG for exact checks inside
// static_assert (so integer kernels are checked in constant evaluation, with no code generated).
#pragma once

#include <rga/rga.hpp>

#include <cstddef>
#include <cstdint>
#include <random>
#include <type_traits>
#include <utility>

#include "counting.hpp"

namespace rga_test {

// Every slot of a named type (or multivector) drawn at random: general, non-unit values, so
// nothing cancels by accident of a constraint. Integers from -9 … 9, the rest from [-2, 2].
template <class N, class Gen>
N random_value(Gen& gen) {
  using T = rga::scalar_of<N>;
  N x{};
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    if constexpr (std::is_integral_v<T>) {
      std::uniform_int_distribution<int> d(-9, 9);
      ((rga::set_slot<K>(x) = T(d(gen))), ...);
    } else {
      std::uniform_real_distribution<double> d(-2.0, 2.0);
      ((rga::set_slot<K>(x) = T(d(gen))), ...);
    }
  }(std::make_index_sequence<rga::blade_indices<N>().size()>{});
  return x;
}

// The same value on the counting scalar, slot by slot (no arithmetic).
template <class N>
auto counted_copy(const N& x) {
  using C = rga::result_type_t<rga::algebra_of<N>, counted, rga::shape_of<N>>;
  C c{};
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((rga::set_slot<K>(c) = counted(static_cast<double>(rga::get_slot<K>(x)))), ...);
  }(std::make_index_sequence<rga::blade_indices<N>().size()>{});
  return c;
}

// A fixed-seed LCG usable in constant evaluation: each draw is an integer in -9 … 9.
struct lcg {
  std::uint64_t state;
  constexpr long long next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<long long>((state >> 33) % 19) - 9;
  }
};
template <class N>
constexpr N draw(lcg& g) {
  N x{};
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((rga::set_slot<K>(x) = rga::scalar_of<N>(g.next())), ...);
  }(std::make_index_sequence<rga::blade_indices<N>().size()>{});
  return x;
}
// f(g) draws its inputs from g and compares; true when every one of Trials trials agrees.
template <int Trials = 8, class F>
constexpr bool on_random_integers(std::uint64_t seed, F f) {
  lcg g{seed};
  for (int i = 0; i < Trials; ++i)
    if (!f(g)) return false;
  return true;
}

}  // namespace rga_test
