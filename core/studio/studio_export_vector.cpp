// The studio's vector export: the camera's frames as SVG and Lottie (core/export), evaluated
// by evaluators of the export's own so the paper's caches and drawing orders stay as they are.
#include <algorithm>
#include <cmath>

#include "core/export/number_text.hpp"
#include "core/export/svg_writer.hpp"
#include "core/studio/output_subject.hpp"
#include "core/studio/studio.hpp"

namespace ink {
namespace {

// What the export can show: the camera's picture of the scene, or the sketch as a still when
// there is no scene (core/studio/output_subject.hpp).
Result<> exportable(const Document& doc) {
  if (std::string_view why = nothingToOutput(doc); !why.empty()) return refuse(std::string(why));
  return {};
}

DrawingView exportedView(const Document& doc, const EvaluatedFrame* frame) {
  DrawingView v;
  v.strokes = frame ? StrokeRuns(frame->drawing) : StrokeRuns(doc.strokes);
  v.paper = doc.paper;
  v.tips = doc.tips;
  return v;
}

}  // namespace

Result<std::string> Studio::svgOfFrame(double frame) {
  const Document& doc = document();
  if (Result<> r = exportable(doc); !r) return r.refusal();
  const int last = std::max(0, doc.timeline.frameCount - 1);
  if (!std::isfinite(frame) || frame < 0 || frame > last) {
    std::string shown;
    appendNumber(shown, frame);
    return refuse("frame " + (std::isfinite(frame) ? shown : std::string("(not a number)")) +
                  " is outside the timeline (0 to " + std::to_string(last) + ")");
  }
  if (!svgReady_ || svgRevision_ != documentRevision()) {
    svgFrames_.setModels(doc.models);
    svgRevision_ = documentRevision();
    svgReady_ = true;
  }
  if (outputShowsSketch(doc)) return frameSvg(exportedView(doc, nullptr), doc.scene.camera.output);
  // Each frame afresh, as Studio::outputFrame draws it: a sequence matches the PNGs of it.
  svgFrames_.forgetOrders();
  const EvaluatedFrame& f = svgFrames_.evaluate(doc.scene, doc.timeline, frame);
  return frameSvg(exportedView(doc, &f), doc.scene.camera.output);
}

Result<> Studio::beginLottie() {
  const Document& doc = document();
  if (Result<> r = exportable(doc); !r) return r;
  if (Result<> r = lottie_.begin(doc.scene.camera.output, doc.paper, doc.timeline.fps, doc.timeline.frameCount); !r)
    return r;
  // A fresh evaluator: frame 0 starts from the drawn order, as when the project is opened there.
  lottieFrames_ = FrameEvaluator{};
  lottieFrames_.setModels(doc.models);
  lottieRevision_ = documentRevision();
  return {};
}

Result<int> Studio::addLottieFrames(int count) {
  if (!lottie_.begun()) return refuse("no Lottie export under way (begin one first)");
  if (lottieRevision_ != documentRevision()) {
    lottie_.cancel();
    return refuse("the project changed during the Lottie export: it was stopped, begin again");
  }
  if (count < 1) return refuse("add at least one frame");
  const Document& doc = document();
  for (int n = 0; n < count && lottie_.framesAdded() < lottie_.frameCount(); ++n) {
    if (outputShowsSketch(doc)) {
      if (Result<> r = lottie_.addFrame(exportedView(doc, nullptr)); !r) return r.refusal();
      continue;
    }
    lottieFrames_.forgetOrders();
    const EvaluatedFrame& f = lottieFrames_.evaluate(doc.scene, doc.timeline, lottie_.framesAdded());
    if (Result<> r = lottie_.addFrame(exportedView(doc, &f)); !r) return r.refusal();
  }
  return lottie_.framesAdded();
}

Result<std::string> Studio::finishLottie() {
  if (lottie_.begun() && lottieRevision_ != documentRevision()) {
    lottie_.cancel();
    return refuse("the project changed during the Lottie export: it was stopped, begin again");
  }
  return lottie_.finish();
}

void Studio::cancelLottie() { lottie_.cancel(); }

}  // namespace ink
