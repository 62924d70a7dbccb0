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

double Cubic::nearestT(Vec2 q) const {
  // Coarse samples find the basin; Newton on d/dt |B(t)-q|^2 polishes it.
  constexpr int kSteps = 16;
  double bestT = 0.0, bestD = lengthSquared(at(0.0) - q);
  for (int i = 1; i <= kSteps; ++i) {
    double t = double(i) / kSteps, d = lengthSquared(at(t) - q);
    if (d < bestD) bestD = d, bestT = t;
  }
  double t = bestT;
  for (int it = 0; it < 6; ++it) {
    Vec2 r = at(t) - q, d1 = derivative(t), d2 = secondDerivative(t);
    double num = glm::dot(r, d1), den = glm::dot(d1, d1) + glm::dot(r, d2);
    if (std::abs(den) < 1e-18) break;
    double next = std::clamp(t - num / den, 0.0, 1.0);
    if (std::abs(next - t) < 1e-12) { t = next; break; }
    t = next;
  }
  return lengthSquared(at(t) - q) <= bestD ? t : bestT;
}

}  // namespace ink
