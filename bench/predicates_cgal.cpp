// CGAL's filtered orientation predicates for rga_bench_predicates (see predicates_cgal.hpp).
#include "predicates_cgal.hpp"

#include <benchmark/benchmark.h>

#ifdef RGA_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace bench_predicates {

#ifdef RGA_HAVE_CGAL
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using cgal3 = std::array<K::Point_3, 4>;
using cgal2 = std::array<K::Point_2, 3>;
cgal3 to_cgal(const config3& c) {
  return {K::Point_3(c[0][0], c[0][1], c[0][2]), K::Point_3(c[1][0], c[1][1], c[1][2]),
          K::Point_3(c[2][0], c[2][1], c[2][2]), K::Point_3(c[3][0], c[3][1], c[3][2])};
}
cgal2 to_cgal(const config2& c) {
  return {K::Point_2(c[0][0], c[0][1]), K::Point_2(c[1][0], c[1][1]), K::Point_2(c[2][0], c[2][1])};
}
[[gnu::always_inline]] inline int orient(const cgal3& c) { return -static_cast<int>(CGAL::orientation(c[0], c[1], c[2], c[3])); }
[[gnu::always_inline]] inline int orient(const cgal2& c) { return static_cast<int>(CGAL::orientation(c[0], c[1], c[2])); }

template <class C>
void run(benchmark::State& state, const std::vector<C>& in) {
  for (auto _ : state) {
    int sum = 0;
    for (const auto& c : in) sum += orient(c);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * in.size()));
}
}  // namespace

bool cgal_available() { return true; }
const char* cgal_version() { return CGAL_VERSION_STR; }
int cgal_orient3d(const config3& c) { return orient(to_cgal(c)); }
int cgal_orient2d(const config2& c) { return orient(to_cgal(c)); }
void register_cgal(const std::string& tail, const std::vector<config3>& c3, const std::vector<config2>& c2) {
  std::vector<cgal3> p3;
  std::vector<cgal2> p2;
  for (const auto& c : c3) p3.push_back(to_cgal(c));
  for (const auto& c : c2) p2.push_back(to_cgal(c));
  benchmark::RegisterBenchmark(("orient3d/cgal" + tail).c_str(), [p3](benchmark::State& s) { run(s, p3); });
  benchmark::RegisterBenchmark(("orient2d/cgal" + tail).c_str(), [p2](benchmark::State& s) { run(s, p2); });
}
#else
bool cgal_available() { return false; }
const char* cgal_version() { return "none"; }
int cgal_orient3d(const config3&) { return 0; }
int cgal_orient2d(const config2&) { return 0; }
void register_cgal(const std::string&, const std::vector<config3>&, const std::vector<config2>&) {}
#endif

}  // namespace bench_predicates
