#pragma once
// One cubic Bézier segment: the primitive every stroke is made of.
#include <array>
#include "core/geom/vec2.hpp"

namespace ink {

struct Cubic {
  std::array<Vec2, 4> p;  // control points, scene px

  Vec2 at(double t) const;
  Vec2 derivative(double t) const;
  Vec2 secondDerivative(double t) const;
  /// Splits at t into the two halves [0,t] and [t,1]; together they trace the same curve.
  std::pair<Cubic, Cubic> split(double t) const;
  /// Arc length, by adaptive Gauss-Legendre quadrature (relative error ~1e-6).
  double length() const;
  /// Parameter of the point nearest to q (global search, then Newton refinement).
  double nearestT(Vec2 q) const;
};

/// One scalar cubic Bernstein polynomial (widths, opacities along a segment).
inline double bernstein3(double a, double b, double c, double d, double t) {
  double s = 1.0 - t;
  return s * s * s * a + 3.0 * s * s * t * b + 3.0 * s * t * t * c + t * t * t * d;
}

}  // namespace ink
