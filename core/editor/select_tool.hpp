#pragma once
// Selecting and transforming strokes. A tap selects the topmost stroke under the pointer (or
// clears the selection on empty paper); a drag on empty paper draws a lasso that selects the
// strokes mostly inside it; a drag on the selection frame moves, scales or rotates the
// selection about the pivot (live, one undoable edit per drag), or moves the pivot. A drag
// starting on an unselected stroke selects it and moves it.
#include <optional>
#include <vector>

#include "core/doc/pending_edit.hpp"
#include "core/editor/selection_frame.hpp"
#include "core/editor/tool_state.hpp"

namespace ink {

/// Pointer travel (CSS px) below which a press is a tap.
inline constexpr double kTapTravelCss = 3.0;
/// Extra reach (CSS px) beyond half a stroke's width for tap selection.
inline constexpr double kTapSlackCss = 4.0;
/// Share of a stroke's sampled curve that must lie inside a lasso to select it.
inline constexpr double kLassoShare = 0.5;

class SelectTool : public ToolState {
 public:
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  bool active() const override { return mode_ != Mode::Idle; }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  enum class Mode { Idle, Pressing, Lasso, Dragging };
  void preview(EditContext& ctx, Vec2 to);
  void tap(EditContext& ctx);

  Mode mode_ = Mode::Idle;
  Vec2 downScene_{0, 0}, downCss_{0, 0};
  FrameHit hit_;
  std::optional<SelectionFrame> frameAtDown_;
  std::vector<Vec2> lasso_;
  std::optional<PendingEdit> pending_;
  Affine current_;
};

}  // namespace ink
