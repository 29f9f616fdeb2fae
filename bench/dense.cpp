// What the compile-time table buys: the geometric antiproduct of two dense 16-component values
// with a 16×16 table read at run time (the naive baseline), rga's dense product on
// multivector<T> (16 blades, all 256 terms, but with the table's zeros and signs compiled in),
// and rga on motor ⟇ motor (the shapes' 64 terms of which 48 are non-zero).
#include "common.hpp"

namespace {

using bench::run_items;

// e_i ⟇ e_j for every pair of basis blades, read off rga by multiplying basis multivectors.
template <class T>
hand::dense_table<T> make_table() {
  hand::dense_table<T> t{};
  for (std::size_t i = 0; i < 16; ++i)
    for (std::size_t j = 0; j < 16; ++j) {
      rga::multivector<T> a{}, b{};
      a[i] = T(1);
      b[j] = T(1);
      const std::array<T, 16> c = rga::to_dense(rga::geometric_antiproduct(a, b));
      int nonzero = 0;
      t.index[i][j] = 0;
      t.sign[i][j] = T(0);
      for (std::size_t k = 0; k < 16; ++k)
        if (c[k] != T(0)) {
          ++nonzero;
          t.index[i][j] = static_cast<unsigned char>(k);
          t.sign[i][j] = c[k];
        }
      if (nonzero > 1 || (nonzero == 1 && t.sign[i][j] != T(1) && t.sign[i][j] != T(-1))) {
        std::fprintf(stderr, "rga_bench: e%zu * e%zu is not a signed basis blade\n", i, j);
        std::abort();
      }
    }
  return t;
}

template <class T>
hand::dense_table<T>& table() {
  static hand::dense_table<T> t = make_table<T>();
  return t;
}

template <class T>
struct dense_data {
  bench::vec<std::array<T, 16>> a, b, c;
  bench::vec<rga::multivector<T>> ma, mb, mc;
  bench::vec<rga::motor<T>> qa, qb, qc;
  explicit dense_data(std::size_t n) : a(n), b(n), c(n), ma(n), mb(n), mc(n), qa(n), qb(n), qc(n) {
    bench::rng r(19);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 16; ++k) {
        a[i][k] = T(r.uniform(-1, 1));
        b[i][k] = T(r.uniform(-1, 1));
        ma[i][k] = a[i][k];
        mb[i][k] = b[i][k];
      }
      qa[i] = bench::random_motor<T>(r);
      qb[i] = bench::random_motor<T>(r);
    }
  }
};

template <class T>
dense_data<T>& data() {
  static dense_data<T> d(bench::call_n);
  return d;
}

template <class T>
void register_for() {
  const char* t = bench::type_name<T>();
  constexpr std::size_t n = bench::call_n;
  benchmark::RegisterBenchmark(bench::name("dense", "naive_table", t, n).c_str(), [](benchmark::State& st) {
    auto& d = data<T>();
    const hand::dense_table<T>* tab = &table<T>();
    benchmark::DoNotOptimize(tab);
    run_items(st, n, 3 * 16 * sizeof(T), [&] {
      for (std::size_t i = 0; i < n; ++i) hand::dense_antiproduct(*tab, d.a[i].data(), d.b[i].data(), d.c[i].data());
    });
  });
  benchmark::RegisterBenchmark(bench::name("dense", "rga_multivector", t, n).c_str(), [](benchmark::State& st) {
    auto& d = data<T>();
    run_items(st, n, 3 * 16 * sizeof(T), [&] {
      for (std::size_t i = 0; i < n; ++i) d.mc[i] = rga::geometric_antiproduct(d.ma[i], d.mb[i]);
    });
  });
  benchmark::RegisterBenchmark(bench::name("dense", "rga_motor", t, n).c_str(), [](benchmark::State& st) {
    auto& d = data<T>();
    run_items(st, n, 3 * sizeof(rga::motor<T>), [&] {
      for (std::size_t i = 0; i < n; ++i) d.qc[i] = rga::geometric_antiproduct(d.qa[i], d.qb[i]);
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
  auto& d = data<T>();
  for (std::size_t i = 0; i < d.a.size(); ++i) {
    std::array<T, 16> got{};
    hand::dense_antiproduct(table<T>(), d.a[i].data(), d.b[i].data(), got.data());
    bench::expect_close("naive 16x16-table antiproduct vs rga on multivector", t, got,
                        rga::to_dense(rga::geometric_antiproduct(d.ma[i], d.mb[i])));
  }
}

}  // namespace

void bench::self_check_dense() {
  check_for<float>();
  check_for<double>();
}
