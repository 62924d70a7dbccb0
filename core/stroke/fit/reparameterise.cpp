#include "core/stroke/fit/reparameterise.hpp"

#include <algorithm>
#include <cmath>

namespace ink::fit {

namespace {

// The cubic in power form, c(t) = a + t (b + t (c + t d)): these loops run over every sample of
// the tail at every refit, and Horner's rule costs half the multiplications of the Bernstein
// form.
struct PowerCubic {
  Vec2 a, b, c, d;
  explicit PowerCubic(const Cubic& k)
      : a(k.p[0]),
        b(3.0 * (k.p[1] - k.p[0])),
        c(3.0 * (k.p[2] - 2.0 * k.p[1] + k.p[0])),
        d(k.p[3] - k.p[0] + 3.0 * (k.p[1] - k.p[2])) {}
  Vec2 at(double t) const { return a + t * (b + t * (c + t * d)); }
  Vec2 derivative(double t) const { return b + t * (2.0 * c + t * (3.0 * d)); }
  Vec2 secondDerivative(double t) const { return 2.0 * c + (6.0 * t) * d; }
};

}  // namespace

void chordLengthParameters(const double* arc, std::size_t n, double* u) {
  double total = arc[n - 1] - arc[0];
  for (std::size_t i = 0; i < n; ++i) u[i] = total > 0 ? (arc[i] - arc[0]) / total : 0.0;
  u[n - 1] = 1.0;
}

bool reparameterise(const Cubic& c, const Vec2* p, std::size_t n, double* u) {
  PowerCubic k(c);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double t = u[i];
    Vec2 q1 = k.derivative(t);
    Vec2 r = k.at(t) - p[i];
    double num = glm::dot(r, q1), den = glm::dot(q1, q1) + glm::dot(r, k.secondDerivative(t));
    if (std::abs(den) > 1e-18) u[i] = std::clamp(t - num / den, 0.0, 1.0);
  }
  for (std::size_t i = 1; i < n; ++i)
    if (u[i] < u[i - 1]) return false;
  return true;
}

FitError maxError(const Cubic& c, const Vec2* p, const double* u, std::size_t n) {
  FitError e;
  PowerCubic k(c);
  double worst2 = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double d2 = lengthSquared(k.at(u[i]) - p[i]);
    if (d2 > worst2) worst2 = d2, e.worst = i;
  }
  e.distance = std::sqrt(worst2);
  return e;
}

}  // namespace ink::fit
