// rga::shadow<T, H>: a scalar that runs a float program and, alongside it, the same program in a
// reference type H (default: 50-digit cpp_bin_float), so that the float result's error can be read
// off afterwards (docs/verification.md). Optional: <rga/rga.hpp> does not include this header.
//
// The working value w is computed exactly as plain T computes it: every operation applies T's
// operation to the working values (and std::sqrt, std::sin, ... of T), so w is, bit for bit, the
// value the same code gives with T (compiled without fma contraction: -ffp-contract=off, see
// docs/verification.md, "Bit for bit"). The reference r is the same operation on the reference values
// in H (H's own sqrt, sin, ... found by ADL). Comparisons look at w only: the branches taken are
// the float program's (what is being verified), and the reference follows them. A comparison
// whose outcome differs in the reference is counted (shadow_log::branch_divergences()): there the
// reference is the float program's path computed in H, not necessarily H's own best answer.
//
// constexpr: construction, arithmetic, comparisons and conversions are constexpr, usable in
// constant expressions when H is a literal type (shadow<float, double>, shadow<float, long
// double>); cpp_bin_float_50 is not one (Boost 1.81), so the default shadow<T> is a run-time tool.
// The math functions (sqrt, sin, ...) are not constexpr. In constant evaluation rga itself takes
// its constexpr fallbacks (core/math.hpp) for a shadow as for any class scalar.
#pragma once

#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include "core/multivector.hpp"
#include "core/split_scalar.hpp"

RGA_BEGIN_NAMESPACE

template <class T, class H = boost::multiprecision::cpp_bin_float_50>
class shadow;

namespace detail {
// Counts comparisons whose outcome on the references differs from that on the working values.
inline std::atomic<long long>& shadow_branch_counter() {
  static std::atomic<long long> n{0};
  return n;
}
// Whether From converts to To without narrowing (float -> double: yes; double -> float: no).
template <class From, class To>
concept shadow_widens = std::is_convertible_v<From, To> && requires(From f) { To{f}; };
}  // namespace detail

template <class T, class H>
class shadow {
  static_assert(std::is_floating_point_v<T>, "rga::shadow<T, H>: T must be float, double or long double");
  static_assert(std::numeric_limits<H>::is_specialized && std::numeric_limits<H>::digits >= std::numeric_limits<T>::digits,
                "rga::shadow<T, H>: H must be a floating type at least as precise as T");

 public:
  using working_type = T;
  using reference_type = H;

  // Zero, as T{} is.
  constexpr shadow() : w_(0), r_(0) {}
  // From a number of the program (T, int, a double literal): w = T(a) rounded as T(a) rounds,
  // r = a exactly (a double constant in float code is its double value in the reference).
  // Implicit, so that code templated on the scalar runs unchanged.
  template <class A>
    requires std::is_arithmetic_v<A>
  constexpr shadow(A a) : w_(static_cast<T>(a)), r_(static_cast<H>(a)) {}  // NOLINT(google-explicit-constructor)
  // From a reference-type number (e.g. a constant known to 50 digits): w = T(h), r = h.
  constexpr explicit shadow(const H& h)
    requires(!std::is_arithmetic_v<H>)
      : w_(static_cast<T>(h)), r_(h) {}
  // From another shadow: implicit when T2 -> T widens (float -> double), explicit otherwise.
  template <class T2, class H2>
    requires(!std::is_same_v<shadow<T2, H2>, shadow>)
  constexpr explicit(!(detail::shadow_widens<T2, T> && std::is_convertible_v<H2, H>))
      shadow(const shadow<T2, H2>& o)
      : w_(static_cast<T>(o.working())), r_(static_cast<H>(o.reference())) {}

  // The two parts as given (no rounding of w against r: they may disagree).
  [[nodiscard]] static constexpr shadow from_parts(const T& w, const H& r) {
    shadow s;
    s.w_ = w;
    s.r_ = r;
    return s;
  }

  // The working value (what the T program computed) and the reference (the same in H).
  [[nodiscard]] constexpr const T& working() const { return w_; }
  [[nodiscard]] constexpr const H& reference() const { return r_; }

  // To a number: the working value, converted as T converts (explicit, as double -> float is).
  template <class A>
    requires std::is_arithmetic_v<A>
  constexpr explicit operator A() const {
    return static_cast<A>(w_);
  }

  // ---- arithmetic: T's operation on w, H's on r ----------------------------------------------
  [[nodiscard]] friend constexpr shadow operator+(const shadow& a, const shadow& b) {
    return from_parts(T(a.w_ + b.w_), H(a.r_ + b.r_));
  }
  [[nodiscard]] friend constexpr shadow operator-(const shadow& a, const shadow& b) {
    return from_parts(T(a.w_ - b.w_), H(a.r_ - b.r_));
  }
  [[nodiscard]] friend constexpr shadow operator*(const shadow& a, const shadow& b) {
    return from_parts(T(a.w_ * b.w_), H(a.r_ * b.r_));
  }
  [[nodiscard]] friend constexpr shadow operator/(const shadow& a, const shadow& b) {
    return from_parts(T(a.w_ / b.w_), H(a.r_ / b.r_));
  }
  [[nodiscard]] friend constexpr shadow operator-(const shadow& a) { return from_parts(T(-a.w_), H(-a.r_)); }
  [[nodiscard]] friend constexpr shadow operator+(const shadow& a) { return a; }
  constexpr shadow& operator+=(const shadow& b) { return *this = *this + b; }
  constexpr shadow& operator-=(const shadow& b) { return *this = *this - b; }
  constexpr shadow& operator*=(const shadow& b) { return *this = *this * b; }
  constexpr shadow& operator/=(const shadow& b) { return *this = *this / b; }

  // ---- comparisons: on the working values (the T program's branches) -------------------------
  [[nodiscard]] friend constexpr bool operator==(const shadow& a, const shadow& b) {
    return compared(a.w_ == b.w_, a.r_ == b.r_);
  }
  [[nodiscard]] friend constexpr bool operator!=(const shadow& a, const shadow& b) {
    return compared(a.w_ != b.w_, a.r_ != b.r_);
  }
  [[nodiscard]] friend constexpr bool operator<(const shadow& a, const shadow& b) {
    return compared(a.w_ < b.w_, a.r_ < b.r_);
  }
  [[nodiscard]] friend constexpr bool operator<=(const shadow& a, const shadow& b) {
    return compared(a.w_ <= b.w_, a.r_ <= b.r_);
  }
  [[nodiscard]] friend constexpr bool operator>(const shadow& a, const shadow& b) {
    return compared(a.w_ > b.w_, a.r_ > b.r_);
  }
  [[nodiscard]] friend constexpr bool operator>=(const shadow& a, const shadow& b) {
    return compared(a.w_ >= b.w_, a.r_ >= b.r_);
  }

  // ---- math functions (found by ADL, as rga's core/math.hpp looks them up) --------------------
  // Each is T's std:: function on w (the overload plain T code calls) and H's on r.
#define RGA_SHADOW_UNARY(f)                                    \
  [[nodiscard]] friend shadow f(const shadow& x) {             \
    using std::f;                                              \
    return from_parts(T(f(x.w_)), H(f(x.r_)));                 \
  }
  RGA_SHADOW_UNARY(sqrt)
  RGA_SHADOW_UNARY(cbrt)
  RGA_SHADOW_UNARY(sin)
  RGA_SHADOW_UNARY(cos)
  RGA_SHADOW_UNARY(tan)
  RGA_SHADOW_UNARY(asin)
  RGA_SHADOW_UNARY(acos)
  RGA_SHADOW_UNARY(atan)
  RGA_SHADOW_UNARY(sinh)
  RGA_SHADOW_UNARY(cosh)
  RGA_SHADOW_UNARY(tanh)
  RGA_SHADOW_UNARY(exp)
  RGA_SHADOW_UNARY(log)
  RGA_SHADOW_UNARY(log2)
  RGA_SHADOW_UNARY(log10)
  RGA_SHADOW_UNARY(floor)
  RGA_SHADOW_UNARY(ceil)
  RGA_SHADOW_UNARY(trunc)
  RGA_SHADOW_UNARY(round)
#undef RGA_SHADOW_UNARY
#define RGA_SHADOW_BINARY(f)                                        \
  [[nodiscard]] friend shadow f(const shadow& a, const shadow& b) { \
    using std::f;                                                   \
    return from_parts(T(f(a.w_, b.w_)), H(f(a.r_, b.r_)));          \
  }
  RGA_SHADOW_BINARY(atan2)
  RGA_SHADOW_BINARY(pow)
  RGA_SHADOW_BINARY(hypot)
  RGA_SHADOW_BINARY(fmod)
  RGA_SHADOW_BINARY(copysign)
#undef RGA_SHADOW_BINARY
  // |x|: each part's own magnitude (exact in both).
  [[nodiscard]] friend shadow abs(const shadow& x) {
    using std::abs;
    return from_parts(std::fabs(x.w_), H(abs(x.r_)));
  }
  [[nodiscard]] friend shadow fabs(const shadow& x) { return abs(x); }
  // a b + c: std::fma on w (one rounding), the same a b + c on r (H's rounding of each step).
  [[nodiscard]] friend shadow fma(const shadow& a, const shadow& b, const shadow& c) {
    using std::fma;
    return from_parts(T(fma(a.w_, b.w_, c.w_)), H(a.r_ * b.r_ + c.r_));
  }
  // std::fmin / fmax on w, and the same on r (a NaN loses in each).
  [[nodiscard]] friend shadow fmin(const shadow& a, const shadow& b) {
    return from_parts(std::fmin(a.w_, b.w_), (b.r_ < a.r_ || !(a.r_ == a.r_)) ? b.r_ : a.r_);
  }
  [[nodiscard]] friend shadow fmax(const shadow& a, const shadow& b) {
    return from_parts(std::fmax(a.w_, b.w_), (a.r_ < b.r_ || !(a.r_ == a.r_)) ? b.r_ : a.r_);
  }
  // x 2^e, exact in both (unless T over- or underflows).
  [[nodiscard]] friend shadow ldexp(const shadow& x, int e) {
    using std::ldexp;
    return from_parts(T(ldexp(x.w_, e)), H(ldexp(x.r_, e)));
  }
  // The working value's mantissa and exponent; the reference is scaled by the same power of two.
  [[nodiscard]] friend shadow frexp(const shadow& x, int* e) {
    using std::frexp;
    using std::ldexp;
    const T m = frexp(x.w_, e);
    return from_parts(m, H(ldexp(x.r_, -*e)));
  }
  // Classification of the working value.
  [[nodiscard]] friend constexpr bool isnan(const shadow& x) { return x.w_ != x.w_; }
  [[nodiscard]] friend bool isinf(const shadow& x) { return std::isinf(x.w_); }
  [[nodiscard]] friend bool isfinite(const shadow& x) { return std::isfinite(x.w_); }
  [[nodiscard]] friend bool signbit(const shadow& x) { return std::signbit(x.w_); }

  // Prints the working value, as the T program would print it (with_reference(x) shows both).
  template <class C, class Tr>
  friend std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const shadow& x) {
    return os << x.w_;
  }

 private:
  T w_;
  H r_;

  [[nodiscard]] static constexpr bool compared(bool on_working, bool on_reference) {
    if (!RGA_CONSTANT_EVALUATED() && on_working != on_reference)
      detail::shadow_branch_counter().fetch_add(1, std::memory_order_relaxed);
    return on_working;
  }
};

// ---- errors ------------------------------------------------------------------------------------

namespace detail {
template <class>
inline constexpr bool is_shadow = false;
template <class T, class H>
inline constexpr bool is_shadow<shadow<T, H>> = true;

// The spacing of T just above |x| (x finite): 2^(e − p + 1) for 2^e ≤ |x| < 2^(e+1), and the
// smallest denormal for zero and for denormal x.
template <class T>
[[nodiscard]] T ulp_of(T x) {
  using L = std::numeric_limits<T>;
  if (!(std::fabs(x) >= L::min())) return L::denorm_min();
  return std::ldexp(T(1), std::ilogb(x) - L::digits + 1);
}
// h rounded to the nearest T (ties to even), whatever H's own conversion does.
template <class T, class H>
[[nodiscard]] T round_to(const H& h) {
  using std::abs;
  const T t = static_cast<T>(h);
  if (!std::isfinite(t)) return t;
  T best = t;
  H best_d = H(abs(H(H(t) - h)));
  for (const T n : {std::nextafter(t, -std::numeric_limits<T>::infinity()),
                    std::nextafter(t, std::numeric_limits<T>::infinity())}) {
    if (!std::isfinite(n)) continue;
    const H d = H(abs(H(H(n) - h)));
    const bool n_even = std::fmod(n / ulp_of(n), T(2)) == T(0);  // its last significand bit is 0
    if (d < best_d || (d == best_d && n_even)) {
      best = n;
      best_d = d;
    }
  }
  return best;
}

}  // namespace detail

// The working value's error in ulps of T: |w − R| / ulp(R), R the reference rounded to the nearest
// T and ulp(R) the spacing of T just above |R| (the smallest denormal when R is zero or denormal).
// 0 when w is the correctly rounded reference; an integer while w and R share a binade. Not
// finite: 0 when w and R are the same infinity or both NaN, +inf when only one is NaN or infinite.
template <class T, class H>
[[nodiscard]] double ulps(const shadow<T, H>& x) {
  const T w = x.working();
  const H& r = x.reference();
  const bool r_nan = !(r == r), w_nan = std::isnan(w);
  if (r_nan || w_nan) return r_nan && w_nan ? 0.0 : std::numeric_limits<double>::infinity();
  const T R = detail::round_to<T>(r);
  if (!std::isfinite(R) || !std::isfinite(w)) return w == R ? 0.0 : std::numeric_limits<double>::infinity();
  const long double d = std::fabs(static_cast<long double>(w) - static_cast<long double>(R));
  return static_cast<double>(d / static_cast<long double>(detail::ulp_of(R)));
}
// The largest ulps over the coefficients of an rga value of shadow scalars.
template <value X>
  requires detail::is_shadow<scalar_of<X>>
[[nodiscard]] double ulps(const X& x) {
  double m = 0;
  for (const auto& c : to_dense(x)) {
    const double u = ulps(c);
    if (u > m || u != u) m = u;
  }
  return m;
}

// |w − r| in H: the working value's absolute error.
template <class T, class H>
[[nodiscard]] H abs_error(const shadow<T, H>& x) {
  using std::abs;
  return H(abs(H(H(x.working()) - x.reference())));
}
// The largest |w − r| over the coefficients of an rga value of shadow scalars.
template <value X>
  requires detail::is_shadow<scalar_of<X>>
[[nodiscard]] auto abs_error(const X& x) {
  using H = typename scalar_of<X>::reference_type;
  H m(0);
  for (const auto& c : to_dense(x)) {
    const H e = abs_error(c);
    if (e > m) m = e;
  }
  return m;
}

// Prints "w (reference r, n ulps)", r to H's digits.
template <class T, class H>
struct shadow_with_reference {
  shadow<T, H> x;  // a copy: with_reference(a + b) may be kept past the expression
  template <class C, class Tr>
  friend std::basic_ostream<C, Tr>& operator<<(std::basic_ostream<C, Tr>& os, const shadow_with_reference& s) {
    const auto flags = os.flags();
    const auto precision = os.precision();
    os << s.x.working() << " (reference ";
    os.precision(std::numeric_limits<H>::digits10);
    os << s.x.reference();
    os.precision(6);
    os << ", " << ulps(s.x) << " ulps)";
    os.flags(flags);
    os.precision(precision);
    return os;
  }
};
// x printed with its reference and its error in ulps: std::cout << with_reference(x).
template <class T, class H>
[[nodiscard]] shadow_with_reference<T, H> with_reference(const shadow<T, H>& x) {
  return {x};
}

// ---- the error log -----------------------------------------------------------------------------

// One label's worst record: the largest ulps recorded under it and that record's numbers.
struct shadow_record {
  std::string label;
  double ulps = 0;               // the largest ulps(x) recorded under this label
  long double abs_error = 0;     // |w − r| of that record (for a value: the largest over its coefficients)
  long double working = 0;       // w and r of that record (a value's coefficient of most ulps)
  long double reference = 0;
  std::string file;              // where that record was made
  unsigned line = 0;
  std::size_t count = 0;         // how many records were made under this label
};

// The error log: shadow_log::record(x, "label") notes the error of x (a shadow scalar or an rga
// value of them) under a label and keeps, per label, the worst one; worst() is the worst of all,
// print() a table. Thread-safe: every function takes one mutex, so records from several threads
// merge into the one log (the branch counter is an atomic). reset() empties it.
class shadow_log {
 public:
  // Records x's error under label (the caller's file and line are kept); returns ulps(x).
  template <class X>
  static double record(const X& x, std::string_view label = "", const char* file = __builtin_FILE(),
                       unsigned line = __builtin_LINE()) {
    long double w = 0, r = 0, e = 0;
    const double u = worst_coefficient(x, w, r, e);
    std::lock_guard<std::mutex> lock(state().mutex);
    auto& entries = state().entries;
    shadow_record* rec = nullptr;
    for (auto& existing : entries)
      if (existing.label == label) rec = &existing;
    if (rec == nullptr) {
      entries.push_back(shadow_record{});
      rec = &entries.back();
      rec->label = std::string(label);
    }
    ++rec->count;
    if (rec->count == 1 || u > rec->ulps || (u != u && rec->ulps == rec->ulps)) {
      rec->ulps = u;
      rec->abs_error = e;
      rec->working = w;
      rec->reference = r;
      rec->file = file;
      rec->line = line;
    }
    return u;
  }

  // The record of largest ulps over all labels (an empty record, ulps 0, if none).
  [[nodiscard]] static shadow_record worst() {
    std::lock_guard<std::mutex> lock(state().mutex);
    shadow_record best;
    for (const auto& rec : state().entries)
      if (rec.ulps > best.ulps || rec.ulps != rec.ulps || best.label.empty()) best = rec;
    return best;
  }
  // Every label's worst record, in the order the labels were first recorded.
  [[nodiscard]] static std::vector<shadow_record> entries() {
    std::lock_guard<std::mutex> lock(state().mutex);
    return state().entries;
  }
  // The number of record() calls since the last reset.
  [[nodiscard]] static std::size_t records() {
    std::lock_guard<std::mutex> lock(state().mutex);
    std::size_t n = 0;
    for (const auto& rec : state().entries) n += rec.count;
    return n;
  }
  // Comparisons of shadows (every comparison, recorded or not) whose outcome on the references
  // differed from that on the working values, since the last reset.
  [[nodiscard]] static long long branch_divergences() {
    return detail::shadow_branch_counter().load(std::memory_order_relaxed);
  }
  // Empties the log and zeroes the branch counter.
  static void reset() {
    std::lock_guard<std::mutex> lock(state().mutex);
    state().entries.clear();
    detail::shadow_branch_counter().store(0, std::memory_order_relaxed);
  }
  // A table: label, records, worst ulps, its absolute error, working and reference values.
  template <class C, class Tr>
  static void print(std::basic_ostream<C, Tr>& os) {
    const auto all = entries();
    const auto flags = os.flags();
    const auto precision = os.precision();
    os << "shadow log: " << all.size() << " labels, " << branch_divergences() << " branch divergences\n";
    for (const auto& rec : all) {
      os.precision(4);
      os << "  " << (rec.label.empty() ? std::string("(no label)") : rec.label) << ": " << rec.count
         << " records, worst " << rec.ulps << " ulps, |error| " << static_cast<double>(rec.abs_error);
      os.precision(9);
      os << " (working " << static_cast<double>(rec.working) << ", reference "
         << static_cast<double>(rec.reference) << ") at " << rec.file << ":" << rec.line << "\n";
    }
    os.flags(flags);
    os.precision(precision);
  }

 private:
  struct state_t {
    std::mutex mutex;
    std::vector<shadow_record> entries;
  };
  static state_t& state() {
    static state_t s;
    return s;
  }
  template <class T, class H>
  static double worst_coefficient(const shadow<T, H>& x, long double& w, long double& r, long double& e) {
    w = static_cast<long double>(x.working());
    r = static_cast<long double>(x.reference());
    e = static_cast<long double>(abs_error(x));
    return ulps(x);
  }
  template <value X>
    requires detail::is_shadow<scalar_of<X>>
  static double worst_coefficient(const X& x, long double& w, long double& r, long double& e) {
    double u = -1;
    long double worst_e = 0;
    for (const auto& c : to_dense(x)) {
      long double cw = 0, cr = 0, ce = 0;
      const double cu = worst_coefficient(c, cw, cr, ce);
      if (ce > worst_e) worst_e = ce;
      if (u == u && (cu > u || cu != cu)) {
        u = cu;
        w = cw;
        r = cr;
      }
    }
    e = worst_e;
    return u;
  }
};

RGA_END_NAMESPACE

// A product of values of shadows computes its working parts as T's product of the working parts
// (the very kernel a T program runs: on vector lanes for float where rga takes them, summing the
// terms in the lane kernel's order) and its reference parts as H's product (core/split_scalar.hpp).
template <class T, class H>
struct rga::detail::split_scalar<rga::shadow<T, H>> {
  static constexpr bool split = true;
  using working_type = T;
  using reference_type = H;
  [[nodiscard]] static constexpr const T& working(const rga::shadow<T, H>& x) { return x.working(); }
  [[nodiscard]] static constexpr const H& reference(const rga::shadow<T, H>& x) { return x.reference(); }
  [[nodiscard]] static constexpr rga::shadow<T, H> join(const T& w, const H& r) { return rga::shadow<T, H>::from_parts(w, r); }
};

// line_to_line computes float in double (rigid3/screw.hpp): shadow<float> in shadow<double>, so that
// its working values are the float program's.
template <class H>
struct rga::detail::line_to_line_scalar_impl<rga::shadow<float, H>> {
  using type = rga::shadow<double, H>;
};

// ---- std::numeric_limits and std::common_type --------------------------------------------------

// T's limits; the values are shadows of T's (reference = the same number in H). rga reads them
// for its scaled norms (core/scaling.hpp) and unit tolerances (core/tolerance.hpp), so a shadow
// takes exactly T's decisions there.
template <class T, class H>
class std::numeric_limits<rga::shadow<T, H>> : public std::numeric_limits<T> {
  using S = rga::shadow<T, H>;
  using L = std::numeric_limits<T>;

 public:
  static constexpr S min() noexcept { return S(L::min()); }
  static constexpr S max() noexcept { return S(L::max()); }
  static constexpr S lowest() noexcept { return S(L::lowest()); }
  static constexpr S epsilon() noexcept { return S(L::epsilon()); }
  static constexpr S round_error() noexcept { return S(L::round_error()); }
  static constexpr S infinity() noexcept { return S(L::infinity()); }
  static constexpr S quiet_NaN() noexcept { return S(L::quiet_NaN()); }
  static constexpr S signaling_NaN() noexcept { return S(L::signaling_NaN()); }
  static constexpr S denorm_min() noexcept { return S(L::denorm_min()); }
};

// shadow<float> with shadow<double>: shadow<double> (the more precise reference type if the two
// differ); a shadow with a built-in number: the shadow (as rga::common_scalar_t gives).
template <class T1, class H1, class T2, class H2>
struct std::common_type<rga::shadow<T1, H1>, rga::shadow<T2, H2>> {
  using type = rga::shadow<std::common_type_t<T1, T2>,
                           std::conditional_t<(std::numeric_limits<H1>::digits >= std::numeric_limits<H2>::digits), H1, H2>>;
};
template <class T, class H, class A>
  requires std::is_arithmetic_v<A>
struct std::common_type<rga::shadow<T, H>, A> {
  using type = rga::shadow<T, H>;
};
template <class A, class T, class H>
  requires std::is_arithmetic_v<A>
struct std::common_type<A, rga::shadow<T, H>> {
  using type = rga::shadow<T, H>;
};
