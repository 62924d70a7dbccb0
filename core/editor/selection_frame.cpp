#include "core/editor/selection_frame.hpp"

#include <cmath>
#include <numbers>

#include "core/editor/stroke_geometry.hpp"

namespace ink {

std::optional<SelectionFrame> selectionFrame(const std::vector<Stroke>& strokes, const std::vector<std::size_t>& indices,
                                             std::optional<Vec2> pivot, double cssToScene) {
  SelectionFrame f;
  for (std::size_t i : indices)
    for (Vec2 p : sampleCurve(strokes[i].path, 8)) f.box.add(p);
  if (f.box.empty()) return std::nullopt;
  Vec2 a = f.box.min, b = f.box.max, c = f.box.centre();
  f.handles = {Vec2{a.x, a.y}, Vec2{c.x, a.y}, Vec2{b.x, a.y}, Vec2{b.x, c.y},
               Vec2{b.x, b.y}, Vec2{c.x, b.y}, Vec2{a.x, b.y}, Vec2{a.x, c.y}};
  f.rotateHandle = Vec2{c.x, a.y - kRotateHandleCss * cssToScene};
  f.pivot = pivot.value_or(c);
  return f;
}

FrameHit frameHit(const SelectionFrame& f, Vec2 q, double cssToScene) {
  double reach = kHandleReachCss * cssToScene;
  if (glm::distance(q, f.pivot) <= reach) return {FramePart::Pivot, -1};
  if (glm::distance(q, f.rotateHandle) <= reach) return {FramePart::Rotate, -1};
  for (int k = 0; k < 8; ++k)
    if (glm::distance(q, f.handles[k]) <= reach) return {FramePart::Scale, k};
  if (f.box.grown(0.5 * reach).contains(q)) return {FramePart::Inside, -1};
  return {};
}

namespace {

double ratio(double now, double then) {
  if (std::abs(then) < 1e-9) return 1.0;
  double s = now / then;
  // Never collapse to zero: a flat selection could not be scaled back.
  return std::abs(s) < 0.01 ? std::copysign(0.01, s == 0 ? 1.0 : s) : s;
}

}  // namespace

Affine dragTransform(const SelectionFrame& f, FrameHit hit, Vec2 from, Vec2 to) {
  Vec2 p = f.pivot;
  switch (hit.part) {
    case FramePart::Inside:
      return Affine::translation(to - from);
    case FramePart::Rotate: {
      Vec2 a = from - p, b = to - p;
      if (lengthSquared(a) == 0 || lengthSquared(b) == 0) return {};
      double deg = std::atan2(cross(a, b), glm::dot(a, b)) * 180.0 / std::numbers::pi;
      return Affine::aboutPivot(p, {0, 0}, deg, 1, 1);
    }
    case FramePart::Scale: {
      Vec2 h = f.handles[hit.handle] - p, now = to - (from - f.handles[hit.handle]) - p;
      double sx = 1, sy = 1;
      if (hit.handle % 2 == 0) {  // corner: uniform, along the pivot-to-corner direction
        double l2 = lengthSquared(h);
        sx = sy = l2 > 1e-18 ? ratio(glm::dot(now, h), l2) : 1.0;
      } else if (hit.handle == 1 || hit.handle == 5) {
        sy = ratio(now.y, h.y);
      } else {
        sx = ratio(now.x, h.x);
      }
      return Affine::aboutPivot(p, {0, 0}, 0, sx, sy);
    }
    default:
      return {};
  }
}

void drawFrame(const SelectionFrame& f, Overlay& out) {
  OverlayLine box;
  box.closed = true;
  box.points = {f.handles[0], f.handles[2], f.handles[4], f.handles[6]};
  out.lines.push_back(box);
  out.lines.push_back(OverlayLine{{f.handles[1], f.rotateHandle}, false, 1.0f, box.color, false});
  for (Vec2 h : f.handles) out.handles.push_back({h, 8.0f, HandleShape::Square, box.color});
  out.handles.push_back({f.rotateHandle, 10.0f, HandleShape::Circle, box.color});
  out.handles.push_back({f.pivot, 10.0f, HandleShape::Circle, Rgba{0.95f, 0.45f, 0.1f, 1.0f}});
}

}  // namespace ink
