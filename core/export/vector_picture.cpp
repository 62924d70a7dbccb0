#include "core/export/vector_picture.hpp"

#include <cmath>

#include "core/geom/box.hpp"
#include "core/render/brush_dabs.hpp"
#include "core/render/stroke_render.hpp"

namespace ink {

namespace {

// Points closer than the files' hundredth of a px to the one before are written once: they
// would print the same (flattening keeps points that differ by less, e.g. at a pause).
Ring toOutput(const Ring& picture, const OutputFraming& framing) {
  constexpr double kSame = 0.005;
  Ring out;
  out.reserve(picture.size());
  for (Vec2 p : picture) {
    const Vec2 q = framing.toOutput(p);
    if (out.empty() || std::abs(q.x - out.back().x) >= kSame || std::abs(q.y - out.back().y) >= kSame) out.push_back(q);
  }
  if (out.size() > 1 && std::abs(out.back().x - out[0].x) < kSame && std::abs(out.back().y - out[0].y) < kSame)
    out.pop_back();
  return out;
}

// The closed strokes that cut holes in each fill, as core/render/document_mesh.cpp finds them:
// unfilled closed strokes whose every on-curve point lies inside the fill's centre ring.
std::vector<std::vector<const Stroke*>> holesOfFills(const std::vector<const Stroke*>& shown, double toleranceScene) {
  std::vector<std::vector<const Stroke*>> holes(shown.size());
  std::vector<std::size_t> closed;
  for (std::size_t i = 0; i < shown.size(); ++i)
    if (shown[i]->closed && shown[i]->path.segmentCount() > 0) closed.push_back(i);
  if (closed.size() < 2) return holes;
  std::vector<Box> onCurve(closed.size());
  for (std::size_t c = 0; c < closed.size(); ++c) {
    const auto& pts = shown[closed[c]]->path.points;
    for (std::size_t k = 0; k < pts.size(); k += 3) onCurve[c].add(pts[k]);
  }
  Ring ring;
  std::vector<FlatPoint> scratch;
  for (std::size_t c = 0; c < closed.size(); ++c) {
    const Stroke& outer = *shown[closed[c]];
    if (!drawsFill(outer)) continue;
    Box hull;
    for (Vec2 p : outer.path.points) hull.add(p);
    bool ringMade = false;
    for (std::size_t d = 0; d < closed.size(); ++d) {
      const Stroke& inner = *shown[closed[d]];
      if (d == c || drawsFill(inner) || !hull.contains(onCurve[d])) continue;
      if (!ringMade) {
        centreRing(outer, toleranceScene, ring, scratch);
        ringMade = true;
      }
      if (liesInside(inner, ring)) holes[closed[c]].push_back(&inner);
    }
  }
  return holes;
}

const BrushTip* tipOf(const DrawingView& drawing, const std::string& id) {
  if (id.empty()) return nullptr;
  for (const BrushTip& t : drawing.tips)
    if (t.id == id && t.width > 0 && t.height > 0 && t.rgba.size() == std::size_t(t.width) * std::size_t(t.height) * 4)
      return &t;
  return nullptr;  // a tip the drawing lacks paints round, as on the paper
}

}  // namespace

std::vector<VectorStroke> vectorPicture(const DrawingView& drawing, const OutputFraming& framing) {
  const TessellationScale scale = framing.tessellation();
  std::vector<const Stroke*> shown;
  for (std::size_t i = 0; i < drawing.strokes.size(); ++i)
    if (drawing.strokes[i].visible) shown.push_back(&drawing.strokes[i]);
  const auto holes = holesOfFills(shown, scale.toleranceScene());
  std::vector<VectorStroke> out;
  std::vector<FlatPoint> scratch;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const Stroke& s = *shown[i];
    VectorStroke v;
    if (drawsFill(s) && s.path.segmentCount() > 0) {
      VectorShape fill{{}, true, *s.style.fill};
      Ring ring;
      centreRing(s, scale.toleranceScene(), ring, scratch);
      fill.rings.push_back(toOutput(ring, framing));
      for (const Stroke* h : holes[i]) {
        centreRing(*h, scale.toleranceScene(), ring, scratch);
        fill.rings.push_back(toOutput(ring, framing));
      }
      v.fill = std::move(fill);
    }
    if (paintsWithDabs(s)) {
      VectorDabs d{s.style.brush.kind, s.style.color, s.style.brush.softness, tipOf(drawing, s.style.brush.tipId), {}};
      appendDabs(s, d.dabs);
      for (Dab& dab : d.dabs) {
        const Vec2 at = framing.toOutput({dab.x, dab.y});
        dab.x = float(at.x), dab.y = float(at.y);
        dab.radius = float(dab.radius * framing.scale);
      }
      if (!d.dabs.empty()) v.dabs = std::move(d);
    } else {
      VectorShape line{{}, false, s.style.color};
      line.colour.a *= meanAlpha(s.path, scale);
      for (const Ring& r : strokeOutline(s.path, s.closed, scale)) line.rings.push_back(toOutput(r, framing));
      if (!line.rings.empty()) v.outline = std::move(line);
    }
    if (!v.empty()) out.push_back(std::move(v));
  }
  return out;
}

}  // namespace ink
