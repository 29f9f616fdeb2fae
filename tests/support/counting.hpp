// A counting scalar for operation-count tests: wraps a double and counts, in static counters,
// every multiply, add (binary + and binary -), negation and division done on it.
//
//   rga_test::count_scope scope;        // resets the counters; scope.counts() reads them
//   auto l = rga::wedge(p, q);          // p, q hold rga_test::counted
//   CHECK(scope.counts() == rga_test::op_counts{12, 6, 0, 0});
//
// Operations in constant evaluation are not counted (static counters cannot change there), so
// constexpr code stays usable with this type.
#pragma once

#include <ostream>
#include <type_traits>

namespace rga_test {

struct op_counts {
  long multiplies = 0;
  long adds = 0;  // binary + and binary -
  long negations = 0;
  long divisions = 0;

  friend constexpr bool operator==(const op_counts&, const op_counts&) = default;
  friend std::ostream& operator<<(std::ostream& os, const op_counts& c) {
    return os << "{multiplies " << c.multiplies << ", adds " << c.adds << ", negations " << c.negations
              << ", divisions " << c.divisions << "}";
  }
};

struct counted {
  double value = 0.0;

  static inline op_counts counts{};
  static void reset() { counts = {}; }

  constexpr counted() = default;
  constexpr counted(int v) : value(v) {}     // NOLINT: implicit on purpose, like a number
  constexpr counted(double v) : value(v) {}  // NOLINT

  friend constexpr counted operator*(const counted& a, const counted& b) {
    if (!std::is_constant_evaluated()) ++counts.multiplies;
    return counted(a.value * b.value);
  }
  friend constexpr counted operator+(const counted& a, const counted& b) {
    if (!std::is_constant_evaluated()) ++counts.adds;
    return counted(a.value + b.value);
  }
  friend constexpr counted operator-(const counted& a, const counted& b) {
    if (!std::is_constant_evaluated()) ++counts.adds;
    return counted(a.value - b.value);
  }
  friend constexpr counted operator-(const counted& a) {
    if (!std::is_constant_evaluated()) ++counts.negations;
    return counted(-a.value);
  }
  friend constexpr counted operator/(const counted& a, const counted& b) {
    if (!std::is_constant_evaluated()) ++counts.divisions;
    return counted(a.value / b.value);
  }
  // Comparisons are not arithmetic: not counted.
  friend constexpr bool operator==(const counted& a, const counted& b) { return a.value == b.value; }

  friend std::ostream& operator<<(std::ostream& os, const counted& c) { return os << c.value; }
};

// Resets the counters on construction and on reset(); counts() is what happened since.
class count_scope {
 public:
  count_scope() { counted::reset(); }
  ~count_scope() { counted::reset(); }
  count_scope(const count_scope&) = delete;
  count_scope& operator=(const count_scope&) = delete;

  void reset() { counted::reset(); }
  op_counts counts() const { return counted::counts; }
};

// The operations f() performs on the counting scalar (its result is computed, then dropped).
template <class F>
op_counts count_of(F f) {
  count_scope scope;
  const auto r = f();
  static_cast<void>(r);
  return scope.counts();
}

}  // namespace rga_test
