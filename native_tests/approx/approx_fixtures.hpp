#pragma once
// Outlines the approximate-3D tests draw (model px, y down): closed strokes through polygons
// (one straight cubic per side), ellipses, a peanut with a narrow waist, and objects posed.
#include <cmath>
#include <vector>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/object_pose.hpp"
#include "core/approx/surface_ray.hpp"
#include "core/stroke/stroke.hpp"

namespace ink::approx_test {

/// A closed stroke through `points` and back to the first.
inline Stroke closedStroke(const std::vector<Vec2>& points) {
  Stroke s;
  s.closed = true;
  s.path.points.push_back(points.front());
  for (std::size_t i = 1; i <= points.size(); ++i) {
    const Vec2 a = points[i - 1], b = points[i % points.size()];
    s.path.points.push_back(a + (b - a) / 3.0);
    s.path.points.push_back(a + 2.0 * (b - a) / 3.0);
    s.path.points.push_back(b);
  }
  s.path.widths.assign(s.path.points.size(), 2.0f);
  s.path.alphas.assign(s.path.points.size(), 1.0f);
  return s;
}

/// `n` points of the ellipse about `centre`, semi-axes a (turned `angle` radians from +x) and
/// b, each pushed out by `wobble` x b x sin(5 theta) (a hand's unevenness).
inline std::vector<Vec2> ellipsePoints(Vec2 centre, double a, double b, double angle = 0, int n = 120,
                                       double wobble = 0) {
  std::vector<Vec2> out;
  const double c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = 1 + wobble * std::sin(5 * t);
    const double x = a * r * std::cos(t), y = b * r * std::sin(t);
    out.push_back(centre + Vec2{c * x - s * y, s * x + c * y});
  }
  return out;
}

/// A Cassini oval about the origin, foci at (+-c, 0), product b^2 (b > c): two round lobes
/// reaching x = +-sqrt(c^2 + b^2), a waist of half-height sqrt(b^2 - c^2) at x = 0.
inline std::vector<Vec2> peanutPoints(double c = 100, double b = 105, int n = 240) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n, k = std::cos(2 * t);
    const double r = std::sqrt(c * c * k + std::sqrt(std::pow(c, 4) * k * k + std::pow(b, 4) - std::pow(c, 4)));
    out.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return out;
}

inline ApproxObject objectOf(const Stroke& source, ApproxShape shape = ApproxShape::Auto, double depth = 1) {
  ApproxObject o;
  o.id = "o1";
  o.name = "Object 1";
  o.source = source;
  o.shape = shape;
  o.depth = depth;
  return o;
}

/// A pose of one object turned by yaw, pitch, roll (degrees) about its centre.
inline ApproxPose turned(double yaw, double pitch, double roll, std::size_t objects = 1) {
  ApproxPose p;
  p.extremeId = "e1";
  p.objects.resize(objects);
  for (auto& o : p.objects) o.rotate = {yaw, pitch, roll};
  return p;
}

}  // namespace ink::approx_test
