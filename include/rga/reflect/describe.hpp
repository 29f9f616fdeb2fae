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
#include <type_traits>

#include "../core/multivector.hpp"

RGA_BEGIN_NAMESPACE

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

// A description reaches its members by member pointers (RGA_COMPONENTS: members()) or, for
// RGA_ADAPT, which also takes nested members (pose.position.x, which no member pointer can
// name), by one accessor lambda per member (accessors(), an accessor_list).
template <class D>
concept described_by_accessors = requires { D::accessors(); };

// The accessor lambdas of RGA_ADAPT in declaration order: a list of its own rather than a
// std::tuple, so that the named types of every TU do not parse <tuple> (0.06 G instructions
// of g++, docs/compile_time.md).
template <class... F>
struct accessor_list {};
template <class F, class... R>
struct accessor_list<F, R...> {
  F head;
  accessor_list<R...> tail;
};
[[nodiscard]] constexpr accessor_list<> make_accessor_list() { return {}; }
template <class F, class... R>
[[nodiscard]] constexpr accessor_list<F, R...> make_accessor_list(F f, R... r) {
  return {f, make_accessor_list(r...)};
}
template <std::size_t K, class F, class... R>
[[nodiscard]] constexpr const auto& accessor_at(const accessor_list<F, R...>& l) {
  if constexpr (K == 0)
    return l.head;
  else
    return accessor_at<K - 1>(l.tail);
}

// Member K (declaration order) of s, by reference.
template <class D, std::size_t K, class S>
[[nodiscard]] constexpr auto& member_ref(S& s) {
  if constexpr (described_by_accessors<D>)
    return accessor_at<K>(D::accessors())(s);
  else
    return s.*(D::members()[K]);
}

// The vector blades of an algebra: those of non-zero square (e1 e2 e3) and the projective ones
// (square zero: e4 in rigid3, e3 in rigid2).
template <class Alg>
[[nodiscard]] constexpr shape_t vector_blades(bool projective) {
  shape_t s = 0;
  for (std::size_t v = 0; v < Alg::dim; ++v)
    if ((Alg::metric[v] == 0) == projective) s |= shape_t{1} << Alg::basis.index_of_mask[std::uint32_t{1} << v];
  return s;
}

// name_view, named through the scalar T, so that in a named type template the description's
// names and blades are dependent: their initializers are checked where a type is instantiated and
// its names read, not once more where the template is defined (0.01 G g++ instructions for
// rigid3's six types, docs/compile_time.md). RGA_COMPONENTS only.
template <class T>
struct name_view_for {
  using type = name_view;
};

template <char... Name>
struct unknown_blade_name_in_named_type {
  static constexpr bool value = false;
};

// Everything from one pass over the members of a named type: the blade of each member (-1 for
// a name the algebra lacks), the first such member, the shape, and the member of each storage
// slot. One function per algebra and member count, not per type (a lambda in named_layout made
// each named type, and each of its scalars, instantiate its own: 0.01 G instructions of g++ per
// type, docs/compile_time.md).
template <std::size_t N>
struct member_layout {
  std::array<int, N> blade_of_member{};
  int first_unknown = -1;
  shape_t shape = 0;
  std::array<std::size_t, N> member_of_slot{};
};
template <class Alg, std::size_t N>
[[nodiscard]] constexpr member_layout<N> make_member_layout(const name_view* blades) {
  member_layout<N> l{};
  int* const blade = l.blade_of_member.data();
  std::size_t* const member = l.member_of_slot.data();
  for (std::size_t k = 0; k < N; ++k) {
    blade[k] = blade_index<Alg>(blades[k]);
    if (blade[k] < 0) {
      if (l.first_unknown < 0) l.first_unknown = static_cast<int>(k);
    } else {
      l.shape |= shape_t{1} << blade[k];
    }
  }
  // Storage slot (basis order) -> member (declaration order).
  for (std::size_t k = 0; k < N; ++k)
    if (blade[k] >= 0) member[slot_of(l.shape, static_cast<std::size_t>(blade[k]))] = k;
  return l;
}

// The shape a named type's description declares (RGA_RESULT_TYPE's key), without the checks
// of named_layout.
template <class Alg, std::size_t N>
[[nodiscard]] constexpr shape_t shape_of_blades(const name_view* blades) {
  // the blades by their vectors alone (named_layout checks the spelling where the type is used)
  shape_t s = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const char* const c = blades[k].data();
    const std::size_t n = blades[k].size();
    std::uint32_t mask = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const int v = c[i] - '1';
      mask |= v >= 0 && v < static_cast<int>(Alg::dim) ? 1u << v : blade_count<Alg>;  // a bad name: no blade
    }
    if (mask < blade_count<Alg>) s |= shape_t{1} << Alg::basis.index_of_mask[mask];
  }
  return s;
}
template <class S>
inline constexpr shape_t described_shape =
    shape_of_blades<typename named_description<S>::algebra_type, named_description<S>::blades.size()>(
        named_description<S>::blades.data());

// Every member has the description's scalar type (an accessor returns a reference to it).
template <class D, class S>
[[nodiscard]] constexpr bool members_have_scalar() {
  if constexpr (described_by_accessors<D>)
    return []<std::size_t... K>(std::index_sequence<K...>) {
      return (std::is_same_v<decltype(member_ref<D, K>(std::declval<S&>())), typename D::scalar_type&> && ...);
    }(std::make_index_sequence<D::names.size()>{});
  else
    return true;
}

// Whether an adapted type (accessors) holds the Euclidean vector blades alone (below). Intrusive
// types never ask, so that they neither instantiate nor evaluate vector_blades (small.cpp: 0.0025 G
// instructions of clang, none of g++; docs/compile_time.md).
template <class D, class Alg>
[[nodiscard]] constexpr bool bare_direction(shape_t shape) {
  if constexpr (described_by_accessors<D>)
    return shape == vector_blades<Alg>(false) && vector_blades<Alg>(true) != 0;
  else
    return false;
}

template <class S>
struct named_layout {
  using D = named_description<S>;
  using Alg = typename D::algebra_type;
  static constexpr std::size_t n = D::names.size();

  static constexpr member_layout<n> data = make_member_layout<Alg, n>(D::blades.data());
  static constexpr std::array<int, n> blade_of_member = data.blade_of_member;

  // The diagnostic machinery is instantiated only for a type that declares an unknown blade.
  template <std::size_t K>
  [[nodiscard]] static constexpr bool report_unknown_blade() {
    using report = decltype(spell<unknown_blade_name_in_named_type>([] { return D::blades[K]; }));
    static_assert(report::value, "rga: a named type declares a blade name that its algebra does not have");
    return false;
  }
  [[nodiscard]] static constexpr bool check_names() {
    if constexpr (data.first_unknown >= 0)
      return report_unknown_blade<static_cast<std::size_t>(data.first_unknown)>();
    else
      return true;
  }
  static constexpr bool names_valid = check_names();

  static constexpr shape_t shape = data.shape;
  static_assert(!names_valid || shape_size(shape) == n, "rga: a named type declares the same blade twice");

  // An adapted x, y, z (the Euclidean vector blades, no weight) is a direction, which translations
  // leave alone: almost never what a struct Vec3 { x, y, z } means, so it must be said.
  static constexpr bool is_bare_direction = bare_direction<D, Alg>(shape);
  static_assert(!is_bare_direction || requires { D::explicit_direction; },
                "rga: RGA_ADAPT of the Euclidean coordinates alone (x e1, y e2, z e3) would be a direction (w = 0, "
                "untouched by translations): write RGA_ADAPT_POINT for a point with w = 1, or RGA_ADAPT_DIRECTION "
                "for a direction");

  static constexpr bool scalars_match = members_have_scalar<D, S>();
  static_assert(scalars_match, "rga: every member of an adapted type must have the type of its first member");

  // Storage slot (basis order) -> member (declaration order).
  static constexpr std::array<std::size_t, n> member_of_slot = data.member_of_slot;
};

// The member pointer of each storage slot, from the members in declaration order.
template <class P, std::size_t N>
[[nodiscard]] constexpr std::array<P, N> make_slot_members(const std::array<P, N>& all, const std::size_t* member_of_slot) {
  std::array<P, N> r{};
  P* const out = r.data();
  const P* const in = all.data();
  for (std::size_t k = 0; k < N; ++k) out[k] = in[member_of_slot[k]];
  return r;
}

// Copies v into a named (or any) target, checking that no blade of v is lost and, unless
// Explicit (value_cast), that the scalar does not narrow. An expression is evaluated first.
template <bool Explicit = false, class Target, operand V>
constexpr void convert_into(Target& target, const V& v) {
  if constexpr (expression<V>) {
    convert_into<Explicit>(target, eval_keep<~shape_t{0}>(v));
  } else {
    check_same_algebra<Target, V>();
    check_shape_fits<Target, V>();
    if constexpr (!Explicit) check_scalar_widens<Target, V>();
    if constexpr (shape_fits<Target, V>) assign_components(target, v);  // else: one error, not more
  }
}

}  // namespace detail

template <class S>
  requires named_type<S> && detail::described_by_accessors<named_description<S>>
struct value_traits<S> {
  using D = named_description<S>;
  using algebra_type = typename D::algebra_type;
  using scalar_type = typename D::scalar_type;
  static constexpr shape_t shape = detail::named_layout<S>::shape;
  // The member stored in slot Slot (read-only), through the type's accessors.
  template <std::size_t Slot>
  [[nodiscard]] static constexpr const scalar_type& get(const S& s) {
    return detail::member_ref<D, detail::named_layout<S>::member_of_slot[Slot]>(s);
  }
  // The member stored in slot Slot (writable), through the type's accessors.
  template <std::size_t Slot>
  [[nodiscard]] static constexpr scalar_type& get(S& s) {
    return detail::member_ref<D, detail::named_layout<S>::member_of_slot[Slot]>(s);
  }
};
template <class S>
  requires named_type<S> && (!detail::described_by_accessors<named_description<S>>)
struct value_traits<S> {
  using D = named_description<S>;
  using algebra_type = typename D::algebra_type;
  using scalar_type = typename D::scalar_type;
  static constexpr shape_t shape = detail::named_layout<S>::shape;
  // The member pointer of each storage slot, computed once (a constant, so that an access is one
  // load at a fixed offset, with no array of member pointers for the optimizer to fold away).
  // (A direct call, not a lambda: docs/compile_time.md.)
  static constexpr std::array<scalar_type S::*, detail::named_layout<S>::n> slot_members =
      detail::make_slot_members(D::members(), detail::named_layout<S>::member_of_slot.data());
  // The member (declaration order) stored in each slot: the memory order of the packed kernels.
  static constexpr const std::array<std::size_t, detail::named_layout<S>::n>& member_of_slot =
      detail::named_layout<S>::member_of_slot;
  // The member stored in slot Slot (read-only).
  template <std::size_t Slot>
  [[nodiscard]] static constexpr const scalar_type& get(const S& s) {
    constexpr scalar_type S::*m = slot_members[Slot];
    return s.*m;
  }
  // The member stored in slot Slot (writable).
  template <std::size_t Slot>
  [[nodiscard]] static constexpr scalar_type& get(S& s) {
    constexpr scalar_type S::*m = slot_members[Slot];
    return s.*m;
  }
};

// Converts any value to a target type that holds all its blades, with any scalar conversion
// (static_cast of each coefficient, narrowing included): the way to get an adapted struct (which
// has no converting constructor) out of a computation, and to go from double to float.
template <class Target, operand V>
[[nodiscard]] constexpr Target value_cast(const V& v) {
  Target t{};
  detail::convert_into<true>(t, v);
  return t;
}

RGA_END_NAMESPACE

// The macros below apply a macro to each (member, blade) pair with a fixed-arity chain (up to 64
// members: every blade of a 6-dimensional algebra), not with Boost.Preprocessor's generic
// sequence loops: the named types of rga.hpp were a third of its preprocessing time with those.
// Up to 8 elements the loop is written out (M(d, e1) sep() ... M(d, e8)), past 8 it takes 8 at a
// time, and a description counts its members once (RGA_DETAIL_FOR_EACH_N): the recursion by one
// element re-collected the remaining arguments at every step, and the count ran in each of a
// description's six loops (rigid3's six named types: 0.007 G g++ instructions, docs/compile_time.md).
#define RGA_DETAIL_CAT_(a, b) a##b
#define RGA_DETAIL_CAT(a, b) RGA_DETAIL_CAT_(a, b)
#define RGA_DETAIL_FIRST(a, b) a
#define RGA_DETAIL_COMMA() ,
#define RGA_DETAIL_NOTHING()

#define RGA_DETAIL_COUNT(...) RGA_DETAIL_COUNT_(__VA_ARGS__, 64, 63, 62, 61, 60, 59, 58, 57, 56, 55, 54, 53, 52, 51, 50, 49, 48, 47, 46, 45, 44, 43, 42, 41, 40, 39, 38, 37, 36, 35, 34, 33, 32, 31, 30, 29, 28, 27, 26, 25, 24, 23, 22, 21, 20, 19, 18, 17, 16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0)
#define RGA_DETAIL_COUNT_(_1, _2, _3, _4, _5, _6, _7, _8, _9, _10, _11, _12, _13, _14, _15, _16, _17, _18, _19, _20, _21, _22, _23, _24, _25, _26, _27, _28, _29, _30, _31, _32, _33, _34, _35, _36, _37, _38, _39, _40, _41, _42, _43, _44, _45, _46, _47, _48, _49, _50, _51, _52, _53, _54, _55, _56, _57, _58, _59, _60, _61, _62, _63, _64, n, ...) n
// RGA_DETAIL_FOR_EACH(M, d, sep, e1, ..., en): M(d, e1) sep() M(d, e2) sep() ... M(d, en)
#define RGA_DETAIL_FOR_EACH(M, d, sep, ...) \
  RGA_DETAIL_CAT(RGA_DETAIL_FOR_EACH_, RGA_DETAIL_COUNT(__VA_ARGS__))(M, d, sep, __VA_ARGS__)
// The same with the count N of the elements given (counted once per description, not per loop).
#define RGA_DETAIL_FOR_EACH_N(N, M, d, sep, ...) RGA_DETAIL_CAT_(RGA_DETAIL_FOR_EACH_, N)(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_1(M, d, sep, e1) M(d, e1)
#define RGA_DETAIL_FOR_EACH_2(M, d, sep, e1, e2) M(d, e1) sep() M(d, e2)
#define RGA_DETAIL_FOR_EACH_3(M, d, sep, e1, e2, e3) M(d, e1) sep() M(d, e2) sep() M(d, e3)
#define RGA_DETAIL_FOR_EACH_4(M, d, sep, e1, e2, e3, e4) M(d, e1) sep() M(d, e2) sep() M(d, e3) sep() M(d, e4)
#define RGA_DETAIL_FOR_EACH_5(M, d, sep, e1, e2, e3, e4, e5) M(d, e1) sep() M(d, e2) sep() M(d, e3) sep() M(d, e4) sep() M(d, e5)
#define RGA_DETAIL_FOR_EACH_6(M, d, sep, e1, e2, e3, e4, e5, e6) M(d, e1) sep() M(d, e2) sep() M(d, e3) sep() M(d, e4) sep() M(d, e5) sep() M(d, e6)
#define RGA_DETAIL_FOR_EACH_7(M, d, sep, e1, e2, e3, e4, e5, e6, e7) M(d, e1) sep() M(d, e2) sep() M(d, e3) sep() M(d, e4) sep() M(d, e5) sep() M(d, e6) sep() M(d, e7)
#define RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) M(d, e1) sep() M(d, e2) sep() M(d, e3) sep() M(d, e4) sep() M(d, e5) sep() M(d, e6) sep() M(d, e7) sep() M(d, e8)
#define RGA_DETAIL_FOR_EACH_9(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_1(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_10(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_2(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_11(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_3(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_12(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_4(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_13(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_5(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_14(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_6(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_15(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_7(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_16(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_8(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_17(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_9(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_18(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_10(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_19(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_11(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_20(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_12(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_21(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_13(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_22(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_14(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_23(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_15(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_24(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_16(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_25(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_17(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_26(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_18(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_27(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_19(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_28(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_20(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_29(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_21(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_30(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_22(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_31(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_23(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_32(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_24(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_33(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_25(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_34(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_26(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_35(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_27(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_36(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_28(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_37(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_29(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_38(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_30(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_39(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_31(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_40(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_32(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_41(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_33(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_42(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_34(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_43(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_35(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_44(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_36(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_45(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_37(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_46(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_38(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_47(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_39(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_48(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_40(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_49(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_41(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_50(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_42(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_51(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_43(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_52(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_44(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_53(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_45(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_54(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_46(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_55(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_47(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_56(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_48(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_57(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_49(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_58(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_50(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_59(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_51(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_60(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_52(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_61(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_53(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_62(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_54(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_63(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_55(M, d, sep, __VA_ARGS__)
#define RGA_DETAIL_FOR_EACH_64(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8, ...) \
  RGA_DETAIL_FOR_EACH_8(M, d, sep, e1, e2, e3, e4, e5, e6, e7, e8) sep() RGA_DETAIL_FOR_EACH_56(M, d, sep, __VA_ARGS__)

#define RGA_DETAIL_MEMBER(T, elem) T RGA_DETAIL_FIRST elem{};
// (Each applies a two-parameter macro to the pair itself, `M_ (x, e1)`: one expansion fewer per
// member than stringizing or pasting the result of RGA_DETAIL_FIRST elem.)
#define RGA_DETAIL_NAME(data, elem) RGA_DETAIL_NAME_ elem
#define RGA_DETAIL_NAME_(member, blade) #member
#define RGA_DETAIL_BLADE(data, elem) RGA_DETAIL_BLADE_ elem
#define RGA_DETAIL_BLADE_(member, blade) #blade
#define RGA_DETAIL_POINTER(Self, elem) &Self::RGA_DETAIL_FIRST elem
#define RGA_DETAIL_PARAM(T, elem) T RGA_DETAIL_ARG_ elem
#define RGA_DETAIL_ARG_(member, blade) member##_arg
#define RGA_DETAIL_INIT(data, elem) RGA_DETAIL_INIT_ elem
#define RGA_DETAIL_INIT_(member, blade) member(member##_arg)

#define RGA_DETAIL_DESCRIPTION(N, Self, Alg, T, ...)                                                          \
  using algebra_type = Alg;                                                                                   \
  using scalar_type = T;                                                                                      \
  static constexpr std::array<typename ::rga::detail::name_view_for<T>::type, N> names{ \
      RGA_DETAIL_FOR_EACH_N(N, RGA_DETAIL_NAME, ~, RGA_DETAIL_COMMA, __VA_ARGS__)};                           \
  static constexpr std::array<typename ::rga::detail::name_view_for<T>::type, N> blades{ \
      RGA_DETAIL_FOR_EACH_N(N, RGA_DETAIL_BLADE, ~, RGA_DETAIL_COMMA, __VA_ARGS__)};                          \
  static constexpr std::array<scalar_type Self::*, N> members() {                                             \
    return {RGA_DETAIL_FOR_EACH_N(N, RGA_DETAIL_POINTER, Self, RGA_DETAIL_COMMA, __VA_ARGS__)};               \
  }

#define RGA_DETAIL_COMPONENTS(N, Self, Alg, T, ...)                                                           \
  RGA_DETAIL_FOR_EACH_N(N, RGA_DETAIL_MEMBER, T, RGA_DETAIL_NOTHING, __VA_ARGS__)                             \
  struct rga_description {                                                                                    \
    RGA_DETAIL_DESCRIPTION(N, Self, Alg, T, __VA_ARGS__)                                                      \
  };                                                                                                          \
  constexpr Self() = default;                                                                                 \
  constexpr Self(RGA_DETAIL_FOR_EACH_N(N, RGA_DETAIL_PARAM, T, RGA_DETAIL_COMMA, __VA_ARGS__))                \
      : RGA_DETAIL_FOR_EACH_N(N, RGA_DETAIL_INIT, ~, RGA_DETAIL_COMMA, __VA_ARGS__) {}                        \
  template <::rga::operand RgaValue>                                                                          \
    requires(!std::is_same_v<std::remove_cvref_t<RgaValue>, Self>)                                            \
  constexpr Self(const RgaValue& rga_value) {                                                                 \
    ::rga::detail::convert_into(*this, rga_value);                                                            \
  }

// Inside a struct body: declares the members (zero-initialized), their blades, a constructor
// from the components in declaration order and an implicit conversion from any value whose
// blades the type holds.
#define RGA_COMPONENTS(Self, Alg, T, ...) RGA_DETAIL_COMPONENTS_(RGA_DETAIL_COUNT(__VA_ARGS__), Self, Alg, T, __VA_ARGS__)
#define RGA_DETAIL_COMPONENTS_(N, ...) RGA_DETAIL_COMPONENTS(N, __VA_ARGS__)

#define RGA_DETAIL_ACCESSOR(data, elem) [](auto& rga_s) -> auto& { return rga_s.RGA_DETAIL_FIRST elem; }
#define RGA_DETAIL_FIRST_SCALAR(Type, first) std::remove_cvref_t<decltype(std::declval<Type&>().RGA_DETAIL_FIRST first)>

// An adapted type's description: members reached by accessors, so that a member may be nested
// (pose.position.x). Extra: more declarations (the explicit-direction mark).
#define RGA_DETAIL_ADAPT_DESCRIPTION(Template, Type, Alg, Extra, first, ...)                                  \
  template <>                                                                                                 \
  struct rga::Template<Type> {                                                                                \
    using algebra_type = Alg;                                                                                 \
    using scalar_type = RGA_DETAIL_FIRST_SCALAR(Type, first);                                                 \
    static constexpr std::array<::rga::name_view, RGA_DETAIL_COUNT(first __VA_OPT__(, ) __VA_ARGS__)> names{  \
        RGA_DETAIL_FOR_EACH(RGA_DETAIL_NAME, ~, RGA_DETAIL_COMMA, first __VA_OPT__(, ) __VA_ARGS__)};         \
    static constexpr std::array<::rga::name_view, RGA_DETAIL_COUNT(first __VA_OPT__(, ) __VA_ARGS__)> blades{ \
        RGA_DETAIL_FOR_EACH(RGA_DETAIL_BLADE, ~, RGA_DETAIL_COMMA, first __VA_OPT__(, ) __VA_ARGS__)};        \
    [[nodiscard]] static constexpr auto accessors() {                                                                       \
      return ::rga::detail::make_accessor_list(RGA_DETAIL_FOR_EACH(RGA_DETAIL_ACCESSOR, ~, RGA_DETAIL_COMMA, first __VA_OPT__(, ) __VA_ARGS__)); \
    }                                                                                                         \
    Extra                                                                                                     \
  };

// At global namespace scope: describes an existing struct's members as blades, without changing it.
// A member may be nested: (pose.position.x, e1). The Euclidean coordinates alone (x e1, y e2,
// z e3 in rigid3) are refused: say RGA_ADAPT_POINT (w = 1) or RGA_ADAPT_DIRECTION (w = 0).
#define RGA_ADAPT(Type, Alg, first, ...) RGA_DETAIL_ADAPT_DESCRIPTION(named_description, Type, Alg, , first, __VA_ARGS__)

// The same for a struct that is meant as a direction (a point at infinity, w = 0): translations
// do not move it.
#define RGA_ADAPT_DIRECTION(Type, Alg, first, ...) \
  RGA_DETAIL_ADAPT_DESCRIPTION(named_description, Type, Alg, static constexpr bool explicit_direction = true;, first, \
                               __VA_ARGS__)

// Makes every computed value of Template's shape a Template<T> (one named type per shape).
#define RGA_RESULT_TYPE(Alg, Template)                                                                        \
  template <class T>                                                                                          \
  struct rga::result_type<Alg, T, ::rga::detail::described_shape<Template<int>>> {                            \
    using type = Template<T>;                                                                                 \
  };
// The same with the shape given: an algebra's own named types register so (rigid3/types.hpp,
// rigid2/types.hpp), because finding the shape from the description instantiates Template<int>
// and reads its names, for every type of the algebra in every TU that computes a product (0.014 G
// instructions of g++ and clang for rigid3's six, docs/compile_time.md). tests/static/shapes.cpp
// checks each given shape against the type's description.
#define RGA_RESULT_TYPE_SHAPE(Alg, Template, Shape)                                                           \
  template <class T>                                                                                          \
  struct rga::result_type<Alg, T, (Shape)> {                                                                  \
    using type = Template<T>;                                                                                 \
  };
