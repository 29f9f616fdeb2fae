// A line cannot become a point: the point type lacks the line's blades. The diagnostic names the
// line's blades and the missing ones (here all six), spelled out as template arguments; the
// instantiation context names the two types (check_shape_fits<point<double>, line<double>>), not
// their masks ("From = 2016; To = 30" before). g++ 12 prints
//   note: 'rga::detail::cannot_convert<rga::detail::value_blades<'e', '4', '1', ' ', ...>,
//          rga::detail::target_type_lacks_blades<'e', '4', '1', ' ', ...> >::value' evaluates to false
// and clang 14 the same in "static_assert failed due to requirement ...".
// expect: target_type_lacks_blades<'e', '4', '1', ' ', 'e', '4', '2', ' ', 'e', '4', '3', ' ', 'e', '2', '3', ' ', 'e', '3', '1', ' ', 'e', '1', '2'>
// expect: the target type lacks blades that the value holds
#include <rga/rga.hpp>

int main() {
  const rga::line<double> l{1, 2, 3, 4, 5, 6};
#ifdef RGA_FAIL_GOOD
  const rga::motor<double> target = l;  // a motor holds every blade of a line
#else
  const rga::point<double> target = l;
#endif
  return static_cast<int>(rga::to_dense(target)[0]);
}
