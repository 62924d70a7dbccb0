#include "core/model/curve_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

constexpr int kSamplesPerSegment = 8;

bool insideEvenOdd(const std::vector<Vec2>& ring, Vec2 q) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double distanceToRing(const std::vector<Vec2>& ring, Vec2 q) {
  double best = INFINITY;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[j], ab = ring[i] - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::distance(q, a + t * ab));
  }
  return best;
}

// Some point of `a` inside `b`'s fill, farther than `margin` from its edge.
bool reachesInto(const CurveOutline& a, const CurveOutline& b, double margin) {
  if (!b.filled || b.points.size() < 3) return false;
  for (Vec2 q : a.points)
    if (b.bounds.contains(q) && insideEvenOdd(b.points, q) && distanceToRing(b.points, q) > margin) return true;
  return false;
}

}  // namespace

CurveOutline curveOutline(const StrokePath& path, bool closedAndFilled) {
  CurveOutline out;
  out.filled = closedAndFilled;
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    const Cubic c = path.segment(i);
    for (int s = 0; s < kSamplesPerSegment; ++s) out.points.push_back(c.at(double(s) / kSamplesPerSegment));
  }
  if (!path.points.empty()) out.points.push_back(path.points.back());
  for (Vec2 p : out.points) out.bounds.add(p);
  for (float w : path.widths) out.halfWidth = std::max(out.halfWidth, 0.5 * double(w));
  return out;
}

bool curvesOverlap(const CurveOutline& a, const CurveOutline& b) {
  const double margin = a.halfWidth + b.halfWidth + 1.0;
  if (!a.bounds.grown(margin).intersects(b.bounds)) return false;
  return reachesInto(a, b, margin) || reachesInto(b, a, margin);
}

}  // namespace ink
