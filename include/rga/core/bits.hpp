// popcount and countr_zero on unsigned integers, for the engine's shapes and masks: the compilers'
// builtins, which are constant expressions, instead of <bit>, whose parse costs every TU about
// 0.01 G instructions of g++ or clang (docs/compile_time.md); <bit> on other compilers.
#pragma once

#include "config.hpp"

#if !defined(__GNUC__) && !defined(__clang__)
#include <bit>
#endif

RGA_BEGIN_NAMESPACE

namespace detail {
// The number of set bits of x.
template <class U>
[[nodiscard]] constexpr int popcount(U x) noexcept {
  static_assert(U(-1) > U(0) && sizeof(U) <= sizeof(unsigned long long), "popcount of an unsigned integer");
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(x);
#else
  return std::popcount(x);
#endif
}
// The number of zero bits below the lowest set bit of x (the width of U for x = 0).
template <class U>
[[nodiscard]] constexpr int countr_zero(U x) noexcept {
  static_assert(U(-1) > U(0) && sizeof(U) <= sizeof(unsigned long long), "countr_zero of an unsigned integer");
#if defined(__GNUC__) || defined(__clang__)
  return x == 0 ? static_cast<int>(8 * sizeof(U)) : __builtin_ctzll(x);
#else
  return std::countr_zero(x);
#endif
}
}  // namespace detail

RGA_END_NAMESPACE
