#pragma once
// The Pose tool: turns the bones of the posed instance (the pose context) in the camera view.
// A press near a bone's tail, then a drag: with an IK chain length of 1 the bone turns in the
// picture plane about its head so its tail follows the pointer; with 2 or more the chain
// ending at that bone reaches for the pointer. The keys are shown live and committed as one
// undo step on release.
#include <optional>
#include <string>

#include "core/edit/pose_view.hpp"
#include "core/edit/skeleton_state.hpp"
#include "core/edit/tool_state.hpp"

namespace ink {

class PoseTool : public ToolState {
 public:
  explicit PoseTool(SkeletonState& skeleton) : skel_(skeleton) {}
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  bool active() const override { return dragging_; }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  void preview(EditContext& ctx, Vec2 pointer);
  void takeBackPreview(EditContext& ctx);

  SkeletonState& skel_;
  bool dragging_ = false;
  std::string bone_;
  std::optional<PosedInstance> atStart_;
  Vec2 head_{0, 0}, tail_{0, 0}, pointer_{0, 0};  // scene px at the press, and now
  std::optional<Edit> shown_;                     // the keys applied live
};

}  // namespace ink
