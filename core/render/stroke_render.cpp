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
                  MeshWriter& out, StrokeScratch& scratch) {
  const bool fill = drawsFill(s) && s.path.segmentCount() > 0, outline = !paintsWithDabs(s);
  if (!fill && !outline) return;
  // The holes' rings first, so the stroke's own flattening is left in `flat` for its outline.
  if (fill) {
    scratch.rings.resize(1 + holes.size());
    for (std::size_t k = 0; k < holes.size(); ++k)
      centreRing(*holes[k], scale.toleranceScene(), scratch.rings[k + 1], scratch.flat);
  }
  flattenPath(s.path, scale.toleranceScene(), scratch.flat);
  if (fill) {
    std::vector<Vec2>& ring = scratch.rings[0];
    ring.clear();
    for (const FlatPoint& p : scratch.flat) ring.push_back(p.at);
    appendEvenOddFill(scratch.rings, packPremultiplied(*s.style.fill), out, scratch.fill);
  }
  // A paint or air brush stroke's line is its dabs (core/render/brush_dabs.hpp), not an outline.
  if (outline) appendFlatOutline(scratch.flat, s.closed, s.style.color, scale, out);
}

}  // namespace ink
