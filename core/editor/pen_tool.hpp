#pragma once
// The pen: samples go into an OnlineFitter once each while the stroke is drawn; on pen-up the
// stroke is finished (closing, fill, a tap is a dot) and either becomes a new stroke or, by the
// oversketch rules (oversketch.hpp), corrects an existing one. One undoable edit either way.
#include <memory>
#include <optional>
#include <vector>

#include "core/editor/tool_state.hpp"
#include "core/stroke/online_fitter.hpp"

namespace ink {

/// Distance (CSS px) within which a stroke's end meeting its start closes it.
inline constexpr double kCloseDistanceCss = 8.0;
/// Near distance of oversketch in CSS px (see oversketch.hpp).
inline constexpr double kOversketchNearCss = 10.0;

class PenTool : public ToolState {
 public:
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  void predicted(EditContext& ctx, const PointerEvent& e) override;
  void beginBatch(EditContext& ctx) override;
  void endBatch(EditContext& ctx) override;
  bool active() const override { return fitter_ != nullptr; }
  const Stroke* liveStroke() const override { return fitter_ ? &live_ : nullptr; }

 private:
  void add(const PointerEvent& e);
  void reset();

  std::unique_ptr<OnlineFitter> fitter_;
  Device device_ = Device::Pen;
  PressureCurve pressure_;
  double startTime_ = 0, lastTime_ = 0;
  bool refused_ = false;            // absurd coordinates: the stroke is dropped at pen-up
  std::vector<Sample> raw_;         // as the pen reported them (scene px, ms from start)
  std::vector<Sample> predicted_;   // provisional tail, this batch only
  Stroke live_;
};

/// The stroke a finished fitter makes: raw samples and settings kept, closing detected, fill.
Stroke finishedStroke(OnlineFitter& fitter, std::vector<Sample> raw, const Brush& brush,
                      Device device, double closeDistance);

/// S refitted from new raw samples with its own settings; id, style and device kept.
Stroke refitted(const Stroke& s, std::vector<Sample> samples, double closeDistance);

}  // namespace ink
