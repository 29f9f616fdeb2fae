// Types whose storage is not one member per blade (a pose of quaternion + translation, an Eigen
// vector, a struct of x, y, z that means a point of weight 1): adapted by a pair of conversion
// functions to and from an rga type, the customization point rga::adapt<U>:
//
//   template <> struct rga::adapt<Pose> {
//     static constexpr rga::motor<double> to_rga(const Pose&);
//     static constexpr Pose from_rga(const rga::motor<double>&);
//   };
//
// Such a type, and a named user type (RGA_ADAPT, RGA_COMPONENTS) of a named rga type's shape,
// is a "user type" standing for an rga type, rga_type_t<U> (motor<double> above, point<float> for
// RGA_ADAPT(Vec4, ..., (x, e1) ... (w, e4)) over floats). The operations of ops/ that take a named
// rga type take a user type too (overloads below): the arguments go through to_rga, and a result
// whose type is exactly rga_type_t<U> of a user-typed argument U (the first one) comes back as U
// through from_rga. So sqrt(pose) is a Pose, transform(Q, pose) a Pose (the operand moved: its
// members that hold no blade are kept), log(pose) a line<double>, and a motor<double> moving a
// point<float>-like Vec4 gives a point<double> (no narrowing back). sqrt, interpolate, blend and
// constrain also narrow a motor result into a user type of fewer blades (an Eigen quaternion).
//
// RGA_ADAPT_POINT(Type, Alg, (member, blade)...) adapts a struct of Euclidean coordinates as a
// point of weight 1 on the projective blade (e4 in rigid3, e3 in rigid2): to_rga reads w = 1,
// from_rga writes the Euclidean point x / w, y / w, z / w (precondition: w ≠ 0).
//
// Operators (^ & * ~ !) are not extended to converted types: an Eigen type's own operators
// (Quaternion * Quaternion) would be taken over by rga's under `using namespace rga`. The named
// functions take them.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "../core/bits.hpp"
#include "../core/precondition.hpp"
#include "../core/products.hpp"
#include "../expr/sandwich.hpp"
#include "../ops/interior.hpp"
#include "../ops/measure.hpp"
#include "../ops/norm.hpp"
#include "../ops/projection.hpp"
#include "../rigid3/transform.hpp"
#include "../rigid3/algebra.hpp"
#include "../reflect/describe.hpp"

RGA_BEGIN_NAMESPACE

namespace precondition {
struct adapted_point_needs_nonzero_weight {
  static constexpr const char* what =
      "rga::from_rga: a point of weight 0 (a direction) cannot be written into a type adapted with RGA_ADAPT_POINT";
};
}  // namespace precondition

// Specialize with static to_rga(const U&) -> an rga value and from_rga(that value) -> U.
template <class U>
struct adapt {};

// The description RGA_ADAPT_POINT writes: like named_description (names, blades, accessors()).
template <class U>
struct point_description {};

template <class U>
concept converted_type = !value<U> && !expression<U> && requires(const std::remove_cvref_t<U>& u) {
  { adapt<std::remove_cvref_t<U>>::to_rga(u) } -> value;
};

namespace detail {
template <class U>
struct rga_type_of {
  using type = std::remove_cvref_t<U>;
};
template <converted_type U>
struct rga_type_of<U> {
  using type = std::remove_cvref_t<decltype(adapt<std::remove_cvref_t<U>>::to_rga(std::declval<const U&>()))>;
};
template <class U>
  requires(named_type<U> && value<U>)
struct rga_type_of<U> {
  using type = result_type_t<algebra_of<U>, scalar_of<U>, shape_of<U>>;
};
}  // namespace detail

// The rga type a user type stands for (the type itself for an rga type).
template <class U>
using rga_type_t = typename detail::rga_type_of<std::remove_cvref_t<U>>::type;

// A named user type (RGA_ADAPT, RGA_COMPONENTS) of the shape of a named rga type (point, line,
// ..., or one registered with RGA_RESULT_TYPE) other than itself.
template <class U>
concept user_value = value<U> && named_type<U> && !std::is_same_v<rga_type_t<U>, std::remove_cvref_t<U>> &&
                     !detail::is_basic_multivector<rga_type_t<U>>;

template <class U>
concept user_type = converted_type<U> || user_value<U>;

// u as its rga type (an rga value is returned as it is).
template <class U>
[[nodiscard]] constexpr decltype(auto) to_rga(const U& u) {
  if constexpr (converted_type<U>)
    return adapt<std::remove_cvref_t<U>>::to_rga(u);
  else if constexpr (user_value<U>)
    return rga_type_t<U>(u);
  else
    return (u);
}

// x (any value of U's algebra whose blades rga_type_t<U> holds) as a U. Precondition: that of
// adapt<U>::from_rga (RGA_ADAPT_POINT and Eigen vectors: w ≠ 0).
template <user_type U, class X>
[[nodiscard]] constexpr U from_rga(const X& x) {
  if constexpr (converted_type<U>)
    return adapt<U>::from_rga(rga_type_t<U>(x));
  else
    return value_cast<U>(x);
}

namespace detail {
// r back as the first user type among Us whose rga type r is; r itself if none.
template <class... Us, class R>
[[nodiscard]] constexpr auto back_as(R&& r) {
  using V = std::remove_cvref_t<R>;
  constexpr std::size_t n = sizeof...(Us);
  constexpr std::array<bool, n == 0 ? 1 : n> match{(user_type<Us> && std::is_same_v<rga_type_t<Us>, V>)...};
  constexpr std::size_t k = [&] {
    for (std::size_t i = 0; i < n; ++i)
      if (match[i]) return i;
    return n;
  }();
  if constexpr (k < n)
    return from_rga<std::remove_cvref_t<std::tuple_element_t<k, std::tuple<Us...>>>>(r);
  else
    return V(static_cast<R&&>(r));
}

// The first named rigid3 type holding x's blades, for the functions that take named types: a
// rotor-shaped value (an Eigen quaternion) as a motor. Anything else as it is. By value: x may
// be the temporary that to_rga made.
template <class X>
[[nodiscard]] constexpr auto as_named(const X& x) {
  if constexpr (is_basic_multivector<X> && std::is_same_v<algebra_of<X>, rigid3>) {
    using T = scalar_of<X>;
    constexpr shape_t s = shape_of<X>;
    if constexpr ((s & ~shape_of<point<T>>) == 0)
      return point<T>(x);
    else if constexpr ((s & ~shape_of<line<T>>) == 0)
      return line<T>(x);
    else if constexpr ((s & ~shape_of<plane<T>>) == 0)
      return plane<T>(x);
    else if constexpr ((s & ~shape_of<motor<T>>) == 0)
      return motor<T>(x);
    else if constexpr ((s & ~shape_of<flector<T>>) == 0)
      return flector<T>(x);
    else
      return x;
  } else {
    return x;
  }
}
template <class U>
[[nodiscard]] constexpr auto to_named(const U& u) {
  return as_named(to_rga(u));
}

// For the functions whose result is a motion of the argument's kind (sqrt, interpolate, blend,
// constrain): as back_as, and also into a user type whose rga type holds fewer blades than the
// result (a quaternion from a motor: these functions of rotations about the origin are rotations
// about the origin, so the other blades are zero).
template <class... Us, class R>
[[nodiscard]] constexpr auto back_as_narrowed(R&& r) {
  using V = std::remove_cvref_t<R>;
  constexpr std::size_t n = sizeof...(Us);
  constexpr auto fits = []<class U>(std::type_identity<U>) {
    if constexpr (user_type<U>) {
      using N = rga_type_t<U>;
      return std::is_same_v<N, V> ||
             (std::is_same_v<algebra_of<N>, algebra_of<V>> && std::is_same_v<scalar_of<N>, scalar_of<V>> &&
              (shape_of<N> & ~shape_of<V>) == 0);
    } else {
      return false;
    }
  };
  constexpr std::array<bool, n == 0 ? 1 : n> match{fits(std::type_identity<std::remove_cvref_t<Us>>{})...};
  constexpr std::size_t k = [&] {
    for (std::size_t i = 0; i < n; ++i)
      if (match[i]) return i;
    return n;
  }();
  if constexpr (k < n) {
    using U = std::remove_cvref_t<std::tuple_element_t<k, std::tuple<Us...>>>;
    using N = rga_type_t<U>;
    if constexpr (std::is_same_v<N, V>) {
      return from_rga<U>(r);
    } else {
      constexpr shape_t s = shape_of<N>;
      N narrow{};
      const auto d = to_dense(r);
      [&]<std::size_t... K>(std::index_sequence<K...>) { ((set_slot<K>(narrow) = d[blades_of<s>.b[K]]), ...); }(
          std::make_index_sequence<shape_size(s)>{});
      return from_rga<U>(narrow);
    }
  } else {
    return V(static_cast<R&&>(r));
  }
}

// For RGA_ADAPT_POINT: the point type, and the copies in and out.
template <class U>
struct point_adapter {
  using D = point_description<U>;
  using Alg = typename D::algebra_type;
  using T = typename D::scalar_type;
  static constexpr std::size_t n = D::names.size();
  static constexpr shape_t projective = vector_blades<Alg>(true);
  static_assert(detail::popcount(projective) == 1, "rga: RGA_ADAPT_POINT needs an algebra with one projective vector");
  static constexpr std::size_t w_blade = static_cast<std::size_t>(detail::countr_zero(projective));
  static constexpr std::array<int, n> blade_of_member = [] {
    std::array<int, n> b{};
    for (std::size_t k = 0; k < n; ++k) b[k] = blade_index<Alg>(D::blades[k]);
    return b;
  }();
  static constexpr shape_t shape = [] {
    shape_t s = projective;
    for (int b : blade_of_member)
      if (b >= 0) s |= shape_t{1} << b;
    return s;
  }();
  static_assert([] {
    for (int b : blade_of_member)
      if (b < 0 || b == static_cast<int>(w_blade)) return false;
    return detail::popcount(shape) == static_cast<int>(n) + 1;
  }(), "rga: RGA_ADAPT_POINT takes distinct blades of the algebra other than the projective one (w = 1 is implied)");
  using R = result_type_t<Alg, T, shape>;

  [[nodiscard]] static constexpr R to_rga(const U& u) {
    std::array<T, shape_size(shape)> c{};
    c[slot_of(shape, w_blade)] = T(1);
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((c[slot_of(shape, static_cast<std::size_t>(blade_of_member[K]))] = member_ref<D, K>(u)), ...);
    }(std::make_index_sequence<n>{});
    return make_result<Alg, T, shape>(c);
  }
  // The Euclidean point: each coordinate divided by w.
  [[nodiscard]] static constexpr U from_rga(const R& p) {
    U u{};
    write(u, p);
    return u;
  }
  // Only the listed members of u change.
  static constexpr void write(U& u, const R& p) {
    const auto c = to_dense(p);
    const T w = c[w_blade];
    expects<precondition::adapted_point_needs_nonzero_weight>(!(w == T(0)));
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((member_ref<D, K>(u) = T(c[static_cast<std::size_t>(blade_of_member[K])] / w)), ...);
    }(std::make_index_sequence<n>{});
  }
};
}  // namespace detail

template <class U>
  requires requires { typename point_description<U>::algebra_type; }
struct adapt<U> : detail::point_adapter<U> {};

namespace detail {
// r (of type rga_type_t<U>) written over a copy of u: the members that hold no blade (a name, an
// id) stay as they were in u, for a struct adapted member by member (RGA_ADAPT, RGA_ADAPT_POINT);
// a type adapted by conversion functions is from_rga(r).
template <user_type U, class R>
[[nodiscard]] constexpr U written_over(const U& u, const R& r) {
  if constexpr (user_value<U>) {
    U t = u;
    convert_into(t, r);
    return t;
  } else if constexpr (requires { typename point_description<U>::algebra_type; }) {
    U t = u;
    point_adapter<U>::write(t, r);
    return t;
  } else {
    return from_rga<U>(r);
  }
}
// transform's result: the moved u, as a U when the result has its rga type.
template <class U, class R>
[[nodiscard]] constexpr auto moved(const U& u, R&& r) {
  using V = std::remove_cvref_t<R>;
  if constexpr (user_type<U> && std::is_same_v<rga_type_t<U>, V>)
    return written_over(u, r);
  else
    return V(static_cast<R&&>(r));
}
}  // namespace detail

// ---- the operations on user types ---------------------------------------------------------

// transform: a motor or flector on a user type takes the named type's fast formula (to_rga is a
// copy), a user type as the operator is its rga type. The moved u keeps its other members.
template <class A, user_type U>
  requires requires(const motor<A>& q, const U& u) { transform(q, to_rga(u)); }
[[nodiscard]] constexpr auto transform(const motor<A>& q, const U& u) {
  return detail::moved(u, transform(q, to_rga(u)));
}
// F ⟇ u ⟇ F̰ on a user type, by the named type's formula (precondition: transform_needs_unit_operator).
template <class A, user_type U>
  requires requires(const flector<A>& f, const U& u) { transform(f, to_rga(u)); }
[[nodiscard]] constexpr auto transform(const flector<A>& f, const U& u) {
  return detail::moved(u, transform(f, to_rga(u)));
}
// Both values (more constrained than the generic transform of rigid3/transform.hpp).
template <value X, value U>
  requires(user_value<X> || user_value<U>)
[[nodiscard]] constexpr auto transform(const X& x, const U& u) {
  return detail::moved(u, transform(detail::to_named(x), to_rga(u)));
}
// A converted type on either side.
template <class X, class U>
  requires(converted_type<X> || converted_type<U>) &&
          requires(const X& x, const U& u) { transform(detail::to_named(x), to_rga(u)); }
[[nodiscard]] constexpr auto transform(const X& x, const U& u) {
  return detail::moved(u, transform(detail::to_named(x), to_rga(u)));
}

// The motion functions (rigid3/screw.hpp, rigid3/matrix.hpp, constrain; in 2D rigid2/screw.hpp and rigid2/matrix.hpp, found
// by argument-dependent lookup), whose arguments are motors or lines: each with the same
// precondition as for the rga type.
#define RGA_DETAIL_LIFT_UNARY(name, back)                                             \
  template <user_type U>                                                              \
    requires requires(const U& u) { name(detail::to_named(u)); }                      \
  [[nodiscard]] constexpr auto name(const U& u) {                                     \
    return detail::back<U>(name(detail::to_named(u)));                                \
  }

RGA_DETAIL_LIFT_UNARY(exp, back_as)
RGA_DETAIL_LIFT_UNARY(log, back_as)
RGA_DETAIL_LIFT_UNARY(screw_parameters, back_as)
RGA_DETAIL_LIFT_UNARY(to_matrix, back_as)
RGA_DETAIL_LIFT_UNARY(to_inverse_matrix, back_as)
RGA_DETAIL_LIFT_UNARY(sqrt, back_as_narrowed)
RGA_DETAIL_LIFT_UNARY(constrain, back_as_narrowed)

// line_to_line(k, l) with a user type on either side (its preconditions).
template <class A, class B>
  requires(user_type<A> || user_type<B>) &&
          requires(const A& a, const B& b) { line_to_line(detail::to_named(a), detail::to_named(b)); }
[[nodiscard]] constexpr auto line_to_line(const A& a, const B& b) {
  return line_to_line(detail::to_named(a), detail::to_named(b));
}

// interpolate, blend (t in the motors' scalar).
template <class A, class B>
  requires(user_type<A> || user_type<B>) &&
          requires(const A& a, const B& b, scalar_of<rga_type_t<A>> t) {
            interpolate(detail::to_named(a), detail::to_named(b), t);
          }
[[nodiscard]] constexpr auto interpolate(const A& a, const B& b, scalar_of<rga_type_t<A>> t) {
  return detail::back_as_narrowed<A, B>(interpolate(detail::to_named(a), detail::to_named(b), t));
}
template <class A, class B>
  requires(user_type<A> || user_type<B>) &&
          requires(const A& a, const B& b, scalar_of<rga_type_t<A>> t) {
            blend(detail::to_named(a), detail::to_named(b), t);
          }
// blend(Q₁, Q₂, t) with a user type on either side.
[[nodiscard]] constexpr auto blend(const A& a, const B& b, scalar_of<rga_type_t<A>> t) {
  return detail::back_as_narrowed<A, B>(blend(detail::to_named(a), detail::to_named(b), t));
}

// inverse: generic over values (rigid3/transform.hpp); for a user type the result comes back in it.
template <value X>
  requires user_value<X>
[[nodiscard]] constexpr auto inverse(const X& x) {
  return detail::back_as<X>(inverse(to_rga(x)));
}
// X⁻¹ of a converted type (precondition: inverse_needs_nonzero_weight).
template <converted_type X>
[[nodiscard]] constexpr auto inverse(const X& x) {
  return detail::back_as<X>(inverse(to_rga(x)));
}

// Every generic operation of core/ and ops/ (defined on all values, so already taking named user
// types) for converted types.
#define RGA_DETAIL_LIFT_CONVERTED_UNARY(name)                                         \
  template <converted_type U>                                                         \
    requires requires(const U& u) { name(to_rga(u)); }                                \
  [[nodiscard]] constexpr auto name(const U& u) {                                     \
    return detail::back_as<U>(name(to_rga(u)));                                       \
  }
#define RGA_DETAIL_LIFT_CONVERTED_BINARY(name)                                        \
  template <class A, class B>                                                         \
    requires(converted_type<A> || converted_type<B>) &&                               \
            requires(const A& a, const B& b) { name(to_rga(a), to_rga(b)); }          \
  [[nodiscard]] constexpr auto name(const A& a, const B& b) {                         \
    return detail::back_as<A, B>(name(to_rga(a), to_rga(b)));                         \
  }

RGA_DETAIL_LIFT_CONVERTED_BINARY(wedge)
RGA_DETAIL_LIFT_CONVERTED_BINARY(antiwedge)
RGA_DETAIL_LIFT_CONVERTED_BINARY(geometric_product)
RGA_DETAIL_LIFT_CONVERTED_BINARY(geometric_antiproduct)
RGA_DETAIL_LIFT_CONVERTED_BINARY(dot)
RGA_DETAIL_LIFT_CONVERTED_BINARY(antidot)
RGA_DETAIL_LIFT_CONVERTED_BINARY(bulk_contraction)
RGA_DETAIL_LIFT_CONVERTED_BINARY(weight_contraction)
RGA_DETAIL_LIFT_CONVERTED_BINARY(bulk_expansion)
RGA_DETAIL_LIFT_CONVERTED_BINARY(weight_expansion)
RGA_DETAIL_LIFT_CONVERTED_BINARY(project)
RGA_DETAIL_LIFT_CONVERTED_BINARY(antiproject)
RGA_DETAIL_LIFT_CONVERTED_BINARY(central_project)
RGA_DETAIL_LIFT_CONVERTED_BINARY(central_antiproject)
RGA_DETAIL_LIFT_CONVERTED_BINARY(distance)
RGA_DETAIL_LIFT_CONVERTED_BINARY(angle)
RGA_DETAIL_LIFT_CONVERTED_BINARY(sandwich)
RGA_DETAIL_LIFT_CONVERTED_UNARY(right_complement)
RGA_DETAIL_LIFT_CONVERTED_UNARY(left_complement)
RGA_DETAIL_LIFT_CONVERTED_UNARY(reverse)
RGA_DETAIL_LIFT_CONVERTED_UNARY(antireverse)
RGA_DETAIL_LIFT_CONVERTED_UNARY(bulk)
RGA_DETAIL_LIFT_CONVERTED_UNARY(weight)
RGA_DETAIL_LIFT_CONVERTED_UNARY(bulk_dual)
RGA_DETAIL_LIFT_CONVERTED_UNARY(weight_dual)
RGA_DETAIL_LIFT_CONVERTED_UNARY(left_bulk_dual)
RGA_DETAIL_LIFT_CONVERTED_UNARY(left_weight_dual)
RGA_DETAIL_LIFT_CONVERTED_UNARY(attitude)
RGA_DETAIL_LIFT_CONVERTED_UNARY(bulk_norm)
RGA_DETAIL_LIFT_CONVERTED_UNARY(weight_norm)
RGA_DETAIL_LIFT_CONVERTED_UNARY(geometric_norm)
RGA_DETAIL_LIFT_CONVERTED_UNARY(unitize)
RGA_DETAIL_LIFT_CONVERTED_UNARY(euclidean)
RGA_DETAIL_LIFT_CONVERTED_UNARY(support)
RGA_DETAIL_LIFT_CONVERTED_UNARY(antisupport)
RGA_DETAIL_LIFT_CONVERTED_UNARY(to_dense)

#undef RGA_DETAIL_LIFT_UNARY
#undef RGA_DETAIL_LIFT_CONVERTED_UNARY
#undef RGA_DETAIL_LIFT_CONVERTED_BINARY

RGA_END_NAMESPACE

// At global namespace scope: an existing struct of Euclidean coordinates as a point of weight 1
// (w = 1 on the projective blade, implied). Writing a result back gives the Euclidean point
// (x / w, ...; precondition w ≠ 0). Members may be nested, as in RGA_ADAPT.
#define RGA_ADAPT_POINT(Type, Alg, first, ...) \
  RGA_DETAIL_ADAPT_DESCRIPTION(point_description, Type, Alg, , first, __VA_ARGS__)
