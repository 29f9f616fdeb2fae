// Norms at every scale (docs/geometry.md, "Scale"). A homogeneous value means the same at any
// scale, but a sum of squares overflows for components above √max and loses precision to
// underflow for components below √(min/ε). So a sum of squares s is used as it is only when it is
// in the safe range [min/ε, max] (the fast path: two comparisons); otherwise the components are
// multiplied by a power of two 2^(∓K), which is exact, K chosen so that the largest component's
// square lands in the safe range whatever it was (from the smallest denormal up to max), and the
// sum is recomputed. The result is then divided by that power of two, exactly again.
//
// Only for scalars whose std::numeric_limits is specialized, radix 2, not exact and not integer
// (float, double, long double, Boost's binary floats); every other scalar (integers, rationals,
// rga::symbolic, the counting scalar of the tests) takes the plain formula, unchanged.
#pragma once

#include <limits>
#include <type_traits>

#include "arithmetic.hpp"
#include "math.hpp"
#include "precondition.hpp"
#include "products.hpp"

RGA_BEGIN_NAMESPACE namespace detail {

// The scale constants of T: the safe range of a sum of at most 16 squares is [2^−L, max];
// K (see above) lies in [max(D − L/2, E/2 + 2), L/2 + E/2 − 2] with E = max_exponent,
// min/ε = 2^−L, denorm_min = 2^−D, with a margin of one on each side.
template <class T, bool = std::numeric_limits<T>::is_specialized>
struct scale_traits {
  static constexpr bool enabled = false;
};
template <class T>
struct scale_traits<T, true> {
  using limits = std::numeric_limits<T>;
  static constexpr long E = limits::max_exponent;
  static constexpr long L = 2 - long(limits::min_exponent) - long(limits::digits);  // min/ε = 2^−L
  static constexpr long D = long(limits::digits) - long(limits::min_exponent);      // denorm_min = 2^−D
  static constexpr long k_lo = (D - L / 2 + 1) > (E / 2 + 3) ? (D - L / 2 + 1) : (E / 2 + 3);
  static constexpr long k_hi = L / 2 + E / 2 - 3;
  static constexpr bool enabled = limits::radix == 2 && !limits::is_exact && !limits::is_integer && E > 0 &&
                                  L > 0 && k_lo <= k_hi && k_hi < E && k_hi < 1 - long(limits::min_exponent);
  static constexpr long K = (k_lo + k_hi) / 2;
};

template <class T>
inline constexpr bool scaled_norms = scale_traits<T>::enabled;

// 2^k by repeated squaring: exact while every step is in range (|k| < max_exponent).
template <class T>
[[nodiscard]] constexpr T pow2_of(long k) {
  T r(1), b(k < 0 ? T(0.5) : T(2));
  unsigned long n = k < 0 ? static_cast<unsigned long>(-k) : static_cast<unsigned long>(k);
  while (n != 0) {
    if ((n & 1u) != 0) r = T(r * b);
    n >>= 1;
    if (n != 0) b = T(b * b);
  }
  return r;
}

// The constant 2^k: folded at compile time for the built-in types, computed once for the others.
template <class T, long k>
const T& pow2_cached() {
  static const T v = pow2_of<T>(k);
  return v;
}
template <class T, long k>
[[nodiscard]] constexpr T pow2() {
  if constexpr (std::is_floating_point_v<T>) {
    constexpr T v = pow2_of<T>(k);
    return v;
  } else {
    if (RGA_CONSTANT_EVALUATED()) return pow2_of<T>(k);
    return pow2_cached<T, k>();
  }
}

// The safe range of a sum of squares.
template <class T>
[[nodiscard]] constexpr T squares_low() {
  return pow2<T, -scale_traits<T>::L>();
}
template <class T>
[[nodiscard]] constexpr bool squares_in_range(const T& s) {
  if constexpr (std::is_floating_point_v<T>)
    return s >= squares_low<T>() && s <= std::numeric_limits<T>::max();
  else
    return s >= squares_low<T>() && s <= T(std::numeric_limits<T>::max());
}
// The range of a root (a norm, or a product of two) in which nothing squared or multiplied
// before it over- or underflowed: [2^−⌊L/2⌋, 2^(E/2 − 1)].
template <class T>
[[nodiscard]] constexpr bool roots_in_range(const T& r) {
  return r >= pow2<T, -(scale_traits<T>::L / 2)>() && r <= pow2<T, scale_traits<T>::E / 2 - 1>();
}
// The power of two that brings the components of a value whose sum of squares s is out of range
// into it: 2^−K when s overflowed, 2^K when it is small (NaN: 2^K, and NaN stays NaN).
template <class T>
[[nodiscard]] constexpr T rescale_factor(const T& s) {
  if constexpr (std::is_floating_point_v<T>) {
    if (s > std::numeric_limits<T>::max()) return pow2<T, -scale_traits<T>::K>();
  } else {
    if (s > T(std::numeric_limits<T>::max())) return pow2<T, -scale_traits<T>::K>();
  }
  return pow2<T, scale_traits<T>::K>();
}

// x · 2^k for any k of the type's range, in two exact steps (2^k itself may not be representable).
template <class T>
[[nodiscard]] constexpr T times_pow2(const T& x, long k) {
  const long h = k / 2;
  return T(T(x * pow2_of<T>(h)) * pow2_of<T>(k - h));
}

// ⌊log2 x⌋ for a finite x > 0 (constexpr: no frexp), by halving steps 2^(2^j).
template <class T>
[[nodiscard]] constexpr long floor_log2(T x) {
  long top = 1;
  while (2 * top < scale_traits<T>::E) top *= 2;
  long e = 0;
  for (long step = top; step >= 1; step /= 2) {
    const T p = pow2_of<T>(step);
    while (x >= p) {
      x = T(x / p);
      e += step;
    }
    while (x * p < T(1)) {
      x = T(x * p);
      e -= step;
    }
  }
  return e;
}

template <value X, class F>
[[nodiscard]] constexpr auto scaled_by(const X& x, const F& f) {
  using T = scalar_of<X>;
  return map_coefficients<T>(x, [&](const T& c) { return T(c * f); });
}

template <value X>
[[nodiscard]] constexpr scalar_of<X> raw_weight_squared(const X& x) {
  return coefficient<antiscalar_index<algebra_of<X>>>(antidot(x, x));
}
template <value X>
[[nodiscard]] constexpr scalar_of<X> raw_bulk_squared(const X& x) {
  return coefficient<scalar_index<algebra_of<X>>>(dot(x, x));
}

// max |c| over the components of x (NaN skipped): in constant evaluation, where a square that
// overflows is a compile error rather than ∞, and for the quantization of a subnormal motor
// (rigid3/screw.hpp, constrained_parts).
template <value X>
[[nodiscard]] constexpr scalar_of<X> max_abs(const X& x) {
  using T = scalar_of<X>;
  const auto p = slot_pointers(x);
  T m(0);
  for (std::size_t k = 0; k < shape_size(shape_of<X>); ++k) {
    m = math::max(math::abs(T(*p.p[k])), m);
  }
  return m;
}
// In constant evaluation: true when the squares of x's components could overflow.
template <value X>
[[nodiscard]] constexpr bool too_large_to_square(const X& x) {
  using T = scalar_of<X>;
  return max_abs(x) > pow2<T, scale_traits<T>::E / 2 - 3>();
}

// The parts a norm reads: the weight (for ‖x‖○) or the bulk (for ‖x‖●), so that scaling them
// cannot overflow the other part's components.
struct weight_part {
  template <value X>
  [[nodiscard]] static constexpr auto of(const X& x) {
    return weight(x);
  }
  template <value X>
  [[nodiscard]] static constexpr scalar_of<X> squared(const X& x) {
    return raw_weight_squared(x);
  }
};
struct bulk_part {
  template <value X>
  [[nodiscard]] static constexpr auto of(const X& x) {
    return bulk(x);
  }
  template <value X>
  [[nodiscard]] static constexpr scalar_of<X> squared(const X& x) {
    return raw_bulk_squared(x);
  }
};

// √(Part::squared(x)) at every scale, and its scaled form: {s', f} with s' = Part::squared(x f)
// in the safe range (or 0, or NaN) and the root √s' / f.
template <class T>
struct scaled_squares {
  T s, f;
};
template <class Part, value X>
[[nodiscard]] constexpr scaled_squares<scalar_of<X>> rescaled(const X& x, const scalar_of<X>& s) {
  using T = scalar_of<X>;
  const auto y = Part::of(x);
  const T f = rescale_factor(s);
  return {T(Part::squared(scaled_by(y, f))), f};
}
// s is out of its safe range or (constant evaluation) its squares would overflow.
template <class Part, value X>
[[nodiscard]] constexpr bool needs_rescaling(const X& x, scalar_of<X>& s) {
  using T = scalar_of<X>;
  if (RGA_CONSTANT_EVALUATED() && too_large_to_square(Part::of(x))) {
    s = std::numeric_limits<T>::infinity();  // what the square would have been
    return true;
  }
  s = Part::squared(x);
  return !squares_in_range(s);
}

template <class Part, value X>
[[nodiscard]] constexpr scalar_of<X> scaled_root(const X& x) {
  using T = scalar_of<X>;
  if constexpr (scaled_norms<T>) {
    T s(0);
    if (needs_rescaling<Part>(x, s)) {
      const auto r = rescaled<Part>(x, s);
      return T(math::sqrt(r.s) / r.f);
    }
    return math::sqrt(s);
  } else {
    return math::sqrt(Part::squared(x));
  }
}
template <value X>
[[nodiscard]] constexpr scalar_of<X> weight_root(const X& x) {
  return scaled_root<weight_part>(x);
}
template <value X>
[[nodiscard]] constexpr scalar_of<X> bulk_root(const X& x) {
  return scaled_root<bulk_part>(x);
}

// x / ‖x‖○ with the precondition Reason (non-zero weight), at every scale. Out of the safe
// range: w' = ‖x f‖○ is computed in range, and the components are divided by w = w'/f (exact)
// when w is a normal number, else (w denormal or above max) divided as (c f)/w', which over- or
// underflows only where c/w does.
template <class Reason, value X>
[[nodiscard]] constexpr auto unitized_by_weight(const X& x) {
  using T = scalar_of<X>;
  if constexpr (scaled_norms<T>) {
    T w2(0);
    if (needs_rescaling<weight_part>(x, w2)) {
      const auto r = rescaled<weight_part>(x, w2);
      expects<Reason>(!(r.s == T(0)));
      const T wf = math::sqrt(r.s);
      const T w = T(wf / r.f);
      if (w >= T(std::numeric_limits<T>::min()) && w <= T(std::numeric_limits<T>::max()))
        return map_coefficients<T>(x, [&](const T& c) { return T(c / w); });
      return map_coefficients<T>(x, [&](const T& c) { return T(T(c * r.f) / wf); });
    }
    // In range: w2 > 0, so the precondition holds.
    const T w = math::sqrt(w2);
    return map_coefficients<T>(x, [&](const T& c) { return T(c / w); });
  } else {
    const T w2 = raw_weight_squared(x);
    expects<Reason>(!(w2 == T(0)));
    const T w = math::sqrt(w2);
    return map_coefficients<T>(x, [&](const T& c) { return T(c / w); });
  }
}

// The e with ‖x‖○ · 2^−e in [1, 2), 0 when the weight is zero or not finite.
template <value X>
[[nodiscard]] constexpr long weight_exponent(const X& x) {
  using T = scalar_of<X>;
  if constexpr (!scaled_norms<T>) {
    return 0;
  } else {
    const T w = weight_root(x);
    if (!(w > T(0)) || !(w <= T(std::numeric_limits<T>::max()))) return 0;
    return floor_log2(w);
  }
}
// x · 2^k, component by component (exact where the results are normal).
template <value X>
[[nodiscard]] constexpr X times_pow2_each(const X& x, long k) {
  using T = scalar_of<X>;
  if (k == 0) return x;
  static_assert(scaled_norms<T>);
  return X(map_coefficients<T>(x, [&](const T& c) { return times_pow2(c, k); }));
}
// x times the power of two that brings its weight norm into [1, 2): the same value, exactly, for
// formulas that multiply two operands (distance, angle, constrain).
template <value X>
[[nodiscard]] constexpr X weight_prescaled(const X& x) {
  if constexpr (!scaled_norms<scalar_of<X>>)
    return x;
  else
    return times_pow2_each(x, -weight_exponent(x));
}

// In the range where products of two components and their squares neither overflow nor
// underflow: every non-zero |c| in [2^−⌊L/4⌋, 2^⌊E/4 − 2⌋].
template <value X>
[[nodiscard]] constexpr bool components_moderate(const X& x) {
  using T = scalar_of<X>;
  if constexpr (!scaled_norms<T>) {
    return true;
  } else {
    const auto p = slot_pointers(x);
    const T lo = pow2<T, -(scale_traits<T>::L / 4)>(), hi = pow2<T, scale_traits<T>::E / 4 - 2>();
    for (std::size_t k = 0; k < shape_size(shape_of<X>); ++k) {
      const T c = math::abs(T(*p.p[k]));
      if (!(c <= hi) || (c < lo && !(c == T(0)))) return false;
    }
    return true;
  }
}

}  // namespace detail
RGA_END_NAMESPACE
