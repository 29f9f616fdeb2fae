// Ray queries with joins and meets, each checked against the plain vector formula:
//   1. ray–plane hit        the ray's line meets the plane: g ∨ l
//   2. ray–triangle hit     inside test by the signs of l ∧ (a ∧ b), l ∧ (b ∧ c), l ∧ (c ∧ a)
//   3. closest points of two skew lines, and their common perpendicular
//   4. distances point–line and line–line
// The example exits with 1 if any result differs from the vector formula by more than 1e-12.
#include <rga/rga.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

using rga::line;
using rga::plane;
using rga::point;

// ---- Plain 3-vectors, for the reference formulas -------------------------------------------
struct vec {
  double x, y, z;
};
vec operator+(vec a, vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
vec operator-(vec a, vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
vec operator*(double s, vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
vec cross(vec a, vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(vec a) { return std::sqrt(dot(a, a)); }

point<double> to_point(vec v) { return {v.x, v.y, v.z}; }   // w = 1: a finite point
point<double> to_direction(vec v) { return {v.x, v.y, v.z, 0.0}; }  // w = 0: a point at infinity
vec to_vec(const point<double>& p) {  // the position: euclidean gives the point with w = +1
  const point<double> e = rga::euclidean(p);
  return {e.x, e.y, e.z};
}

int failures = 0;
void check(const char* what, double got, double want) {
  const bool ok = std::fabs(got - want) <= 1e-12;
  std::printf("  %-34s rga %.15f  vectors %.15f  %s\n", what, got, want, ok ? "ok" : "MISMATCH");
  if (!ok) ++failures;
}
void check(const char* what, vec got, vec want) {
  const bool ok = length(got - want) <= 1e-12;
  std::printf("  %-34s rga (%.12f, %.12f, %.12f)  vectors (%.12f, %.12f, %.12f)  %s\n", what, got.x, got.y, got.z,
              want.x, want.y, want.z, ok ? "ok" : "MISMATCH");
  if (!ok) ++failures;
}

int main() {
  // A ray: an origin o and a direction d. Its line is o ∧ d, the join of a finite point with a
  // point at infinity; it runs from o in the direction d.
  const vec o{0.5, -1.0, 2.0}, d{0.2, 0.9, -0.6};
  const line<double> ray = to_point(o) ^ to_direction(d);

  // ---- 1. Ray–plane ---------------------------------------------------------------------------
  // The plane n·x + w = 0 with n = (1, 2, 2), w = -3.
  const vec n{1, 2, 2};
  const double w = -3;
  const plane<double> g{n.x, n.y, n.z, w};
  const point<double> hit = g & ray;  // g ∨ l: homogeneous, weight ≠ 0 unless the ray is parallel to g
  std::printf("1. ray-plane: the meet g v l = ");
  std::cout << hit << "\n  its position, euclidean(hit) = " << rga::euclidean(hit) << '\n';
  // Vectors: o + t d with n·(o + t d) + w = 0.
  const double t = -(dot(n, o) + w) / dot(n, d);
  check("hit point", to_vec(hit), o + t * d);
  // The meet is the whole line's crossing: the ray hits when it lies in front of o, t > 0.
  const double t_rga = dot(to_vec(hit) - o, d) / dot(d, d);
  check("ray parameter t", t_rga, t);
  std::printf("  t %s 0: %s\n", t_rga > 0 ? ">" : "<=", t_rga > 0 ? "in front, a hit" : "behind, no hit");

  // ---- 2. Ray–triangle ------------------------------------------------------------------------
  // For two lines, l ∧ k is an antiscalar whose sign says on which side l passes k (it is zero
  // when they meet). The ray passes through the triangle abc exactly when it passes its three
  // edge lines a∧b, b∧c, c∧a on the same side.
  const vec a{0, 0, 0}, b{2, 0, 0.5}, c{0, 2, 1.5};
  const point<double> pa = to_point(a), pb = to_point(b), pc = to_point(c);
  const auto side = [&](const line<double>& edge) { return rga::coefficient<15>(ray ^ edge); };  // e1234
  const double s1 = side(pa ^ pb), s2 = side(pb ^ pc), s3 = side(pc ^ pa);
  const bool inside = (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
  const point<double> on_triangle = rga::euclidean((pa ^ pb ^ pc) & ray);  // meet with the triangle's plane
  // (Like the plane test, this is about the line; the ray also needs the hit in front, t > 0.)
  std::printf("2. ray-triangle: edge signs %+.4f %+.4f %+.4f -> %s\n", s1, s2, s3, inside ? "inside" : "outside");
  // Vectors: Möller–Trumbore, barycentric (u, v) and the ray parameter.
  const vec e1 = b - a, e2 = c - a, pv = cross(d, e2);
  const double det = dot(e1, pv);
  const vec s = o - a, qv = cross(s, e1);
  const double u = dot(s, pv) / det, v = dot(d, qv) / det, tt = dot(e2, qv) / det;
  const bool inside_vec = u >= 0 && v >= 0 && u + v <= 1;
  std::printf("  barycentric u = %.6f, v = %.6f -> %s\n", u, v, inside_vec ? "inside" : "outside");
  if (inside != inside_vec) ++failures;
  check("hit on the triangle's plane", to_vec(on_triangle), o + tt * d);

  // ---- 3. Closest points of two skew lines --------------------------------------------------
  // k through p1 with direction d1, l through p2 with direction d2.
  const vec p1{1, 0, 0}, d1{0, 1, 1}, p2{0, 2, -1}, d2{1, 0.5, 0};
  const line<double> k = to_point(p1) ^ to_direction(d1);
  const line<double> l = to_point(p2) ^ to_direction(d2);
  // closest_points gives the nearest point of each line (any pair of lines of non-zero weight:
  // parallel lines give feet of a common perpendicular), common_perpendicular the line meeting
  // both at right angles (docs/geometry.md).
  const auto [on_k, on_l] = rga::closest_points(k, l);
  const line<double> perpendicular = rga::common_perpendicular(k, l);
  std::printf("3. skew lines: common perpendicular ");
  std::cout << perpendicular << '\n';
  // Vectors: minimize |p1 + s d1 - (p2 + u d2)|: the 2×2 normal equations.
  const vec r = p1 - p2;
  const double A = dot(d1, d1), B = dot(d1, d2), C = dot(d2, d2), D = dot(d1, r), E = dot(d2, r);
  const double den = A * C - B * B, sk = (B * E - C * D) / den, ul = (A * E - B * D) / den;
  check("closest point on k", to_vec(on_k), p1 + sk * d1);
  check("closest point on l", to_vec(on_l), p2 + ul * d2);
  // The perpendicular is orthogonal to both: its angle with each line is 90 degrees.
  check("cos angle(perpendicular, k)", rga::angle(perpendicular, k).value(), 0.0);
  check("cos angle(perpendicular, l)", rga::angle(perpendicular, l).value(), 0.0);
  check("perpendicular through on_k", rga::distance(on_k, perpendicular).value(), 0.0);
  check("perpendicular through on_l", rga::distance(on_l, perpendicular).value(), 0.0);

  // ---- 4. Distances ----------------------------------------------------------------------------
  // distance() is a magnitude (bulk, weight); value() divides.
  const vec q{3, 1, -2};
  std::printf("4. distances\n");
  check("point-line  d(q, k)", rga::distance(to_point(q), k).value(), length(cross(q - p1, d1)) / length(d1));
  const vec dn = cross(d1, d2);
  check("line-line   d(k, l)", rga::distance(k, l).value(), std::fabs(dot(p2 - p1, dn)) / length(dn));
  check("            |on_k - on_l|", length(to_vec(on_k) - to_vec(on_l)), std::fabs(dot(p2 - p1, dn)) / length(dn));
  check("point-plane d(q, g)", rga::distance(to_point(q), g).value(), std::fabs(dot(n, q) + w) / length(n));
  // Projection of q onto k, project(q, k) = k ∨ (q ∧ k☆): the foot of the perpendicular.
  const vec foot = p1 + (dot(q - p1, d1) / dot(d1, d1)) * d1;
  check("foot of q on k (project)", to_vec(rga::project(to_point(q), k)), foot);

  if (failures) {
    std::printf("%d check(s) failed\n", failures);
    return 1;
  }
  std::printf("all checks passed\n");
  return 0;
}
