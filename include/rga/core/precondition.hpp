// Precondition checks. In a constant expression a violated precondition calls a non-constexpr
// function whose name states it, so the static_assert or constexpr variable fails to compile
// with that name in the message. At run time: an exception of type rga::precondition_error when
// RGA_THROW_ON_PRECONDITION is defined (the tests do), else assert() in debug builds; in release
// builds the operation goes on and its documented result is NaN-valued (never a silent finite value).
#pragma once

#include "config.hpp"

#include <cassert>
#include <new>  // std::exception, the base of std::bad_alloc (<exception> adds exception_ptr and typeinfo)

RGA_BEGIN_NAMESPACE

// A std::exception carrying the precondition's message (a string literal of static storage).
// Not a std::domain_error: <stdexcept> brings <string>, a quarter of the umbrella header's
// compile time (bench/compile_time), into every translation unit.
struct precondition_error : std::exception {
  // Keeps the pointer `what` (a string literal: nothing is copied).
  explicit precondition_error(const char* what) noexcept : what_(what) {}
  // The broken precondition's message (its Reason::what).
  const char* what() const noexcept override { return what_; }

 private:
  const char* what_;
};

namespace detail {
// Not constexpr on purpose: reaching it during constant evaluation is the compile error, and the
// diagnostic names Reason (e.g. rga::precondition::unitize_needs_nonzero_weight).
template <class Reason>
void precondition_violated() {
#ifdef RGA_THROW_ON_PRECONDITION
  throw precondition_error(Reason::what);
#else
  assert(false && "rga precondition violated (see Reason::what)");
#endif
}
}  // namespace detail

// The preconditions, one type each, so the compile error names the broken one.
namespace precondition {
struct unitize_needs_nonzero_weight {
  static constexpr const char* what = "rga::unitize: the value has zero weight (a point at infinity or the horizon)";
};
}  // namespace precondition

// Checks a precondition: false is a compile error in constant evaluation (naming Reason), else
// throws precondition_error (RGA_THROW_ON_PRECONDITION) or asserts.
template <class Reason>
constexpr void expects(bool condition) {
  if (!condition) detail::precondition_violated<Reason>();
}

RGA_END_NAMESPACE
