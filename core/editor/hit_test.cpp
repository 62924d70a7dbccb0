#include "core/editor/hit_test.hpp"

#include <algorithm>

#include "core/editor/stroke_geometry.hpp"

namespace ink {

bool lineTouches(const Stroke& s, const StrokeExtent& extent, Vec2 q, double slack) {
  if (!extent.box.grown(slack).contains(q)) return false;
  if (!s.visible) return false;  // hidden curves of an extreme are not hit
  return nearestOnPath(s.path, q).distance <= 0.5 * extent.maxWidth + slack;
}

std::optional<std::size_t> strokeAt(const std::vector<Stroke>& strokes,
                                    const std::vector<StrokeExtent>& extents, Vec2 q, double slack) {
  for (std::size_t i = std::min(strokes.size(), extents.size()); i-- > 0;)
    if (lineTouches(strokes[i], extents[i], q, slack)) return i;
  return std::nullopt;
}

bool insidePolygon(const std::vector<Vec2>& polygon, Vec2 q) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

double fractionInside(const StrokePath& path, const std::vector<Vec2>& polygon) {
  if (polygon.size() < 3) return 0;
  std::vector<Vec2> pts = sampleCurve(path, 8);
  if (pts.empty()) return 0;
  std::size_t in = 0;
  for (Vec2 p : pts) in += insidePolygon(polygon, p);
  return double(in) / double(pts.size());
}

bool sweepTouches(const StrokePath& path, Vec2 a, Vec2 b, double radius) {
  double reach = radius + 0.5 * maxWidth(path);
  Box sweep;
  sweep.add(a), sweep.add(b);
  if (!pathBounds(path).intersects(sweep.grown(reach))) return false;
  if (path.segmentCount() == 0) return distanceToSegment(path.points[0], a, b) <= reach;
  // Sample the swept segment finely enough that the curve's nearest point is not missed.
  double len = glm::distance(a, b);
  int steps = std::max(1, int(len / std::max(0.5 * radius, 0.5)));
  for (int k = 0; k <= steps; ++k) {
    Vec2 q = glm::mix(a, b, double(k) / steps);
    if (nearestOnPath(path, q).distance <= reach) return true;
  }
  return false;
}

}  // namespace ink
