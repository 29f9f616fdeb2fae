// What the engine operates on: any type with value_traits (an algebra, a scalar type, a shape
// and access to its stored coefficients in basis order). basic_multivector has them here; named
// types get them from reflect/; nothing in the engine knows a particular named type.
#pragma once

#include <concepts>
#include <type_traits>

#include "algebra.hpp"
#include "bits.hpp"

RGA_BEGIN_NAMESPACE

// Specialize (or partially specialize with a constraint) to make a type an rga value:
//   using algebra_type = ...; using scalar_type = ...; static constexpr shape_t shape = ...;
//   template <std::size_t Slot> static constexpr const scalar_type& get(const X&);
template <class X>
struct value_traits {};

template <class X>
concept value = requires {
  typename value_traits<std::remove_cvref_t<X>>::algebra_type;
  typename value_traits<std::remove_cvref_t<X>>::scalar_type;
  value_traits<std::remove_cvref_t<X>>::shape;
};

template <value X>
using algebra_of = typename value_traits<std::remove_cvref_t<X>>::algebra_type;
template <value X>
using scalar_of = typename value_traits<std::remove_cvref_t<X>>::scalar_type;
template <value X>
inline constexpr shape_t shape_of = value_traits<std::remove_cvref_t<X>>::shape;

// The coefficient in storage slot Slot of x (read-only; set_slot writes).
template <std::size_t Slot, value X>
[[nodiscard]] constexpr const scalar_of<X>& get_slot(const X& x) {
  return value_traits<std::remove_cvref_t<X>>::template get<Slot>(x);
}

// The number of coefficients a shape stores, and the storage slot of a blade in it.
[[nodiscard]] constexpr std::size_t shape_size(shape_t s) { return static_cast<std::size_t>(detail::popcount(s)); }
[[nodiscard]] constexpr std::size_t slot_of(shape_t s, std::size_t blade) {
  return shape_size(s & ((shape_t{1} << blade) - 1));
}
// The shape holding the given basis blades (by basis index).
template <class... I>
[[nodiscard]] constexpr shape_t blade_shape(I... blade) {
  return (shape_t{0} | ... | (shape_t{1} << blade));
}
// Whether shape s holds basis blade `blade`.
[[nodiscard]] constexpr bool has_blade(shape_t s, std::size_t blade) { return (s >> blade) & 1u; }

// The blade index stored in slot k of shape s.
[[nodiscard]] constexpr std::size_t blade_at(shape_t s, std::size_t k) {
  for (std::size_t b = 0; b < 64; ++b)
    if (has_blade(s, b) && k-- == 0) return b;
  return 64;
}

// Lazy expressions (expr/) derive from expression_tag; an operand is a value or an expression.
struct expression_tag {};
template <class E>
concept expression = std::is_base_of_v<expression_tag, std::remove_cvref_t<E>>;
template <class X>
concept operand = value<X> || expression<X>;

// Evaluates an expression computing only the blades in Keep (defined in expr/expression.hpp).
template <shape_t Keep, expression E>
[[nodiscard]] constexpr auto eval_keep(const E& e);

// A scalar is anything that is not an rga value or expression (double, int, a Multiprecision number, ...).
template <class S>
concept scalar = !value<S> && !expression<S> && requires(const S& s) { s * s; s + s; s - s; };

namespace detail {
template <class A, class B>
struct common_scalar_impl {
  using type = std::common_type_t<A, B>;
};
template <class A>
struct common_scalar_impl<A, A> {
  using type = A;
};
// An arithmetic type mixed with a class type (a Multiprecision number, a counting or
// symbolic scalar) yields the class type: std::common_type cannot always see that.
template <class A, class B>
  requires(std::is_arithmetic_v<A> && !std::is_arithmetic_v<B>)
struct common_scalar_impl<A, B> {
  using type = B;
};
template <class A, class B>
  requires(!std::is_arithmetic_v<A> && std::is_arithmetic_v<B>)
struct common_scalar_impl<A, B> {
  using type = A;
};
}  // namespace detail

namespace detail {
// The value type of a scalar operand: an expression-template node (Boost.Multiprecision's a * b
// with et_on: mpfr_float, cpp_rational, ...) names the number it evaluates to result_type.
template <class S>
struct evaluated_scalar {
  using type = S;
};
template <class S>
  requires(!std::is_arithmetic_v<S> && requires { typename S::result_type; })
struct evaluated_scalar<S> {
  using type = typename S::result_type;
};
template <class S>
using evaluated_scalar_t = typename evaluated_scalar<std::remove_cvref_t<S>>::type;
}  // namespace detail

namespace detail {
// The scalar in which line_to_line computes for T (rigid3/screw.hpp, rigid2/motion.hpp): double for
// float, T itself otherwise; rga::shadow<float> names shadow<double> (shadow.hpp), so that its
// working values stay the float program's.
template <class T>
struct line_to_line_scalar_impl {
  using type = T;
};
template <>
struct line_to_line_scalar_impl<float> {
  using type = double;
};
template <class T>
using line_to_line_scalar = typename line_to_line_scalar_impl<T>::type;
}  // namespace detail

template <class A, class B>
using common_scalar_t = typename detail::common_scalar_impl<detail::evaluated_scalar_t<A>, detail::evaluated_scalar_t<B>>::type;

// A readable failure for mixing algebras, shared by every binary operation.
template <value A, value B>
constexpr void check_same_algebra() {
  static_assert(std::is_same_v<algebra_of<A>, algebra_of<B>>,
                "rga: the operands belong to different algebras (e.g. a rigid3 value and a rigid2 value)");
}

RGA_END_NAMESPACE
