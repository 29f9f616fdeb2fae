// Printing in Lengyel's notation with a space between a coefficient and its blade:
// 3 e41 + 4 e42 - 12 e23, 2.5 e1 (never 2.5e1, which reads as 25), e1234 for a unit antiscalar,
// 1e-07 e41 for an exponent, nan e1 and inf e4 for non-finite coefficients, 0 for zero.
//
// The operators are templates on the stream's traits, so this header needs only the stream
// declarations (<iosfwd>): the stream classes are complete wherever a stream is printed to (the
// caller has included <ostream>, <iostream> or <sstream>), and a translation unit that never
// prints does not pay for <ostream> and <sstream>. std::basic_string is declared by <iosfwd> and
// complete wherever a stream is (the stream headers include <string>), so <string> is not here.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string_view>
#include <utility>

#include "../core/multivector.hpp"
#include "../expr/expression.hpp"

RGA_BEGIN_NAMESPACE

namespace detail {
// Keeps what a stream writes into it: the formatted text of one coefficient.
template <class Traits>
struct captured_text : std::basic_streambuf<char, Traits> {
  std::basic_string<char, Traits> text;

 protected:
  typename Traits::int_type overflow(typename Traits::int_type c) override {
    if (!Traits::eq_int_type(c, Traits::eof())) text.push_back(Traits::to_char_type(c));
    return Traits::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    text.append(s, static_cast<std::size_t>(n));
    return n;
  }
};

// Whether a coefficient's text needs parentheses to stay one term: a space, or a sign that is
// not an exponent's (a custom scalar printing "a + b", a locale's digit grouping). A number alone,
// exponent and "inf" / "nan" included, never does: the space before the blade ends it.
[[nodiscard]] constexpr bool needs_parentheses(std::string_view n) {
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n[i] == ' ') return true;
    const bool exponent_sign = i > 0 && (n[i - 1] == 'e' || n[i - 1] == 'E' || n[i - 1] == 'p' || n[i - 1] == 'P');
    if ((n[i] == '+' || n[i] == '-') && i > 0 && !exponent_sign) return true;  // p: std::hexfloat
  }
  return false;
}

template <class Traits, class T>
void print_term(std::basic_ostream<char, Traits>& os, const T& c, std::string_view blade, bool first) {
  // The number is formatted as os would format it (flags, precision, locale), on its own.
  captured_text<Traits> buffer;
  std::basic_ostream<char, Traits> num(&buffer);
  num.copyfmt(os);
  // The signs are the terms' own (" - ", " + "): showpos would add a second one, and a field
  // width would pad single coefficients (operator<< ignores width, see below).
  num.unsetf(decltype(num)::showpos);  // (dependent: <ios> is complete where a stream is printed to)
  num.width(0);
  bool negative = c < T(0);
  num << (negative ? T(-c) : c);
  // Read in place (a view): a moved or erased std::string here trips g++ 12's false
  // -Wmaybe-uninitialized at -O3.
  std::basic_string_view<char, Traits> n(buffer.text.data(), buffer.text.size());
  // A NaN with its sign bit set formats as "-nan": the sign goes where the other signs go.
  if (!negative && !n.empty() && n.front() == '-') {
    negative = true;
    n.remove_prefix(1);
  }
  const bool parenthesized = needs_parentheses(std::string_view(n.data(), n.size()));
  if (first)
    os << (negative ? "-" : "");
  else
    os << (negative ? " - " : " + ");
  const auto number = [&] {
    if (parenthesized) os << '(';
    os << n;
    if (parenthesized) os << ')';
  };
  // A space between the coefficient and its blade, so that 2.5 e1 never reads as 25: an
  // exponent stays inside its number (1e-07 e41), and a unit coefficient is the blade alone.
  if (blade == "1") {
    number();
  } else if (!parenthesized && n.size() == 1 && n.front() == '1') {
    os << blade;
  } else {
    number();
    os << ' ' << blade;
  }
}
}  // namespace detail

// Components with zero coefficients are skipped, in basis order. The stream's number format
// (precision, fixed, scientific, locale) applies to each coefficient; showpos and the field width
// do not (a value is several numbers: the width is reset, as after any output).
template <class Traits, value X>
std::basic_ostream<char, Traits>& operator<<(std::basic_ostream<char, Traits>& os, const X& x) {
  using Alg = algebra_of<X>;
  using T = scalar_of<X>;
  os.width(0);
  const auto d = to_dense(x);
  bool first = true;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] == T(0)) continue;
    detail::print_term(os, d[i], blade_name<Alg>(i), first);
    first = false;
  }
  if (first) os << '0';
  return os;
}

// A name (blade_name, a named type's member or blade) prints as its characters, as a
// std::string_view would (the field width applies).
template <class Traits>
std::basic_ostream<char, Traits>& operator<<(std::basic_ostream<char, Traits>& os, name_view n) {
  return os << std::basic_string_view<char, Traits>(n.data(), n.size());
}

// An expression prints as the value it evaluates to.
template <class Traits, expression E>
std::basic_ostream<char, Traits>& operator<<(std::basic_ostream<char, Traits>& os, const E& e) {
  return os << eval(e);
}

RGA_END_NAMESPACE
