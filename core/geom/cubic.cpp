#include "core/geom/cubic.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

Vec2 Cubic::at(double t) const {
  double s = 1.0 - t;
  return s * s * s * p[0] + 3.0 * s * s * t * p[1] + 3.0 * s * t * t * p[2] + t * t * t * p[3];
}

Vec2 Cubic::derivative(double t) const {
  double s = 1.0 - t;
  return 3.0 * (s * s * (p[1] - p[0]) + 2.0 * s * t * (p[2] - p[1]) + t * t * (p[3] - p[2]));
}

Vec2 Cubic::secondDerivative(double t) const {
  return 6.0 * ((1.0 - t) * (p[2] - 2.0 * p[1] + p[0]) + t * (p[3] - 2.0 * p[2] + p[1]));
}

std::pair<Cubic, Cubic> Cubic::split(double t) const {
  Vec2 a = glm::mix(p[0], p[1], t), b = glm::mix(p[1], p[2], t), c = glm::mix(p[2], p[3], t);
  Vec2 d = glm::mix(a, b, t), e = glm::mix(b, c, t);
  Vec2 m = glm::mix(d, e, t);
  return {Cubic{{p[0], a, d, m}}, Cubic{{m, e, c, p[3]}}};
}

namespace {

// 8-point Gauss-Legendre on [0,1] of the speed.
double gaussLength(const Cubic& c, double t0, double t1) {
  static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                  0.9602898564975363};
  static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                  0.1012285362903763};
  double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1), sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    sum += w[i] * (glm::length(c.derivative(mid - half * x[i])) +
                   glm::length(c.derivative(mid + half * x[i])));
  }
  return sum * half;
}

double adaptiveLength(const Cubic& c, double t0, double t1, double whole, int depth) {
  double m = 0.5 * (t0 + t1);
  double left = gaussLength(c, t0, m), right = gaussLength(c, m, t1);
  if (depth >= 12 || std::abs(left + right - whole) <= 1e-7 * (left + right) + 1e-12)
    return left + right;
  return adaptiveLength(c, t0, m, left, depth + 1) + adaptiveLength(c, m, t1, right, depth + 1);
}

}  // namespace

double Cubic::length() const { return adaptiveLength(*this, 0.0, 1.0, gaussLength(*this, 0.0, 1.0), 0); }

namespace {

// Local minimum of |c(t) - q| inside [lo, hi] near t: bisection on the sign of
// d/dt |c(t)-q|^2 / 2, sped up by Newton steps whenever they stay inside the bracket.
double refineNearest(const Cubic& c, Vec2 q, double t, double lo, double hi) {
  for (int it = 0; it < 60; ++it) {
    Vec2 r = c.at(t) - q, d1 = c.derivative(t), d2 = c.secondDerivative(t);
    double f = glm::dot(r, d1), fp = glm::dot(d1, d1) + glm::dot(r, d2);
    if (f > 0) hi = t;
    else lo = t;
    double next = fp > 0 ? t - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) < 1e-14 || hi - lo < 1e-14) return next;
    t = next;
  }
  return t;
}

}  // namespace

double Cubic::nearestT(Vec2 q) const {
  // Coarse samples find the basins; each discrete local minimum is refined within its bracket
  // (a single Newton run from the best sample can settle in the wrong basin).
  constexpr int kSteps = 32;
  double d[kSteps + 1];
  for (int i = 0; i <= kSteps; ++i) d[i] = lengthSquared(at(double(i) / kSteps) - q);
  double bestT = 0.0, bestD = d[0];
  for (int i = 0; i <= kSteps; ++i) {
    bool localMin = (i == 0 || d[i] <= d[i - 1]) && (i == kSteps || d[i] <= d[i + 1]);
    if (!localMin) continue;
    double t0 = double(i) / kSteps;
    double lo = std::max(0.0, t0 - 1.0 / kSteps), hi = std::min(1.0, t0 + 1.0 / kSteps);
    double t = refineNearest(*this, q, t0, lo, hi);
    double dt = lengthSquared(at(t) - q);
    if (d[i] < dt) t = t0, dt = d[i];
    if (dt < bestD) bestD = dt, bestT = t;
  }
  return bestT;
}

}  // namespace ink
