#pragma once
// The Group tool: picks control points and transforms them. A drag on empty paper draws a
// lasso (or, in box mode, a box) and picks every control point of the visible curves inside
// it; a tap on empty paper clears the pick. With points picked, a drag on their frame moves,
// rotates or scales only those points about the pivot (live, one undoable edit per drag), or
// moves the pivot. Points outside the pick stay exactly where they are.
#include <optional>
#include <vector>

#include "core/doc/pending_edit.hpp"
#include "core/editor/point_transform.hpp"
#include "core/editor/tool_state.hpp"

namespace ink {

class GroupTool : public ToolState {
 public:
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  bool active() const override { return mode_ != Mode::Idle; }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  enum class Mode { Idle, Pressing, Picking, Dragging };
  void preview(EditContext& ctx, Vec2 to);
  void pick(EditContext& ctx);
  void finishDrag(EditContext& ctx);

  Mode mode_ = Mode::Idle;
  Vec2 downScene_{0, 0}, downCss_{0, 0};
  FrameHit hit_;
  std::optional<SelectionFrame> frameAtDown_;
  std::optional<Vec2> pivotAtDown_;
  std::vector<Vec2> lasso_;  // the lasso, or the screen box's four corners in the scene
  std::vector<PickedCurve> moving_;
  std::optional<PendingEdit> pending_;
  Affine current_;
};

/// The frame of handles around the target's pick, if anything is picked.
std::optional<SelectionFrame> pickFrame(const EditContext& ctx);

}  // namespace ink
