#include "core/editor/editor.hpp"

#include <utility>

#include <cmath>

#include "core/commands/restyle_across.hpp"
#include "core/editor/close_toggle.hpp"
#include "core/editor/curve_structure.hpp"
#include "core/editor/editor_state.hpp"
#include "core/editor/pick_overlay.hpp"
#include "core/editor/selection_frame.hpp"
#include "core/editor/stroke_transform.hpp"
#include "core/editor/view_fit.hpp"
#include "core/render/view_transform.hpp"

namespace ink {

Editor::Editor() : s_(std::make_unique<State>()) {}
Editor::~Editor() = default;

const Document& Editor::document() const { return s_->ctx.doc; }

void Editor::replaceDocument(Document doc) {
  s_->cancelGesture();
  s_->ctx.doc = std::move(doc);
  // The brush's tip belonged to the project being closed.
  s_->ctx.brush.style.brush.tipId.clear();
  s_->ctx.history.clear();
  s_->ctx.extentCache.clear();
  s_->ctx.validateTarget();
  s_->ctx.setSelection({});
  s_->ctx.setPick({});
  s_->deform.clearSource();
  s_->ctx.extents();  // measured with the opening, not on the first pen-down frame
}

std::uint64_t Editor::documentRevision() const { return s_->ctx.history.revision(); }
const History& Editor::history() const { return s_->ctx.history; }

void Editor::observeSteps(std::function<void(const Edit&)> observer) { s_->ctx.history.observeSteps(std::move(observer)); }

void Editor::pointer(const double* records, std::size_t count) {
  using namespace pointer_record;
  State& s = *s_;
  if (s.gesture) s.gesture->beginBatch(s.ctx);
  for (std::size_t k = 0; k < count; ++k) {
    PointerEvent e = decodePointer(records + k * kSize, s.ctx.view);
    switch (e.phase) {
      case Down: {
        if (s.gesture) {  // a second down ends the first gesture where it was
          PointerEvent end = e;
          end.positionOk = end.absurd = false;
          s.gesture->up(s.ctx, end);
          s.ctx.settleDraft();
        }
        s.gesture = nullptr;
        if (!e.positionOk) break;
        ToolState& t = e.eraserEnd ? s.eraser : s.toolFor(s.tool);
        // Tools that change the drawing live need the in-between drawn on in the document from
        // the start; the pen puts it in only at pen-up, when it has a stroke (a tap is nothing).
        if (&t != &s.pen && &t != &s.bone && &t != &s.pose) s.ctx.realiseDraft();
        t.beginBatch(s.ctx);
        t.down(s.ctx, e);
        s.gesture = &t;
        break;
      }
      case Move:
        if (s.gesture) s.gesture->move(s.ctx, e);
        else s.toolFor(s.tool).hover(s.ctx, e);
        break;
      case Up:
        if (s.gesture) s.gesture->up(s.ctx, e);  // an up without a down is ignored
        s.gesture = nullptr;
        s.ctx.settleDraft();
        break;
      case Cancel:
        s.cancelGesture();
        break;
      case Predicted:
        if (s.gesture) s.gesture->predicted(s.ctx, e);
        break;
      default:
        break;
    }
  }
  if (s.gesture) s.gesture->endBatch(s.ctx);
}

void Editor::setTool(Tool tool) {
  if (tool == s_->tool) return;
  s_->cancelGesture();
  s_->tool = tool;
}
Tool Editor::tool() const { return s_->tool; }
void Editor::setCaptureStrokes(bool on) {
  s_->ctx.captureStrokes = on;
  if (!on) s_->ctx.captured.reset();
}
bool Editor::captureStrokes() const { return s_->ctx.captureStrokes; }
std::optional<Stroke> Editor::takeCapturedStroke() { return std::exchange(s_->ctx.captured, std::nullopt); }

Brush& Editor::brush() { return s_->ctx.brush; }
const Brush& Editor::brush() const { return s_->ctx.brush; }

void Editor::setEraser(EraserMode mode, double radiusCssPx) {
  s_->ctx.eraserMode = mode;
  if (std::isfinite(radiusCssPx) && radiusCssPx > 0) s_->ctx.eraserRadiusCss = std::min(radiusCssPx, 500.0);
}
EraserMode Editor::eraserMode() const { return s_->ctx.eraserMode; }
double Editor::eraserRadius() const { return s_->ctx.eraserRadiusCss; }

void Editor::setView(const View& view) {
  View v = view;
  if (!std::isfinite(v.zoom) || v.zoom <= 0) v.zoom = 1;
  v.zoom = std::clamp(v.zoom, kMinZoom, kMaxZoom);
  if (!std::isfinite(v.panX)) v.panX = 0;
  if (!std::isfinite(v.panY)) v.panY = 0;
  v.rotation = normalisedDegrees(v.rotation);
  s_->ctx.view = v;
}
const View& Editor::view() const { return s_->ctx.view; }
void Editor::fitToDrawing() { s_->ctx.view = fittedView(s_->ctx.drawing(), s_->ctx.view); }

bool Editor::undo() {
  s_->cancelGesture();
  std::uint64_t before = s_->ctx.history.revision();
  bool ok = s_->ctx.history.undo(s_->ctx.doc);
  if (ok) s_->ctx.followHistory(before, s_->ctx.history.redoEdit(), true);
  if (ok) s_->afterHistoryStep(s_->ctx.history.redoEdit());
  return ok;
}
bool Editor::redo() {
  s_->cancelGesture();
  std::uint64_t before = s_->ctx.history.revision();
  bool ok = s_->ctx.history.redo(s_->ctx.doc);
  if (ok) s_->ctx.followHistory(before, s_->ctx.history.undoEdit(), false);
  if (ok) s_->afterHistoryStep(s_->ctx.history.undoEdit());
  return ok;
}
std::size_t Editor::undoMemoryBytes() const { return s_->ctx.history.bytes(); }
bool Editor::canUndo() const { return s_->ctx.history.canUndo(); }
bool Editor::canRedo() const { return s_->ctx.history.canRedo(); }
std::string Editor::undoLabel() const { return s_->ctx.history.undoLabel(); }
std::string Editor::redoLabel() const { return s_->ctx.history.redoLabel(); }
bool Editor::gestureActive() const { return s_->gesture != nullptr; }

namespace {
Edit propsEdit(const Document& doc, DocumentProps after, const char* label) {
  Edit e;
  e.label = label;
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  e.propsBefore = DocumentProps{doc.name, doc.paper};
  e.propsAfter = std::move(after);
  return e;
}
}  // namespace

void Editor::setPaper(Rgba paper) {
  s_->ctx.commit(propsEdit(s_->ctx.doc, {s_->ctx.doc.name, paper}, "Paper colour"));
}
void Editor::rename(std::string name) {
  s_->ctx.commit(propsEdit(s_->ctx.doc, {std::move(name), s_->ctx.doc.paper}, "Rename"));
}

const std::vector<std::string>& Editor::selection() const { return s_->ctx.selection; }
void Editor::select(std::vector<std::string> ids) { s_->ctx.setSelection(std::move(ids)); }

void Editor::selectAll() {
  std::vector<std::string> ids;
  for (const Stroke& s : s_->ctx.drawing()) ids.push_back(s.id);
  s_->ctx.setSelection(std::move(ids));
}

void Editor::deleteSelection() {
  State& s = *s_;
  s.onDrawing([&] {
    Edit e;
    e.label = "Delete";
    e.target = s.ctx.target;
    e.nextIdBefore = e.nextIdAfter = s.ctx.doc.nextId;
    for (std::size_t i : s.ctx.selectedIndices()) e.removed.push_back({i, s.ctx.drawing()[i]});
    s.ctx.commit(std::move(e));
  });
  s.ctx.setSelection({});
}

void Editor::duplicateSelection() {
  s_->onDrawing([&] { duplicateSelected(); });
}

void Editor::duplicateSelected() {
  State& s = *s_;
  Edit e;
  e.label = "Duplicate";
  e.nextIdBefore = s.ctx.doc.nextId;
  double off = s.ctx.cssToScene(kDuplicateOffsetCss);
  Affine shift = Affine::translation({off, off});
  std::vector<std::string> ids;
  e.target = s.ctx.target;
  std::size_t at = s.ctx.drawing().size();
  for (std::size_t i : s.ctx.selectedIndices()) {
    Stroke copy = transformed(s.ctx.drawing()[i], shift);
    copy.id = s.ctx.doc.newStrokeId();
    ids.push_back(copy.id);
    e.added.push_back({at++, std::move(copy)});
  }
  e.nextIdAfter = s.ctx.doc.nextId;
  s.ctx.commit(std::move(e));
  s.ctx.setSelection(std::move(ids));
}

namespace {

const DocumentModel* editedModel(const EditContext& ctx) {
  if (ctx.target.isSketch()) return nullptr;
  for (const DocumentModel& m : ctx.doc.models)
    if (m.id == ctx.target.modelId) return &m;
  return nullptr;
}

// The selection restyled in the drawing edited and, with `everyExtreme` in an extreme, the same
// curves of the model's other extremes: one edit, one undo step.
void restyleSelection(EditContext& ctx, const char* label, const Restyle& restyle, bool everyExtreme) {
  std::vector<std::size_t> idx = ctx.selectedIndices();
  if (idx.empty()) return;
  std::vector<Stroke> changed;
  for (std::size_t i : idx) {
    Stroke st = ctx.drawing()[i];
    st.style = restyle(st.style);
    changed.push_back(std::move(st));
  }
  Edit edit = replaceStrokesEdit(ctx.doc, ctx.target, idx, std::move(changed), label);
  if (const DocumentModel* m = editedModel(ctx); m && everyExtreme)
    edit.modelSteps = restyleInOtherExtremes(*m, ctx.target.extremeId, ctx.selection, restyle);
  ctx.commit(std::move(edit));
}

}  // namespace

void Editor::setSelectionColor(Rgba color, bool everyExtreme) {
  s_->onDrawing([&] {
    restyleSelection(s_->ctx, "Colour", [&](StrokeStyle st) { st.color = color; return st; }, everyExtreme);
  });
}

void Editor::setSelectionFill(std::optional<Rgba> fill, bool everyExtreme) {
  s_->onDrawing([&] {
    restyleSelection(s_->ctx, "Fill", [&](StrokeStyle st) { st.fill = fill; return st; }, everyExtreme);
  });
}

bool Editor::selectionOneColourEverywhere() const {
  const DocumentModel* m = editedModel(s_->ctx);
  return m && oneColourEverywhere(*m, s_->ctx.selection);
}

void Editor::scaleSelectionWidth(double factor) {
  if (!std::isfinite(factor) || factor <= 0) return;
  s_->editSelection("Width", [&](Stroke st) {
    for (float& w : st.path.widths) w = float(w * factor);
    return st;
  });
}

bool Editor::toggleSelectionClosed() {
  return s_->onDrawing([&] { return toggleSelected(); });
}

bool Editor::toggleSelected() {
  State& s = *s_;
  std::vector<std::size_t> idx = s.ctx.selectedIndices();
  bool anyOpen = false;
  for (std::size_t i : idx) anyOpen |= !s.ctx.drawing()[i].closed && s.ctx.drawing()[i].path.segmentCount() > 0;
  std::vector<std::size_t> at;
  std::vector<Stroke> changed;
  double snap = s.ctx.cssToScene(kCloseDistanceCss);
  for (std::size_t i : idx) {
    const Stroke& st = s.ctx.drawing()[i];
    std::optional<Stroke> c = anyOpen ? closedStroke(st, s.ctx.brush, snap) : openedStroke(st);
    if (!c) continue;
    at.push_back(i);
    changed.push_back(std::move(*c));
  }
  if (at.empty()) return false;
  s.ctx.commit(replaceStrokesEdit(s.ctx.doc, s.ctx.target, at, std::move(changed), anyOpen ? "Close" : "Open"));
  return true;
}

void Editor::transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY) {
  for (double v : {dx, dy, rotateDeg, scaleX, scaleY})
    if (!std::isfinite(v)) return;
  if (scaleX == 0 || scaleY == 0) return;
  Vec2 p = pivot();
  Affine m = Affine::aboutPivot(p, {dx, dy}, rotateDeg, scaleX, scaleY);
  s_->editSelection("Transform", [&](const Stroke& st) { return transformed(st, m); });
  if (!s_->ctx.selection.empty()) s_->ctx.pivot = m(p);
}

Vec2 Editor::pivot() const {
  const EditContext& c = s_->ctx;
  if (c.pivot) return *c.pivot;
  auto f = selectionFrame(c.drawing(), c.selectedIndices(), std::nullopt, c.cssToScene(1.0));
  return f ? f->pivot : Vec2(0);
}

void Editor::setPivot(Vec2 scenePoint) {
  if (std::isfinite(scenePoint.x) && std::isfinite(scenePoint.y)) s_->ctx.pivot = scenePoint;
}

const Stroke* Editor::liveStroke() const { return s_->gesture ? s_->gesture->liveStroke() : nullptr; }

OversketchPreview Editor::oversketchPreview() const {
  const State& s = *s_;
  if (s.gesture != &s.pen || !s.pen.preview()) return {};
  const OversketchMatch& m = *s.pen.preview();
  return {m.strokeId, m.kind == OversketchKind::Replace ? "replace" : "extend"};
}
void Editor::setShowCurveStructure(bool on) { s_->ctx.showCurveStructure = on; }
bool Editor::showCurveStructure() const { return s_->ctx.showCurveStructure; }

const Overlay& Editor::overlay() const {
  const State& s = *s_;
  const EditContext& c = s.ctx;
  s.overlay.clear();
  if (c.showCurveStructure) drawCurveStructure(c.drawing(), liveStroke(), s.overlay);
  if (s.tool == Tool::Select) {
    if (auto f = selectionFrame(c.drawing(), c.selectedIndices(), c.pivot, c.cssToScene(1.0)))
      drawFrame(*f, s.overlay);
  }
  if (s.tool == Tool::Group || s.tool == Tool::Deform)
    drawPick(c.drawing(), c.pick(), c.showCurveStructure, s.overlay);
  const ToolState* shown = s.gesture ? s.gesture : &s.toolFor(s.tool);
  shown->drawOverlay(c, s.overlay);
  return s.overlay;
}

}  // namespace ink
