// The build configuration a header sees, and what keeps translation units of different
// configurations apart.
//
// Two things change rga's template bodies between translation units: the lane width of the
// target (core/lanes.hpp: 16 bytes with SSE2, 32 with AVX, 64 with AVX-512) and how violated
// preconditions are handled (core/precondition.hpp: throw with RGA_THROW_ON_PRECONDITION, assert
// without NDEBUG, unchecked in release). Programs link TUs built with different flags (one
// file with -mavx512f, a test built with RGA_THROW_ON_PRECONDITION): if both instantiated
// rga::transform<double> under one name, the linker would keep one body for both, and one TU
// would run the other's code (an ODR violation). So every rga entity lives in an inline
// namespace named after the configuration, rga::cfg_<lanes>_<checks> (e.g. rga::cfg_sse_throw),
// which users never write: rga::point names it from every configuration, and the mangled names
// differ. tests/odr/ links two such TUs and checks that each keeps its own behaviour.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#if defined(__AVX512F__)
#define RGA_LANE_BYTES 64
#define RGA_DETAIL_CONFIG_LANES avx512
#elif defined(__AVX__)
#define RGA_LANE_BYTES 32
#define RGA_DETAIL_CONFIG_LANES avx
#else
#define RGA_LANE_BYTES 16
#define RGA_DETAIL_CONFIG_LANES sse
#endif
#else
#define RGA_LANE_BYTES 0
#define RGA_DETAIL_CONFIG_LANES scalar
#endif

#if defined(RGA_THROW_ON_PRECONDITION)
#define RGA_DETAIL_CONFIG_CHECKS throw
#elif !defined(NDEBUG)
#define RGA_DETAIL_CONFIG_CHECKS assert
#else
#define RGA_DETAIL_CONFIG_CHECKS unchecked
#endif

#define RGA_DETAIL_CONFIG_CAT_(a, b) cfg_##a##_##b
#define RGA_DETAIL_CONFIG_CAT(a, b) RGA_DETAIL_CONFIG_CAT_(a, b)
// The inline namespace of this configuration (rga::cfg_sse_throw, ...).
#define RGA_CONFIG_NAMESPACE RGA_DETAIL_CONFIG_CAT(RGA_DETAIL_CONFIG_LANES, RGA_DETAIL_CONFIG_CHECKS)
// Every rga header opens and closes namespace rga with these.
#define RGA_BEGIN_NAMESPACE \
  namespace rga {           \
  inline namespace RGA_CONFIG_NAMESPACE {
#define RGA_END_NAMESPACE \
  }                       \
  }

// RGA_ALWAYS_INLINE: small per-item kernels (a transform formula, the body of a batch loop) are
// inlined into their caller even at -O2, where GCC's size heuristics otherwise leave a call per
// item, and with it stores of temporaries that the callee reloads (measured in bench/).
#if defined(__GNUC__) || defined(__clang__)
#define RGA_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define RGA_ALWAYS_INLINE inline
#endif

// Whether the call is being constant evaluated. The builtin, not std::is_constant_evaluated(): g++
// folds the builtin while it lowers the function, so the branch not taken (the scalar rendering
// beside a lane kernel) is never gimplified, where std::is_constant_evaluated() is a call that
// folds only after inlining, by which time both branches went through the early passes (0.03 G
// instructions of g++ for two float motors composed, docs/compile_time.md). Only the test as
// written folds early: write `if (RGA_CONSTANT_EVALUATED()) scalar; else lanes;`, not
// `if (!RGA_CONSTANT_EVALUATED())`, which g++ lowers as a run-time branch.
#if defined(__GNUC__) || defined(__clang__)
#define RGA_CONSTANT_EVALUATED() __builtin_is_constant_evaluated()
#else
#include <type_traits>
#define RGA_CONSTANT_EVALUATED() std::is_constant_evaluated()
#endif

// The same for a lambda's call operator (written after the parameter list).
#if defined(__GNUC__) || defined(__clang__)
#define RGA_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))
#else
#define RGA_ALWAYS_INLINE_LAMBDA
#endif
