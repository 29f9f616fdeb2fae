// A construction in the plane with rga::planar, drawn to an SVG file (docs/planar.svg):
//   - two lines, each the join of two points, and their meet;
//   - a flag-shaped polygon, its mirror image in the first line (a flector) and a copy turned
//     about the meet (a motor);
//   - an interpolated motion from the flag to a moved copy: the in-between poses, the path of
//     one vertex, and the fixed point of the motion read off its logarithm.
// Every infinite line is clipped to the picture by meeting it with the four border lines.
//
//   example_planar_svg [out.svg]      (default: planar.svg in the current directory)
//
// The example checks its own construction (the meet lies on both lines, the mirror image is at
// the mirror distance, the interpolation ends at the target) and exits with 1 if anything is off.
#include <rga/planar.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace pl = rga::planar;
using point = pl::point<double>;
using line = pl::line<double>;
using motor = pl::motor<double>;
using flector = pl::flector<double>;

namespace {

constexpr double pi = 3.14159265358979323846;

// The picture: x in [-8, 8], y in [-8, 6], 50 pixels per unit, y up.
constexpr double xmin = -8, xmax = 8, ymin = -8, ymax = 6, unit = 50;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}
// Positions are read with euclidean (weight +1): a flector's images have weight −1.
std::string sx(const point& p) { return fmt((euclidean(p).x - xmin) * unit); }
std::string sy(const point& p) { return fmt((ymax - euclidean(p).y) * unit); }

struct svg {
  std::ostringstream body;

  void segment(const point& a, const point& b, const std::string& style) {
    body << "<line x1=\"" << sx(a) << "\" y1=\"" << sy(a) << "\" x2=\"" << sx(b) << "\" y2=\"" << sy(b)
         << "\" style=\"" << style << "\"/>\n";
  }
  // The part of an infinite line inside the picture: its meets with the border lines x = xmin,
  // x = xmax, y = ymin, y = ymax that fall on the border, the two farthest apart.
  void infinite_line(const line& l, const std::string& style) {
    const line border[] = {{1, 0, -xmin}, {1, 0, -xmax}, {0, 1, -ymin}, {0, 1, -ymax}};
    std::vector<point> hits;
    for (const line& b : border) {
      const point m = l & b;
      if (std::abs(m.w) < 1e-12) continue;  // parallel to that border
      const double x = euclidean(m).x, y = euclidean(m).y;
      if (x >= xmin - 1e-9 && x <= xmax + 1e-9 && y >= ymin - 1e-9 && y <= ymax + 1e-9) hits.push_back(m);
    }
    if (hits.size() < 2) return;
    point a = hits[0], b = hits[1];
    for (const point& h : hits)
      if (rga::distance(a, h).value() > rga::distance(a, b).value()) b = h;
    segment(a, b, style);
  }
  void polygon(const std::vector<point>& ps, const std::string& style) {
    body << "<polygon points=\"";
    for (const point& p : ps) body << sx(p) << "," << sy(p) << " ";
    body << "\" style=\"" << style << "\"/>\n";
  }
  void polyline(const std::vector<point>& ps, const std::string& style) {
    body << "<polyline points=\"";
    for (const point& p : ps) body << sx(p) << "," << sy(p) << " ";
    body << "\" style=\"fill:none;" << style << "\"/>\n";
  }
  void dot(const point& p, const std::string& color, double r = 4) {
    body << "<circle cx=\"" << sx(p) << "\" cy=\"" << sy(p) << "\" r=\"" << r << "\" style=\"fill:" << color
         << ";stroke:white;stroke-width:1\"/>\n";
  }
  void label(const point& p, const std::string& text, double dx = 8, double dy = -8, const std::string& color = "#222") {
    body << "<text x=\"" << fmt(std::stod(sx(p)) + dx) << "\" y=\"" << fmt(std::stod(sy(p)) + dy)
         << "\" style=\"font:15px sans-serif;fill:" << color << "\">" << text << "</text>\n";
  }
  std::string str() const {
    std::ostringstream os;
    os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << (xmax - xmin) * unit << "\" height=\""
       << (ymax - ymin) * unit << "\" viewBox=\"0 0 " << (xmax - xmin) * unit << " " << (ymax - ymin) * unit
       << "\">\n<rect width=\"100%\" height=\"100%\" style=\"fill:white\"/>\n"
       << body.str() << "</svg>\n";
    return os.str();
  }
};

template <class X>
std::vector<point> moved(const X& x, const std::vector<point>& ps) {
  std::vector<point> r;
  for (const point& p : ps) r.push_back(pl::transform(x, p));
  return r;
}

bool check(bool ok, const char* what) {
  if (!ok) std::cerr << "planar_svg: check failed: " << what << "\n";
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "planar.svg";
  svg pic;
  bool ok = true;

  // a faint grid and the axes
  for (int i = -7; i <= 7; ++i) pic.infinite_line(line{1, 0, double(-i)}, "stroke:#eee;stroke-width:1");
  for (int i = -7; i <= 5; ++i) pic.infinite_line(line{0, 1, double(-i)}, "stroke:#eee;stroke-width:1");
  pic.infinite_line(line{1, 0, 0}, "stroke:#ccc;stroke-width:1");
  pic.infinite_line(line{0, 1, 0}, "stroke:#ccc;stroke-width:1");

  // Two lines through given points, and where they meet.
  const point a{-7, -2.5}, b{6, 0.5}, c{-4, 5}, d{3, -6};
  const line ab = a ^ b, cd = c ^ d;
  const point x = ab & cd;
  ok &= check(rga::distance(x, ab).value() < 1e-12 && rga::distance(x, cd).value() < 1e-12, "the meet is on both lines");
  pic.infinite_line(ab, "stroke:#3a6ea5;stroke-width:2");
  pic.infinite_line(cd, "stroke:#7a7a7a;stroke-width:2;stroke-dasharray:8,5");

  // A flag: asymmetric, so that a reflection shows.
  const std::vector<point> flag = {point{-5.5, 0.5}, point{-5.5, 3.1}, point{-3.9, 2.6}, point{-5.0, 2.2},
                                   point{-5.0, 0.5}};
  pic.polygon(flag, "fill:#f2b134;fill-opacity:0.9;stroke:#8a5a00;stroke-width:2");

  // Its mirror image in ab: the flector is the unitized line (weights of the images are −1, so
  // positions are read with euclidean).
  const flector mirror = flector::reflection(ab);
  const std::vector<point> mirrored = moved(mirror, flag);
  pic.polygon(mirrored, "fill:#3a6ea5;fill-opacity:0.35;stroke:#3a6ea5;stroke-width:2");
  ok &= check(std::abs(rga::distance(flag[2], ab).value() - rga::distance(mirrored[2], ab).value()) < 1e-9,
              "the mirror image is as far from the mirror");

  // A copy turned through −75° (clockwise) about the meet.
  const motor turn = motor::rotation(x, -75 * pi / 180);
  pic.polygon(moved(turn, flag), "fill:#c0392b;fill-opacity:0.35;stroke:#c0392b;stroke-width:2");

  // An interpolated motion: from the flag to a copy turned by 110° about its foot and moved by
  // (9, −4.3). The composition is a turn about one fixed point, which the interpolation follows.
  const motor target = motor::translation(9, -4.3) * motor::rotation(flag[0], 110 * pi / 180);
  const motor identity = motor::identity();
  for (int i = 1; i <= 5; ++i) {
    const double t = i / 6.0;
    pic.polygon(moved(pl::interpolate(identity, target, t), flag),
                "fill:none;stroke:#27ae60;stroke-width:1.5;stroke-opacity:" + fmt(0.3 + 0.1 * i));
  }
  pic.polygon(moved(target, flag), "fill:#27ae60;fill-opacity:0.35;stroke:#27ae60;stroke-width:2");
  std::vector<point> trail;
  for (int i = 0; i <= 60; ++i) trail.push_back(pl::transform(pl::interpolate(identity, target, i / 60.0), flag[2]));
  pic.polyline(trail, "stroke:#27ae60;stroke-width:1.5;stroke-dasharray:3,3");
  ok &= check(rga::distance(trail.back(), pl::transform(target, flag[2])).value() < 1e-9, "the motion ends at the target");
  // its fixed point: log(target) = −(φ/2) ĉ, so ĉ is the log divided by its e3 part
  const point center = pl::log(target);
  pic.dot(center, "#27ae60", 5);
  pic.label(center, "fixed point", 8, 18, "#1e8449");

  // the points, on top
  for (const point& p : {a, b, c, d}) pic.dot(p, "#222");
  pic.label(a, "a", 8, 18);
  pic.label(b, "b", -4, -10);
  pic.label(c, "c");
  pic.label(d, "d");
  pic.dot(x, "#c0392b", 5);
  pic.label(x, "a∧b ∨ c∧d", 10, 18, "#c0392b");
  pic.label(point{-7.8, -7.6}, "flag; mirrored in a∧b (blue); turned −75° about the meet (red); interpolated motion (green)",
            0, 0, "#444");

  std::ofstream out(file);
  out << pic.str();
  if (!out) {
    std::cerr << "planar_svg: cannot write " << file << "\n";
    return 1;
  }
  std::cout << "wrote " << file << "\n";
  return ok ? 0 : 1;
}
