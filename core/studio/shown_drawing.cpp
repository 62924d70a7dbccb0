#include "core/studio/shown_drawing.hpp"

#include <cmath>
#include <iterator>

#include "core/anim/onion_skin.hpp"
#include "core/studio/stopwatch.hpp"

namespace ink {
const DrawingView& ShownDrawing::update(const Document& doc, const ShownState& state) {
  Key key;
  key.shown = state.shown;
  key.documentRevision = state.documentRevision;
  if (state.model) key.modelId = state.model->id;
  if (state.shown == Shown::Extreme) {
    key.extremeCurves = state.extremeCurves.data();
    key.extremeCount = state.extremeCurves.size();
  }
  if (state.approx) key.approxRevision = state.approx->revision();
  // The extreme's (or the in-between's) paint and guides go between and over its curves: a
  // drawing of its own.
  const bool composed = (state.shown == Shown::Extreme || state.shown == Shown::Inbetween) && state.approx &&
                        (!state.approx->paint().empty() || !state.approx->guides().empty());
  const bool inDocument = state.shown == Shown::Sketch || state.shown == Shown::Extreme;
  if (inDocument) key.drawing = state.drawing;
  if (state.shown == Shown::Inbetween) key.sliders = state.sliders;
  if (state.shown == Shown::Camera) {
    key.frame = state.frame;
    key.onion = state.onion;
  }
  // The paper colour and the tips are part of the document: its revision covers them.
  if (haveKey_ && key == key_) return view_;
  const double start = nowMs();
  // The same drawing of the document, some revisions on: the history may say how its strokes
  // changed, so the render caches follow those strokes alone.
  std::optional<std::vector<DrawingStep>> steps;
  if (haveKey_ && inDocument && state.history && key_.shown == key.shown && key_.drawing == key.drawing)
    steps = state.history->drawingSteps(key.drawing, key_.documentRevision, key.documentRevision);
  key_ = std::move(key);
  haveKey_ = true;
  view_ = DrawingView{};
  view_.paper = doc.paper;
  view_.tips = doc.tips;
  view_.revision = ++revision_;
  view_.tipsRevision = state.documentRevision;
  if (steps && !composed && !wasComposed_) changes_.add(view_.revision, *steps);
  else changes_.reset(view_.revision);
  view_.changes = &changes_;
  switch (state.shown) {
    case Shown::Sketch:
      view_.strokes = StrokeRuns(doc.strokes);
      break;
    case Shown::Extreme:
      if (composed) {
        state.approx->compose(state.extremeCurves, composed_);
        view_.strokes = StrokeRuns(composed_);
      } else {
        view_.strokes = StrokeRuns(state.extremeCurves);
      }
      view_.hiddenOpacity = kHiddenCurveOpacity;
      break;
    case Shown::Inbetween:
      if (state.model) showInbetween(*state.model, state.sliders, state.documentRevision);
      if (state.model && composed) {
        state.approx->compose(inbetween_, composed_);
        view_.strokes = StrokeRuns(composed_);
      }
      break;
    case Shown::Camera:
      showCameraFrame(doc, state.documentRevision, state.frame, state.onion);
      break;
  }
  wasComposed_ = composed;
  evaluateMs_ += nowMs() - start;
  return view_;
}

void ShownDrawing::showInbetween(const Model& m, const std::vector<double>& sliders, std::uint64_t documentRevision) {
  if (!haveInbetweens_ || inbetweenModel_ != m.id || inbetweenRevision_ != documentRevision) {
    inbetweens_.build(m);
    inbetweenModel_ = m.id;
    inbetweenRevision_ = documentRevision;
    haveInbetweens_ = true;
  }
  inbetweens_.evaluate(sliders, inbetween_);
  view_.strokes = StrokeRuns(inbetween_);
}

void ShownDrawing::showCameraFrame(const Document& doc, std::uint64_t documentRevision, double frame,
                                   const OnionSettings& onion) {
  // One cache build per edit, not one per frame or onion frame.
  if (!evaluatorReady_ || evaluatorRevision_ != documentRevision) {
    evaluator_.setModels(doc.models);
    evaluatorRevision_ = documentRevision;
    evaluatorReady_ = true;
  }
  FrameEvaluator& evaluator = evaluator_;
  onionSkins_.clear();
  const double last = std::max(0, doc.timeline.frameCount - 1);
  OnionSkin skin;
  skin.opacity = float(onion.opacity);
  for (double f : onionFrames(frame, onion.before, onion.after)) {
    if (f > last) continue;
    const bool before = f < frame;
    const int distance = int(std::lround(std::abs(f - frame)));
    // Aside: an onion frame must not become the previous frame of the one on show.
    std::vector<Stroke> d = evaluator.evaluateAside(doc.scene, doc.timeline, f).drawing;
    tintDrawing(d, before ? skin.beforeTint : skin.afterTint, skin.tintAmount,
                onionOpacity(skin, distance, before ? onion.before : onion.after));
    onionSkins_.insert(onionSkins_.end(), std::make_move_iterator(d.begin()), std::make_move_iterator(d.end()));
  }
  const EvaluatedFrame& now = evaluator.evaluate(doc.scene, doc.timeline, frame);
  camera_ = &now;
  view_.strokes.add(onionSkins_);
  view_.strokes.add(now.drawing);
}

void ShownDrawing::reset() {
  haveKey_ = false;
  haveInbetweens_ = false;
  // A fresh evaluator: another project's instance i1 must not inherit this one's drawing order.
  evaluator_ = FrameEvaluator{};
  evaluatorReady_ = false;
  camera_ = nullptr;
  inbetween_.clear();
  onionSkins_.clear();
  view_ = DrawingView{};
}

}  // namespace ink
