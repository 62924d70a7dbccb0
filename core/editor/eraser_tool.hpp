#pragma once
// The eraser: whole-stroke mode deletes every stroke the eraser's path touches (within its
// radius + half the stroke's width); partial mode cuts out the parts of strokes within the
// radius, splitting them into pieces. The document shows the result while erasing; the whole
// gesture is one undoable edit. The overlay shows the eraser circle at the pointer.
#include <optional>

#include "core/doc/pending_edit.hpp"
#include "core/editor/tool_state.hpp"

namespace ink {

class EraserTool : public ToolState {
 public:
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  void hover(EditContext& ctx, const PointerEvent& e) override;
  bool active() const override { return pending_.has_value(); }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  void sweep(EditContext& ctx, Vec2 from, Vec2 to);

  std::optional<PendingEdit> pending_;
  std::optional<Vec2> cursor_;  // scene px, where the circle is drawn
};

}  // namespace ink
