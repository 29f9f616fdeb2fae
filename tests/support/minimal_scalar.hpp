// A scalar with only what rga documents as required of any scalar: construction from int,
// + - (binary and unary) * / == <, all constexpr. No sqrt, no sin, no >, no conversion out, no
// printing: a function that takes a root must then work through rga's own constexpr fallbacks
// (core/math.hpp), in constant evaluation and at run time alike. It wraps a double so that its
// results can be compared with double's.
#pragma once

namespace rga_test {

class minimal_scalar {
 public:
  constexpr minimal_scalar() = default;
  constexpr minimal_scalar(int v) : v_(v) {}  // NOLINT: implicit, as a number type
  static constexpr minimal_scalar of(double v) {
    minimal_scalar r;
    r.v_ = v;
    return r;
  }
  constexpr double get() const { return v_; }  // for the tests only: rga never calls it

  friend constexpr minimal_scalar operator+(minimal_scalar a, minimal_scalar b) { return of(a.v_ + b.v_); }
  friend constexpr minimal_scalar operator-(minimal_scalar a, minimal_scalar b) { return of(a.v_ - b.v_); }
  friend constexpr minimal_scalar operator-(minimal_scalar a) { return of(-a.v_); }
  friend constexpr minimal_scalar operator*(minimal_scalar a, minimal_scalar b) { return of(a.v_ * b.v_); }
  friend constexpr minimal_scalar operator/(minimal_scalar a, minimal_scalar b) { return of(a.v_ / b.v_); }
  friend constexpr bool operator==(minimal_scalar a, minimal_scalar b) { return a.v_ == b.v_; }
  friend constexpr bool operator<(minimal_scalar a, minimal_scalar b) { return a.v_ < b.v_; }

 private:
  double v_ = 0;
};

}  // namespace rga_test
