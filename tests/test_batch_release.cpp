// The batch transform's documented behaviour for broken preconditions in a release build
// (NDEBUG, no RGA_THROW_ON_PRECONDITION): mismatched sizes are clamped to the shortest span or
// column, and nothing outside the caller's arrays is read or written (every array here is a
// std::vector of exactly its size, so AddressSanitizer, in scripts/test's sanitize build, catches
// any access past one); an overlapping output gets NaN. The checks before the clamp existed:
// in columns of 10 and out columns of 9 wrote past the output (issue 20).
#ifndef NDEBUG
#define NDEBUG
#endif
#undef RGA_THROW_ON_PRECONDITION
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <rga/rga.hpp>

#include "support/motion_reference.hpp"

using namespace rga;
using ref::motion::rng;

namespace {
template <class T>
bool close(T a, T b) {
  return std::abs(a - b) <= (std::is_same_v<T, float> ? T(1e-4) : T(1e-12)) * std::max(T(1), std::abs(b));
}
template <class T>
std::vector<T> random_column(rng& r, std::size_t n, double lo = -5, double hi = 5) {
  std::vector<T> c(n);
  for (auto& v : c) v = T(r.uniform(lo, hi));
  return c;
}
}  // namespace

TEMPLATE_TEST_CASE("release batch: mismatched spans are clamped to the shorter", "[batch][release]", float, double) {
  using T = TestType;
  rng r(80);
  const auto q = ref::motion::random_motor<T>(r);
  for (std::size_t n_in : {0u, 1u, 9u, 10u, 33u})
    for (std::size_t n_out : {0u, 1u, 9u, 10u, 33u}) {
      INFO("in " << n_in << " out " << n_out);
      std::vector<point<T>> in(n_in);
      for (auto& p : in) p = point<T>(T(r.uniform(-5, 5)), T(r.uniform(-5, 5)), T(r.uniform(-5, 5)), T(1));
      const point<T> sentinel(T(-7), T(-7), T(-7), T(-7));
      std::vector<point<T>> out(n_out, sentinel);
      transform(q, std::span<const point<T>>(in), std::span<point<T>>(out));
      const std::size_t n = std::min(n_in, n_out);
      for (std::size_t i = 0; i < n; ++i) CHECK(close(out[i].x, transform(q, in[i]).x));
      for (std::size_t i = n; i < n_out; ++i) CHECK(out[i] == sentinel);
      std::vector<line<T>> lin(n_in), lout(n_out);
      for (auto& l : lin) l = line<T>(T(1), T(0), T(0), T(0), T(r.uniform(-5, 5)), T(r.uniform(-5, 5)));
      transform(q, std::span<const line<T>>(lin), std::span<line<T>>(lout));
      for (std::size_t i = 0; i < n; ++i) CHECK(close(lout[i].mz, transform(q, lin[i]).mz));
      std::vector<plane<T>> gin(n_in, plane<T>(T(0), T(0), T(1), T(-2))), gout(n_out);
      transform(q, std::span<const plane<T>>(gin), std::span<plane<T>>(gout));
      for (std::size_t i = 0; i < n; ++i) CHECK(close(gout[i].w, transform(q, gin[i]).w));
    }
}

TEMPLATE_TEST_CASE("release batch: mismatched columns are clamped to the shortest", "[batch][release]", float,
                   double) {
  using T = TestType;
  rng r(81);
  const auto q = ref::motion::random_motor<T>(r);
  const T sentinel = T(-7);
  // the case: in columns of 10, out columns of 9; then one short column on either side
  for (auto [n_in, n_out, n_short] : {std::array<std::size_t, 3>{10, 9, 10}, {9, 10, 10}, {17, 17, 5}, {40, 40, 0}}) {
    INFO("in " << n_in << " out " << n_out << " in.y " << n_short);
    auto x = random_column<T>(r, n_in), y = random_column<T>(r, n_short), z = random_column<T>(r, n_in),
         w = random_column<T>(r, n_in, 0.5, 2);
    std::vector<T> ox(n_out, sentinel), oy(n_out, sentinel), oz(n_out, sentinel), ow(n_out, sentinel);
    transform(q, point_columns<const T>{x, y, z, w}, point_columns<T>{ox, oy, oz, ow});
    const std::size_t n = std::min({n_in, n_out, n_short});
    for (std::size_t i = 0; i < n; ++i) {
      const auto e = transform(q, point<T>(x[i], y[i], z[i], w[i]));
      CHECK(close(ox[i], e.x));
      CHECK(close(ow[i], e.w));
    }
    for (std::size_t i = n; i < n_out; ++i) CHECK((ox[i] == sentinel && oy[i] == sentinel && oz[i] == sentinel && ow[i] == sentinel));
    // unit points (no w) and a short output column
    std::vector<T> sx(n_out, sentinel), sy(n_out / 2, sentinel), sz(n_out, sentinel);
    transform(q, point_columns<const T>{x, y, z}, point_columns<T>{sx, sy, sz});
    for (std::size_t i = std::min(n, n_out / 2); i < n_out; ++i) CHECK(sx[i] == sentinel);
    // lines and planes
    std::vector<std::vector<T>> l;
    for (std::size_t k = 0; k < 6; ++k) l.push_back(random_column<T>(r, k == 4 ? n_short : n_in));
    std::vector<std::vector<T>> lo(6, std::vector<T>(n_out, sentinel));
    transform(q, line_columns<const T>{l[0], l[1], l[2], l[3], l[4], l[5]},
              line_columns<T>{lo[0], lo[1], lo[2], lo[3], lo[4], lo[5]});
    for (std::size_t i = 0; i < n; ++i)
      CHECK(close(lo[5][i], transform(q, line<T>(l[0][i], l[1][i], l[2][i], l[3][i], l[4][i], l[5][i])).mz));
    for (std::size_t i = n; i < n_out; ++i) CHECK(lo[2][i] == sentinel);
    std::vector<T> px(n_out, sentinel), py(n_out, sentinel), pz(n_out, sentinel), pw(n_out, sentinel);
    transform(q, plane_columns<const T>{x, y, z, w}, plane_columns<T>{px, py, pz, pw});
    for (std::size_t i = n; i < n_out; ++i) CHECK(pw[i] == sentinel);
    // a plane has no implicit w: an empty w column clamps the call to nothing
    transform(q, plane_columns<const T>{x, y, z, {}}, plane_columns<T>{px, py, pz, pw});
  }
}

TEST_CASE("release batch: an overlapping output gets NaN, nothing else is written", "[batch][release]") {
  rng r(82);
  const auto q = ref::motion::random_motor<double>(r);
  const std::size_t n = 9;
  std::vector<point<double>> buf(n + 1, point<double>(1, 2, 3, 1));
  transform(q, std::span<const point<double>>(buf.data(), n), std::span<point<double>>(buf.data() + 1, n));
  CHECK(buf[0] == point<double>(1, 2, 3, 1));
  for (std::size_t i = 1; i <= n; ++i) CHECK(std::isnan(buf[i].x));
  std::vector<double> x(n + 1, 1.0), y(n, 2.0), z(n, 3.0);
  transform(q, point_columns<const double>{std::span<double>(x.data(), n), y, z},
            point_columns<double>{std::span<double>(x.data() + 1, n), y, z});
  CHECK(x[0] == 1.0);
  for (std::size_t i = 1; i <= n; ++i) CHECK(std::isnan(x[i]));
  for (std::size_t i = 0; i < n; ++i) CHECK((std::isnan(y[i]) && std::isnan(z[i])));
}
