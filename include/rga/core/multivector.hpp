// basic_multivector: exactly the coefficients of a shape, in basis order, in a std::array.
#pragma once

#include <array>
#include <cstddef>
#include <utility>

#include "bits.hpp"
#include "value.hpp"

RGA_BEGIN_NAMESPACE

template <algebra_descriptor Alg, class T, shape_t Shape>
struct basic_multivector;

// Which type a computed value of (Alg, T, Shape) becomes. Named types register themselves
// (reflect/); everything else is a basic_multivector.
template <class Alg, class T, shape_t Shape>
struct result_type {
  using type = basic_multivector<Alg, T, Shape>;
};
template <class Alg, class T, shape_t Shape>
using result_type_t = typename result_type<Alg, T, Shape>::type;

namespace detail {
// Report<'e', '4', '1'> for the string a captureless lambda F returns at compile time: the
// compilers spell a pack of chars in their diagnostics, so a report type can name blades.
template <template <char...> class Report, class F>
[[nodiscard]] constexpr auto spell(F) {
  constexpr name_view v = F{}();
  return [&]<std::size_t... I>(std::index_sequence<I...>) { return Report<v[I]...>{}; }(
      std::make_index_sequence<v.size()>{});
}

// The blade names of a shape, separated by spaces ("e41 e42 e43"), for diagnostics.
struct spelled_shape {
  char c[64 * 8]{};
  std::size_t size = 0;
};
template <class Alg, shape_t S>
inline constexpr spelled_shape spelled_blades = [] {
  spelled_shape r{};
  for (std::size_t b = 0; b < 64; ++b)
    if (has_blade(S, b)) {
      if (r.size != 0) r.c[r.size++] = ' ';
      for (const char ch : blade_name<Alg>(b)) r.c[r.size++] = ch;
    }
  return r;
}();

// A failed conversion reads cannot_convert<value_blades<'e', '1', ' ', 'e', '4', '1'>,
// target_type_lacks_blades<'e', '4', '1'>>: what the value holds, and what the target lacks.
template <char...>
struct value_blades {};
template <char...>
struct target_type_lacks_blades {};
template <class Value, class Missing>
struct cannot_convert {
  static constexpr bool value = false;
};
template <template <char...> class Report, class Alg, shape_t S, std::size_t... I>
Report<spelled_blades<Alg, S>.c[I]...> spell_shape(std::index_sequence<I...>);
template <template <char...> class Report, class Alg, shape_t S>
using spelled_shape_t = decltype(spell_shape<Report, Alg, S>(std::make_index_sequence<spelled_blades<Alg, S>.size>{}));
template <class Alg, shape_t From, shape_t To>
using shape_report =
    cannot_convert<spelled_shape_t<value_blades, Alg, From>, spelled_shape_t<target_type_lacks_blades, Alg, From & ~To>>;

// A value of the wrong shape for a type or a function fixed to one (sandwich_operator):
// shape_mismatch<expected_blades<...>, given_blades<...>>.
template <char...>
struct expected_blades {};
template <char...>
struct given_blades {};
template <class Expected, class Given>
struct shape_mismatch {
  static constexpr bool value = false;
};
template <class Alg, shape_t Expected, shape_t Given>
using shape_mismatch_report =
    shape_mismatch<spelled_shape_t<expected_blades, Alg, Expected>, spelled_shape_t<given_blades, Alg, Given>>;

template <class Target, class Source>
inline constexpr bool shape_fits = (shape_of<Source> & ~shape_of<Target>) == 0;

// Target and Source are types (not shapes), so that the compiler's "in instantiation of" line
// names them rather than printing two masks.
template <class Target, class Source>
constexpr void check_shape_fits() {
  using Alg = algebra_of<Source>;
  constexpr shape_t from = shape_of<Source>, to = shape_of<Target>;
  if constexpr ((from & ~to) != 0) {
    using report = shape_report<Alg, from, to>;
    if constexpr ((to & ~from) == 0) {
      // The value holds every blade of the target and more: what X ⟇ u ⟇ X̰ written with the
      // operators gives (its extra blades vanish only in exact arithmetic).
      static_assert(report::value,
                    "rga: cannot convert: the target type lacks blades that the value holds (spelled out in "
                    "target_type_lacks_blades<...>). If the value is a sandwich Q * u * ~Q, write "
                    "rga::sandwich(Q, u) or rga::transform(Q, u): they return u's type");
    } else {
      static_assert(report::value,
                    "rga: cannot convert: the target type lacks blades that the value holds (spelled out in "
                    "target_type_lacks_blades<...>)");
    }
  }
}

// Scalar conversions made implicitly when a value becomes a type of another scalar: those that
// std::is_convertible allows and a braced initialization accepts (no narrowing: float -> double,
// double -> a Multiprecision number), and integer -> floating point (the blade constants, origin
// and horizon are int). Any other (double -> float, double -> int) is written value_cast.
template <class From, class To>
concept widening_scalar = std::is_same_v<From, To> ||
                          (std::is_convertible_v<const From&, To> &&
                           (requires(const From& f) { To{f}; } ||
                            (std::is_integral_v<From> && std::is_floating_point_v<To>)));

// Instantiated with the two scalar types and the target, so that the diagnostic names them.
template <class From, class To, class Target>
struct narrowing_scalar_conversion {
  static constexpr bool value = false;
};
template <class Target, class Source>
constexpr void check_scalar_widens() {
  using From = scalar_of<Source>;
  using To = scalar_of<Target>;
  if constexpr (!widening_scalar<From, To>)
    static_assert(narrowing_scalar_conversion<From, To, Target>::value,
                  "rga: narrowing scalar conversion (narrowing_scalar_conversion<from, to, target type>): "
                  "write rga::value_cast<target type>(x) to convert explicitly");
}
}  // namespace detail

// Copies a value into a target of a shape that holds all its blades (missing ones are zero).
template <class Target, value Source>
constexpr void assign_components(Target& target, const Source& src);

template <algebra_descriptor Alg, class T, shape_t Shape>
struct basic_multivector {
  using algebra_type = Alg;
  using scalar_type = T;
  static constexpr shape_t shape = Shape;
  static constexpr std::size_t size = shape_size(Shape);

  std::array<T, size> coefficients{};

  // All zero. The zeros are assigned one by one: GCC 12 cannot copy a value-initialized array of
  // Boost.Multiprecision fixed-width cpp_int (int256_t, ...) in constant evaluation once a second
  // such array has been made in the same evaluation (it reports reading an inactive union member).
  constexpr basic_multivector() {
    for (auto& c : coefficients) c = T(0);
  }
  // From the coefficients in slot order (for a dense multivector: basis order).
  constexpr explicit basic_multivector(const std::array<T, size>& c) : coefficients(c) {}

  // Implicit from any value of the same algebra whose blades this shape holds and whose scalar
  // converts without narrowing, or from an expression evaluating to one (else value_cast).
  template <value V>
    requires(!std::is_same_v<std::remove_cvref_t<V>, basic_multivector>)
  constexpr basic_multivector(const V& v) {
    check_same_algebra<basic_multivector, V>();
    detail::check_shape_fits<basic_multivector, V>();
    detail::check_scalar_widens<basic_multivector, V>();
    if constexpr (detail::shape_fits<basic_multivector, V>) assign_components(*this, v);  // else: one error, not more
  }
  // From an expression of the same algebra: evaluated, then converted as a value is.
  template <expression E>
  constexpr basic_multivector(const E& e) : basic_multivector(eval_keep<~shape_t{0}>(e)) {}

  // Storage slot access (for a dense multivector the slot is the basis index).
  [[nodiscard]] constexpr T& operator[](std::size_t slot) { return coefficients[slot]; }
  [[nodiscard]] constexpr const T& operator[](std::size_t slot) const { return coefficients[slot]; }
};

template <algebra_descriptor Alg, class T, shape_t Shape>
struct value_traits<basic_multivector<Alg, T, Shape>> {
  using algebra_type = Alg;
  using scalar_type = T;
  static constexpr shape_t shape = Shape;
  // The coefficient in storage slot Slot (read-only).
  template <std::size_t Slot>
  [[nodiscard]] static constexpr const T& get(const basic_multivector<Alg, T, Shape>& x) {
    return x.coefficients[Slot];
  }
  // The coefficient in storage slot Slot (writable).
  template <std::size_t Slot>
  [[nodiscard]] static constexpr T& get(basic_multivector<Alg, T, Shape>& x) {
    return x.coefficients[Slot];
  }
};

namespace detail {
template <class V>
inline constexpr bool is_basic_multivector = false;
template <class Alg, class T, shape_t Shape>
inline constexpr bool is_basic_multivector<basic_multivector<Alg, T, Shape>> = true;

// A named type's member pointer of storage slot I (value_traits<V>::slot_members, reflect/).
template <class V, std::size_t I>
inline constexpr auto slot_member = value_traits<V>::slot_members[I];

template <class P, std::size_t N>
struct slot_pointer_array {
  P* p[N == 0 ? 1 : N];
};

// Pointers to a value's coefficients in slot order (const for a const value), for the kernels:
// one function per type, and none per slot where the type allows it (a named type's member
// pointers are constants, a basic_multivector is contiguous); any other value goes through its
// value_traits get<Slot>.
template <class X>
[[nodiscard]] constexpr auto slot_pointers(X& x) {
  using V = std::remove_cvref_t<X>;
  using P = std::conditional_t<std::is_const_v<X>, const scalar_of<V>, scalar_of<V>>;
  constexpr std::size_t n = shape_size(shape_of<V>);
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    if constexpr (is_basic_multivector<V>) {
      P* const d = x.coefficients.data();
      return slot_pointer_array<P, n>{{(d + I)...}};
    } else if constexpr (requires { value_traits<V>::slot_members; }) {
      return slot_pointer_array<P, n>{{&(x.*slot_member<V, I>)...}};
    } else {
      return slot_pointer_array<P, n>{{&value_traits<V>::template get<I>(x)...}};
    }
  }(std::make_index_sequence<n>{});
}

// The blade indices of a shape in slot order, as a constant (no bit search at each use).
template <std::size_t N>
struct blade_index_list {
  std::uint8_t b[N == 0 ? 1 : N];
};
template <std::size_t N>
[[nodiscard]] constexpr blade_index_list<N> make_blade_index_list(shape_t s) {
  blade_index_list<N> r{};
  for (std::size_t k = 0; s != 0; ++k, s &= s - 1) r.b[k] = static_cast<std::uint8_t>(detail::countr_zero(s));
  return r;
}
// (A direct call, not a lambda: g++ evaluates a lambda initializer about twice, docs/compile_time.md.)
template <shape_t S>
inline constexpr blade_index_list<shape_size(S)> blades_of = make_blade_index_list<shape_size(S)>(S);
}  // namespace detail

// Writable slot access on any value whose traits allow it.
template <std::size_t Slot, value X>
[[nodiscard]] constexpr auto& set_slot(X& x) {
  return value_traits<X>::template get<Slot>(x);
}

namespace detail {
// The explicit conversion of one coefficient (the callers have checked whether it may narrow).
template <class To, class From>
constexpr decltype(auto) convert_scalar(const From& x) {
  if constexpr (std::is_same_v<From, To>)
    return x;
  else
    return static_cast<To>(x);
}
}  // namespace detail

// Writes each blade of src into the same blade of target (converted to target's scalar).
// Target's other blades are unchanged.
template <class Target, value Source>
constexpr void assign_components(Target& target, const Source& src) {
  constexpr shape_t from = shape_of<Source>, to = shape_of<Target>;
  const auto out = detail::slot_pointers(target);
  const auto in = detail::slot_pointers(src);
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((*out.p[slot_of(to, detail::blades_of<from>.b[K])] = detail::convert_scalar<scalar_of<Target>>(*in.p[K])), ...);
  }(std::make_index_sequence<shape_size(from)>{});
}

// Builds the result type of a computation from its coefficients in slot order.
template <class Alg, class T, shape_t Shape>
[[nodiscard]] constexpr result_type_t<Alg, T, Shape> make_result(const std::array<T, shape_size(Shape)>& c) {
  using R = result_type_t<Alg, T, Shape>;
  if constexpr (std::is_same_v<R, basic_multivector<Alg, T, Shape>>) {
    return R(c);
  } else {
    // A registered result type holds exactly this shape: slot k to slot k.
    R r{};
    const auto out = detail::slot_pointers(r);
    const T* const in = c.data();
    [&]<std::size_t... K>(std::index_sequence<K...>) { ((*out.p[K] = in[K]), ...); }(
        std::make_index_sequence<shape_size(Shape)>{});
    return r;
  }
}

// The shape of type X as its blade indices, in storage order.
template <value X>
[[nodiscard]] constexpr auto blade_indices() {
  constexpr shape_t s = shape_of<X>;
  std::array<std::size_t, shape_size(s)> r{};
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = detail::blades_of<s>.b[k];
  return r;
}

// All 2^n coefficients in basis order, zero where the shape has no blade.
template <value X>
[[nodiscard]] constexpr auto to_dense(const X& x) {
  using A = algebra_of<X>;
  std::array<scalar_of<X>, blade_count<A>> r{};
  for (auto& c : r) c = scalar_of<X>(0);
  constexpr shape_t s = shape_of<X>;
  const auto in = detail::slot_pointers(x);
  scalar_of<X>* const out = r.data();
  [&]<std::size_t... K>(std::index_sequence<K...>) { ((out[detail::blades_of<s>.b[K]] = *in.p[K]), ...); }(
      std::make_index_sequence<shape_size(s)>{});
  return r;
}

// The coefficient of a blade (by basis index), zero if the shape lacks it.
template <std::size_t Blade, value X>
[[nodiscard]] constexpr scalar_of<X> coefficient(const X& x) {
  if constexpr (has_blade(shape_of<X>, Blade))
    return get_slot<slot_of(shape_of<X>, Blade)>(x);
  else
    return scalar_of<X>(0);
}

// A blade constant: coefficient 1 (an int, so 2.0 * e41 is double and e41 ^ p takes p's scalar).
// A type of its own, empty, with the one coefficient a constant: every TU of the 3D algebra makes
// its 16 blade constants, and a basic_multivector per blade was 16 class instantiations with
// their constructors (docs/compile_time.md).
template <class Alg, std::size_t Blade>
struct blade_constant {
  static constexpr int coefficient = 1;
};
template <class Alg, std::size_t Blade>
struct value_traits<blade_constant<Alg, Blade>> {
  using algebra_type = Alg;
  using scalar_type = int;
  static constexpr shape_t shape = shape_t{1} << Blade;
  template <std::size_t Slot>
  [[nodiscard]] static constexpr const int& get(const blade_constant<Alg, Blade>&) {
    return blade_constant<Alg, Blade>::coefficient;
  }
};
template <class Alg, std::size_t Blade>
inline constexpr blade_constant<Alg, Blade> basis_blade{};

RGA_END_NAMESPACE
