// A camera flying through four key poses, interpolated two ways:
//   rga::interpolate(Q1, Q2, t)  exact screw interpolation: constant speed along the screw that
//                                carries Q1 to Q2 (a helix about its axis);
//   rga::blend(Q1, Q2, t)        the talk's cheap blend: (1 − t) Q1 + t Q2, unitized and
//                                constrained back to a motor.
// The example samples both paths, draws them from above (projected to the xy plane, with small
// arrows for the camera's view direction) into an SVG file, and prints the largest distance
// between the two paths. It checks that both pass through every key pose and that they stay close.
//
//   example_camera_path [out.svg]     (default: camera_path.svg in the current directory;
//                                      docs/camera_path.svg is its output)
//
// A camera pose is a motor Q: it carries the camera's own frame (eye at the origin, looking
// along +x, up +z) into the world. The eye is transform(Q, origin) and the view direction is
// transform(Q, e1 as a point at infinity).
#include <rga/rga.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using rga::line;
using rga::motor;
using rga::point;

namespace {

constexpr double pi = 3.14159265358979323846;

// A camera at (x, y, z) turned by yaw about the vertical and then pitched up by pitch: the motor
// T ⟇ R_yaw ⟇ R_pitch (applied right to left: pitch in the camera frame, then yaw, then move).
motor<double> camera(double x, double y, double z, double yaw, double pitch) {
  const point<double> o{0, 0, 0};
  const line<double> up = o ^ point<double>{0, 0, 1};     // the z axis
  const line<double> side = o ^ point<double>{0, -1, 0};  // pitch up turns +x toward +z
  return motor<double>::translation(x, y, z) * motor<double>::rotation(up, yaw) * motor<double>::rotation(side, pitch);
}

struct pose {
  point<double> eye;   // unit point
  point<double> view;  // a direction (w = 0), unit length
};
pose look(const motor<double>& q) {
  return {rga::euclidean(rga::transform(q, point<double>{0, 0, 0})), rga::transform(q, point<double>{1, 0, 0, 0})};
}
double gap(const point<double>& a, const point<double>& b) { return rga::distance(a, b).value(); }

// ---- The SVG: x in [xmin, xmax], y in [ymin, ymax], y up ----------------------------------------
constexpr double xmin = -1.5, xmax = 11.5, ymin = -1.0, ymax = 10.0, unit = 60;
std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}
std::string sx(double x) { return fmt((x - xmin) * unit); }
std::string sy(double y) { return fmt((ymax - y) * unit); }

struct svg {
  std::ostringstream body;
  void polyline(const std::vector<pose>& ps, const std::string& style) {
    body << "<polyline style=\"fill:none;" << style << "\" points=\"";
    for (const pose& p : ps) body << sx(p.eye.x) << ',' << sy(p.eye.y) << ' ';
    body << "\"/>\n";
  }
  // The view direction projected to xy, as an arrow of the given length from the eye.
  void arrow(const pose& p, double len, const std::string& color, double width) {
    const double h = std::hypot(p.view.x, p.view.y);
    if (h < 1e-9) return;
    const double dx = p.view.x / h * len, dy = p.view.y / h * len;
    body << "<line x1=\"" << sx(p.eye.x) << "\" y1=\"" << sy(p.eye.y) << "\" x2=\"" << sx(p.eye.x + dx)
         << "\" y2=\"" << sy(p.eye.y + dy) << "\" style=\"stroke:" << color << ";stroke-width:" << width
         << "\" marker-end=\"url(#head-" << color.substr(1) << ")\"/>\n";
  }
  void dot(const pose& p, const std::string& color, double r) {
    body << "<circle cx=\"" << sx(p.eye.x) << "\" cy=\"" << sy(p.eye.y) << "\" r=\"" << r << "\" style=\"fill:"
         << color << "\"/>\n";
  }
  void text(double x, double y, const std::string& s, const std::string& style = "") {
    body << "<text x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" style=\"font-family:sans-serif;font-size:14px;"
         << style << "\">" << s << "</text>\n";
  }
  std::string str(const std::vector<std::string>& colors) const {
    std::ostringstream out;
    const double w = (xmax - xmin) * unit, h = (ymax - ymin) * unit;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" viewBox=\"0 0 "
        << w << ' ' << h << "\">\n<defs>\n";
    for (const std::string& c : colors)
      out << "<marker id=\"head-" << c.substr(1) << "\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\""
          << " markerHeight=\"5\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" style=\"fill:" << c
          << "\"/></marker>\n";
    out << "</defs>\n<rect width=\"100%\" height=\"100%\" style=\"fill:white\"/>\n" << body.str() << "</svg>\n";
    return out.str();
  }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "camera_path.svg";

  // Four key poses: the camera circles a scene while climbing, turning well over 90° between
  // keys, so the blend visibly lags the exact screw.
  const std::vector<motor<double>> keys = {
      camera(0.0, 0.0, 1.0, 0.0, 0.0),
      camera(4.0, 1.0, 2.0, 0.6 * pi, 0.2),
      camera(9.0, 3.0, 1.5, -0.1 * pi, -0.1),
      camera(6.0, 7.0, 3.0, 0.9 * pi, 0.3),
  };

  // Sample each segment with both interpolations.
  constexpr int steps = 40;
  std::vector<pose> exact, blended;
  double worst_position = 0, worst_view = 0;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k)
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      const pose a = look(rga::interpolate(keys[k], keys[k + 1], t));
      const pose b = look(rga::blend(keys[k], keys[k + 1], t));
      exact.push_back(a);
      blended.push_back(b);
      worst_position = std::max(worst_position, gap(a.eye, b.eye));
      // The view directions are unit vectors: their angle from the cosine.
      const double c = std::clamp(a.view.x * b.view.x + a.view.y * b.view.y + a.view.z * b.view.z, -1.0, 1.0);
      worst_view = std::max(worst_view, std::acos(c));
    }

  // Both pass through the key poses (t = 0 and t = 1 of every segment).
  double at_keys = 0;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const pose key = look(keys[k]), next = look(keys[k + 1]);
    at_keys = std::max({at_keys, gap(exact[k * (steps + 1)].eye, key.eye), gap(blended[k * (steps + 1)].eye, key.eye),
                        gap(exact[k * (steps + 1) + steps].eye, next.eye),
                        gap(blended[k * (steps + 1) + steps].eye, next.eye)});
  }

  // The exact path moves at constant speed within a segment (a screw motion): equal steps.
  double speed_spread = 0;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    double lo = 1e300, hi = 0;
    for (int i = 0; i < steps; ++i) {
      const double s = gap(exact[k * (steps + 1) + i].eye, exact[k * (steps + 1) + i + 1].eye);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    speed_spread = std::max(speed_spread, (hi - lo) / hi);
  }

  // How far the blended eye is from the exact curve at all (not from the exact eye at the same
  // t): the nearest of many exact samples of the same segment.
  double off_curve = 0;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    std::vector<point<double>> fine;
    for (int j = 0; j <= 2000; ++j) fine.push_back(look(rga::interpolate(keys[k], keys[k + 1], j / 2000.0)).eye);
    for (int i = 0; i <= steps; ++i) {
      double nearest = 1e300;
      for (const point<double>& f : fine) nearest = std::min(nearest, gap(blended[k * (steps + 1) + i].eye, f));
      off_curve = std::max(off_curve, nearest);
    }
  }

  std::printf("key poses: %zu, samples per segment: %d\n", keys.size(), steps + 1);
  std::printf("max distance between exact and blended eye positions: %.6f\n", worst_position);
  std::printf("max angle between exact and blended view directions: %.4f degrees\n", worst_view * 180 / pi);
  std::printf("max distance of a blended eye from the exact curve: %.6f (same curve, other timing)\n", off_curve);
  std::printf("both paths at the key poses: within %.3g\n", at_keys);
  std::printf("exact path step lengths vary by %.3g (relative)\n", speed_spread);

  // ---- Draw -----------------------------------------------------------------------------------
  const std::string exact_color = "#1f77b4", blend_color = "#d62728", key_color = "#222222";
  svg pic;
  // The exact path as a solid line, the blended one dashed on top; a small dot at every sample,
  // so the different timing shows (the blend runs ahead or behind the exact screw).
  pic.polyline(exact, "stroke:" + exact_color + ";stroke-width:3");
  pic.polyline(blended, "stroke:" + blend_color + ";stroke-width:1.5;stroke-dasharray:6,4");
  for (std::size_t i = 0; i < exact.size(); ++i) {
    pic.dot(exact[i], exact_color, 2.5);
    pic.dot(blended[i], blend_color, 2);
  }
  for (std::size_t i = 0; i < exact.size(); i += 5) {
    pic.arrow(blended[i], 0.45, blend_color, 1.2);
    pic.arrow(exact[i], 0.45, exact_color, 1.2);
  }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const pose p = look(keys[k]);
    pic.dot(p, key_color, 6);
    pic.arrow(p, 0.9, key_color, 2.5);
    char label[64];
    std::snprintf(label, sizeof label, "key %zu (z = %.1f)", k + 1, p.eye.z);
    const double dx[] = {-30, 12, -40, 12}, dy[] = {-20, 22, 30, 22};  // label offsets in pixels
    pic.text((p.eye.x - xmin) * unit + dx[k % 4], (ymax - p.eye.y) * unit + dy[k % 4], label, "fill:" + key_color);
  }
  pic.text(20, 30, "Camera path seen from above (xy plane); arrows: view direction", "font-weight:bold");
  pic.text(20, 52, "\u2014 rga::interpolate (exact screw)", "fill:" + exact_color);
  char dev[128];
  std::snprintf(dev, sizeof dev, "- - rga::blend (linear, unitized): %.3f from the exact pose at the same t,", worst_position);
  pic.text(20, 72, dev, "fill:" + blend_color);
  std::snprintf(dev, sizeof dev, "      at most %.3f off the exact curve; view directions within %.1f\u00b0", off_curve,
                worst_view * 180 / pi);
  pic.text(20, 92, dev, "fill:" + blend_color);

  std::ofstream out(file, std::ios::binary);
  out << pic.str({exact_color, blend_color, key_color});
  if (!out) {
    std::fprintf(stderr, "camera_path: cannot write %s\n", file.c_str());
    return 1;
  }
  std::printf("wrote %s\n", file.c_str());

  // Checks: the key poses are hit, the exact path has constant speed, and the blend is an
  // approximation: different from the exact path, but not far from it.
  if (!(at_keys < 1e-12) || !(speed_spread < 1e-9) || !(worst_position > 1e-3) || !(worst_position < 1.0)) {
    std::printf("FAIL\n");
    return 1;
  }
  return 0;
}
