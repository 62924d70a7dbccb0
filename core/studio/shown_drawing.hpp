#pragma once
// The drawing on the paper, as a view for rendering (core/render/drawing_view.hpp), made only
// when what is shown changed: the sketch layer and the extreme being edited are shown where they
// are in the document (no copy); an in-between is evaluated from the selected model's
// in-between cache; the camera's picture is the animation frame (frame evaluator) over its onion
// skins (neighbouring frames, tinted).
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/frame/frame_evaluator.hpp"
#include "core/doc/document.hpp"
#include "core/doc/history.hpp"
#include "core/face/expression_cache.hpp"
#include "core/render/drawing_view.hpp"
#include "core/studio/approx_extreme_view.hpp"
#include "core/studio/playhead.hpp"
#include "core/studio/shown.hpp"

namespace ink {

/// Curves hidden in the extreme being edited are drawn this faint, so they can be found.
inline constexpr float kHiddenCurveOpacity = 0.15f;

/// Everything the drawing on the paper depends on.
struct ShownState {
  Shown shown = Shown::Sketch;
  std::uint64_t documentRevision = 0;
  const Model* model = nullptr;             // Extreme, Inbetween: the selected model
  std::span<const Stroke> extremeCurves;    // Extreme: the extreme's curves, hidden ones too
  DrawingRef drawing;                       // Sketch, Extreme: the drawing shown
  const History* history = nullptr;         // says how that drawing changed between revisions
  std::vector<double> sliders;              // Inbetween: the model's slider values
  double frame = 0;                         // Camera
  OnionSettings onion;                      // Camera
  /// Extreme (or in-between) of a model with 3D objects: its paint and silhouette guides (chapter 5).
  const ApproxExtremeView* approx = nullptr;
};

class ShownDrawing {
 public:
  /// The view of what `state` shows, evaluated again only when it changed.
  const DrawingView& update(const Document& doc, const ShownState& state);
  /// The next update evaluates its camera frame afresh, without the drawing orders of earlier
  /// frames (an output frame is a function of the project and the frame number alone).
  void forgetOrders() {
    evaluator_.forgetOrders();
    haveKey_ = false;
  }
  /// The view of the last update.
  const DrawingView& view() const { return view_; }
  /// Time spent evaluating since the last call (ms; 0 when nothing changed).
  double takeEvaluateMs() { return std::exchange(evaluateMs_, 0.0); }

  /// The animation frame the view shows (camera view), or null when it shows something else.
  const EvaluatedFrame* cameraFrame() const { return key_.shown == Shown::Camera && haveKey_ ? camera_ : nullptr; }
  /// Forgets everything (New, Open): caches, drawing orders kept for the hysteresis, the view.
  void reset();

 private:
  struct Key {
    Shown shown = Shown::Sketch;
    std::uint64_t documentRevision = 0;
    std::string modelId;
    DrawingRef drawing;
    const Stroke* extremeCurves = nullptr;
    std::size_t extremeCount = 0;
    std::vector<double> sliders;
    double frame = 0;
    OnionSettings onion;
    std::uint64_t approxRevision = 0;
    bool operator==(const Key&) const = default;
  };
  void showInbetween(const Model& m, const std::vector<double>& sliders, std::uint64_t documentRevision);
  void showCameraFrame(const Document& doc, std::uint64_t documentRevision, double frame, const OnionSettings& onion);

  DrawingView view_;
  DrawingChanges changes_;  // how the sketch layer or the extreme shown came from its earlier views
  Key key_;
  bool haveKey_ = false;
  std::uint64_t revision_ = 0;
  double evaluateMs_ = 0;

  ExpressionCache inbetweens_;
  std::string inbetweenModel_;
  std::uint64_t inbetweenRevision_ = 0;
  bool haveInbetweens_ = false;
  std::vector<Stroke> inbetween_;

  FrameEvaluator evaluator_;
  std::uint64_t evaluatorRevision_ = 0;
  bool evaluatorReady_ = false;
  const EvaluatedFrame* camera_ = nullptr;  // the evaluator's frame on show
  std::vector<Stroke> onionSkins_;  // the onion frames, tinted, back to front
  std::vector<Stroke> composed_;    // an extreme's curves with its paint and guides (chapter 5)
  bool wasComposed_ = false;
};

}  // namespace ink
