// The README's quick-start example (tests/test_readme_example.cpp keeps the two in sync).
#include <rga/rga.hpp>
#include <iostream>

int main() {
  using namespace rga;
  const point<double> p{1, 2, 3}, q{4, 6, 3};          // unit points (w = 1)
  const line<double> l = wedge(p, q);                  // the line through them: p ∧ q
  const plane<double> g{0, -1, 0, 4};                  // the plane y = 4, facing -y
  const point<double> x = euclidean(antiwedge(g, l));  // where they meet: g ∨ l, weight 1
  const auto d = distance(point<double>{0, 0, 0}, l);  // a magnitude: bulk / weight
  std::cout << "l = " << l << "\nl meets g at " << x << "\n";
  std::cout << "distance from the origin to l: " << d.value() << "\n";
  static_assert(wedge(point<int>{1, 2, 3}, point<int>{4, 6, 3}) == line<int>{3, 4, 0, -12, 9, -2});
}
