#pragma once
// The Deform tool: two sketched strokes bend the picked points (or the whole drawing when
// nothing is picked) through a Sederberg-Parry lattice laid over their box. The first stroke
// is the source (the object as it is; shown dashed), the second the deformation (how it
// should become): while it is drawn the result is shown live, and on pen-up it is committed
// as one undoable edit and the source is forgotten. Strokes the deformation cannot use
// (shorter than kMinDeformStrokeCss, or lengths more than kMaxDeformLengthRatio apart) change
// nothing and say why in EditContext::toolMessage; a refused deformation stroke keeps the
// source, so the deformation can be drawn again.
#include <optional>
#include <string>
#include <vector>

#include "core/deform/ffd.hpp"
#include "core/deform/two_stroke.hpp"
#include "core/doc/pending_edit.hpp"
#include "core/editor/point_transform.hpp"
#include "core/editor/tool_state.hpp"

namespace ink {

/// Strokes shorter than this (CSS px) are taps, not source or deformation strokes.
inline constexpr double kMinDeformStrokeCss = 3.0;
/// The longer of the two strokes may be at most this many times the shorter one (the rule of
/// deformGrid, checked first so a preview shows nothing until the stroke is long enough).
inline constexpr double kMaxDeformLengthRatio = kMaxStrokeLengthRatio;

class DeformTool : public ToolState {
 public:
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  void endBatch(EditContext& ctx) override;
  bool active() const override { return drawing_; }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

  /// True when a source stroke is waiting for its deformation stroke on the target.
  bool sourceReady(const EditContext& ctx) const;
  void clearSource() { source_.clear(); }

 private:
  /// Shows the deformation the stroke so far makes; the reason it makes none, if it can't.
  std::string preview(EditContext& ctx, bool final = false);
  void revertPreview(EditContext& ctx);
  void reset();

  bool drawing_ = false, deforming_ = false, dirty_ = false;
  std::vector<Vec2> source_, stroke_;
  DrawingRef sourceTarget_;
  std::vector<PickedCurve> moving_;
  std::optional<FfdGrid> rest_, shown_;  // the lattice at rest and as last shown
  std::optional<PendingEdit> pending_;
};

/// The lattice the Deform tool lays over the target's pick (or whole drawing), at rest.
std::optional<FfdGrid> deformLattice(const EditContext& ctx);

}  // namespace ink
