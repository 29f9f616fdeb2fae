// A body spinning about an axis that itself moves: velocity as a line, integrated step by step,
// against the closed form (docs/motion.md, "Velocity").
//
// The body spins at ω = 4 rad/s about an axis along k through c(t) = c0 + u t: the axis slides at
// the constant velocity u (not along k). Its motion is Q(t) = translation(u t) ⟇ rotation(axis0,
// ω t), and a body point goes from x0 to c(t) + R_k(ω t)(x0 − c0) (Rodrigues' formula, in plain
// doubles below). Its velocity, as a line:
//   world frame  V(t) = screw_velocity(axis(t), ω, 0) + velocity(0, 0, 0, u): ω about the
//                current axis plus the axis's drift (varies with t: the axis moves);
//   body frame   V_b(t) = ω â0 + (0, R_k(−ω t) u): the spin about the body's own axis, plus the
//                drift seen from the turning body.
// The example integrates both with N midpoint steps (integrate_world, integrate_body: exact for a
// constant velocity over a step, second order here), prints the largest error of four body points
// over the path against Rodrigues, for N = 100, 1000, 10000, and fails (exit 1) if the error at
// N = 10000 exceeds 1e-6 or does not fall by about 100 for each tenfold N.
#include <rga/rga.hpp>

#include <array>
#include <cmath>
#include <cstdio>

namespace {

using vec = std::array<double, 3>;
vec add(const vec& a, const vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
vec sub(const vec& a, const vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
vec mul(double s, const vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const vec& a, const vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
vec cross(const vec& a, const vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const vec& a) { return std::sqrt(dot(a, a)); }
// x turned through theta about the unit direction k (through the origin).
vec rodrigues(const vec& x, const vec& k, double theta) {
  return add(add(mul(std::cos(theta), x), mul(std::sin(theta), cross(k, x))), mul(dot(k, x) * (1 - std::cos(theta)), k));
}

rga::point<double> pt(const vec& x) { return {x[0], x[1], x[2]}; }
vec xyz(const rga::point<double>& p) { return {p.x / p.w, p.y / p.w, p.z / p.w}; }

const double omega = 4.0, duration = 3.0;
const vec k = mul(1 / std::sqrt(6.0), vec{1, 1, 2}), c0{1, 0, 0}, u{0.5, -0.2, 0.3};
const std::array<vec, 4> body_points{vec{0, 0, 0}, vec{2, 1, -1}, vec{-1, 3, 0.5}, vec{1, 0, 4}};

// The exact position of body point x0 at time t (no rga).
vec exact(const vec& x0, double t) { return add(add(c0, mul(t, u)), rodrigues(sub(x0, c0), k, omega * t)); }

rga::line<double> axis_at(double t) {
  const vec c = add(c0, mul(t, u));
  return pt(c) ^ pt(add(c, k));
}
rga::line<double> world_velocity(double t) {
  return rga::screw_velocity(axis_at(t), omega, 0.0) + rga::velocity(0.0, 0.0, 0.0, u[0], u[1], u[2]);
}
rga::line<double> body_velocity(double t) {
  const vec ub = rodrigues(u, k, -omega * t);
  return rga::screw_velocity(axis_at(0), omega, 0.0) + rga::velocity(0.0, 0.0, 0.0, ub[0], ub[1], ub[2]);
}

struct errors {
  double world = 0, body = 0, closed = 0;
};

errors run(int steps) {
  const double dt = duration / steps;
  rga::motor<double> qw = rga::motor<double>::identity(), qb = qw;
  errors e;
  for (int s = 1; s <= steps; ++s) {
    const double mid = (s - 0.5) * dt, t = s * dt;
    qw = rga::integrate_world(qw, world_velocity(mid), dt);
    qb = rga::integrate_body(qb, body_velocity(mid), dt);
    const rga::motor<double> closed =
        rga::motor<double>::translation(t * u[0], t * u[1], t * u[2]) * rga::motor<double>::rotation(axis_at(0), omega * t);
    for (const vec& x0 : body_points) {
      const vec want = exact(x0, t);
      e.world = std::fmax(e.world, norm(sub(xyz(rga::transform(qw, pt(x0))), want)));
      e.body = std::fmax(e.body, norm(sub(xyz(rga::transform(qb, pt(x0))), want)));
      e.closed = std::fmax(e.closed, norm(sub(xyz(rga::transform(closed, pt(x0))), want)));
    }
  }
  return e;
}

}  // namespace

int main() {
  std::printf("A body spinning at %.1f rad/s about an axis drifting at (%.1f, %.1f, %.1f), for %.1f s:\n", omega, u[0],
              u[1], u[2], duration);
  std::printf("largest position error of 4 body points over the path, against Rodrigues\n");
  std::printf("%8s  %14s  %14s  %14s\n", "steps", "world frame", "body frame", "closed form");
  int failures = 0;
  errors previous{};
  for (const int n : {100, 1000, 10000}) {
    const errors e = run(n);
    std::printf("%8d  %14.3e  %14.3e  %14.3e\n", n, e.world, e.body, e.closed);
    if (n > 100 && (e.world > previous.world / 50 || e.body > previous.body / 50)) {
      std::printf("  not second order: the error should fall by about 100 for 10x the steps\n");
      ++failures;
    }
    previous = e;
  }
  if (previous.world > 1e-6 || previous.body > 1e-6 || previous.closed > 1e-12) {
    std::printf("FAILED: error above the bound (1e-6 integrated, 1e-12 closed form)\n");
    ++failures;
  }
  std::printf(failures == 0 ? "ok\n" : "FAILED\n");
  return failures == 0 ? 0 : 1;
}
