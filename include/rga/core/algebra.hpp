// The algebra descriptor: a diagonal metric and a named basis order.
//
// Every sign in rga comes from here: a basis blade is named by an ordered list of vector
// indices ("e41" = e4 ^ e1), and its sign relative to the ascending ("canonical") product of the
// same vectors is the parity of that list. Nothing below is a typed-in table.
#pragma once

#include "bits.hpp"
#include "config.hpp"
#include "name.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <concepts>

RGA_BEGIN_NAMESPACE

// A shape: bit k set when the value stores the coefficient of basis blade k (basis order).
// With n <= 6 there are at most 64 blades, so a shape is one 64-bit template argument.
using shape_t = std::uint64_t;

namespace detail {

inline constexpr std::size_t max_name = 8;

// One named basis blade.
struct blade_info {
  std::uint32_t mask = 0;          // bit i: the blade contains basis vector e_(i+1)
  int sign = 1;                    // named blade = sign * canonical (ascending) blade
  std::array<char, max_name> name{};  // "1", "e41", ... (NUL-terminated)

  [[nodiscard]] constexpr name_view view() const {
    std::size_t n = 0;
    while (n < max_name && name[n] != '\0') ++n;
    return {name.data(), n};
  }
};

// Thrown (and so a compile error) when a name list is not a valid basis.
inline void invalid_basis_name() {}

[[nodiscard]] constexpr int grade_of(std::uint32_t mask) { return detail::popcount(mask); }

// Parses "1" or "e<digits>" into blade b of an n-dimensional algebra (written in place, through
// pointers: in the compilers' constant evaluators each member call, std::array subscript and
// aggregate copy is a step of its own, and every TU builds its algebra's basis).
constexpr void parse_blade(name_view name, std::size_t n, blade_info& b) {
  const char* const s = name.data();
  const std::size_t size = name.size();
  if (size >= max_name) invalid_basis_name();
  char* const spelled = b.name.data();
  for (std::size_t i = 0; i < size; ++i) spelled[i] = s[i];
  if (size == 1 && s[0] == '1') return;
  if (size < 2 || s[0] != 'e') invalid_basis_name();
  std::uint32_t mask = 0;
  int inversions = 0;
  for (std::size_t i = 1; i < size; ++i) {
    const int v = s[i] - '1';
    if (v < 0 || v >= static_cast<int>(n)) invalid_basis_name();
    if (mask & (1u << v)) invalid_basis_name();  // repeated vector
    inversions += detail::popcount(mask >> v);  // the vectors named before it with a larger index
    mask |= 1u << v;
  }
  b.mask = mask;
  b.sign = (inversions % 2) ? -1 : 1;
}

template <std::size_t N>
struct basis_table {
  static constexpr std::size_t size = std::size_t{1} << N;
  std::array<blade_info, size> blades{};
  std::array<std::uint8_t, size> index_of_mask{};  // canonical mask -> basis index
};

template <std::size_t N>
[[nodiscard]] constexpr basis_table<N> make_basis(const std::array<name_view, (std::size_t{1} << N)>& names) {
  constexpr std::size_t size = basis_table<N>::size;
  basis_table<N> t;
  blade_info* const blades = t.blades.data();
  std::uint8_t* const index = t.index_of_mask.data();
  const name_view* const in = names.data();
  bool seen[size] = {};
  for (std::size_t i = 0; i < size; ++i) {
    parse_blade(in[i], N, blades[i]);
    const std::uint32_t m = blades[i].mask;
    if (seen[m]) invalid_basis_name();  // two names for one blade
    seen[m] = true;
    index[m] = static_cast<std::uint8_t>(i);
  }
  return t;
}

// Default order: by grade, then lexicographic in ascending vector indices ("e12" before "e13").
template <std::size_t N>
[[nodiscard]] constexpr basis_table<N> default_basis() {
  basis_table<N> t;
  std::size_t k = 0;
  for (int g = 0; g <= static_cast<int>(N); ++g) {
    // masks of grade g in lexicographic order of their ascending index lists
    std::array<std::uint32_t, basis_table<N>::size> ms{};
    std::size_t m = 0;
    for (std::uint32_t mask = 0; mask < basis_table<N>::size; ++mask)
      if (grade_of(mask) == g) ms[m++] = mask;
    // lexicographic = compare lowest differing index: a selection sort by that order
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = i + 1; j < m; ++j) {
        const std::uint32_t d = ms[i] ^ ms[j];
        const std::uint32_t low = d & (~d + 1);  // lowest differing vector
        if (ms[j] & low) {  // ms[j] has the smaller index first
          const auto tmp = ms[i];
          ms[i] = ms[j];
          ms[j] = tmp;
        }
      }
    for (std::size_t i = 0; i < m; ++i) {
      blade_info b;
      b.mask = ms[i];
      if (ms[i] == 0) {
        b.name[0] = '1';
      } else {
        std::size_t p = 0;
        b.name[p++] = 'e';
        for (std::size_t v = 0; v < N; ++v)
          if (ms[i] & (1u << v)) b.name[p++] = static_cast<char>('1' + v);
      }
      t.blades[k] = b;
      t.index_of_mask[b.mask] = static_cast<std::uint8_t>(k);
      ++k;
    }
  }
  return t;
}

}  // namespace detail

// An algebra is a type with: dim, metric (diagonal entries), basis (named blades in storage order).
template <class A>
concept algebra_descriptor = requires {
  { A::dim } -> std::convertible_to<std::size_t>;
  A::metric;
  A::basis;
} && (A::dim >= 2) && (A::dim <= 6);

// rga::algebra<g1, ..., gn>: the diagonal metric diag(g1..gn) with the default basis order.
template <int... G>
struct algebra {
  static_assert(sizeof...(G) >= 2 && sizeof...(G) <= 6, "rga::algebra supports 2 to 6 dimensions");
  static constexpr std::size_t dim = sizeof...(G);
  static constexpr std::array<int, dim> metric{G...};
  static constexpr detail::basis_table<dim> basis = detail::default_basis<dim>();
};

template <algebra_descriptor A>
inline constexpr std::size_t blade_count = std::size_t{1} << A::dim;

// The shape holding every blade of A.
template <algebra_descriptor A>
inline constexpr shape_t full_shape = blade_count<A> == 64 ? ~shape_t{0} : (shape_t{1} << blade_count<A>) - 1;

// The basis index of the blade with the given name, or -1. The name is parsed into its set of
// vectors and looked up by mask (one comparison of names, not one per basis blade: named types
// look up every member this way at compile time).
template <algebra_descriptor A>
[[nodiscard]] constexpr int blade_index(name_view name) {
  const char* const s = name.data();  // plain reads, as in parse_blade
  const std::size_t n = name.size();
  std::uint32_t mask = 0;
  if (n != 1 || s[0] != '1') {
    if (n < 2 || s[0] != 'e') return -1;
    for (std::size_t i = 1; i < n; ++i) {
      const int v = s[i] - '1';
      if (v < 0 || v >= static_cast<int>(A::dim) || (mask >> v) & 1u) return -1;
      mask |= 1u << v;
    }
  }
  const std::size_t i = A::basis.index_of_mask[mask];
  const char* const spelled = A::basis.blades[i].name.data();
  if (n >= detail::max_name || spelled[n] != '\0') return -1;
  for (std::size_t k = 0; k < n; ++k)
    if (spelled[k] != s[k]) return -1;
  return static_cast<int>(i);
}

// The name of A's basis blade `index` ("1", "e1", "e41", ..., in A's spelling).
template <algebra_descriptor A>
[[nodiscard]] constexpr name_view blade_name(std::size_t index) {
  return A::basis.blades[index].view();
}

// The grade of A's basis blade `index` (the number of its vectors).
template <algebra_descriptor A>
[[nodiscard]] constexpr int grade(std::size_t index) {
  return detail::grade_of(A::basis.blades[index].mask);
}

// Index of the antiscalar (all vectors) and of the scalar.
template <algebra_descriptor A>
inline constexpr std::size_t antiscalar_index = A::basis.index_of_mask[blade_count<A> - 1];
template <algebra_descriptor A>
inline constexpr std::size_t scalar_index = A::basis.index_of_mask[0];

RGA_END_NAMESPACE
