// Compile-fail test: a batch transform of lines into points fits no overload; instead of a list
// of every transform of rga (121 lines with g++ 12), one static_assert says what is wrong. With
// RGA_FAIL_GOOD the output holds lines too.
// expect: rga: batch transform\(X, in, out\): in and out hold different types
#include <span>
#include <vector>

#include <rga/rga.hpp>

int main() {
  using namespace rga;
  const motor<double> Q = motor<double>::translation(1, 2, 3);
  const std::vector<line<double>> in(4, line<double>{1, 0, 0, 0, 0, 0});
#if defined(RGA_FAIL_GOOD)
  std::vector<line<double>> out(4);
#else
  std::vector<point<double>> out(4);
#endif
  transform(Q, std::span<const line<double>>(in), std::span(out));
  return static_cast<int>(out.size());
}
