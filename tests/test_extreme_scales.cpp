// Issue 20, item 2: homogeneous values at every scale. Every function that takes a norm
// (norms, unitize, distance, angle, the constructors that unitize an axis, a plane or a point,
// constrain, log, sqrt, screw_parameters, interpolate, blend; 3D and 2D) is called on inputs
// multiplied by 2^k and 10^k over the whole finite range of float and double, denormal weights
// included, and must give the answer it gives for the unscaled input (bit for bit for unitize
// and 2^k in the normal range, where the scaling is exact). The norms are checked against
// sums of squares in cpp_bin_float_50, which has the exponent range double lacks. At the true
// edges: components near max, ±∞ and NaN: NaN in gives NaN out, never a finite answer.
#define RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

using big = boost::multiprecision::cpp_bin_float_50;

template <class T, class V>
std::array<T, sizeof(V) / sizeof(T)> comps(const V& v) {
  std::array<T, sizeof(V) / sizeof(T)> a{};
  std::memcpy(a.data(), &v, sizeof v);
  return a;
}
template <class V, class T>
V scaled(const V& v, T s) {
  return V(s * v);
}
template <class T, class V>
bool has_nan(const V& v) {
  for (T c : comps<T>(v))
    if (std::isnan(c)) return true;
  return false;
}
template <class T, class V>
bool all_finite(const V& v) {
  for (T c : comps<T>(v))
    if (!std::isfinite(c)) return false;
  return true;
}

// The scales: 2^k over the whole exponent range (denormals included) and 10^k, both signs.
template <class T>
std::vector<T> pow2_scales() {
  std::vector<T> s;
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits + 8;  // denormals
  const int hi = std::numeric_limits<T>::max_exponent - 8;
  for (int k = lo; k <= hi; k += 7) s.push_back(std::ldexp(T(1), k));
  return s;
}
template <class T>
std::vector<T> pow10_scales() {
  std::vector<T> s;
  const int hi = std::numeric_limits<T>::max_exponent10 - 2;  // float 36, double 306
  const int step = std::is_same_v<T, float> ? 1 : 7;
  for (int k = -hi; k <= hi; k += step) s.push_back(T(std::pow(10.0L, k)));
  s.push_back(std::numeric_limits<T>::denorm_min() * T(1000));  // a denormal weight
  s.push_back(std::numeric_limits<T>::min() / T(3));            // another
  return s;
}
template <class T>
std::vector<T> all_scales() {
  auto s = pow2_scales<T>();
  const auto t = pow10_scales<T>();
  s.insert(s.end(), t.begin(), t.end());
  return s;
}

// The relative precision left in components multiplied by s (inputs of magnitude >= 1/16): eps
// in the normal range, less for denormal results.
template <class T>
T precision_at(T s) {
  const T eps = std::numeric_limits<T>::epsilon();
  const T smallest = std::abs(s) / T(16);
  const T denormal = std::numeric_limits<T>::denorm_min() / smallest;
  return eps > denormal ? eps : denormal;
}

template <class T, class V>
void check_close(const V& got, const V& want, T tol, const char* what, T s) {
  const auto g = comps<T>(got), w = comps<T>(want);
  T scale = 1;
  for (T c : w) scale = std::max(scale, std::abs(c));
  for (std::size_t i = 0; i < g.size(); ++i) {
    INFO(what << " at scale " << s << ", component " << i << ": " << g[i] << " vs " << w[i]);
    CHECK(std::abs(g[i] - w[i]) <= tol * scale);
  }
}

template <class T>
struct inputs {
  std::mt19937_64 engine{2020};
  T u(double lo, double hi) { return T(std::uniform_real_distribution<double>(lo, hi)(engine)); }
  rga::point<T> point() { return {u(-4, 4), u(-4, 4), u(-4, 4), u(0.5, 2)}; }
  rga::line<T> line() {
    for (;;) {
      const rga::line<T> l = rga::wedge(point(), point());
      if (l.vx * l.vx + l.vy * l.vy + l.vz * l.vz > T(0.5)) return l;
    }
  }
  rga::plane<T> plane() { return {u(0.3, 1), u(-1, 1), u(-1, 1), u(-3, 3)}; }
  rga::motor<T> motor() { return rga::motor<T>::screw(line(), u(-3, 3), u(-2, 2)); }
};

template <class V>
auto wn(const V& n) {  // the weight norm's e1234 coefficient
  return rga::detail::antiscalar_coefficient(n);
}
template <class V>
auto bn(const V& n) {  // the bulk norm's scalar coefficient
  return rga::detail::scalar_coefficient(n);
}

template <class T>
T norm_in_50_digits(const std::vector<T>& c) {
  big s = 0;
  for (T x : c) s += big(x) * big(x);
  return T(sqrt(s));
}

}  // namespace

TEMPLATE_TEST_CASE("norms over the whole range against cpp_bin_float_50", "[scales]", float, double) {
  using T = TestType;
  inputs<T> in;
  for (int n = 0; n < 8; ++n) {
    const rga::line<T> l = in.line();
    const rga::point<T> p = in.point();
    for (T s : all_scales<T>()) {
      const rga::line<T> ls = scaled(l, s);
      const rga::point<T> ps = scaled(p, s);
      const T tol = T(4) * precision_at(s);
      const T wl = norm_in_50_digits<T>({ls.vx, ls.vy, ls.vz}), bl = norm_in_50_digits<T>({ls.mx, ls.my, ls.mz});
      const T wp = std::abs(ps.w), bp = norm_in_50_digits<T>({ps.x, ps.y, ps.z});
      INFO("scale " << s);
      CHECK(std::abs(wn(rga::weight_norm(ls)) - wl) <= tol * wl);
      CHECK(std::abs(bn(rga::bulk_norm(ls)) - bl) <= tol * bl);
      CHECK(std::abs(wn(rga::weight_norm(ps)) - wp) <= tol * wp);
      CHECK(std::abs(bn(rga::bulk_norm(ps)) - bp) <= tol * bp);
      const auto g = rga::geometric_norm(ls);
      CHECK(std::abs(g.scalar - bl) <= tol * bl);
      CHECK(std::abs(g.antiscalar - wl) <= tol * wl);
    }
  }
  // A norm above max is ∞ (it is not representable); the squared norms overflow as documented.
  const T big_c = std::numeric_limits<T>::max() / T(1.5);
  CHECK(std::isinf(wn(rga::weight_norm(rga::line<T>(big_c, big_c, big_c, 0, 0, 0)))));
  CHECK(wn(rga::weight_norm(rga::line<T>(big_c, 0, 0, 0, 0, 0))) == big_c);
  CHECK(std::abs(wn(rga::weight_norm(rga::line<T>(big_c / 2, big_c / 2, big_c / 2, 0, 0, 0))) / big_c - T(std::sqrt(0.75))) < T(4) * std::numeric_limits<T>::epsilon());
}

TEMPLATE_TEST_CASE("unitize gives the unscaled answer at every scale", "[scales]", float, double) {
  using T = TestType;
  inputs<T> in;
  for (int n = 0; n < 8; ++n) {
    const rga::line<T> l = in.line();
    const rga::point<T> p = in.point();
    const rga::plane<T> g = in.plane();
    const rga::motor<T> q = in.motor();
    const auto ul = rga::unitize(l);
    const auto up = rga::unitize(p);
    const auto ug = rga::unitize(g);
    const auto uq = rga::unitize(q);
    for (T s : all_scales<T>()) {
      const T tol = T(8) * precision_at(s);
      check_close<T>(rga::unitize(scaled(l, s)), ul, tol, "line", s);
      check_close<T>(rga::unitize(scaled(p, s)), up, tol, "point", s);
      check_close<T>(rga::unitize(scaled(g, s)), ug, tol, "plane", s);
      check_close<T>(rga::unitize(scaled(q, s)), uq, tol, "motor", s);
    }
    // 2^k with every component normal: the scaling is exact, so the result is bit for bit the same.
    for (int k = std::numeric_limits<T>::min_exponent + 8; k < std::numeric_limits<T>::max_exponent - 8; k += 5) {
      const T s = std::ldexp(T(1), k);
      INFO("2^" << k);
      CHECK(comps<T>(rga::unitize(scaled(l, s))) == comps<T>(ul));
      CHECK(comps<T>(rga::unitize(scaled(p, s))) == comps<T>(up));
    }
  }
  // The brief's cases.
  const T e = std::is_same_v<T, float> ? T(1e30) : T(1e200);
  CHECK(comps<T>(rga::unitize(rga::line<T>(e, 0, 0, 0, 0, 0))) == comps<T>(rga::line<T>(1, 0, 0, 0, 0, 0)));
  const T t = std::is_same_v<T, float> ? T(1e-30) : T(1e-200);
  CHECK(comps<T>(rga::unitize(rga::line<T>(0, t, 0, 0, 0, t))) == comps<T>(rga::line<T>(0, 1, 0, 0, 0, 1)));
  // The smallest denormal weight, and weights near max.
  const T dm = std::numeric_limits<T>::denorm_min(), mx = std::numeric_limits<T>::max();
  CHECK(comps<T>(rga::unitize(rga::line<T>(0, 0, dm, 0, 0, 0))) == comps<T>(rga::line<T>(0, 0, 1, 0, 0, 0)));
  CHECK(comps<T>(rga::unitize(rga::point<T>(-mx, 0, 0, mx))) == comps<T>(rga::point<T>(-1, 0, 0, 1)));
  const auto d = rga::unitize(rga::line<T>(mx, mx, 0, 0, 0, 0));
  CHECK(std::abs(d.vx - T(std::sqrt(0.5))) <= std::numeric_limits<T>::epsilon());
  // A point whose unitized coordinates are large but finite: (2^300 / 2^-500) for double.
  if constexpr (std::is_same_v<T, double>) {
    const auto u = rga::unitize(rga::point<T>(std::ldexp(1.0, 300), 0, 0, std::ldexp(1.0, -500)));
    CHECK(u.x == std::ldexp(1.0, 800));
    CHECK(u.w == 1.0);
  }
  // Zero weight is still refused.
  CHECK_THROWS_AS(rga::unitize(rga::line<T>(0, 0, 0, 1, 2, 3)), rga::precondition_error);
  CHECK_THROWS_AS(rga::unitize(rga::point<T>(1, 2, 3, 0)), rga::precondition_error);
}

TEMPLATE_TEST_CASE("distance and angle do not depend on the operands' scales", "[scales]", float, double) {
  using T = TestType;
  inputs<T> in;
  const std::vector<T> scales = all_scales<T>();
  for (int n = 0; n < 6; ++n) {
    const rga::point<T> p = in.point(), p2 = in.point();
    const rga::line<T> l = in.line(), k = in.line();
    const rga::plane<T> g = in.plane(), h = in.plane();
    const T pp = rga::distance(p, p2).value(), pl = rga::distance(p, l).value(), ll = rga::distance(l, k).value();
    const T pg = rga::distance(p, g).value();
    // l moved by (1, 2, 3): a parallel line (m' = m + c × v).
    const rga::line<T> lpar(l.vx, l.vy, l.vz, T(l.mx + (2 * l.vz - 3 * l.vy)), T(l.my + (3 * l.vx - 1 * l.vz)),
                            T(l.mz + (1 * l.vy - 2 * l.vx)));
    const T lp = rga::distance(l, lpar).value();
    const T al = rga::angle(l, k).value(), ag = rga::angle(g, h).value(), alg = rga::angle(l, g).value();
    for (std::size_t i = 0; i < scales.size(); ++i) {
      const T s = scales[i], r = scales[scales.size() - 1 - i];  // two independent scales
      const T tol = T(64) * std::max(precision_at(s), precision_at(r));
      INFO("scales " << s << " and " << r);
      CHECK(std::abs(rga::distance(scaled(p, s), scaled(p2, r)).value() - pp) <= tol * pp);
      CHECK(std::abs(rga::distance(scaled(p, s), scaled(l, r)).value() - pl) <= tol * pl);
      CHECK(std::abs(rga::distance(scaled(l, s), scaled(k, r)).value() - ll) <= tol * std::max(ll, T(1)));
      CHECK(std::abs(rga::distance(scaled(p, s), scaled(g, r)).value() - pg) <= tol * std::max(pg, T(1)));
      CHECK(std::abs(rga::angle(scaled(l, s), scaled(k, r)).value() - al) <= tol);
      CHECK(std::abs(rga::angle(scaled(g, s), scaled(h, r)).value() - ag) <= tol);
      CHECK(std::abs(rga::angle(scaled(l, s), scaled(g, r)).value() - alg) <= tol);
      // Parallel lines (the zero-weight branch) and a point on a line (distance 0).
      // (With 10^k the scaled directions are no longer exactly parallel, and the distance of nearly
      // parallel lines is ill-conditioned: powers of two only, which keep them parallel.)
      int es = 0, er = 0;
      if (std::frexp(s, &es) == T(0.5) && std::frexp(r, &er) == T(0.5) && s >= std::numeric_limits<T>::min() &&
          r >= std::numeric_limits<T>::min())
        CHECK(std::abs(rga::distance(scaled(l, s), scaled(lpar, r)).value() - lp) <= tol * std::max(lp, T(1)));
      CHECK(rga::distance(scaled(rga::point<T>(0, 0, 0, 1), s), scaled(rga::line<T>(1, 0, 0, 0, 0, 0), r)).value() ==
            T(0));
    }
  }
  // The brief's case: (e, e, e, e) is the point (1, 1, 1).
  const T e = std::is_same_v<T, float> ? T(1e30) : T(1e200);
  const T d = rga::distance(rga::point<T>(e, e, e, e), rga::point<T>(0, 0, 0, 1)).value();
  CHECK(std::abs(d - std::sqrt(T(3))) <= T(2) * std::numeric_limits<T>::epsilon());
  const T mx = std::numeric_limits<T>::max();
  CHECK(std::abs(rga::distance(rga::point<T>(mx, mx, mx, mx), rga::point<T>(0, 0, 0, 1)).value() - std::sqrt(T(3))) <=
        T(2) * std::numeric_limits<T>::epsilon());
}

TEMPLATE_TEST_CASE("constructors that unitize accept any scale", "[scales]", float, double) {
  using T = TestType;
  using M = rga::motor<T>;
  using F = rga::flector<T>;
  inputs<T> in;
  for (int n = 0; n < 6; ++n) {
    const rga::line<T> axis = in.line();
    const rga::plane<T> g = in.plane();
    const rga::point<T> c = in.point();
    const T th = in.u(-3, 3), d = in.u(-2, 2);
    const M r = M::rotation(axis, th), sc = M::screw(axis, th, d);
    const F fr = F::reflection(g), fro = F::rotoreflection(axis, th, g), ftr = F::transflection(g, 1, 2, 3);
    const F fi = F::inversion(c);
    for (T s : all_scales<T>()) {
      const T tol = T(16) * precision_at(s);
      check_close<T>(M::rotation(scaled(axis, s), th), r, tol, "rotation", s);
      check_close<T>(M::screw(scaled(axis, s), th, d), sc, tol, "screw", s);
      check_close<T>(F::reflection(scaled(g, s)), fr, tol, "reflection", s);
      check_close<T>(F::rotoreflection(scaled(axis, s), th, scaled(g, s)), fro, tol, "rotoreflection", s);
      check_close<T>(F::transflection(scaled(g, s), 1, 2, 3), ftr, tol, "transflection", s);
      check_close<T>(F::inversion(scaled(c, s)), fi, tol, "inversion", s);
    }
  }
  // The brief's case: a rotation about an axis of weight 1e-200 is the rotation about the unit axis.
  const T t = std::is_same_v<T, float> ? T(1e-30) : T(1e-200);
  check_close<T>(M::rotation(rga::line<T>(0, 0, t, t, 0, 0), T(1)), M::rotation(rga::line<T>(0, 0, 1, 1, 0, 0), T(1)),
                 T(2) * std::numeric_limits<T>::epsilon(), "rotation about a tiny axis", t);
}

TEMPLATE_TEST_CASE("constrain, log, sqrt, screw_parameters, interpolate, blend of scaled motors", "[scales]", float,
                   double) {
  using T = TestType;
  using M = rga::motor<T>;
  inputs<T> in;
  for (int n = 0; n < 6; ++n) {
    const M q = in.motor(), q2 = in.motor();
    const M cq = rga::constrain(q);
    const rga::flector<T> f = rga::flector<T>::rotoreflection(in.line(), T(1), in.plane());
    const rga::flector<T> cf = rga::constrain(f);
    const rga::line<T> lq = rga::log(q);
    const M sq = rga::sqrt(q);
    const auto sp = rga::screw_parameters(q);
    const M iq = rga::interpolate(q, q2, T(0.3)), bq = rga::blend(q, q2, T(0.3));
    const std::vector<T> scales = all_scales<T>();
    for (std::size_t i = 0; i < scales.size(); ++i) {
      const T s = scales[i], r = scales[scales.size() - 1 - i];
      const T tol = T(64) * std::max(precision_at(s), precision_at(r));
      check_close<T>(rga::constrain(scaled(q, s)), cq, tol, "constrain", s);
      check_close<T>(rga::constrain(scaled(f, s)), cf, tol, "constrain (flector)", s);
      check_close<T>(rga::log(scaled(q, s)), lq, tol, "log", s);
      check_close<T>(rga::sqrt(scaled(q, s)), sq, tol, "sqrt", s);
      const auto p = rga::screw_parameters(scaled(q, s));
      check_close<T>(p.axis, sp.axis, tol, "screw_parameters axis", s);
      CHECK(std::abs(p.angle - sp.angle) <= tol * T(4));
      CHECK(std::abs(p.displacement - sp.displacement) <= tol * T(4));
      check_close<T>(rga::interpolate(scaled(q, s), scaled(q2, r), T(0.3)), iq, tol, "interpolate", s);
      check_close<T>(rga::blend(scaled(q, s), scaled(q2, r), T(0.3)), bq, tol, "blend", s);
    }
  }
  const T big_s = std::is_same_v<T, float> ? T(1e30) : T(1e150);
  const M q = in.motor();
  check_close<T>(rga::log(scaled(q, big_s)), rga::log(q), T(8) * std::numeric_limits<T>::epsilon(), "log 1e150", big_s);
  CHECK_THROWS_AS(rga::constrain(M(0, 0, 0, 0, 1, 2, 3, 4)), rga::precondition_error);
  CHECK_THROWS_AS(rga::log(M(0, 0, 0, 0, 1, 2, 3, 4)), rga::precondition_error);
}

TEMPLATE_TEST_CASE("planar: unitize, norms, constructors and motions at every scale", "[scales][planar]", float,
                   double) {
  using T = TestType;
  namespace pl = rga::planar;
  inputs<T> in;
  for (int n = 0; n < 6; ++n) {
    const pl::point<T> c(in.u(-4, 4), in.u(-4, 4), in.u(0.5, 2));
    const pl::line<T> m(in.u(0.3, 1), in.u(-1, 1), in.u(-3, 3));
    const T th = in.u(-3, 3);
    const pl::motor<T> q = pl::motor<T>::rotation(c, th), q2 = pl::motor<T>::rotation(pl::point<T>(1, 2, 1), in.u(-3, 3));
    const auto uc = rga::unitize(c);
    const auto um = rga::unitize(m);
    const auto r = pl::motor<T>::rotation(c, th);
    const auto fr = pl::flector<T>::reflection(m), ft = pl::flector<T>::transflection(m, T(1.5));
    const auto lq = pl::log(q);
    const auto sq = pl::sqrt(q);
    const auto iq = pl::interpolate(q, q2, T(0.3)), bq = pl::blend(q, q2, T(0.3));
    const std::vector<T> scales = all_scales<T>();
    for (std::size_t i = 0; i < scales.size(); ++i) {
      const T s = scales[i], r2 = scales[scales.size() - 1 - i];
      const T tol = T(64) * std::max(precision_at(s), precision_at(r2));
      check_close<T>(rga::unitize(scaled(c, s)), uc, tol, "planar unitize point", s);
      check_close<T>(rga::unitize(scaled(m, s)), um, tol, "planar unitize line", s);
      check_close<T>(pl::motor<T>::rotation(scaled(c, s), th), r, tol, "planar rotation", s);
      check_close<T>(pl::flector<T>::reflection(scaled(m, s)), fr, tol, "planar reflection", s);
      check_close<T>(pl::flector<T>::transflection(scaled(m, s), T(1.5)), ft, tol, "planar transflection", s);
      check_close<T>(pl::log(scaled(q, s)), lq, tol, "planar log", s);
      check_close<T>(pl::sqrt(scaled(q, s)), sq, tol, "planar sqrt", s);
      check_close<T>(pl::interpolate(scaled(q, s), scaled(q2, r2), T(0.3)), iq, tol, "planar interpolate", s);
      check_close<T>(pl::blend(scaled(q, s), scaled(q2, r2), T(0.3)), bq, tol, "planar blend", s);
      const T dist = rga::distance(c, pl::point<T>(0, 0, 1)).value();
      CHECK(std::abs(rga::distance(scaled(c, s), scaled(pl::point<T>(0, 0, 1), r2)).value() - dist) <= tol * dist);
    }
  }
}

TEMPLATE_TEST_CASE("NaN in, NaN out, and infinity never gives a finite answer", "[scales][edges]", float, double) {
  using T = TestType;
  using M = rga::motor<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const rga::line<T> ln(1, nan, 0, 0, 0, 1), li(inf, 0, 0, 0, 0, 1);
  const rga::point<T> pn(nan, 0, 0, 1), pi(1, 0, 0, inf);
  CHECK(has_nan<T>(rga::unitize(ln)));
  CHECK(has_nan<T>(rga::unitize(li)));
  CHECK(has_nan<T>(rga::unitize(pn)));
  CHECK(has_nan<T>(rga::unitize(pi)));
  CHECK(std::isnan(wn(rga::weight_norm(ln))));
  CHECK(std::isnan(bn(rga::bulk_norm(pn))));
  CHECK(std::isinf(wn(rga::weight_norm(li))));
  CHECK(std::isnan(rga::distance(pn, rga::point<T>(0, 0, 0, 1)).value()));
  CHECK(!std::isfinite(rga::distance(pi, rga::point<T>(0, 0, 0, 1)).value()));
  CHECK(std::isnan(rga::angle(ln, rga::line<T>(1, 0, 0, 0, 0, 0)).value()));
  CHECK(has_nan<T>(M::rotation(ln, T(1))));
  CHECK(has_nan<T>(M::rotation(li, T(1))));
  CHECK(has_nan<T>(rga::flector<T>::inversion(pn)));
  const M qn(nan, 0, 0, 1, 0, 0, 0, 0), qi(0, 0, inf, 1, 0, 0, 0, 0);
  CHECK(has_nan<T>(rga::constrain(qn)));
  CHECK(!all_finite<T>(rga::constrain(qi)));
  CHECK(has_nan<T>(rga::log(qn)));
  CHECK(has_nan<T>(rga::sqrt(qn)));
  CHECK(has_nan<T>(rga::interpolate(qn, M(0, 0, 0, 1, 0, 0, 0, 0), T(0.5))));
  CHECK(has_nan<T>(rga::blend(qn, M(0, 0, 0, 1, 0, 0, 0, 0), T(0.5))));
  namespace pl = rga::planar;
  CHECK(has_nan<T>(rga::unitize(pl::line<T>(nan, 1, 0))));
  CHECK(has_nan<T>(pl::motor<T>::rotation(pl::point<T>(nan, 0, 1), T(1))));
  CHECK(has_nan<T>(pl::log(pl::motor<T>(0, 0, nan, 1))));
  CHECK(has_nan<T>(pl::sqrt(pl::motor<T>(0, 0, nan, 1))));
}

TEST_CASE("scaled norms with multiprecision and exact scalars", "[scales][multiprecision]") {
  // cpp_bin_float_50 takes the same path with its own (much wider) range.
  const big e = std::numeric_limits<big>::max() / 4;
  const rga::line<big> l(e, e, 0, 0, 0, 0);
  const big x = rga::unitize(l).vx;
  CHECK(abs(x - sqrt(big(0.5))) < big(1e-45));
  const big t = std::numeric_limits<big>::min() * 4;
  CHECK(abs(rga::unitize(rga::line<big>(0, t, 0, 0, 0, 0)).vy - 1) < big(1e-45));
  // Integers: the squared norms stay exact, no scaling.
  CHECK(rga::weight_norm_squared(rga::line<long long>(3, 4, 0, 1, 2, 3)) == 25);
}

TEST_CASE("long double at the ends of its range", "[scales][long double]") {
  using L = long double;
  const L mx = std::numeric_limits<L>::max(), dm = std::numeric_limits<L>::denorm_min();
  const auto u = rga::unitize(rga::line<L>(mx / 2, mx / 2, 0, 0, 0, 0));
  CHECK(std::abs(u.vx - std::sqrt(L(0.5))) <= 2 * std::numeric_limits<L>::epsilon());
  const auto v = rga::unitize(rga::line<L>(0, 0, dm, 0, 0, 0));
  CHECK(v.vz == 1);
  const L e = std::ldexp(L(1), std::numeric_limits<L>::max_exponent - 4);
  CHECK(std::abs(rga::distance(rga::point<L>(e, e, e, e), rga::point<L>(0, 0, 0, 1)).value() - std::sqrt(L(3))) <=
        4 * std::numeric_limits<L>::epsilon());
}
