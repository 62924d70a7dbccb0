#include "core/stroke/fit/reparameterise.hpp"

#include <algorithm>
#include <cmath>

namespace ink::fit {

void chordLengthParameters(const double* arc, std::size_t n, double* u) {
  double total = arc[n - 1] - arc[0];
  for (std::size_t i = 0; i < n; ++i) u[i] = total > 0 ? (arc[i] - arc[0]) / total : 0.0;
  u[n - 1] = 1.0;
}

bool reparameterise(const Cubic& c, const Vec2* p, std::size_t n, double* u) {
  // Derivative control points, computed once for the whole pass.
  Vec2 d0 = 3.0 * (c.p[1] - c.p[0]), d1 = 3.0 * (c.p[2] - c.p[1]), d2 = 3.0 * (c.p[3] - c.p[2]);
  Vec2 e0 = 2.0 * (d1 - d0), e1 = 2.0 * (d2 - d1);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double t = u[i], s = 1.0 - t;
    Vec2 q = c.at(t);
    Vec2 q1 = s * s * d0 + 2.0 * s * t * d1 + t * t * d2;
    Vec2 q2 = s * e0 + t * e1;
    Vec2 r = q - p[i];
    double num = glm::dot(r, q1), den = glm::dot(q1, q1) + glm::dot(r, q2);
    if (std::abs(den) > 1e-18) u[i] = std::clamp(t - num / den, 0.0, 1.0);
  }
  for (std::size_t i = 1; i < n; ++i)
    if (u[i] < u[i - 1]) return false;
  return true;
}

FitError maxError(const Cubic& c, const Vec2* p, const double* u, std::size_t n) {
  FitError e;
  double worst2 = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double d2 = lengthSquared(c.at(u[i]) - p[i]);
    if (d2 > worst2) worst2 = d2, e.worst = i;
  }
  e.distance = std::sqrt(worst2);
  return e;
}

}  // namespace ink::fit
