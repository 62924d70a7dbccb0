// The camera's output: its size and background, camera view framed on it, and frames rendered
// at its size (what exporters and the command-line render draw).
#include <algorithm>
#include <cmath>

#include "core/studio/output_framing.hpp"
#include "core/studio/output_subject.hpp"
#include "core/studio/studio.hpp"

namespace ink {

Result<> Studio::setOutput(double width, double height, std::string_view background, bool safeArea) {
  for (double side : {width, height})
    if (!(std::isfinite(side) && side == std::floor(side) && side >= kMinOutputSide && side <= kMaxOutputSide))
      return refuse("the output's width and height are whole px from " + std::to_string(kMinOutputSide) + " to " +
                    std::to_string(kMaxOutputSide));
  OutputBackground bg;
  if (background == toName(OutputBackground::Paper)) bg = OutputBackground::Paper;
  else if (background == toName(OutputBackground::Transparent)) bg = OutputBackground::Transparent;
  else return refuse("the background is \"paper\" or \"transparent\"");
  Camera c = document().scene.camera;
  const CameraOutput before = c.output;
  c.output = {int(width), int(height), bg, safeArea};
  if (c.output == before) return {};
  Result<> r = done(editor_.setCamera(c));
  if (r && cameraFitted_) applyCameraFit();  // a new aspect: the field is fitted anew
  return r;
}

void Studio::fitCameraFrame() {
  if (!cameraView()) return;
  applyCameraFit();
  touch();
}

void Studio::applyCameraFit() {
  editor_.setView(fieldFittedView(output(), editor_.view()));
  cameraFitted_ = true;
}

void Studio::followCameraView() {
  const bool on = playhead_.cameraView();
  if (on == framedCamera_) return;
  framedCamera_ = on;
  if (on) {
    paperView_ = editor_.view();
    applyCameraFit();
    return;
  }
  cameraFitted_ = false;
  View v = paperView_;
  const View& now = editor_.view();
  v.widthCss = now.widthCss;
  v.heightCss = now.heightCss;
  v.devicePixelRatio = now.devicePixelRatio;
  editor_.setView(v);
}

const Overlay& Studio::overlayShown() {
  static const Overlay kNoOverlay;
  if (canDraw()) {
    std::optional<ApproxGizmo> g = approxMode_ == "transform" ? gizmo() : std::nullopt;
    if (!g) return editor_.overlay();
    guides_ = editor_.overlay();
    if (gizmoDrag_ && gizmoDrag_->part == GizmoPart::Move) g->centre += gizmoDrag_->to - gizmoDrag_->from;
    g->draw(guides_, 1 / std::max(editor_.view().zoom, 1e-9), gizmoDrag_ ? gizmoDrag_->part : GizmoPart::None);
    return guides_;
  }
  if (!cameraView()) return kNoOverlay;
  guides_.clear();
  addFieldGuides(output(), editor_.view(), guides_);
  addMotionCharts(guides_);
  if (posing() || drawingPath()) {
    const Overlay& bones = editor_.overlay();
    guides_.shades.insert(guides_.shades.end(), bones.shades.begin(), bones.shades.end());
    guides_.lines.insert(guides_.lines.end(), bones.lines.begin(), bones.lines.end());
    guides_.handles.insert(guides_.handles.end(), bones.handles.begin(), bones.handles.end());
  }
  return guides_;
}

Result<const RenderFrame*> Studio::outputFrame(double frame) {
  const Document& doc = document();
  if (std::string_view why = nothingToOutput(doc); !why.empty()) return refuse(std::string(why));
  if (!std::isfinite(frame) || frame < 0 || frame > std::max(0, doc.timeline.frameCount - 1))
    return refuse("frame " + (std::isfinite(frame) ? std::to_string(int(std::floor(frame))) : std::string("?")) +
                  " is not on the timeline (0 to " + std::to_string(std::max(0, doc.timeline.frameCount - 1)) + ")");
  ShownState state;
  state.shown = Shown::Camera;
  state.documentRevision = documentRevision();
  state.frame = frame;
  state.onion = OnionSettings{};
  state.onion.before = state.onion.after = 0;
  DrawingView drawing;
  if (outputShowsSketch(doc)) {
    // The sketch as a still: a new view each call (the builder looks again only then).
    drawing.strokes = StrokeRuns(doc.strokes);
    drawing.paper = doc.paper;
    drawing.tips = doc.tips;
    drawing.revision = ++outputSketchViews_;
    drawing.tipsRevision = documentRevision();
  } else {
    outputPaper_.forgetOrders();
    drawing = outputPaper_.update(doc, state);
  }
  if (output().background == OutputBackground::Transparent) drawing.paper.a = 0;
  static const Overlay kNoGuides;
  return &outputFrames_.build(drawing, nullptr, kNoGuides, outputView(output()));
}

}  // namespace ink
