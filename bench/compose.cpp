// Motor composition A ⟇ B over arrays of pairs: rga's geometric antiproduct (operator*), the
// hand-written 48-multiply formula (bench/hand_formulas.hpp) and the 4×4 matrix product.
#include "common.hpp"

namespace {

using bench::each;
using bench::run_items;

template <class T>
struct compose_data {
  bench::vec<rga::motor<T>> a, b, c;
  bench::vec<hand::motor<T>> ha, hb, hc;
  bench::vec<hand::mat44<T>> ma, mb, mc;
  explicit compose_data(std::size_t n) : a(n), b(n), c(n), ha(n), hb(n), hc(n), ma(n), mb(n), mc(n) {
    bench::rng r(17);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = bench::random_motor<T>(r);
      b[i] = bench::random_motor<T>(r);
      ha[i] = bench::to_hand(a[i]);
      hb[i] = bench::to_hand(b[i]);
      ma[i] = bench::to_mat44(rga::to_matrix(a[i]));
      mb[i] = bench::to_mat44(rga::to_matrix(b[i]));
    }
  }
};

template <class T>
compose_data<T>& data() {
  static compose_data<T> d(bench::call_n);
  return d;
}

template <class T>
void register_for() {
  const char* t = bench::type_name<T>();
  constexpr std::size_t n = bench::call_n;
  benchmark::RegisterBenchmark(bench::name("compose", "rga", t, n).c_str(), [](benchmark::State& st) {
    auto& d = data<T>();
    run_items(st, n, 3 * sizeof(rga::motor<T>), [&] {
      for (std::size_t i = 0; i < n; ++i) d.c[i] = d.a[i] * d.b[i];
    });
  });
  benchmark::RegisterBenchmark(bench::name("compose", "hand48", t, n).c_str(), [](benchmark::State& st) {
    auto& d = data<T>();
    run_items(st, n, 3 * sizeof(hand::motor<T>), [&] {
      for (std::size_t i = 0; i < n; ++i) d.hc[i] = hand::compose(d.ha[i], d.hb[i]);
    });
  });
  benchmark::RegisterBenchmark(bench::name("compose", "matrix4x4", t, n).c_str(), [](benchmark::State& st) {
    auto& d = data<T>();
    run_items(st, n, 3 * sizeof(hand::mat44<T>), [&] {
      for (std::size_t i = 0; i < n; ++i) d.mc[i] = hand::multiply(d.ma[i], d.mb[i]);
    });
  });
}

const bool registered = [] {
  register_for<float>();
  register_for<double>();
  return true;
}();

template <class T>
void check_for() {
  const char* t = bench::type_name<T>();
  const auto& d = data<T>();
  for (std::size_t i = 0; i < d.a.size(); ++i) {
    const rga::motor<T> c = rga::geometric_antiproduct(d.a[i], d.b[i]);
    const auto want = bench::comps(bench::to_hand(c));
    bench::expect_close("hand 48-multiply composition vs rga::geometric_antiproduct", t,
                        bench::comps(hand::compose(d.ha[i], d.hb[i])), want);
    bench::expect_close("operator* vs rga::geometric_antiproduct", t, bench::comps(bench::to_hand(d.a[i] * d.b[i])),
                        want);
    bench::expect_close("4x4 matrix product vs rga::to_matrix(A * B)", t,
                        bench::comps(hand::multiply(d.ma[i], d.mb[i])),
                        bench::comps(bench::to_mat44(rga::to_matrix(c))));
  }
}

}  // namespace

void bench::self_check_compose() {
  check_for<float>();
  check_for<double>();
}
