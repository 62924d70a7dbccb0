#include "core/editor/eraser_tool.hpp"

#include <cmath>
#include <numbers>

#include "core/editor/hit_test.hpp"
#include "core/editor/stroke_cut.hpp"
#include "core/editor/stroke_geometry.hpp"

namespace ink {

void EraserTool::down(EditContext& ctx, const PointerEvent& e) {
  pending_.emplace(ctx.doc, ctx.target, "Erase");
  ctx.pieceOf.clear();
  cursor_ = e.scene;
  sweep(ctx, e.scene, e.scene);
}

void EraserTool::move(EditContext& ctx, const PointerEvent& e) {
  if (!e.positionOk) return;
  Vec2 from = cursor_.value_or(e.scene);
  cursor_ = e.scene;
  if (pending_) sweep(ctx, from, e.scene);
}

void EraserTool::hover(EditContext&, const PointerEvent& e) {
  if (e.positionOk) cursor_ = e.scene;
}

void EraserTool::sweep(EditContext& ctx, Vec2 from, Vec2 to) {
  double radius = ctx.cssToScene(ctx.eraserRadiusCss);
  bool changed = false;
  Box reach;
  reach.add(from), reach.add(to);
  reach = reach.grown(radius);
  std::uint64_t revision = ctx.history.revision();
  std::vector<Stroke>& strokes = ctx.drawing();
  const std::vector<StrokeExtent>& extents = ctx.extents();
  // Top to bottom; a replacement only moves the strokes above i, already passed.
  for (std::size_t i = std::min(strokes.size(), extents.size()); i-- > 0;) {
    if (!extents[i].box.intersects(reach)) continue;
    const Stroke& s = strokes[i];
    if (!s.visible) continue;  // hidden curves of an extreme are not erased
    if (ctx.eraserMode == EraserMode::WholeStroke) {
      if (!sweepTouches(s.path, from, to, radius)) continue;
      pending_->replace(ctx.doc, i, {});
      ctx.extentCache.replaced(strokes, i, 0);
      changed = true;
      continue;
    }
    std::vector<Stroke> pieces = cutStroke(s, EraserSweep{from, to, radius});
    if (pieces.size() == 1 && pieces[0] == s) continue;
    // A piece of a piece still comes from the curve the gesture first cut.
    auto from = ctx.pieceOf.find(s.id);
    std::string origin = from != ctx.pieceOf.end() ? from->second : s.id;
    for (Stroke& p : pieces) {
      p.id = ctx.doc.newStrokeId();
      ctx.pieceOf[p.id] = origin;
    }
    std::size_t count = pieces.size();
    pending_->replace(ctx.doc, i, std::move(pieces));
    ctx.extentCache.replaced(strokes, i, count);
    changed = true;
  }
  if (!changed) return;
  ctx.history.noteChange(pending_->target(), pending_->takeSteps());
  ctx.extentCache.advance(ctx.target, revision, ctx.history.revision());
}

void EraserTool::up(EditContext& ctx, const PointerEvent& e) {
  if (!pending_) return;
  if (e.positionOk) move(ctx, e);
  if (pending_->changed()) {
    ctx.record(pending_->finish(ctx.doc));
    ctx.setSelection(ctx.selection);  // erased strokes leave the selection
  }
  pending_.reset();
}

void EraserTool::cancel(EditContext& ctx) {
  if (!pending_) return;
  if (pending_->changed()) {
    pending_->revert(ctx.doc);
    ctx.history.noteChange();
  }
  ctx.pieceOf.clear();
  pending_.reset();
}

void EraserTool::drawOverlay(const EditContext& ctx, Overlay& out) const {
  if (!cursor_) return;
  double r = ctx.cssToScene(ctx.eraserRadiusCss);
  OverlayLine circle;
  circle.closed = true;
  circle.color = Rgba{0.3f, 0.3f, 0.3f, 0.9f};
  constexpr int kSides = 40;
  for (int k = 0; k < kSides; ++k) {
    double a = 2.0 * std::numbers::pi * k / kSides;
    circle.points.push_back(*cursor_ + r * Vec2(std::cos(a), std::sin(a)));
  }
  out.lines.push_back(std::move(circle));
}

}  // namespace ink
