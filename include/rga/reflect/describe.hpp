// The reflection-style DSL: a named type declares each member together with the blade it holds,
// in one place, and everything else (shape, storage access, conversion, printing, Hana's Struct
// concept) is derived from that description.
//
//   template <class T> struct direction {
//     RGA_COMPONENTS(direction, rga::rigid3, T, (x, e1), (y, e2), (z, e3))
//   };
//
// An existing struct is adapted without touching it (at global namespace scope):
//   struct Vec4 { float x, y, z, w; };
//   RGA_ADAPT(Vec4, rga::rigid3, (x, e1), (y, e2), (z, e3), (w, e4))
//
// The scalar T must be a single token or an alias (a macro argument cannot hold a comma).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>

#include <boost/preprocessor/cat.hpp>
#include <boost/preprocessor/punctuation/comma_if.hpp>
#include <boost/preprocessor/seq/for_each.hpp>
#include <boost/preprocessor/seq/for_each_i.hpp>
#include <boost/preprocessor/seq/size.hpp>
#include <boost/preprocessor/stringize.hpp>
#include <boost/preprocessor/tuple/elem.hpp>
#include <boost/preprocessor/variadic/to_seq.hpp>

#include "../core/multivector.hpp"

namespace rga {

// The description of a named type: algebra_type, scalar_type, names (members), blades (their
// blade names) and members() (member pointers), all in declaration order. Intrusive types carry
// it as a nested rga_description; adapted types specialize this template.
template <class S>
struct named_description {};
template <class S>
  requires requires { typename S::rga_description; }
struct named_description<S> : S::rga_description {};

template <class S>
concept named_type = requires { typename named_description<std::remove_cvref_t<S>>::algebra_type; };

namespace detail {

template <char... Name>
struct unknown_blade_name_in_named_type {
  static constexpr bool value = false;
};

template <class S>
struct named_layout {
  using D = named_description<S>;
  using Alg = typename D::algebra_type;
  static constexpr std::size_t n = D::names.size();

  static constexpr std::array<int, n> blade_of_member = [] {
    std::array<int, n> r{};
    for (std::size_t k = 0; k < n; ++k) r[k] = blade_index<Alg>(D::blades[k]);
    return r;
  }();

  template <std::size_t K>
  static constexpr bool check_member() {
    if constexpr (blade_of_member[K] < 0) {
      using report = decltype(spell<unknown_blade_name_in_named_type>([] { return D::blades[K]; }));
      static_assert(report::value,
                    "rga: a named type declares a blade name that its algebra does not have");
    }
    return blade_of_member[K] >= 0;
  }
  static constexpr bool names_valid = [] {
    return [&]<std::size_t... K>(std::index_sequence<K...>) { return (check_member<K>() && ...); }(
        std::make_index_sequence<n>{});
  }();

  static constexpr shape_t shape = [] {
    shape_t s = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (blade_of_member[k] >= 0) s |= shape_t{1} << blade_of_member[k];
    return s;
  }();
  static_assert(!names_valid || shape_size(shape) == n, "rga: a named type declares the same blade twice");

  // Storage slot (basis order) -> member (declaration order).
  static constexpr std::array<std::size_t, n> member_of_slot = [] {
    std::array<std::size_t, n> r{};
    for (std::size_t k = 0; k < n; ++k)
      if (blade_of_member[k] >= 0) r[slot_of(shape, static_cast<std::size_t>(blade_of_member[k]))] = k;
    return r;
  }();
};

// Copies v into a named (or any) target, checking that no blade of v is lost. An expression is
// evaluated first.
template <class Target, operand V>
constexpr void convert_into(Target& target, const V& v) {
  if constexpr (expression<V>) {
    convert_into(target, eval_keep<~shape_t{0}>(v));
  } else {
    check_same_algebra<Target, V>();
    check_shape_fits<algebra_of<V>, shape_of<V>, shape_of<Target>>();
    assign_components(target, v);
  }
}

}  // namespace detail

template <class S>
  requires named_type<S>
struct value_traits<S> {
  using D = named_description<S>;
  using algebra_type = typename D::algebra_type;
  using scalar_type = typename D::scalar_type;
  static constexpr shape_t shape = detail::named_layout<S>::shape;
  // The member pointer of each storage slot, computed once (a constant, so that an access is one
  // load at a fixed offset, with no array of member pointers for the optimizer to fold away).
  static constexpr std::array<scalar_type S::*, detail::named_layout<S>::n> slot_members = [] {
    std::array<scalar_type S::*, detail::named_layout<S>::n> r{};
    for (std::size_t k = 0; k < r.size(); ++k) r[k] = D::members()[detail::named_layout<S>::member_of_slot[k]];
    return r;
  }();
  template <std::size_t Slot>
  static constexpr const scalar_type& get(const S& s) {
    constexpr scalar_type S::*m = slot_members[Slot];
    return s.*m;
  }
  template <std::size_t Slot>
  static constexpr scalar_type& get(S& s) {
    constexpr scalar_type S::*m = slot_members[Slot];
    return s.*m;
  }
};

// Converts any value to a target type that holds all its blades: the way to get an adapted
// struct (which has no converting constructor) out of a computation.
template <class Target, operand V>
constexpr Target value_cast(const V& v) {
  Target t{};
  detail::convert_into(t, v);
  return t;
}

}  // namespace rga

#define RGA_DETAIL_MEMBER(r, T, elem) T BOOST_PP_TUPLE_ELEM(2, 0, elem){};
#define RGA_DETAIL_NAME(r, data, i, elem) BOOST_PP_COMMA_IF(i) BOOST_PP_STRINGIZE(BOOST_PP_TUPLE_ELEM(2, 0, elem))
#define RGA_DETAIL_BLADE(r, data, i, elem) BOOST_PP_COMMA_IF(i) BOOST_PP_STRINGIZE(BOOST_PP_TUPLE_ELEM(2, 1, elem))
#define RGA_DETAIL_POINTER(r, Self, i, elem) BOOST_PP_COMMA_IF(i) & Self::BOOST_PP_TUPLE_ELEM(2, 0, elem)
#define RGA_DETAIL_PARAM(r, T, i, elem) BOOST_PP_COMMA_IF(i) T BOOST_PP_CAT(BOOST_PP_TUPLE_ELEM(2, 0, elem), _arg)
#define RGA_DETAIL_INIT(r, data, i, elem) \
  BOOST_PP_COMMA_IF(i) BOOST_PP_TUPLE_ELEM(2, 0, elem)(BOOST_PP_CAT(BOOST_PP_TUPLE_ELEM(2, 0, elem), _arg))

#define RGA_DETAIL_DESCRIPTION(Self, Alg, T, seq)                                                             \
  using algebra_type = Alg;                                                                                   \
  using scalar_type = T;                                                                                      \
  static constexpr std::array<std::string_view, BOOST_PP_SEQ_SIZE(seq)> names{                               \
      BOOST_PP_SEQ_FOR_EACH_I(RGA_DETAIL_NAME, ~, seq)};                                                      \
  static constexpr std::array<std::string_view, BOOST_PP_SEQ_SIZE(seq)> blades{                              \
      BOOST_PP_SEQ_FOR_EACH_I(RGA_DETAIL_BLADE, ~, seq)};                                                     \
  static constexpr std::array<scalar_type Self::*, BOOST_PP_SEQ_SIZE(seq)> members() {                        \
    return {BOOST_PP_SEQ_FOR_EACH_I(RGA_DETAIL_POINTER, Self, seq)};                                          \
  }

#define RGA_DETAIL_COMPONENTS(Self, Alg, T, seq)                                                             \
  BOOST_PP_SEQ_FOR_EACH(RGA_DETAIL_MEMBER, T, seq)                                                            \
  struct rga_description {                                                                                    \
    RGA_DETAIL_DESCRIPTION(Self, Alg, T, seq)                                                                 \
  };                                                                                                          \
  constexpr Self() = default;                                                                                 \
  constexpr Self(BOOST_PP_SEQ_FOR_EACH_I(RGA_DETAIL_PARAM, T, seq))                                           \
      : BOOST_PP_SEQ_FOR_EACH_I(RGA_DETAIL_INIT, ~, seq) {}                                                   \
  template <::rga::operand RgaValue>                                                                          \
    requires(!std::is_same_v<std::remove_cvref_t<RgaValue>, Self>)                                            \
  constexpr Self(const RgaValue& rga_value) {                                                                 \
    ::rga::detail::convert_into(*this, rga_value);                                                            \
  }

// Inside a struct body: declares the members (zero-initialized), their blades, a constructor
// from the components in declaration order and an implicit conversion from any value whose
// blades the type holds.
#define RGA_COMPONENTS(Self, Alg, T, ...) RGA_DETAIL_COMPONENTS(Self, Alg, T, BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))

// At global namespace scope: describes an existing struct's members as blades, without changing it.
#define RGA_ADAPT(Type, Alg, first, ...)                                                                      \
  template <>                                                                                                 \
  struct rga::named_description<Type> {                                                                       \
    RGA_DETAIL_DESCRIPTION(Type, Alg,                                                                         \
                           std::remove_cvref_t<decltype(std::declval<Type&>().BOOST_PP_TUPLE_ELEM(2, 0, first))>, \
                           BOOST_PP_VARIADIC_TO_SEQ(first, __VA_ARGS__))                                      \
  };

// Makes every computed value of Template's shape a Template<T> (one named type per shape).
#define RGA_RESULT_TYPE(Alg, Template)                                                                        \
  template <class T>                                                                                          \
  struct rga::result_type<Alg, T, ::rga::shape_of<Template<int>>> {                                           \
    using type = Template<T>;                                                                                 \
  };
