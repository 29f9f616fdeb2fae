// RGA_ALWAYS_INLINE: small per-item kernels (a transform formula, the body of a batch loop) are
// inlined into their caller even at -O2, where GCC's size heuristics otherwise leave a call per
// item, and with it stores of temporaries that the callee reloads (measured in bench/).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define RGA_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define RGA_ALWAYS_INLINE inline
#endif

// The same for a lambda's call operator (written after the parameter list).
#if defined(__GNUC__) || defined(__clang__)
#define RGA_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))
#else
#define RGA_ALWAYS_INLINE_LAMBDA
#endif
