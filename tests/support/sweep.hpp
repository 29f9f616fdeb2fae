// The bad-input sweep (issue 20): every public function × classes of bad inputs, float and double,
// each call's outcome (refused with a named precondition, or the result's components) checked
// against what docs/reference.md ("What bad inputs get") promises for that class. Values are
// compared with the same function in long double on the same (rounded) inputs.
//
// A row is one function with its argument types; each input class is applied to one argument at
// a time (the others ordinary), so a row runs (classes × arguments) calls per scalar type.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <type_traits>
#include <vector>

#include <rga/rga.hpp>

namespace sweep {

using ld = long double;

// The input classes. at_infinity: the weight components zeroed (a point at infinity, a line at
// infinity, the horizon, a motor without weight); for a matrix, m[last][last] = 0. same: the
// argument equals the other one (coincident points, equal lines); for a matrix, a rank-1 3×3
// part. opposite: the argument is minus the other one (a line reversed, a flipped plane).
// nan_one: one component NaN in a value whose others are mostly 0 (the identity motor, the z
// axis, ...), each component in turn: a NaN that comparisons with 0 could skip.
enum cls : int { ordinary, nan, nan_one, pinf, ninf, pzero, nzero, denormal, tiny, huge, at_infinity, same, opposite, n_cls };
inline const char* cls_name(int c) {
  static const char* names[] = {"ordinary", "NaN", "NaN beside zeros", "+Inf", "-Inf", "+0", "-0", "denormal",
                                "1e-300", "1e300", "at infinity", "same", "opposite"};
  return names[c];
}

// What a class gets.
//   value: no refusal, components equal the long double result to rounding
//   nan: some component is NaN;  nonfinite: refused, or some component NaN or Inf
//   finite: no refusal, every component finite;  invariant: equal to the ordinary input's result
//   (homogeneous scale);  refused: precondition_error whose message contains `reason`
//   any: anything but a crash, a hang or a sanitizer report;  measure: a magnitude (distance,
//   angle) whose value() (scalar / antiscalar) equals the long double one: at extreme scales rga
//   may return the magnitude at unit weight (docs/geometry.md, "Scale")
enum kind : int { value, nan_out, nonfinite, finite, invariant, refused, any, measure };
struct expect {
  kind k = value;
  const char* reason = nullptr;
};
inline constexpr expect refuses(const char* reason) { return {refused, reason}; }

struct expectations {
  std::array<expect, n_cls> by_class{};
  constexpr expectations() {
    by_class[nan] = by_class[nan_one] = {nan_out};
    by_class[pinf] = by_class[ninf] = {nonfinite};
    by_class[denormal] = by_class[tiny] = {finite};
    by_class[huge] = {any};
  }
  constexpr expectations& set(cls c, expect e) {
    by_class[c] = e;
    return *this;
  }
  constexpr expectations& set(std::initializer_list<cls> cs, expect e) {
    for (cls c : cs) by_class[c] = e;
    return *this;
  }
};

// Presets of the rows (test_sweep_3d.cpp, test_sweep_2d.cpp). Products and other polynomials:
// every finite input gives a finite value (huge ones may overflow). Exact maps (complements,
// reverses, bulk, weight, duals) move and negate components, and norms and everything that
// unitizes are right at every scale (core/scaling.hpp): extreme scales give the long double
// value. distance and angle are magnitudes, compared by value() at extreme scales. A transform's
// operator is unit by precondition (rigid3/unit.hpp), refused by name; ±Inf is refused or gives a
// non-finite result (the default).
namespace presets {
inline expectations poly() { return {}; }
inline expectations at_any_scale() { return expectations().set({denormal, tiny, huge}, {value}); }
inline expectations measured() { return expectations().set({denormal, tiny, huge}, {measure}); }
inline expectations weighted(const char* reason) { return at_any_scale().set({pzero, nzero, at_infinity}, refuses(reason)); }
inline expectations unit_operator() {
  return expectations().set({pzero, nzero, at_infinity, denormal, tiny, huge}, refuses("is not unit"));
}
}  // namespace presets

// ---- inputs --------------------------------------------------------------------------------

template <class T>
struct scale_of {
  static constexpr T tiny = std::is_same_v<T, float> ? T(1e-30f) : T(1e-300);
  static constexpr T huge = std::is_same_v<T, float> ? T(1e30f) : T(1e300);
};


// ---- outcomes ------------------------------------------------------------------------------

struct outcome {
  bool refused = false;
  std::string message;
  std::vector<ld> values;
};

template <class R>
void flatten(const R& r, std::vector<ld>& out) {
  if constexpr (std::is_arithmetic_v<R>) {
    out.push_back(ld(r));
  } else if constexpr (requires { r.axis; r.angle; r.displacement; }) {
    flatten(r.axis, out);
    out.push_back(ld(r.angle));
    out.push_back(ld(r.displacement));
  } else if constexpr (requires { r[0][0]; r.size(); }) {
    for (const auto& row : r)
      for (const auto& x : row) out.push_back(ld(x));
  } else if constexpr (requires { r.matrix; }) {
    flatten(r.matrix, out);
  } else if constexpr (requires { r.begin(); r.end(); }) {
    for (const auto& x : r) flatten(x, out);
  } else {
    for (const auto& x : rga::to_dense(r)) out.push_back(ld(x));
  }
}

template <class F>
outcome run(F&& f) {
  outcome o;
  try {
    flatten(f(), o.values);
  } catch (const rga::precondition_error& e) {
    o.refused = true;
    o.message = e.what();
  }
  return o;
}

inline bool has_nan(const outcome& o) {
  for (ld v : o.values)
    if (std::isnan(v)) return true;
  return false;
}
inline bool all_finite(const outcome& o) {
  for (ld v : o.values)
    if (!std::isfinite(v)) return false;
  return true;
}
inline bool close(const outcome& a, const outcome& ref, ld tol) {
  if (a.values.size() != ref.values.size()) return false;
  ld big = 1;
  for (ld v : ref.values) big = std::max(big, std::abs(v));
  for (std::size_t i = 0; i < a.values.size(); ++i)
    if (!(std::abs(a.values[i] - ref.values[i]) <= tol * big)) return false;
  return true;
}
// Every component finite and within T's range.
template <class T>
bool fits(const outcome& o) {
  for (ld v : o.values)
    if (!(std::abs(v) <= ld(std::numeric_limits<T>::max()))) return false;
  return true;
}
// scalar / antiscalar of a magnitude's dense coefficients (the first and the last).
inline bool same_measure(const outcome& a, const outcome& ref, ld tol) {
  if (a.values.size() != ref.values.size() || a.values.size() < 2) return false;
  const ld x = a.values.front() / a.values.back(), y = ref.values.front() / ref.values.back();
  return std::abs(x - y) <= tol * std::max(ld(1), std::abs(y));
}
inline std::string show(const outcome& o) {
  if (o.refused) return "refused: " + o.message;
  std::string s = "(";
  for (ld v : o.values) s += std::to_string(double(v)) + " ";
  return s + ")";
}

// ---- rows ----------------------------------------------------------------------------------

template <class T>
ld tolerance() {
  return std::is_same_v<T, float> ? ld(2e-5) : ld(2e-13);
}

// Checks one call of a row: the outcome of class c on argument `arg` in T, with the long double
// outcome of the same inputs and the T outcome of ordinary inputs.
template <class T>
void check(const char* row, int arg, int c, const expect& e, const outcome& o, const outcome& ref, const outcome& base) {
  INFO(row << " [" << (std::is_same_v<T, float> ? "float" : "double") << "], argument " << arg << " " << cls_name(c)
            << ": " << show(o) << "; long double: " << show(ref));
  switch (e.k) {
    case value:
      CHECK(!o.refused);
      // Compared where the exact result is a T (an inverse of a denormal motor overflows T).
      if (!ref.refused && fits<T>(ref)) CHECK(close(o, ref, tolerance<T>()));
      break;
    case nan_out:
      // NaN beside zeros may also meet a precondition that the zeros break (zero weight)
      if (c == nan_one)
        CHECK((o.refused || has_nan(o)));
      else
        CHECK((!o.refused && has_nan(o)));
      break;
    case nonfinite: CHECK((o.refused || !all_finite(o))); break;
    case finite: CHECK((!o.refused && all_finite(o))); break;
    case invariant: CHECK((!o.refused && close(o, base, 8 * tolerance<T>()))); break;
    case refused:
      CHECK(o.refused);
      CHECK_THAT(o.message, Catch::Contains(e.reason));
      break;
    case measure: {
      CHECK(!o.refused);
      INFO("value(): " << double(o.values.front() / o.values.back()) << ", long double "
                       << double(ref.values.front() / ref.values.back()));
      if (!ref.refused && all_finite(ref)) CHECK(same_measure(o, ref, tolerance<T>()));
      break;
    }
    case any: break;
  }
}

// An argument: its ordinary components (first and second: two different ordinary values, the
// second used by same / opposite of a one-argument row), its weight mask, and make(components).
template <class Make>
struct arg {
  std::vector<ld> first, second, simple;  // simple: mostly zeros, for nan_one
  std::vector<bool> weight;
  Make make;
  bool degenerate = false;  // a one-argument row runs same (on second) and opposite on it (matrices)
};
template <class Make>
arg<Make> make_arg(std::vector<ld> first, std::vector<ld> second, std::vector<ld> simple, std::vector<bool> weight,
                   Make make, bool degenerate = false) {
  return {std::move(first), std::move(second), std::move(simple), std::move(weight), make, degenerate};
}

template <class T>
std::vector<T> rounded(const std::vector<ld>& c) {
  std::vector<T> r;
  for (ld v : c) r.push_back(T(v));
  return r;
}
template <class T>
std::vector<T> apply_class(int c, std::vector<T> x, const std::vector<bool>& weight, const std::vector<T>& other) {
  const T inf = std::numeric_limits<T>::infinity();
  switch (c) {
    case nan: for (auto& v : x) v = std::numeric_limits<T>::quiet_NaN(); break;
    case pinf: for (auto& v : x) v = inf; break;
    case ninf: for (auto& v : x) v = -inf; break;
    case pzero: for (auto& v : x) v = T(0); break;
    case nzero: for (auto& v : x) v = T(-0.0); break;
    case denormal: for (auto& v : x) v = T(v * T(8) * std::numeric_limits<T>::denorm_min()); break;
    case tiny: for (auto& v : x) v = T(v * scale_of<T>::tiny); break;
    case huge: for (auto& v : x) v = T(v * scale_of<T>::huge); break;
    case at_infinity: for (std::size_t i = 0; i < x.size(); ++i) if (weight[i]) x[i] = T(0); break;
    case same: x = other; break;
    case opposite: x = other; for (auto& v : x) v = T(-v); break;
    default: break;
  }
  return x;
}

template <class F, class Ins, class... A, std::size_t... I>
outcome call(const F& f, const Ins& in, std::index_sequence<I...>, const A&... a) {
  const auto args = std::tie(a...);
  return run([&] { return f(std::get<I>(args).make(in[I])...); });
}

// The inputs in T of class c on argument k (component i for nan_one).
template <class T, class... A>
std::array<std::vector<T>, sizeof...(A)> inputs(int k, int c, std::size_t i, const A&... a) {
  std::array<std::vector<T>, sizeof...(A)> in{rounded<T>(a.first)...};
  const std::array<const std::vector<ld>*, sizeof...(A)> seconds{&a.second...}, simples{&a.simple...};
  const std::array<const std::vector<bool>*, sizeof...(A)> weights{&a.weight...};
  const std::size_t K = std::size_t(k);
  if (c == nan_one) {  // i < size: in the simple value; else in zero
    const std::size_t n = simples[K]->size();
    in[K] = i < n ? rounded<T>(*simples[K]) : std::vector<T>(n, T(0));
    in[K][i % n] = std::numeric_limits<T>::quiet_NaN();
    return in;
  }
  // same and opposite: the other argument of a two-argument row of one type; for one argument,
  // same is the degenerate second value and opposite the negated first
  std::vector<T> other = rounded<T>(*seconds[K]);
  if (sizeof...(A) == 2 && in[0].size() == in[1].size()) other = in[1 - K];
  else if (c == opposite) other = in[K];
  in[K] = apply_class(c, in[K], *weights[K], other);
  return in;
}

struct table {
  struct doc_row {
    std::string name;
    std::vector<expectations> by_arg;
    bool pairs;  // same / opposite apply: two arguments of one type, or a matrix
  };
  std::vector<doc_row> docs;

  // Runs the row now: every argument × every class, float and double.
  template <class F, class... A>
  void row(const char* name, std::vector<expectations> by_arg, const F& f, const A&... a) {
    constexpr std::size_t n = sizeof...(A);
    const std::array<std::size_t, n> lengths{a.first.size()...};
    docs.push_back({name, by_arg, (n == 2 && lengths[0] == lengths[n - 1]) || (a.degenerate || ...)});
    const auto seq = std::make_index_sequence<n>{};
    const bool degenerate_any = (a.degenerate || ...);
    const std::array<std::size_t, n> sizes{a.simple.size()...};
    for (std::size_t k = 0; k < n; ++k)
      for (int c = 0; c < n_cls; ++c) {
        if ((c == same || c == opposite) && n == 1 && !degenerate_any) continue;
        const expect e = by_arg[k < by_arg.size() ? k : 0].by_class[std::size_t(c)];
        for (std::size_t i = 0; i < (c == nan_one ? 2 * sizes[k] : 1); ++i) {
          const auto one = [&]<class T>() {
            const auto in = inputs<T>(int(k), c, i, a...);
            std::array<std::vector<ld>, n> wide;
            for (std::size_t j = 0; j < n; ++j)
              for (T v : in[j]) wide[j].push_back(ld(v));
            const outcome o = call(f, in, seq, a...);
            const outcome ref = call(f, wide, seq, a...);
            const outcome base = call(f, inputs<T>(int(k), ordinary, 0, a...), seq, a...);
            if (c == nan_one) {
              // Only a component that the result depends on must carry its NaN through (bulk(l)
              // does not read l's weight): changing it from 0 to 0.75 must change the result.
              auto moved = wide, kept = wide;
              moved[k][i % sizes[k]] = ld(0.75);
              kept[k][i % sizes[k]] = ld(0);
              const outcome om = call(f, moved, seq, a...), ok = call(f, kept, seq, a...);
              if (om.refused == ok.refused && close(om, ok, ld(0))) return;
            }
            check<T>(name, int(k), c, e, o, ref, base);
          };
          one.template operator()<float>();
          one.template operator()<double>();
        }
      }
  }

  // The documentation table (docs/reference.md, "What bad inputs get"): rows with the same
  // cells are merged.
  std::string markdown() const {
    const auto word = [](const expect& e) -> std::string {
      switch (e.k) {
        case value: return "value";
        case nan_out: return "NaN";
        case nonfinite: return "NaN or Inf";
        case finite: return "finite";
        case invariant: return "as at scale 1";
        case refused: return std::string("refused: ") + e.reason;
        case any: return "no crash";
        case measure: return "value()";
      }
      return "?";
    };
    const auto cell = [&](const expectations& x, std::initializer_list<cls> cs) {
      std::string r;
      for (cls c : cs) {
        const std::string w = word(x.by_class[c]);
        if (r.empty()) r = w;
        else if (r.find(w) == std::string::npos) r += " / " + w;
      }
      return r;
    };
    std::vector<std::pair<std::string, std::string>> groups;  // cells, names
    for (const auto& d : docs)
      for (std::size_t k = 0; k < d.by_arg.size(); ++k) {
        const auto& x = d.by_arg[k];
        const std::string cells = cell(x, {nan, nan_one}) + " | " + cell(x, {pinf, ninf}) + " | " +
                                  cell(x, {pzero, nzero}) + " | " + cell(x, {denormal}) + " | " +
                                  cell(x, {tiny, huge}) + " | " + cell(x, {at_infinity}) + " | " +
                                  (d.pairs ? cell(x, {same}) + " | " + cell(x, {opposite})
                                       : std::string("— | —"));
        const std::string name = "`" + d.name + "`" + (d.by_arg.size() > 1 ? " (arg " + std::to_string(k + 1) + ")" : "");
        auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == cells; });
        if (it == groups.end()) groups.push_back({cells, name});
        else it->second += ", " + name;
      }
    std::string out =
        "| functions | NaN | ±Inf | ±0 | denormal | 1e±300 | at infinity | same | opposite |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : groups) out += "| " + g.second + " | " + g.first + " |\n";
    return out;
  }
};

// The components of a value in storage order, widened: the arguments' ordinary values.
template <class V>
std::vector<ld> members(const V& v) {
  std::vector<ld> c;
  rga::for_each_component(v, [&](auto, auto, ld x) { c.push_back(x); });
  return c;
}

}  // namespace sweep
