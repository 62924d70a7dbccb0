#include "core/editor/deform_tool.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/deform/two_stroke.hpp"
#include "core/group/pick_ops.hpp"

namespace ink {

namespace {

const Rgba kSourceColour{0.2f, 0.55f, 0.95f, 0.9f};
const Rgba kLatticeColour{0.3f, 0.7f, 0.35f, 0.8f};

/// What the Deform tool moves: the pick, or every visible point when nothing is picked.
PointPick deformedPick(const EditContext& ctx) {
  const PointPick& p = ctx.pick();
  return p.empty() ? wholePick(ctx.drawing()) : p;
}

double lengthOf(const std::vector<Vec2>& line) {
  double l = 0;
  for (std::size_t i = 1; i < line.size(); ++i) l += glm::distance(line[i - 1], line[i]);
  return l;
}

std::string strokeProblem(const EditContext& ctx, const std::vector<Vec2>& source, const std::vector<Vec2>& deformation) {
  double least = ctx.cssToScene(kMinDeformStrokeCss);
  double ls = lengthOf(source), ld = lengthOf(deformation);
  if (ld < least) return "the deformation stroke is a dot: draw how the source should become";
  double ratio = std::max(ls, ld) / std::max(std::min(ls, ld), 1e-12);
  if (ratio > kMaxDeformLengthRatio) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the strokes' lengths differ %.1f times: draw the deformation about as long as "
                  "the source (within %.0f times)", ratio, kMaxDeformLengthRatio);
    return text;
  }
  return {};
}

void drawLattice(const FfdGrid& g, Overlay& out) {
  if (g.points.size() != std::size_t(g.cellsX + 1) * std::size_t(g.cellsY + 1)) return;
  for (int j = 0; j <= g.cellsY; ++j) {
    OverlayLine row{{}, false, 0.75f, kLatticeColour, false};
    for (int i = 0; i <= g.cellsX; ++i) row.points.push_back(g.at(i, j));
    out.lines.push_back(std::move(row));
  }
  for (int i = 0; i <= g.cellsX; ++i) {
    OverlayLine column{{}, false, 0.75f, kLatticeColour, false};
    for (int j = 0; j <= g.cellsY; ++j) column.points.push_back(g.at(i, j));
    out.lines.push_back(std::move(column));
  }
  for (Vec2 p : g.points) out.handles.push_back({p, 4.0f, HandleShape::Circle, kLatticeColour});
}

}  // namespace

std::optional<FfdGrid> deformLattice(const EditContext& ctx) {
  Box box = pickBox(ctx.drawing(), deformedPick(ctx));
  if (box.empty()) return std::nullopt;
  return restGrid(box.min, box.max, ctx.doc.deform.cellsX, ctx.doc.deform.cellsY);
}

bool DeformTool::sourceReady(const EditContext& ctx) const {
  return !source_.empty() && sourceTarget_ == ctx.target;
}

void DeformTool::down(EditContext& ctx, const PointerEvent& e) {
  drawing_ = true;
  deforming_ = sourceReady(ctx);
  stroke_ = {e.scene};
  if (!deforming_) return;
  moving_ = capturePick(ctx.drawing(), deformedPick(ctx));
  rest_ = deformLattice(ctx);
  shown_ = rest_;
  pending_.emplace(ctx.doc, ctx.target, "Deform");
}

void DeformTool::move(EditContext&, const PointerEvent& e) {
  if (!drawing_ || !e.positionOk) return;
  if (glm::distance(e.scene, stroke_.back()) <= 0) return;
  stroke_.push_back(e.scene);
  dirty_ = deforming_;
}

void DeformTool::endBatch(EditContext& ctx) {
  if (dirty_) preview(ctx);
  dirty_ = false;
}

void DeformTool::revertPreview(EditContext& ctx) {
  if (pending_ && pending_->changed()) {
    pending_->revert(ctx.doc);
    pending_.emplace(ctx.doc, ctx.target, "Deform");
    ctx.history.noteChange();
  }
  shown_ = rest_;
}

std::string DeformTool::preview(EditContext& ctx, bool final) {
  if (!rest_ || !pending_) return "nothing to deform: the drawing has no curves";
  std::string problem = strokeProblem(ctx, source_, stroke_);
  if (!problem.empty()) {
    revertPreview(ctx);
    return problem;
  }
  Result<FfdGrid> r = deformGrid(*rest_, source_, stroke_, ctx.doc.deform);
  if (!r) {
    revertPreview(ctx);
    return r.error();
  }
  shown_ = r.value();
  // Every moving point through the lattice in one call (the lattice is set up once).
  std::vector<Vec2> points;
  for (const PickedCurve& c : moving_)
    for (std::uint32_t i : c.points) points.push_back(c.original.path.points[i]);
  deformPoints(r.value(), points);
  for (Vec2 q : points)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
      revertPreview(ctx);
      return "the deformation went out of bounds: draw the strokes again";
    }
  std::span<const Vec2> rest(points);
  for (const PickedCurve& c : moving_) {
    showPath(ctx, *pending_, c, placedPath(c, rest.first(c.points.size())), final);
    rest = rest.subspan(c.points.size());
  }
  ctx.history.noteChange();
  return {};
}

void DeformTool::up(EditContext& ctx, const PointerEvent& e) {
  if (!drawing_) return;
  move(ctx, e);
  if (!deforming_) {
    if (lengthOf(stroke_) < ctx.cssToScene(kMinDeformStrokeCss)) {
      ctx.toolMessage = "the source stroke is a dot: draw along the part to deform";
    } else if (!deformLattice(ctx)) {
      ctx.toolMessage = "nothing to deform: the drawing has no curves";
    } else {
      ctx.toolMessage.clear();
      source_ = stroke_;
      sourceTarget_ = ctx.target;
    }
    reset();
    return;
  }
  std::string problem = preview(ctx, true);
  if (problem.empty() && pending_ && pending_->changed()) {
    ctx.record(pending_->finish(ctx.doc));
    source_.clear();
  } else if (problem.empty()) {
    source_.clear();  // a deformation that moves nothing is still the end of the pair
  }
  ctx.toolMessage = problem;
  reset();
}

void DeformTool::cancel(EditContext& ctx) {
  if (deforming_) revertPreview(ctx);
  reset();
}

void DeformTool::reset() {
  drawing_ = deforming_ = dirty_ = false;
  stroke_.clear();
  moving_.clear();
  rest_.reset();
  shown_.reset();
  pending_.reset();
}

void DeformTool::drawOverlay(const EditContext& ctx, Overlay& out) const {
  if (sourceReady(ctx) && source_.size() >= 2)
    out.lines.push_back(OverlayLine{source_, false, 2.0f, kSourceColour, true});
  if (drawing_ && stroke_.size() >= 2)
    out.lines.push_back(OverlayLine{stroke_, false, 2.0f, kSourceColour, false});
  if (!ctx.showCurveStructure) return;
  if (shown_) drawLattice(*shown_, out);
  else if (auto g = deformLattice(ctx)) drawLattice(*g, out);
}

}  // namespace ink
