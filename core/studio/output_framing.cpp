#include "core/studio/output_framing.hpp"

#include <algorithm>
#include <cmath>

#include "core/render/view_transform.hpp"

namespace ink {
namespace {

std::vector<Vec2> corners(const PictureRect& r) { return {r.lo, {r.hi.x, r.lo.y}, r.hi, {r.lo.x, r.hi.y}}; }

}  // namespace

View outputView(const CameraOutput& output) {
  const PictureRect field = outputField(output);
  View v;
  v.zoom = outputScale(output);
  v.panX = -field.lo.x * v.zoom;
  v.panY = -field.lo.y * v.zoom;
  v.devicePixelRatio = 1;
  v.rotation = 0;  // the picture is never turned: the animator's view rotation is not in it
  v.widthCss = output.width;
  v.heightCss = output.height;
  return v;
}

View fieldFittedView(const CameraOutput& output, const View& canvas) {
  const PictureRect field = outputField(output);
  View v = canvas;
  // A turned view fits the field's turned bound.
  const ViewTurn turn = turnOf(canvas);
  const double w = std::abs(turn.c) * field.width() + std::abs(turn.s) * field.height();
  const double h = std::abs(turn.s) * field.width() + std::abs(turn.c) * field.height();
  v.zoom = kFieldFitFill * std::min(canvas.widthCss / w, canvas.heightCss / h);
  const Vec2 centre = turn.apply((field.lo + field.hi) * 0.5);
  v.panX = canvas.widthCss / 2 - centre.x * v.zoom;
  v.panY = canvas.heightCss / 2 - centre.y * v.zoom;
  return v;
}

void addFieldGuides(const CameraOutput& output, const View& view, Overlay& overlay) {
  const PictureRect field = outputField(output);
  // Everything outside the field, to past the canvas's edges: a ring around the field's ring.
  const double reach = (view.widthCss + view.heightCss) / std::max(view.zoom, 1e-9);
  const Vec2 out{reach, reach};
  OverlayShade dim;
  dim.rings = {corners({field.lo - out, field.hi + out}), corners(field)};
  dim.color = {0.42f, 0.43f, 0.47f, 0.5f};
  overlay.shades.push_back(std::move(dim));
  OverlayLine frame;
  frame.points = corners(field);
  frame.closed = true;
  frame.widthPx = 1.5f;
  frame.color = {0.15f, 0.15f, 0.2f, 0.9f};
  overlay.lines.push_back(std::move(frame));
  if (!output.safeArea) return;
  for (double fraction : {kActionSafe, kTitleSafe}) {
    OverlayLine safe;
    safe.points = corners(insetField(field, fraction));
    safe.closed = true;
    safe.widthPx = 1;
    safe.dashed = true;
    safe.color = {0.1f, 0.45f, 0.95f, 0.6f};
    overlay.lines.push_back(std::move(safe));
  }
}

}  // namespace ink
