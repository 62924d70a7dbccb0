#include "core/editor/stroke_geometry.hpp"

#include <cmath>
#include <limits>

namespace ink {

Box pathBounds(const StrokePath& path, bool withWidth) {
  Box b;
  for (Vec2 p : path.points) b.add(p);
  return withWidth ? b.grown(0.5 * maxWidth(path)) : b;
}

double maxWidth(const StrokePath& path) {
  double w = 0;
  for (float x : path.widths) w = std::max(w, double(x));
  return w;
}

PathHit nearestOnPath(const StrokePath& path, Vec2 q) {
  PathHit best{0, std::numeric_limits<double>::infinity()};
  if (path.empty()) return best;
  std::size_t n = path.segmentCount();
  if (n == 0) return {0, glm::distance(q, path.points[0])};
  for (std::size_t i = 0; i < n; ++i) {
    Box b;
    for (int k = 0; k < 4; ++k) b.add(path.points[3 * i + k]);
    // The curve lies in its control box: skip segments that cannot be nearer.
    Vec2 outside = glm::max(glm::max(b.min - q, q - b.max), Vec2(0));
    if (glm::length(outside) >= best.distance) continue;
    Cubic c = path.segment(i);
    double t = c.nearestT(q), d = glm::distance(c.at(t), q);
    if (d < best.distance) best = {double(i) + t, d};
  }
  return best;
}

Vec2 pathPointAt(const StrokePath& path, double u) {
  std::size_t n = path.segmentCount();
  if (n == 0) return path.points.empty() ? Vec2(0) : path.points[0];
  u = std::clamp(u, 0.0, double(n));
  std::size_t i = std::min(std::size_t(u), n - 1);
  return path.segment(i).at(u - double(i));
}

std::vector<Vec2> sampleCurve(const StrokePath& path, int perSegment) {
  std::vector<Vec2> out;
  std::size_t n = path.segmentCount();
  if (path.empty()) return out;
  out.reserve(n * perSegment + 1);
  for (std::size_t i = 0; i < n; ++i) {
    Cubic c = path.segment(i);
    for (int k = 0; k < perSegment; ++k) out.push_back(c.at(double(k) / perSegment));
  }
  out.push_back(path.points.back());
  return out;
}

double pathLength(const StrokePath& path) {
  double len = 0;
  for (std::size_t i = 0; i < path.segmentCount(); ++i) len += path.segment(i).length();
  return len;
}

double distanceToSegment(Vec2 q, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double l2 = lengthSquared(ab);
  double t = l2 > 0 ? std::clamp(glm::dot(q - a, ab) / l2, 0.0, 1.0) : 0.0;
  return glm::distance(q, a + t * ab);
}

}  // namespace ink
