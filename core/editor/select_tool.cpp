#include "core/editor/select_tool.hpp"

#include "core/editor/hit_test.hpp"
#include "core/editor/stroke_transform.hpp"

namespace ink {

void SelectTool::down(EditContext& ctx, const PointerEvent& e) {
  mode_ = Mode::Pressing;
  downScene_ = e.scene;
  downCss_ = e.css;
  lasso_ = {e.scene};
  double k = ctx.cssToScene(1.0);
  frameAtDown_ = selectionFrame(ctx.drawing(), ctx.selectedIndices(), ctx.pivot, k);
  hit_ = frameAtDown_ ? frameHit(*frameAtDown_, e.scene, k) : FrameHit{};
  if (hit_.part != FramePart::None) return;
  // Pressing on an unselected stroke selects it, ready to be dragged along.
  if (auto i = strokeAt(ctx.drawing(), ctx.extents(), e.scene, ctx.cssToScene(kTapSlackCss))) {
    ctx.selectOne(*i);
    frameAtDown_ = selectionFrame(ctx.drawing(), ctx.selectedIndices(), ctx.pivot, k);
    if (frameAtDown_) hit_ = {FramePart::Inside, -1};
  }
}

void SelectTool::move(EditContext& ctx, const PointerEvent& e) {
  if (!e.positionOk) return;
  if (mode_ == Mode::Pressing && glm::distance(e.css, downCss_) > kTapTravelCss) {
    if (hit_.part == FramePart::None) {
      mode_ = Mode::Lasso;
    } else {
      mode_ = Mode::Dragging;
      const char* label = hit_.part == FramePart::Inside ? "Move"
                          : hit_.part == FramePart::Rotate ? "Rotate"
                                                           : "Scale";
      if (hit_.part != FramePart::Pivot) pending_.emplace(ctx.doc, ctx.target, label);
    }
  }
  if (mode_ == Mode::Lasso) lasso_.push_back(e.scene);
  if (mode_ == Mode::Dragging) preview(ctx, e.scene);
}

void SelectTool::preview(EditContext& ctx, Vec2 to) {
  if (hit_.part == FramePart::Pivot) {
    ctx.pivot = to;
    return;
  }
  if (!pending_ || !frameAtDown_) return;
  current_ = dragTransform(*frameAtDown_, hit_, downScene_, to);
  const std::uint64_t revision = ctx.history.revision();
  for (std::size_t i : ctx.selectedIndices()) {
    const Stroke* original = pending_->original(ctx.drawing()[i].id);
    Stroke moved = transformed(original ? *original : ctx.drawing()[i], current_);
    pending_->replace(ctx.doc, i, {std::move(moved)});
    ctx.extentCache.replaced(ctx.drawing(), i, 1);
  }
  ctx.pivot = current_(frameAtDown_->pivot);
  // Said stroke by stroke, so the render data and the extents follow only the moved strokes.
  ctx.history.noteChange(pending_->target(), pending_->takeSteps());
  ctx.extentCache.advance(ctx.target, revision, ctx.history.revision());
}

void SelectTool::tap(EditContext& ctx) {
  auto i = strokeAt(ctx.drawing(), ctx.extents(), downScene_, ctx.cssToScene(kTapSlackCss));
  if (i) ctx.selectOne(*i);
  else if (hit_.part == FramePart::None) ctx.setSelection({});
}

void SelectTool::up(EditContext& ctx, const PointerEvent& e) {
  if (e.positionOk) move(ctx, e);
  if (mode_ == Mode::Pressing) {
    if (hit_.part != FramePart::Pivot) tap(ctx);
  } else if (mode_ == Mode::Lasso) {
    // A stroke mostly inside has curve points inside, so its extent meets the lasso's box.
    Box around;
    for (Vec2 p : lasso_) around.add(p);
    const std::vector<Stroke>& strokes = ctx.drawing();
    const std::vector<StrokeExtent>& extents = ctx.extents();
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < strokes.size() && i < extents.size(); ++i) {
      const Stroke& s = strokes[i];
      if (!extents[i].box.intersects(around)) continue;
      if (s.visible && fractionInside(s.path, lasso_) > kLassoShare) ids.push_back(s.id);
    }
    ctx.setSelection(std::move(ids));
  } else if (mode_ == Mode::Dragging && pending_ && pending_->changed()) {
    ctx.record(pending_->finish(ctx.doc));
  }
  pending_.reset();
  lasso_.clear();
  mode_ = Mode::Idle;
}

void SelectTool::cancel(EditContext& ctx) {
  if (pending_ && pending_->changed()) {
    pending_->revert(ctx.doc);
    ctx.history.noteChange();
  }
  if (mode_ == Mode::Dragging && frameAtDown_) ctx.pivot = frameAtDown_->pivot;
  pending_.reset();
  lasso_.clear();
  mode_ = Mode::Idle;
}

void SelectTool::drawOverlay(const EditContext&, Overlay& out) const {
  if (mode_ != Mode::Lasso || lasso_.size() < 2) return;
  OverlayLine line;
  line.points = lasso_;
  line.closed = true;
  line.dashed = true;
  out.lines.push_back(std::move(line));
}

}  // namespace ink
