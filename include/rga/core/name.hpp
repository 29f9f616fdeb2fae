// rga::name_view: a name in rga's tables (a basis blade's "e41", a named type's member "vx"),
// a pointer to its characters and their count. Not std::string_view: <string_view> is a tenth
// of what the small TU of docs/compile_time.md costs to compile, and every TU reads the basis
// names. It converts to and from std::string_view wherever the program has included
// <string_view> (a constrained conversion, so this header does not need it), and compares with
// string literals and string_views.
#pragma once

#include "config.hpp"

#include <concepts>
#include <cstddef>

RGA_BEGIN_NAMESPACE

namespace detail {
// A std::basic_string_view of char (or a type with its interface): the one kind of type a
// name_view converts to and from.
template <class V>
concept char_string_view = requires(V v, const V cv, const char* p, std::size_t n) {
  typename V::traits_type;
  v.remove_prefix(n);
  { cv.data() } -> std::same_as<const char*>;
  { cv.size() } -> std::same_as<std::size_t>;
  V(p, n);
};
}  // namespace detail

// A view of a name's characters (not NUL-terminated in general): constexpr, compared by its
// characters with another name_view, a string literal or a std::string_view.
class name_view {
 public:
  constexpr name_view() noexcept = default;
  // The characters of a string literal (N - 1 of them: the terminating NUL left out).
  template <std::size_t N>
  constexpr name_view(const char (&literal)[N]) noexcept : data_(literal), size_(N - 1) {}
  // The `size` characters at `data`.
  constexpr name_view(const char* data, std::size_t size) noexcept : data_(data), size_(size) {}
  // The characters a std::string_view shows.
  template <detail::char_string_view View>
  constexpr name_view(View v) noexcept : data_(v.data()), size_(v.size()) {}

  // The first character.
  [[nodiscard]] constexpr const char* data() const noexcept { return data_; }
  // The number of characters.
  [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
  // Whether there are no characters.
  [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
  // Character i (precondition: i < size()).
  [[nodiscard]] constexpr char operator[](std::size_t i) const noexcept { return data_[i]; }
  // The characters, for a range-for.
  [[nodiscard]] constexpr const char* begin() const noexcept { return data_; }
  [[nodiscard]] constexpr const char* end() const noexcept { return data_ + size_; }

  // The same characters as a std::string_view (where the program has included <string_view>).
  template <detail::char_string_view View>
  constexpr operator View() const noexcept {
    return View(data_, size_);
  }

  // Equal when the characters are.
  friend constexpr bool operator==(name_view a, name_view b) noexcept {
    if (a.size_ != b.size_) return false;
    for (std::size_t i = 0; i < a.size_; ++i)
      if (a.data_[i] != b.data_[i]) return false;
    return true;
  }
  // Against a std::string_view (exact on both sides, so neither conversion makes it ambiguous).
  template <detail::char_string_view View>
  friend constexpr bool operator==(name_view a, const View& b) noexcept {
    return a == name_view(b.data(), b.size());
  }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

RGA_END_NAMESPACE
