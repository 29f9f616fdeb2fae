// unitize per item over arrays of points and lines (ops/norm.hpp): the cost of the scaled norm's
// range check (docs/geometry.md, "Scale"). Inputs of ordinary scale, so the fast path is timed.
#include "common.hpp"

namespace {

using bench::each;
using bench::run_items;

template <class T>
struct norm_data {
  bench::vec<rga::point<T>> p, pout;
  bench::vec<rga::line<T>> l, lout;
  explicit norm_data(std::size_t n) : p(n), pout(n), l(n), lout(n) {
    bench::rng r(29);
    for (std::size_t i = 0; i < n; ++i) {
      const rga::point<T> q = bench::random_point<T>(r);
      const T w = T(r.uniform(0.5, 2.0));
      p[i] = rga::point<T>(q.x * w, q.y * w, q.z * w, w);  // weights not 1: unitize has work to do
      l[i] = bench::random_line<T>(r);
    }
  }
};

template <class T>
norm_data<T>& data() {
  static norm_data<T> d(bench::call_n);
  return d;
}

template <class T, class Body>
void reg(const char* variant, Body body) {
  constexpr std::size_t n = bench::call_n;
  benchmark::RegisterBenchmark(bench::name("norm", variant, bench::type_name<T>(), n).c_str(),
                               [body](benchmark::State& st) {
                                 auto& d = data<T>();
                                 run_items(st, n, 0, [&] { body(d, n); });
                               });
}

template <class T>
void register_for() {
  reg<T>("unitize_point", [](norm_data<T>& d, std::size_t n) {
    each(d.p.data(), d.pout.data(), n, [](const rga::point<T>& p) { return rga::unitize(p); });
  });
  reg<T>("unitize_line", [](norm_data<T>& d, std::size_t n) {
    each(d.l.data(), d.lout.data(), n, [](const rga::line<T>& l) { return rga::unitize(l); });
  });
}

const bool registered = [] {
  register_for<float>();
  register_for<double>();
  return true;
}();

}  // namespace
