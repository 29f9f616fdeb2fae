// Compile-fail test: a long double angle past the table of 2/π (2^1150 and more) is refused by
// name in constant evaluation; every float and double angle is reduced exactly. With
// RGA_FAIL_GOOD the bivector's weight is 1e300, which is fine.
// expect: constexpr_angle_needs_magnitude_below_2_pow_1150
#include <rga/rga.hpp>

#if defined(RGA_FAIL_GOOD)
constexpr long double weight = 1e300L;
#else
constexpr long double weight = 1e400L;
#endif
constexpr rga::motor<long double> q = rga::exp(rga::line<long double>(weight, 0, 0, 0, 0, 0));

int main() { return q.vw > 2 ? 1 : 0; }
