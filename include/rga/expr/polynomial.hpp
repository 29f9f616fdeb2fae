// The tracing arithmetic of rga::fuse: polynomials with integer coefficients over numbered
// variables, for constant evaluation.
//
// A monomial is one 64-bit key: its variables (ids 1 … 255, repeated for powers) sorted
// ascending from the most significant byte down, unused low bytes zero. So the degree is the
// number of non-zero bytes (at most max_degree = 8), the product of two monomials is a merge of
// two sorted byte lists, a prefix of the variable list is the key with its low bytes masked, and
// comparing keys as integers orders monomials lexicographically.
//
// A poly_set holds one polynomial per basis blade as one flat list of terms grouped by blade.
// Like terms are combined by a term_accumulator: an open-addressing hash table keyed by
// (blade, monomial), sized from the number of raw terms it will receive, so combining costs a
// few steps per raw term (no sorting of raw terms).
//
// Coefficients are integers: the Cayley tables have integer entries, and every scalar of a fused
// body (a factor 0.5, a divisor's reciprocal) is a variable, not a coefficient.
//
// Everything here is written for the constant evaluator's step counters (clang stops at
// 1,048,576 steps per evaluation): the storage is a value-initialized new[] (std::vector costs
// clang 20 to 40 steps per element filled or appended), and hot loops index raw pointers.
#pragma once

#include "../core/config.hpp"

#include <cstddef>
#include <cstdint>

#include "../core/bits.hpp"

RGA_BEGIN_NAMESPACE namespace detail {

inline constexpr std::size_t max_degree = 8;
inline constexpr std::size_t max_variables = 255;

using monomial = std::uint64_t;

[[nodiscard]] constexpr std::size_t degree_of(monomial m) {
  return m == 0 ? 0 : 8 - static_cast<std::size_t>(detail::countr_zero(m)) / 8;
}
[[nodiscard]] constexpr monomial variable_monomial(std::size_t v) { return static_cast<monomial>(v) << 56; }
// The i-th smallest variable of m (i < degree_of(m)).
[[nodiscard]] constexpr std::uint8_t variable_at(monomial m, std::size_t i) { return static_cast<std::uint8_t>(m >> (56 - 8 * i)); }
// The first n variables of m.
[[nodiscard]] constexpr monomial monomial_prefix(monomial m, std::size_t n) { return n == 0 ? 0 : m & (~monomial{0} << (64 - 8 * n)); }
// m without its i-th variable.
[[nodiscard]] constexpr monomial remove_variable(monomial m, std::size_t i) {
  const monomial below = i + 1 < 8 ? m << (8 * (i + 1)) : 0;
  return monomial_prefix(m, i) | (below >> (8 * i));
}
// The product of two monomials whose degrees sum to at most max_degree: y's variables inserted
// one by one into x's sorted list, each insertion starting where the previous one ended.
[[nodiscard]] constexpr monomial multiply(monomial x, monomial y) {
  std::size_t k = 0;              // variables of x before the insertion point
  std::size_t d = degree_of(x);   // the degree of x so far
  for (; y != 0; y <<= 8) {
    const monomial v = y >> 56;
    while (k < d && ((x >> (56 - 8 * k)) & 0xFF) <= v) ++k;
    const monomial head = monomial_prefix(x, k);
    x = head | (v << (56 - 8 * k)) | ((x ^ head) >> 8);
    ++k;
    ++d;
  }
  return x;
}

struct uninitialized_t {};
inline constexpr uninitialized_t uninitialized{};

// An owning array of n value-initialized elements (or, with `uninitialized`, default-initialized
// ones that are written before they are read: the constant evaluator zeroes element by element),
// move-only.
template <class T>
class buffer {
 public:
  constexpr buffer() = default;
  constexpr explicit buffer(std::size_t n) : data_(n == 0 ? nullptr : new T[n]{}), size_(n) {}
  constexpr buffer(std::size_t n, uninitialized_t) : data_(n == 0 ? nullptr : new T[n]), size_(n) {}
  constexpr buffer(buffer&& o) noexcept : data_(o.data_), size_(o.size_) {
    o.data_ = nullptr;
    o.size_ = 0;
  }
  constexpr buffer& operator=(buffer&& o) noexcept {
    if (this != &o) {
      delete[] data_;
      data_ = o.data_;
      size_ = o.size_;
      o.data_ = nullptr;
      o.size_ = 0;
    }
    return *this;
  }
  buffer(const buffer&) = delete;
  buffer& operator=(const buffer&) = delete;
  constexpr ~buffer() { delete[] data_; }

  [[nodiscard]] constexpr T* data() { return data_; }
  [[nodiscard]] constexpr const T* data() const { return data_; }
  [[nodiscard]] constexpr std::size_t size() const { return size_; }
  [[nodiscard]] constexpr T& operator[](std::size_t i) { return data_[i]; }
  [[nodiscard]] constexpr const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

struct poly_term {
  monomial key = 0;
  long long coef = 0;
};

// One polynomial per blade: the terms of blade b are terms[begin[b]] … terms[begin[b + 1] - 1].
struct poly_set {
  buffer<poly_term> terms;
  buffer<std::uint32_t> begin;  // blade count + 1 entries

  [[nodiscard]] constexpr std::size_t count(std::size_t b) const { return begin[b + 1] - begin[b]; }
  [[nodiscard]] constexpr std::size_t blades() const { return begin.size() - 1; }
};

[[nodiscard]] constexpr poly_set empty_poly_set(std::size_t blades) { return {buffer<poly_term>(), buffer<std::uint32_t>(blades + 1)}; }

// Sums terms into (blade, monomial) cells; finish() drops zero sums and groups the rest by blade,
// in the order in which each (blade, monomial) first arrived.
class term_accumulator {
 public:
  constexpr explicit term_accumulator(std::size_t expected) : order_(expected, uninitialized) {
    std::size_t size = 16;
    while (size < expected + expected / 2) size *= 2;  // load at most 2/3
    shift_ = 64 - detail::countr_zero(size);
    mask_ = size - 1;
    table_ = buffer<entry>(size);
  }

  constexpr void add(std::size_t blade, monomial key, long long coef) {
    const auto tag = static_cast<std::uint32_t>(blade + 1);
    entry* const t = table_.data();
    auto h = static_cast<std::size_t>(((key ^ tag) * 0x9E3779B97F4A7C15ULL) >> shift_);
    while (t[h].tag != 0 && (t[h].key != key || t[h].tag != tag)) h = (h + 1) & mask_;
    if (t[h].tag == 0) {
      t[h] = {key, coef, tag};
      order_.data()[used_++] = static_cast<std::uint32_t>(h);
    } else {
      t[h].coef += coef;
    }
  }

  [[nodiscard]] constexpr poly_set finish(std::size_t blades) const {
    poly_set p = empty_poly_set(blades);
    const entry* const t = table_.data();
    const std::uint32_t* const order = order_.data();
    std::uint32_t* const begin = p.begin.data();
    for (std::size_t i = 0; i < used_; ++i)
      if (t[order[i]].coef != 0) ++begin[t[order[i]].tag];
    for (std::size_t b = 0; b < blades; ++b) begin[b + 1] += begin[b];
    p.terms = buffer<poly_term>(begin[blades], uninitialized);
    poly_term* const terms = p.terms.data();
    buffer<std::uint32_t> next(blades, uninitialized);
    std::uint32_t* const at = next.data();
    for (std::size_t b = 0; b < blades; ++b) at[b] = begin[b];
    for (std::size_t i = 0; i < used_; ++i)
      if (const entry& e = t[order[i]]; e.coef != 0) terms[at[e.tag - 1]++] = {e.key, e.coef};
    return p;
  }

 private:
  struct entry {
    monomial key = 0;
    long long coef = 0;
    std::uint32_t tag = 0;  // blade + 1; 0: empty
  };
  buffer<entry> table_;
  buffer<std::uint32_t> order_;  // the occupied entries, in order of arrival
  std::size_t used_ = 0, mask_ = 15;
  int shift_ = 60;
};

// Sorts each blade's terms by monomial, a canonical order for the emitted kernel (a bottom-up
// merge sort on raw pointers: std::sort costs several times the constexpr steps).
constexpr void sort_terms(poly_set& p) {
  buffer<poly_term> scratch(p.terms.size(), uninitialized);
  poly_term* const home = p.terms.data();
  const std::uint32_t* const begin = p.begin.data();
  for (std::size_t b = 0; b < p.blades(); ++b) {
    const std::size_t lo = begin[b], hi = begin[b + 1];
    poly_term* src = home;
    poly_term* dst = scratch.data();
    for (std::size_t width = 1; width < hi - lo; width *= 2) {
      for (std::size_t left = lo; left < hi; left += 2 * width) {
        const std::size_t mid = left + width < hi ? left + width : hi;
        const std::size_t right = mid + width < hi ? mid + width : hi;
        std::size_t i = left, j = mid, k = left;
        while (i < mid && j < right) dst[k++] = src[j].key < src[i].key ? src[j++] : src[i++];
        while (i < mid) dst[k++] = src[i++];
        while (j < right) dst[k++] = src[j++];
      }
      poly_term* const swap = src;
      src = dst;
      dst = swap;
    }
    if (src != home)
      for (std::size_t i = lo; i < hi; ++i) home[i] = src[i];
  }
}

}  // namespace detail
RGA_END_NAMESPACE
