#include "core/render/stroke_render.hpp"

#include <cmath>

#include "core/render/brush_dabs.hpp"
#include "core/render/fill_mesh.hpp"
#include "core/render/ink_colour.hpp"

namespace ink {

void centreRing(const Stroke& s, double toleranceScene, std::vector<Vec2>& ring, std::vector<FlatPoint>& scratch) {
  flattenPath(s.path, toleranceScene, scratch);
  ring.clear();
  for (const FlatPoint& p : scratch) ring.push_back(p.at);
}

bool insideRing(const std::vector<Vec2>& ring, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (b.x - a.x) * (p.y - a.y) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

bool liesInside(const Stroke& inner, const std::vector<Vec2>& ring) {
  if (ring.size() < 3 || inner.path.points.empty()) return false;
  for (std::size_t k = 0; k < inner.path.points.size(); k += 3) {
    Vec2 p = inner.path.points[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !insideRing(ring, p)) return false;
  }
  return true;
}

void appendStroke(const Stroke& s, const std::vector<const Stroke*>& holes, const TessellationScale& scale,
                  MeshWriter& out, std::vector<FlatPoint>& scratch) {
  if (drawsFill(s) && s.path.segmentCount() > 0) {
    std::vector<std::vector<Vec2>> rings(1 + holes.size());
    centreRing(s, scale.toleranceScene(), rings[0], scratch);
    for (std::size_t k = 0; k < holes.size(); ++k) centreRing(*holes[k], scale.toleranceScene(), rings[k + 1], scratch);
    appendEvenOddFill(rings, packPremultiplied(*s.style.fill), out);
  }
  // A paint or air brush stroke's line is its dabs (core/render/brush_dabs.hpp), not an outline.
  if (!paintsWithDabs(s)) appendStrokeOutline(s.path, s.closed, s.style.color, scale, out, scratch);
}

}  // namespace ink
