#pragma once
// The Path tool: draws the arc of motion of one instance (the path context) in the camera view.
// The pen's picture points are taken onto the plane of the instance's depth at the shown frame
// (as the camera sees it there) and fitted as any stroke; pen-up commits the path as one undo
// step. A stroke drawn along part of the instance's path corrects that part, and one drawn on
// from an end extends it, by the oversketch rules (core/editor/oversketch.hpp; Alt at pen-down
// or the Oversketch toggle off: a new path); any other stroke is a new path replacing the old.
// An instance with no position keys is keyed at the path's start on the first frame and at its
// end on the last, in the same step, so a drawn path plays at once.
#include <string>
#include <vector>

#include "core/editor/tool_state.hpp"

namespace ink {

/// The instance whose path the tool draws, and the frame the camera view shows.
struct PathContext {
  std::string instance;  // "" = none
  double frame = 0;
};

class MotionPathTool : public ToolState {
 public:
  explicit MotionPathTool(PathContext& context) : path_(context) {}
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  bool active() const override { return drawing_; }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  void commit(EditContext& ctx);
  PathContext& path_;
  bool drawing_ = false;
  bool plain_ = false;          // Alt at pen-down: a new path, no oversketch
  std::vector<Vec2> picture_;   // the pen's points as drawn, picture px
};

}  // namespace ink
