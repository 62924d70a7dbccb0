#include "core/editor/group_tool.hpp"

#include <cmath>

#include "core/editor/moving_points.hpp"
#include "core/group/pick_ops.hpp"
#include "core/editor/select_tool.hpp"
#include "core/render/view_transform.hpp"

namespace ink {

namespace {

// The box is dragged on screen: on a turned view its corners in the scene are a turned box.
std::vector<Vec2> screenBoxCorners(Vec2 aCss, Vec2 bCss, const View& v) {
  return {screenToScene(aCss, v), screenToScene({bCss.x, aCss.y}, v), screenToScene(bCss, v),
          screenToScene({aCss.x, bCss.y}, v)};
}

double polygonArea(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += cross(p[j], p[i]);
  return 0.5 * a;
}

const char* labelOf(FramePart part) {
  switch (part) {
    case FramePart::Inside: return "Move points";
    case FramePart::Rotate: return "Rotate points";
    default: return "Scale points";
  }
}

}  // namespace

std::optional<SelectionFrame> pickFrame(const EditContext& ctx) {
  Box box = pickBox(ctx.drawing(), ctx.pick());
  if (box.empty()) return std::nullopt;
  return pointFrame(box, ctx.pointPivot, ctx.cssToScene(1.0));
}

void GroupTool::down(EditContext& ctx, const PointerEvent& e) {
  mode_ = Mode::Pressing;
  downScene_ = e.scene;
  downCss_ = e.css;
  lasso_ = {e.scene};
  frameAtDown_ = pickFrame(ctx);
  pivotAtDown_ = ctx.pointPivot;
  hit_ = frameAtDown_ ? frameHit(*frameAtDown_, e.scene, ctx.cssToScene(1.0)) : FrameHit{};
}

void GroupTool::move(EditContext& ctx, const PointerEvent& e) {
  if (!e.positionOk) return;
  if (mode_ == Mode::Pressing && glm::distance(e.css, downCss_) > kTapTravelCss) {
    if (hit_.part == FramePart::None) {
      mode_ = Mode::Picking;
    } else {
      mode_ = Mode::Dragging;
      if (hit_.part != FramePart::Pivot) {
        moving_ = capturePick(ctx.drawing(), movingPick(ctx));
        pending_.emplace(ctx.doc, ctx.target, labelOf(hit_.part));
      }
    }
  }
  if (mode_ == Mode::Picking) {
    if (ctx.pickShape == PickShape::Box) lasso_ = screenBoxCorners(downCss_, e.css, ctx.view);
    else lasso_.push_back(e.scene);
  }
  if (mode_ == Mode::Dragging) preview(ctx, e.scene);
}

void GroupTool::preview(EditContext& ctx, Vec2 to) {
  if (hit_.part == FramePart::Pivot) {
    ctx.pointPivot = to;
    return;
  }
  if (!pending_ || !frameAtDown_) return;
  current_ = dragTransform(*frameAtDown_, hit_, downScene_, to);
  for (const PickedCurve& c : moving_) showPath(ctx, *pending_, c, movedPath(c, current_), false);
  ctx.pointPivot = current_(frameAtDown_->pivot);
  ctx.history.noteChange();
}

void GroupTool::pick(EditContext& ctx) {
  ctx.toolMessage.clear();
  if (ctx.pickShape == PickShape::Box) {
    if (lasso_.size() != 4 || !(std::abs(polygonArea(lasso_)) > 0)) {
      ctx.toolMessage = "the box has no area: nothing was picked";
      ctx.setPick({});
      return;
    }
    if (ctx.view.rotation == 0) ctx.setPick(pickInBox(ctx.drawing(), lasso_[0], lasso_[2]));
    else ctx.setPick(pickInLasso(ctx.drawing(), lasso_));
  } else {
    if (lasso_.size() < 3 || std::abs(polygonArea(lasso_)) <= 1e-9) {
      ctx.toolMessage = "the lasso has no area: draw round the points to pick";
      ctx.setPick({});
      return;
    }
    ctx.setPick(pickInLasso(ctx.drawing(), lasso_));
  }
  if (ctx.pick().empty()) ctx.toolMessage = "no control points inside: nothing was picked";
}

void GroupTool::finishDrag(EditContext& ctx) {
  if (!pending_ || !pending_->changed()) return;
  for (const PickedCurve& c : moving_) showPath(ctx, *pending_, c, movedPath(c, current_), true);
  Edit e = pending_->finish(ctx.doc);
  if (auto anchors = carriedAnchors(ctx, current_)) {
    e.groupsBefore = ctx.doc.groups;
    ctx.doc.groups = std::move(*anchors);
    e.groupsAfter = ctx.doc.groups;
  }
  ctx.record(std::move(e));
}

void GroupTool::up(EditContext& ctx, const PointerEvent& e) {
  if (e.positionOk) move(ctx, e);
  if (mode_ == Mode::Pressing && hit_.part == FramePart::None) ctx.setPick({});
  else if (mode_ == Mode::Picking) pick(ctx);
  else if (mode_ == Mode::Dragging) finishDrag(ctx);
  pending_.reset();
  moving_.clear();
  lasso_.clear();
  mode_ = Mode::Idle;
}

void GroupTool::cancel(EditContext& ctx) {
  if (pending_ && pending_->changed()) {
    pending_->revert(ctx.doc);
    ctx.history.noteChange();
  }
  if (mode_ == Mode::Dragging) ctx.pointPivot = pivotAtDown_;
  pending_.reset();
  moving_.clear();
  lasso_.clear();
  mode_ = Mode::Idle;
}

void GroupTool::drawOverlay(const EditContext& ctx, Overlay& out) const {
  if (mode_ == Mode::Picking && lasso_.size() >= 2) {
    OverlayLine line;
    line.closed = true;
    line.dashed = true;
    line.points = lasso_;
    out.lines.push_back(std::move(line));
    return;
  }
  if (auto f = pickFrame(ctx)) drawFrame(*f, out);
}

}  // namespace ink
