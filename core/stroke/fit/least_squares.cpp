#include "core/stroke/fit/least_squares.hpp"

#include <algorithm>
#include <cmath>

namespace ink::fit {

Cubic fitWithTangents(const Vec2* p, const double* u, std::size_t n, Vec2 t0, Vec2 t1) {
  Vec2 a = p[0], d = p[n - 1];
  // The normal equations of the two tangent lengths, gathered as sums over the samples of the
  // Bernstein weights and the residual vectors; the tangents enter once, at the end.
  double s11 = 0, s12 = 0, s22 = 0;
  Vec2 r1{0, 0}, r2{0, 0};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double t = u[i], s = 1.0 - t;
    double b1 = 3 * s * s * t, b2 = 3 * s * t * t;
    Vec2 rest = p[i] - (a * (s * s * (1.0 + 2.0 * t)) + d * (t * t * (3.0 - 2.0 * t)));
    s11 += b1 * b1;
    s12 += b1 * b2;
    s22 += b2 * b2;
    r1 += b1 * rest;
    r2 += b2 * rest;
  }
  // p1 = a + alpha0 t0, p2 = d - alpha1 t1.
  double c00 = s11 * glm::dot(t0, t0), c11 = s22 * glm::dot(t1, t1);
  double c01 = -s12 * glm::dot(t0, t1);
  double x0 = glm::dot(t0, r1), x1 = -glm::dot(t1, r2);
  double chord = glm::distance(a, d);
  double det = c00 * c11 - c01 * c01;
  double alpha0 = 0, alpha1 = 0;
  if (std::abs(det) > 1e-12 * std::max(1.0, c00 * c11)) {
    alpha0 = (x0 * c11 - x1 * c01) / det;
    alpha1 = (c00 * x1 - c01 * x0) / det;
  }
  double eps = 1e-6 * chord;
  if (!(alpha0 > eps) || !(alpha1 > eps) || !std::isfinite(alpha0) || !std::isfinite(alpha1))
    alpha0 = alpha1 = chord / 3.0;
  return Cubic{{a, a + alpha0 * t0, d - alpha1 * t1, d}};
}

void fitInnerValues(const float* v, const double* u, std::size_t n, float v0, float v3,
                    float& v1, float& v2) {
  double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
  float lo = std::min(v0, v3), hi = std::max(v0, v3);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double t = u[i], s = 1.0 - t;
    double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
    double rest = v[i] - (b0 * v0 + b3 * v3);
    c00 += b1 * b1;
    c01 += b1 * b2;
    c11 += b2 * b2;
    x0 += b1 * rest;
    x1 += b2 * rest;
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
  }
  double det = c00 * c11 - c01 * c01;
  if (n < 4 || !(std::abs(det) > 1e-12)) {
    v1 = v0 + (v3 - v0) / 3.0f;
    v2 = v0 + 2.0f * (v3 - v0) / 3.0f;
    return;
  }
  v1 = std::clamp(float((x0 * c11 - x1 * c01) / det), lo, hi);
  v2 = std::clamp(float((c00 * x1 - c01 * x0) / det), lo, hi);
}

}  // namespace ink::fit
