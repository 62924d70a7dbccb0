// The ellipse of a drawn form from its area moments (Green's theorem over the outline): an
// ellipse of semi-axes a, b has second moments a^2/4 and b^2/4 along its axes, so the moments
// give the ellipse directly, without iterations or degenerate cases, and a wobbly hand-drawn
// ellipse still gives the ellipse the animator meant.
#include <algorithm>
#include <cmath>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/outline.hpp"

namespace ink {

namespace {

// Distance from p to the axis-aligned ellipse x^2/a^2 + y^2/b^2 = 1 (a >= b > 0): Newton on
// the angle of the nearest point, from the angle of p scaled onto the ellipse.
double ellipseDistance(glm::dvec2 p, double a, double b) {
  const double px = std::abs(p.x), py = std::abs(p.y);
  double t = std::atan2(py * a, px * b);
  for (int i = 0; i < 12; ++i) {
    const double c = std::cos(t), s = std::sin(t);
    const double ex = a * c, ey = b * s;
    // f(t) = (e - p) . e'(t), e' = (-a s, b c)
    const double f = (ex - px) * (-a * s) + (ey - py) * (b * c);
    const double df = (a * s) * (a * s) + (b * c) * (b * c) + (ex - px) * (-a * c) + (ey - py) * (-b * s);
    if (!(std::abs(df) > 0)) break;
    t = std::clamp(t - f / df, 0.0, M_PI / 2);
  }
  return std::hypot(a * std::cos(t) - px, b * std::sin(t) - py);
}

}  // namespace

EllipseFit fitEllipse(const std::vector<glm::dvec2>& outline) {
  EllipseFit fit;
  const std::size_t n = outline.size();
  if (n < 3) return fit;
  // Moments relative to the first point keep precision far from the origin.
  const glm::dvec2 o = outline[0];
  double area = 0, cx = 0, cy = 0, xx = 0, yy = 0, xy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 p = outline[i] - o, q = outline[(i + 1) % n] - o;
    const double c = p.x * q.y - q.x * p.y;
    area += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
    xx += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
    yy += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
    xy += (p.x * q.y + 2 * p.x * p.y + 2 * q.x * q.y + q.x * p.y) * c;
  }
  area /= 2;
  if (!(std::abs(area) > 0)) return fit;
  cx /= 6 * area;
  cy /= 6 * area;
  // Central second moments per unit area.
  const double mxx = xx / (12 * area) - cx * cx, myy = yy / (12 * area) - cy * cy;
  const double mxy = xy / (24 * area) - cx * cy;
  const double mean = (mxx + myy) / 2, diff = (mxx - myy) / 2;
  const double root = std::sqrt(diff * diff + mxy * mxy);
  const double l1 = mean + root, l2 = mean - root;
  if (!(l2 > 0)) return fit;
  fit.centre = o + glm::dvec2{cx, cy};
  fit.a = 2 * std::sqrt(l1);
  fit.b = 2 * std::sqrt(l2);
  fit.angle = 0.5 * std::atan2(2 * mxy, mxx - myy);
  const double c = std::cos(fit.angle), s = std::sin(fit.angle);
  double worst = 0;
  for (glm::dvec2 p : outline) {
    const glm::dvec2 d = p - fit.centre;
    worst = std::max(worst, ellipseDistance({c * d.x + s * d.y, -s * d.x + c * d.y}, fit.a, fit.b));
  }
  fit.error = worst / fit.b;
  fit.ok = std::isfinite(fit.error);
  return fit;
}

}  // namespace ink
