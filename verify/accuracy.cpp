// Accuracy of float and double against cpp_bin_float_100, for every operation that rounds.
//
// For each operation and each of float and double: N random inputs (fixed seeds; a quarter of them
// near-degenerate: rotation angles within 1e-6 of 0 and ±π, translations and coordinates of 1e6,
// nearly parallel planes and lines, nearly coincident points, mixed magnitudes). The inputs are
// rounded to T once; the reference is the same library function evaluated in cpp_bin_float_100 on
// exactly those T inputs, so what is measured is the rounding of the evaluation itself, not of the
// inputs. The error of one result is
//
//   max_i |result_i − reference_i| / ulp_T(max_i |reference_i|)
//
// over its components (16 blades, or the matrix entries, or axis + angle + displacement), i.e. in
// ulps of the result's magnitude. The program prints a markdown table of the maximum and the
// 99.9th percentile per operation and returns 1 when an operation's maximum exceeds its bound in
// `bounds` below, over all inputs or over the regular ones (the same numbers are in
// docs/accuracy.md, with a measured table).
//
// N is 100 000 with `verify_accuracy full`, else the default below (chosen so that the ctest run
// stays near a minute on two cores); any other argument is taken as N. Diagnostics:
// RGA_ACCURACY_ONLY=<text> measures only the operations whose name contains <text>, and
// RGA_ACCURACY_WORST=1 prints the inputs of each operation's worst sample (also printed for an
// operation over its bound).
#include <rga/rga.hpp>

#include "corpus.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace {

namespace mp = boost::multiprecision;
using R100 = mp::cpp_bin_float_100;

constexpr int default_count = 20000;

// ---- the documented bounds: max error in ulps of the result's magnitude -----------------------
// Over all inputs, and over the regular three quarters alone (the near-degenerate quarter is where
// the ill-conditioned operations lose digits to cancellation: a join of far, nearly collinear
// points, the meet of nearly parallel flats, ...). Set from a 100 000-sample run (GCC 12 -O2;
// docs/accuracy.md has the measured table) as twice the measured maximum, rounded up to two
// digits. The ctest run draws a prefix of the same inputs, so its maxima are at most those. An
// operation without an entry here fails.
struct bound {
  const char* op;
  double max_float, max_double, regular_float, regular_double;
};
constexpr bound bounds[] = {
    {"wedge point ∧ point", 2.9e+07, 2.5e+08, 59, 44},
    {"wedge line ∧ point", 8.6e+09, 2.7e+10, 150, 290},
    {"antiwedge plane ∨ plane", 4500, 1500, 23, 32},
    {"antiwedge line ∨ plane", 12000, 17000, 230, 1800},
    {"geometric_product dense ⟑ dense", 11, 14, 11, 14},
    {"geometric_antiproduct dense ⟇ dense", 11, 15, 11, 12},
    {"dot line • line, antidot line ∘ line", 2000, 3200, 2000, 2000},
    {"bulk_norm line", 2.7, 2.8, 2.7, 2.8},
    {"weight_norm line", 2.7, 2.7, 2.7, 2.7},
    {"geometric_norm point", 2.7, 2.6, 2.7, 2.5},
    {"unitize point", 1, 1, 1, 1},
    {"unitize line", 4.2, 4.2, 4.2, 4.2},
    {"unitize plane", 4.2, 4.5, 4.2, 4.5},
    {"unitize motor", 4.4, 5.3, 4.4, 4.6},
    {"distance point–point", 3.5, 3.4, 3.5, 3.4},
    {"distance point–line", 84, 120, 16, 17},
    {"distance point–plane", 29000, 22000, 34, 41},
    {"distance line–line", 1.7e+07, 1.5e+07, 310, 240},
    {"distance plane–plane", 1.3e+06, 1.2e+06, 49, 79},
    {"angle plane–plane", 5.8, 5.8, 5.8, 5.7},
    {"angle line–line", 4.3, 5.8, 4.3, 5.8},
    {"angle line–plane", 6.1, 6.4, 6.1, 6.4},
    {"project point → plane", 12, 11, 12, 11},
    {"project point → line", 13, 9.1, 13, 9.1},
    {"project line → plane", 9.2e+06, 1.1e+07, 69, 130},
    {"support line", 3, 2.9, 3, 2.8},
    {"transform motor · point", 50, 51, 30, 28},
    {"transform motor · line", 220, 500, 69, 88},
    {"transform motor · plane", 33000, 25000, 92, 93},
    {"transform motor · motor", 78, 60, 78, 60},
    {"transform flector · point", 51, 37, 35, 28},
    {"transform flector · plane", 28000, 6100, 97, 76},
    {"sandwich motor · point (fused)", 56, 57, 56, 44},
    {"sandwich motor · line (fused)", 240, 190, 67, 67},
    {"compose motor ⟇ motor", 34, 32, 26, 26},
    {"inverse motor", 5.6, 5.9, 5.6, 5.2},
    {"constrain motor", 5.5, 6.6, 5.5, 6.6},
    {"motor::rotation(axis, angle)", 6, 5.5, 6, 5.5},
    {"motor::screw(axis, angle, d)", 6.6, 6.9, 6.6, 6.9},
    {"exp line", 7.3, 7.4, 7.3, 7.4},
    {"log motor", 9.7, 13, 9.7, 13},
    {"sqrt motor", 7.8, 9.1, 7.7, 7.7},
    {"screw_parameters motor", 160, 280, 120, 190},
    {"interpolate(Q1, Q2, t)", 120, 220, 87, 87},
    {"blend(Q1, Q2, t)", 64, 33, 23, 19},
    {"line_to_line(k, l)", 1, 20, 1, 20},
    {"to_matrix motor", 4.8, 5.1, 4.8, 4.6},
    {"motor_from_matrix", 7.8, 7.9, 7.8, 7.9},
    {"flector_from_matrix", 6.6, 9.3, 6.6, 9.3},
};

// The inputs and the operations: verify/corpus.hpp.
using namespace rga_corpus;

// A result as its components in cpp_bin_float_100 (exact for float and double).
template <class X>
void flatten_into(std::vector<R100>& out, const X& x) {
  if constexpr (rga::value<X>) {
    for (const auto& c : rga::to_dense(x)) out.push_back(R100(c));
  } else if constexpr (requires { x.axis; x.angle; x.displacement; }) {
    flatten_into(out, x.axis);
    out.push_back(R100(x.angle));
    out.push_back(R100(x.displacement));
  } else if constexpr (requires { x[0][0]; }) {
    for (const auto& row : x)
      for (const auto& c : row) out.push_back(R100(c));
  } else {
    out.push_back(R100(x));
  }
}

// Error in ulps of the reference's magnitude (infinite for NaN or a non-zero result of a zero
// reference).
template <class T>
double ulp_error(const std::vector<R100>& r, const std::vector<R100>& ref) {
  R100 mag = 0, diff = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (isnan(r[i]) || isnan(ref[i])) return std::numeric_limits<double>::infinity();
    mag = std::max(mag, R100(abs(ref[i])));
    diff = std::max(diff, R100(abs(R100(r[i] - ref[i]))));
  }
  if (mag == 0) return diff == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  const double m = static_cast<double>(mag);
  const double ulp = std::ldexp(1.0, std::ilogb(m) - (std::numeric_limits<T>::digits - 1));
  return static_cast<double>(diff) / ulp;
}

// ---- the measurement --------------------------------------------------------------------------
struct stats {
  double max = 0, p999 = 0, max_regular = 0;
  std::string worst;  // the inputs of the worst sample
};

struct row {
  std::string op;
  stats f, d;
  double bound_f = 0, bound_d = 0, bound_rf = 0, bound_rd = 0;
  bool has_bound = false, ok = true;
  double seconds = 0;
};

std::uint64_t hash(const char* s) {
  std::uint64_t h = 1469598103934665603ull;
  for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 1099511628211ull;
  return h;
}

template <class T, class Gen, class F>
stats errors_for(const char* name, int n, Gen& gen, F& f) {
  source src(hash(name) + std::numeric_limits<T>::digits);
  std::vector<double> errs;
  errs.reserve(static_cast<std::size_t>(n));
  std::vector<R100> a, b;
  stats st;
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const bool deg = i % 4 == 0;
    const auto in = cast_all<T>(gen(src, deg));
    const auto in_ref = cast_all<R100>(in);
    a.clear();
    b.clear();
    flatten_into(a, std::apply(f, in));
    flatten_into(b, std::apply(f, in_ref));
    const double e = ulp_error<T>(a, b);
    if (errs.empty() || !(e <= worst)) {
      worst = e;
      std::vector<R100> x;
      std::apply([&](const auto&... v) { (flatten_into(x, v), ...); }, in);
      st.worst.clear();
      for (const auto& c : x) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g ", static_cast<double>(c));
        st.worst += buf;
      }
    }
    errs.push_back(e);
    if (!deg && !(e <= st.max_regular)) st.max_regular = e;
  }
  st.max = *std::max_element(errs.begin(), errs.end(), [](double x, double y) { return x < y || std::isnan(y); });
  const auto k = static_cast<std::ptrdiff_t>(0.999 * static_cast<double>(errs.size() - 1));
  std::nth_element(errs.begin(), errs.begin() + k, errs.end());
  st.p999 = errs[static_cast<std::size_t>(k)];
  return st;
}

std::vector<row> rows;
int count = default_count;

template <class Gen, class F>
void measure(const char* name, Gen gen, F f) {
  // RGA_ACCURACY_ONLY=<text>: measure only the operations whose name contains it (diagnostics)
  if (const char* only = std::getenv("RGA_ACCURACY_ONLY"); only && !std::strstr(name, only)) return;
  const auto t0 = std::chrono::steady_clock::now();
  row r;
  r.op = name;
  r.f = errors_for<float>(name, count, gen, f);
  r.d = errors_for<double>(name, count, gen, f);
  for (const auto& b : bounds)
    if (r.op == b.op) {
      r.has_bound = true;
      r.bound_f = b.max_float;
      r.bound_d = b.max_double;
      r.bound_rf = b.regular_float;
      r.bound_rd = b.regular_double;
    }
  r.ok = r.has_bound && r.f.max <= r.bound_f && r.d.max <= r.bound_d && r.f.max_regular <= r.bound_rf &&
         r.d.max_regular <= r.bound_rd;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "%-40s %6.2f s\n", name, r.seconds);
  if (!r.ok && r.has_bound)
    std::printf("over its bound: %s; worst float inputs: %s; worst double inputs: %s\n", name, r.f.worst.c_str(),
                r.d.worst.c_str());
  if (std::getenv("RGA_ACCURACY_WORST"))
    std::fprintf(stderr, "  worst float inputs: %s\n  worst double inputs: %s\n", r.f.worst.c_str(), r.d.worst.c_str());
  rows.push_back(r);
}


// 3 significant digits, no exponent below 1e5.
std::string fmt(double x) {
  char b[32];
  if (std::isinf(x) || std::isnan(x)) return "inf";
  if (x < 1e5)
    std::snprintf(b, sizeof b, "%.3g", x);
  else
    std::snprintf(b, sizeof b, "%.2e", x);
  return b;
}

void run_all() {
  operations([](const char* name, auto gen, auto f) { measure(name, gen, f); });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) count = std::strcmp(argv[1], "full") == 0 ? 100000 : std::atoi(argv[1]);
  if (count < 4) count = 4;
  const auto t0 = std::chrono::steady_clock::now();
  run_all();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("## Accuracy: error in ulps of the result's magnitude, %d inputs per operation and type "
              "(a quarter near-degenerate)\n\n",
              count);
  std::printf("| operation | float max | float p99.9 | float max, regular | bounds (all / regular) | double max | "
              "double p99.9 | double max, regular | bounds (all / regular) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int failed = 0;
  auto bound_text = [](const row& r, double all, double regular) {
    return r.has_bound ? fmt(all) + " / " + fmt(regular) : std::string("none");
  };
  for (const auto& r : rows) {
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s |%s\n", r.op.c_str(), fmt(r.f.max).c_str(),
                fmt(r.f.p999).c_str(), fmt(r.f.max_regular).c_str(), bound_text(r, r.bound_f, r.bound_rf).c_str(),
                fmt(r.d.max).c_str(), fmt(r.d.p999).c_str(), fmt(r.d.max_regular).c_str(),
                bound_text(r, r.bound_d, r.bound_rd).c_str(), r.ok ? "" : " **exceeds its bound**");
    failed += !r.ok;
  }
  std::printf("\n%zu operations, %d over their bounds, %.1f s\n", rows.size(), failed, secs);
  return failed == 0 ? 0 : 1;
}
