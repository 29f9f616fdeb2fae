// Compile-fail test: sine and cosine in a constant expression reduce every finite float and
// double exactly, and refuse Inf (and NaN) by name instead of "overflow in constant expression".
// With RGA_FAIL_GOOD the angle is the largest finite double, which is reduced exactly.
// expect: constexpr_angle_must_be_finite
#include <limits>

#include <rga/rga.hpp>

#if defined(RGA_FAIL_GOOD)
constexpr double angle = std::numeric_limits<double>::max();
#else
constexpr double angle = std::numeric_limits<double>::infinity();
#endif
constexpr rga::motor<double> q = rga::motor<double>::rotation(rga::line<double>(0, 0, 1, 0, 0, 0), angle);

int main() { return q.vw > 2 ? 1 : 0; }
