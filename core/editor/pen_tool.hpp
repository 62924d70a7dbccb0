#pragma once
// The pen: samples go into an OnlineFitter once each while the stroke is drawn; on pen-up the
// stroke is finished (closing, fill, a tap is a dot) and either becomes a new stroke or, by the
// oversketch rules (oversketch.hpp), corrects an existing one. One undoable edit either way.
// While drawing, the oversketch decision is taken again at the end of every batch that brought
// new samples (one call of findOversketch: 64 probes against the few strokes whose extents hold
// the pen-down point, not a search per sample), and its stroke is highlighted. Pen-up does what
// the last highlight said (samples of the pen-up batch itself, drawn after the last frame, do
// not change that decision); a stroke whose batches ended with fewer than two samples drawn
// (sent whole in one or two batches) was never shown and is decided by the rules at pen-up.
// Alt at pen-down (kFlagPlainStroke) or Brush::oversketch off: a plain new stroke.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/editor/oversketch.hpp"
#include "core/editor/tool_state.hpp"
#include "core/stroke/online_fitter.hpp"

namespace ink {

/// Distance (CSS px on screen) within which a stroke's end meeting its start closes it (or the
/// stroke's width at its ends, when wider; closing.hpp has the turning rule).
inline constexpr double kCloseDistanceCss = 6.0;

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
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;
  /// What pen-up would do now (none while plain or nothing matches).
  const std::optional<OversketchMatch>& preview() const { return preview_; }

 private:
  void add(const PointerEvent& e);
  void reset();
  std::optional<OversketchMatch> match(const EditContext& ctx);

  std::unique_ptr<OnlineFitter> fitter_;
  Device device_ = Device::Pen;
  PressureCurve pressure_;
  double startTime_ = 0, lastTime_ = 0;
  bool refused_ = false;            // absurd coordinates: the stroke is dropped at pen-up
  std::vector<Sample> raw_;         // as the pen reported them (scene px, ms from start)
  std::vector<Sample> predicted_;   // provisional tail, this batch only
  Stroke live_;
  bool plain_ = false;              // no oversketch for this stroke
  std::size_t previewedAt_ = 0;     // raw_.size() when preview_ was last decided
  std::optional<OversketchMatch> preview_;
  std::optional<OversketchSearch> search_;  // the strokes this one could oversketch
  std::uint64_t searchRevision_ = 0;        // the document's revision and zoom search_ was made at
  double searchZoom_ = 0;
};

/// The stroke a finished fitter makes: raw samples and settings kept, closing detected (ends
/// within the larger of `closeDistance` scene px and the ends' width, closing.hpp), fill.
Stroke finishedStroke(OnlineFitter& fitter, std::vector<Sample> raw, const Brush& brush,
                      Device device, double closeDistance);

/// S refitted from new raw samples with its own settings; id, style and device kept. Closed as
/// S was when `keepClosed` (a correction), else closing is detected as for a new stroke.
Stroke refitted(const Stroke& s, std::vector<Sample> samples, double closeDistance, bool keepClosed);

/// A closed stroke gets the brush's fill (or its colour) when the brush fills closed strokes.
void fillIfBrushFills(Stroke& s, const Brush& brush);

}  // namespace ink
