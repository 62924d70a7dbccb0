#include "core/editor/view_fit.hpp"

#include <algorithm>

#include "core/editor/stroke_geometry.hpp"
#include "core/render/view_transform.hpp"

namespace ink {

View fittedView(const std::vector<Stroke>& strokes, View view) {
  // Bounds in the turned frame (screen axes at zoom 1): a turned view fits what it shows. A
  // curve lies inside its control points' hull, so their bound holds it.
  const ViewTurn turn = turnOf(view);
  Box all;
  for (const Stroke& s : strokes) {
    if (!s.visible || s.path.points.empty()) continue;
    Box b;
    for (Vec2 p : s.path.points) b.add(turn.apply(p));
    all.add(b.grown(0.5 * maxWidth(s.path)));
  }
  view.panX = view.panY = 0;
  view.zoom = 1;
  if (all.empty()) return view;
  Vec2 size = glm::max(all.size(), Vec2(1e-6));
  double w = std::max(view.widthCss - 2 * kFitMarginCss, 1.0);
  double h = std::max(view.heightCss - 2 * kFitMarginCss, 1.0);
  view.zoom = std::clamp(std::min(w / size.x, h / size.y), kMinZoom, kMaxZoom);
  Vec2 c = all.centre();
  view.panX = 0.5 * view.widthCss - c.x * view.zoom;
  view.panY = 0.5 * view.heightCss - c.y * view.zoom;
  return view;
}

}  // namespace ink
