// Vector lanes: the GCC/Clang vector type of the target's widest registers for float and double,
// loads, stores and broadcasts between scalars and lanes, and one compiler workaround.
#pragma once

#include <cstddef>
#include <type_traits>

#include "config.hpp"

RGA_BEGIN_NAMESPACE

namespace detail::lanes {

// Lanes: a GCC/Clang vector of the target's widest registers (RGA_LANE_BYTES, core/config.hpp:
// 16 bytes with SSE2, 32 with AVX, 64 with AVX-512). Vector extensions cost nothing to include
// (<experimental/simd> is a heavy parse for every TU) and do not depend on the optimizer's cost model.

// The rule for a kernel called once per item in the caller's loop (a product, a transform): lanes
// pay when their operations, shuffles counted twice (x86 cores have half as many shuffle ports as
// floating-point ones), are fewer than the scalar form's, and with lanes wider than 16 bytes at
// most half as many: there compilers vectorize a loop of scalar kernels across items
// (bench/lanes.cpp, -O3 -march=native: the plane transform on lanes 2.2 times its formula; a first
// 32-byte motor product 2.97 ns against the scalar kernel's 1.66, while the plan with b's members
// broadcast from memory, 16 vector operations, runs at 0.6 times the formula), while with SSE2
// alone they do not (-O2: the motor product 9.3 ns scalar, 3.4 packed). Bytes: the kernel's
// registers, where it is not the target's widest: a kernel of 16-byte registers takes the first
// rule on every target (a 4-lane motor product with AVX-512: 2.8 ns per call against 5.8 scalar,
// though 2.5 against 1.7 in a plain loop that the compiler vectorizes across items).
[[nodiscard]] constexpr bool per_item_lanes_pay(std::size_t shuffles, std::size_t others, std::size_t scalar_ops,
                                                std::size_t bytes = RGA_LANE_BYTES) {
  const std::size_t weighted = 2 * shuffles + others;
  return bytes == 16 ? weighted < scalar_ops : 2 * weighted <= scalar_ops;
}

#if RGA_LANE_BYTES > 0
#define RGA_HAVE_LANES 1
inline constexpr std::size_t lane_bytes = RGA_LANE_BYTES;
template <class T>
inline constexpr bool lane_scalar = std::is_same_v<T, float> || std::is_same_v<T, double>;
template <class T>
struct lane_traits {
  typedef T type __attribute__((vector_size(lane_bytes)));
  static constexpr std::size_t size = lane_bytes / sizeof(T);
};
template <class T>
using lanes_t = typename lane_traits<T>::type;
#else
#define RGA_HAVE_LANES 0
template <class T>
inline constexpr bool lane_scalar = false;
#endif

template <class L, class T>
RGA_ALWAYS_INLINE L load(const T* p, std::size_t i) {
  if constexpr (std::is_same_v<L, T>) {
    return p[i];
  } else {
    L v;
    __builtin_memcpy(&v, p + i, sizeof v);
    return v;
  }
}
template <class L, class T>
RGA_ALWAYS_INLINE void store(const L& v, T* p, std::size_t i) {
  if constexpr (std::is_same_v<L, T>)
    p[i] = v;
  else
    __builtin_memcpy(p + i, &v, sizeof v);
}
template <class L, class T>
RGA_ALWAYS_INLINE L broadcast(const T& x) {
  if constexpr (std::is_same_v<L, T>)
    return x;
  else
    return L{} + x;
}

// GCC 12 miscompiles some one-source shuffles of 8 doubles with AVX-512
// (__builtin_shufflevector(v, v, 0, 1, 7, 3, 4, 5, 6, 7) becomes an in-lane vpermilpd), and it
// folds chains of two-source shuffles into such one-source ones. So every shuffle here has two
// different sources, and with AVX-512 an empty asm between the steps keeps each one as written
// (elsewhere the asm would only stop GCC from combining shuffles that it combines correctly).
template <class V>
RGA_ALWAYS_INLINE void keep_shuffle([[maybe_unused]] V& v) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX512F__)
  asm("" : "+v"(v));
#endif
}

}  // namespace detail::lanes

RGA_END_NAMESPACE
