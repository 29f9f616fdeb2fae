// rga_bench_predicates: the exact predicates (rga/ops/predicates.hpp) against the plain double
// evaluation of the same polynomial (the engine's products, no filter: the cost of exactness),
// and against CGAL's Exact_predicates_inexact_constructions_kernel (CGAL::orientation of four
// Point_3 / three Point_2, bench/predicates_cgal.cpp) when CGAL was found (bench/CMakeLists.txt).
//
// Inputs, 1024 configurations per benchmark, fixed seeds:
//   random      uniform points in [-1, 1]^3 (^2), weight 1: the filter decides
//   nearly      the first point built on the plane (line) of the others in doubles: rounded off
//               it by an ulp or so; the filter fails, the exact sign is non-zero
//   degenerate  integer points exactly on a common plane (line): every sign is 0, exact path
// Names: <predicate>/<implementation>/<inputs>/1024. Before any benchmark runs, the predicates
// are checked against CGAL on every input (and the plain evaluation's sign against the exact one
// on the random inputs); a mismatch aborts. Listing the benchmarks runs only that check, so it
// is the ctest rga_bench_predicates_self_check.
#include <benchmark/benchmark.h>

#include <rga/planar.hpp>
#include <rga/rga.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "predicates_cgal.hpp"

namespace {

constexpr std::size_t count = 1024;
enum class inputs { random, nearly, degenerate };
constexpr const char* input_names[] = {"random", "nearly", "degenerate"};

using P3 = rga::point<double>;
using P2 = rga::planar::point<double>;

std::vector<std::array<P3, 4>> make3(inputs kind, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), a(-3, 3);
  std::uniform_int_distribution<int> i(-1000, 1000), k(-20, 20);
  std::vector<std::array<P3, 4>> r(count);
  for (auto& c : r) {
    if (kind == inputs::random) {
      for (auto& p : c) p = P3{u(gen), u(gen), u(gen)};
      continue;
    }
    const bool integers = kind == inputs::degenerate;
    for (std::size_t j = 1; j < 4; ++j)
      c[j] = integers ? P3{double(i(gen)), double(i(gen)), double(i(gen))} : P3{u(gen), u(gen), u(gen)};
    const double s = integers ? k(gen) : a(gen), t = integers ? k(gen) : a(gen);
    c[0] = P3{c[1].x + s * (c[2].x - c[1].x) + t * (c[3].x - c[1].x), c[1].y + s * (c[2].y - c[1].y) + t * (c[3].y - c[1].y),
              c[1].z + s * (c[2].z - c[1].z) + t * (c[3].z - c[1].z)};
  }
  return r;
}

std::vector<std::array<P2, 3>> make2(inputs kind, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), a(-3, 3);
  std::uniform_int_distribution<int> i(-1000, 1000), k(-20, 20);
  std::vector<std::array<P2, 3>> r(count);
  for (auto& c : r) {
    if (kind == inputs::random) {
      for (auto& p : c) p = P2{u(gen), u(gen)};
      continue;
    }
    const bool integers = kind == inputs::degenerate;
    for (std::size_t j = 1; j < 3; ++j) c[j] = integers ? P2{double(i(gen)), double(i(gen))} : P2{u(gen), u(gen)};
    const double s = integers ? k(gen) : a(gen);
    c[0] = P2{c[1].x + s * (c[2].x - c[1].x), c[1].y + s * (c[2].y - c[1].y)};
  }
  return r;
}

// The plain double evaluation of the same polynomials: the engine's p ∧ q ∧ r ∧ s, no filter.
[[gnu::always_inline]] inline int plain3(const std::array<P3, 4>& c) {
  const auto v = rga::wedge(rga::wedge(rga::wedge(c[0], c[1]), c[2]), c[3]);
  const double d = rga::coefficient<rga::antiscalar_index<rga::rigid3>>(v);
  return (d > 0) - (d < 0);
}
[[gnu::always_inline]] inline int exact3(const std::array<P3, 4>& c) { return rga::orientation(c[0], c[1], c[2], c[3]); }
[[gnu::always_inline]] inline int plain2(const std::array<P2, 3>& c) {
  const auto v = rga::planar::wedge(rga::planar::wedge(c[0], c[1]), c[2]);
  const double d = rga::coefficient<rga::antiscalar_index<rga::rigid2>>(v);
  return (d > 0) - (d < 0);
}
[[gnu::always_inline]] inline int exact2(const std::array<P2, 3>& c) { return rga::planar::orientation(c[0], c[1], c[2]); }

bench_predicates::config3 plain_coords(const std::array<P3, 4>& c) {
  bench_predicates::config3 r;
  for (std::size_t j = 0; j < 4; ++j) r[j] = {c[j].x, c[j].y, c[j].z};
  return r;
}
bench_predicates::config2 plain_coords(const std::array<P2, 3>& c) {
  bench_predicates::config2 r;
  for (std::size_t j = 0; j < 3; ++j) r[j] = {c[j].x, c[j].y};
  return r;
}

// F is a lambda (a type of its own), not a function pointer: the call is inlined into the loop at
// every flag set (a pointer argument is an indirect call per item at -O2), as CGAL's is.
template <class Config, class F>
void run(benchmark::State& state, const std::vector<Config>& in, F f) {
  for (auto _ : state) {
    int sum = 0;
    for (const auto& c : in) sum += f(c);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * in.size()));
}

[[noreturn]] void mismatch(const char* what, inputs kind, std::size_t n) {
  std::fprintf(stderr, "rga_bench_predicates: self-check failed: %s on %s input %zu\n", what, input_names[int(kind)], n);
  std::exit(1);
}

const bool registered = [] {
  for (const inputs kind : {inputs::random, inputs::nearly, inputs::degenerate}) {
    const std::string tail = std::string("/") + input_names[int(kind)] + "/1024";
    const auto d3 = make3(kind, 1 + unsigned(kind));
    const auto d2 = make2(kind, 11 + unsigned(kind));
    std::size_t zeros3 = 0, zeros2 = 0;
    for (std::size_t n = 0; n < count; ++n) {
      zeros3 += exact3(d3[n]) == 0, zeros2 += exact2(d2[n]) == 0;
      if (kind == inputs::random && plain3(d3[n]) != exact3(d3[n])) mismatch("plain orient3d", kind, n);
      if (kind == inputs::random && plain2(d2[n]) != exact2(d2[n])) mismatch("plain orient2d", kind, n);
    }
    if (kind == inputs::degenerate && (zeros3 != count || zeros2 != count)) mismatch("degenerate inputs not all zero", kind, 0);
    if (kind == inputs::nearly && (zeros3 > count / 10 || zeros2 > count / 2)) mismatch("nearly: too many zeros", kind, 0);
    benchmark::RegisterBenchmark(("orient3d/plain" + tail).c_str(), [d3](benchmark::State& s) { run(s, d3, [](const auto& c) __attribute__((always_inline)) { return plain3(c); }); });
    benchmark::RegisterBenchmark(("orient3d/rga" + tail).c_str(), [d3](benchmark::State& s) { run(s, d3, [](const auto& c) __attribute__((always_inline)) { return exact3(c); }); });
    benchmark::RegisterBenchmark(("orient2d/plain" + tail).c_str(), [d2](benchmark::State& s) { run(s, d2, [](const auto& c) __attribute__((always_inline)) { return plain2(c); }); });
    benchmark::RegisterBenchmark(("orient2d/rga" + tail).c_str(), [d2](benchmark::State& s) { run(s, d2, [](const auto& c) __attribute__((always_inline)) { return exact2(c); }); });
    if (bench_predicates::cgal_available()) {
      std::vector<bench_predicates::config3> c3;
      std::vector<bench_predicates::config2> c2;
      for (std::size_t n = 0; n < count; ++n) {
        c3.push_back(plain_coords(d3[n]));
        c2.push_back(plain_coords(d2[n]));
        if (bench_predicates::cgal_orient3d(c3[n]) != exact3(d3[n])) mismatch("orient3d against CGAL", kind, n);
        if (bench_predicates::cgal_orient2d(c2[n]) != exact2(d2[n])) mismatch("orient2d against CGAL", kind, n);
      }
      bench_predicates::register_cgal(tail, c3, c2);
    }
  }
  if (bench_predicates::cgal_available())
    std::fprintf(stderr, "rga_bench_predicates: self-check passed (rga agrees with CGAL %s on every input and with "
                         "the plain evaluation on the random ones)\n", bench_predicates::cgal_version());
  else
    std::fprintf(stderr, "rga_bench_predicates: self-check passed (rga agrees with the plain evaluation on the random "
                         "inputs; CGAL not found: no CGAL rows)\n");
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
