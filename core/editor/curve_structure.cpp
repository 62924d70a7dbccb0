#include "core/editor/curve_structure.hpp"

namespace ink {

namespace {

const Rgba kPolygon{0.85f, 0.2f, 0.45f, 0.8f};

void drawPath(const StrokePath& path, Overlay& out) {
  if (path.empty()) return;
  OverlayLine polygon;
  polygon.points = path.points;
  polygon.widthPx = 0.75f;
  polygon.color = kPolygon;
  out.lines.push_back(std::move(polygon));
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    bool anchor = i % 3 == 0;
    out.handles.push_back({path.points[i], anchor ? 5.0f : 4.0f,
                           anchor ? HandleShape::Square : HandleShape::Circle, kPolygon});
  }
}

}  // namespace

void drawCurveStructure(const std::vector<Stroke>& strokes, const Stroke* live, Overlay& out) {
  for (const Stroke& s : strokes)
    if (s.visible) drawPath(s.path, out);
  if (live) drawPath(live->path, out);
}

}  // namespace ink
