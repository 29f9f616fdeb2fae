// transform by a motor that is not unit, in constant evaluation: the compile error names the
// precondition (rga::precondition::transform_needs_unit_operator). Lines of weights 2 and 3 give
// a motor of weight 6 (issue 15, item 2); the good variant unitizes it first.
// expect: transform_needs_unit_operator
#include <rga/rga.hpp>

constexpr rga::line<double> k(3, 0, 0, 0, 0, 0);
constexpr rga::line<double> l(2, 0, 0, 0, 0, -2);
#ifdef RGA_FAIL_GOOD
constexpr rga::motor<double> q = rga::motor<double>(rga::geometric_antiproduct(l, k)) / 6.0;
#else
constexpr rga::motor<double> q = rga::motor_from_lines(l, k);
#endif
constexpr rga::point<double> p = rga::transform(q, rga::point<double>{0, 0, 0});
static_assert(p.y / p.w == 2.0 || p.y / p.w == -2.0);

int main() { return 0; }
