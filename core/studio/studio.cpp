// The studio's input, frames, tools, selection, history and files.
#include "core/studio/studio.hpp"

#include <cmath>
#include <cstdio>

#include "core/io/project_json.hpp"
#include "core/studio/stopwatch.hpp"
#include "core/studio/studio_checks.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {
Studio::Studio() { journalEdits(); }
Studio::~Studio() = default;

Shown Studio::shown() const {
  if (playhead_.cameraView()) return Shown::Camera;
  if (!model(selected_)) return Shown::Sketch;
  if (editor_.onInbetween()) return Shown::Inbetween;
  return editor_.target().modelId == selected_ ? Shown::Extreme : Shown::Inbetween;
}

bool Studio::posing() const { return playhead_.cameraView() && editor_.tool() == Tool::Pose; }
bool Studio::drawingPath() const { return playhead_.cameraView() && editor_.tool() == Tool::Path; }

std::string Studio::cannotDrawHere() const {
  if (editor_.tool() == Tool::Path && !playhead_.cameraView())
    return "an arc of motion is drawn in the camera view: turn on Camera view (or press Path in the timeline)";
  if (playhead_.cameraView() && editor_.tool() == Tool::Bone)
    return "bones belong to the model: leave the camera view (Camera view) to drag them out";
  if (playhead_.cameraView())
    return "the camera's picture is view only: leave the camera view (or pick an extreme) to draw";
  return "this model has no extremes yet: Create extreme here to start drawing it";
}

Result<> Studio::pointer(const double* records, std::size_t count) {
  if (count == 0) return {};
  if (tilesActive()) return pointerInTiles(records, count);
  if (approxMode_ == "transform") return gizmoPointer(records, count);
  if (!(canDraw() || posing() || drawingPath()) || (editor_.tool() == Tool::Path && !drawingPath()))
    return refuse(cannotDrawHere());
  const double start = nowMs();
  syncPoseContext();
  editor_.pointer(records, count);
  // The object or paint mode's stroke, finished in this batch, makes its 3D edit (chapter 5).
  Result<> made;
  if (std::optional<Stroke> s = editor_.takeCapturedStroke()) made = finishApproxStroke(std::move(*s));
  pendingCoreMs_ += nowMs() - start;
  touch();
  return made;
}

const DrawingView& Studio::drawingShown() {
  sync();
  if (const DrawingView* tiles = tilesShown()) return *tiles;
  ShownState state;
  state.shown = shown();
  state.documentRevision = documentRevision();
  const DocumentModel* m = model(selected_);
  state.model = m;
  if (state.shown == Shown::Extreme) state.extremeCurves = editor_.targetCurves();
  if (state.shown == Shown::Extreme) state.drawing = editor_.target();
  if (state.shown == Shown::Extreme && m && m->id == editor_.target().modelId && !m->approx.empty()) {
    approxView_.update(*m, editor_.target().extremeId, documentRevision(), showSilhouettes_);
    state.approx = &approxView_;
  }
  state.history = &editor_.history();
  if (state.shown == Shown::Inbetween && m) state.sliders = sliders_.valuesOf(*m);
  // The in-between's paint, blended as the frame blends it (chapter 5).
  if (state.shown == Shown::Inbetween && m && !m->approx.paint.empty()) {
    approxView_.updateInbetween(*m, state.sliders, documentRevision());
    state.approx = &approxView_;
  }
  if (state.shown == Shown::Camera) {
    state.frame = playhead_.frame();
    state.onion = playhead_.onion();
  }
  return paper_.update(document(), state);
}

const RenderFrame& Studio::frame() {
  const double start = nowMs();
  followCameraView();
  const DrawingView& drawing = drawingShown();
  syncPoseContext();
  const bool tiles = tilesActive();
  const Stroke* live = tiles ? tilesLive(editor_.liveStroke()) : canDraw() ? editor_.liveStroke() : nullptr;
  const RenderFrame& f = frames_.build(drawing, live, tiles ? tiles_.overlay : overlayShown(), editor_.view());
  stats_.coreFrameMs = pendingCoreMs_ + (nowMs() - start);
  stats_.evaluateMs = paper_.takeEvaluateMs();
  pendingCoreMs_ = 0;
  stats_.drawCalls = int(f.commands.size());
  stats_.strokes = int(document().strokes.size());
  stats_.shownStrokes = int(drawing.strokes.size());
  stats_.dabs = int(f.dabs.dabs.size());
  stats_.brushStrokes = int(f.brushes.size());
  return f;
}

const Stroke* Studio::shownStroke(std::size_t i) {
  const StrokeRuns& s = drawingShown().strokes;
  return i < s.size() ? &s[i] : nullptr;
}

std::size_t Studio::shownStrokeCount() { return drawingShown().strokes.size(); }

Result<> Studio::resize(double cssWidth, double cssHeight, double devicePixelRatio) {
  for (double v : {cssWidth, cssHeight, devicePixelRatio})
    if (!(std::isfinite(v) && v > 0)) return refuse("a canvas size and pixel ratio are numbers above 0");
  followCameraView();
  View v = editor_.view();
  v.widthCss = cssWidth;
  v.heightCss = cssHeight;
  v.devicePixelRatio = devicePixelRatio;
  editor_.setView(v);
  // The field stays framed the same way at any window size.
  if (framedCamera_ && cameraFitted_) applyCameraFit();
  touch();
  return {};
}

Result<> Studio::setView(double panX, double panY, double zoom, double rotationDegrees) {
  if (!std::isfinite(panX) || !std::isfinite(panY)) return refuse("the pan needs finite numbers");
  if (!(std::isfinite(zoom) && zoom > 0)) return refuse("the zoom is a number above 0");
  if (!std::isfinite(rotationDegrees)) return refuse("the rotation is a finite number of degrees");
  followCameraView();
  View v = editor_.view();
  v.panX = panX;
  v.panY = panY;
  v.zoom = zoom;
  v.rotation = rotationDegrees;
  editor_.setView(v);
  cameraFitted_ = false;  // panned or zoomed by hand: a resize no longer refits
  touch();
  return {};
}

void Studio::fitToDrawing() {
  followCameraView();
  if (cameraView()) return fitCameraFrame();  // in camera view, F frames the output
  editor_.fitToDrawing();
  touch();
}

Result<> Studio::setTool(std::string_view name) {
  Result<Tool> t = kToolNames.parse(name);
  if (!t) return t.refusal();
  editor_.setTool(t.value());
  touch();
  return {};
}

Result<> Studio::setEraser(std::string_view mode, double radiusCssPx) {
  Result<EraserMode> m = kEraserModeNames.parse(mode);
  if (!m) return m.refusal();
  if (auto r = checkRange(radiusCssPx, 0.5, 500, "the eraser's radius", " px"); !r) return r;
  editor_.setEraser(m.value(), radiusCssPx);
  touch();
  return {};
}

Result<> Studio::undo() {
  if (!editor_.undo()) return refuse("there is nothing to undo");
  note_.clear();  // what it said may be undone
  sync();
  touch();
  return {};
}

Result<> Studio::redo() {
  if (!editor_.redo()) return refuse("there is nothing to redo");
  note_.clear();
  sync();
  touch();
  return {};
}

Result<> Studio::selectAll() {
  if (!canDraw()) return refuse(kNoDrawingHere);
  editor_.selectAll();
  touch();
  return {};
}

void Studio::clearSelection() {
  editor_.select({});
  touch();
}

Result<> Studio::deleteSelection() {
  if (!canDraw()) return refuse(kNoDrawingHere);
  editor_.deleteSelection();
  touch();
  return {};
}

Result<> Studio::duplicateSelection() {
  if (!canDraw()) return refuse(kNoDrawingHere);
  editor_.duplicateSelection();
  touch();
  return {};
}

Result<> Studio::setSelectionColour(double r, double g, double b, double a, bool everyExtreme) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  const Rgba colour{float(r), float(g), float(b), float(a)};
  if (auto ok = checkColour(colour, "the colour"); !ok) return ok;
  editor_.setSelectionColor(colour, everyExtreme);
  touch();
  return {};
}

Result<> Studio::setSelectionFill(bool filled, double r, double g, double b, double a, bool everyExtreme) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  const Rgba colour{float(r), float(g), float(b), float(a)};
  if (filled)
    if (auto ok = checkColour(colour, "the fill colour"); !ok) return ok;
  editor_.setSelectionFill(filled ? std::optional<Rgba>(colour) : std::nullopt, everyExtreme);
  touch();
  return {};
}

Result<> Studio::scaleSelectionWidth(double factor) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  if (!(std::isfinite(factor) && factor > 0)) return refuse("the width's factor is a number above 0");
  editor_.scaleSelectionWidth(factor);
  touch();
  return {};
}

Result<> Studio::toggleClosed() {
  if (!canDraw()) return refuse(kNoDrawingHere);
  if (editor_.selection().empty()) return refuse("select the strokes to close or open first (V, then tap or lasso)");
  if (!editor_.toggleSelectionClosed()) return refuse("a dot cannot be closed: select a line");
  touch();
  return {};
}

Result<> Studio::transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  for (double v : {dx, dy, rotateDeg, scaleX, scaleY})
    if (!std::isfinite(v)) return refuse("a transform needs finite numbers");
  editor_.transformSelection(dx, dy, rotateDeg, scaleX, scaleY);
  touch();
  return {};
}

std::optional<StrokePathInfo> Studio::strokePath(std::size_t i) const {
  const std::vector<Stroke>& strokes = document().strokes;
  if (i >= strokes.size()) return std::nullopt;
  return pathInfoOf(strokes[i]);
}

std::string Studio::saveProject() const { return ink::saveProject(document()); }

Result<> Studio::openProject(std::string_view text) {
  Result<Document> r = ink::loadProject(text);
  if (!r) return refuse(r.error().empty() ? "the file could not be read" : r.error());
  editor_.replaceDocument(std::move(r).value());
  journal_.replaceAll();
  // The opened file may hold the ids of the drawing edited before: start on its sketch layer.
  editor_.setTarget(DrawingRef{});
  resetView();
  sync();
  // An animation without a sketch (the house, the head) opens on the camera's picture at frame
  // 0 instead of on an empty sheet.
  const Document& doc = document();
  if (!doc.scene.instances.empty() && doc.strokes.empty()) playhead_.setCameraView(true);
  touch();
  return {};
}

void Studio::newProject() {
  editor_.replaceDocument(Document{});
  journal_.replaceAll();
  editor_.setTarget(DrawingRef{});
  resetView();
  sync();
}

void Studio::resetView() {
  selected_.clear();
  approxView_.reset();
  approxObject_.clear();
  paintPrimitive_.clear();
  sliders_.clear();
  playhead_.reset();
  paper_.reset();
  orders_ = FrameEvaluator{};
  ordersReady_ = false;
  timelineInstance_.clear();
  poseInstance_.clear();
  poseContext_ = "-";
  rigModel_.clear();
  nearestModel_.clear();
  tiles_.reset();  // All extremes is the mode of one project's model
  touch();
}

void Studio::sync() {
  // Undo, New or Open can take away the tip the brush paints with: back to the round tip.
  std::string& tip = editor_.brush().style.brush.tipId;
  if (!tip.empty()) {
    bool known = false;
    for (const BrushTip& t : document().tips) known = known || t.id == tip;
    if (!known) tip.clear();
  }
  const DrawingRef& t = editor_.target();
  // Undo/redo of a drawing edit re-targets its drawing: follow it.
  if (!t.isSketch() && t.modelId != selected_) selected_ = t.modelId;
  const DocumentModel* m = model(selected_);
  if (!m) {
    selected_.clear();
    return;
  }
  sliders_.valuesOf(*m);
  if (!t.isSketch()) {
    if (auto e = m->extremeIndex(t.extremeId)) sliders_.moveTo(*m, m->extremes[*e].coords);
  }
  // The in-between shown is the one the tools draw on (evaluated again when the model changed).
  if (!playhead_.cameraView() && (t.isSketch() || editor_.onInbetween())) editExtremeAt(*m);
}

void Studio::noteMadeExtreme() {
  const std::string id = editor_.takeMadeExtreme();
  const DocumentModel* m = modelOfExtreme(document(), id);
  if (!m) return;
  const Extreme& e = m->extremes[*m->extremeIndex(id)];
  std::string at;
  for (std::size_t c = 0; c < m->channels.size() && c < e.coords.size(); ++c) {
    const Channel& ch = m->channels[c];
    const std::string name = ch.kind == ChannelKind::Yaw ? "Y" : ch.kind == ChannelKind::Pitch ? "X" : ch.name;
    char value[32];
    std::snprintf(value, sizeof value, "%g", e.coords[c]);
    at += (c ? ", " : "") + name + " " + value + (ch.kind == ChannelKind::Custom ? "" : "°");
  }
  note_ = "New extreme " + std::to_string(*m->extremeIndex(id) + 1) + " at " + at;
  ++noteCount_;
  selected_ = m->id;
  sync();
}

}  // namespace ink
