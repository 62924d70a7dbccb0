#include "core/editor/view_fit.hpp"

#include <algorithm>

#include "core/editor/stroke_geometry.hpp"

namespace ink {

View fittedView(const std::vector<Stroke>& strokes, View view) {
  Box all;
  for (const Stroke& s : strokes)
    if (s.visible) all.add(pathBounds(s.path, true));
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
