#pragma once
// The Pose tool: turns the bones of the posed instance (the pose context) in the camera view.
// A press near a bone's tail, then a drag: with an IK chain length of 1 the bone turns in the
// picture plane about its head so its tail follows the pointer; with 2 or more the chain
// ending at that bone reaches for the pointer. A press on a bone's body (near its segment, away
// from its tail) turns it out of the picture plane instead, as a trackball: horizontal motion
// about the screen's vertical axis, vertical about its horizontal one, kOutOfPlaneDegreesPerCss.
// The keys are shown live and committed as one undo step on release. A press on no bone, on a
// drawn point of the instance's group hierarchy (a model without bones), drags that chain of
// groups instead (group_pose_drag.hpp).
#include <optional>
#include <string>

#include "core/commands/pose_view.hpp"
#include "core/editor/group_pose_drag.hpp"
#include "core/editor/skeleton_state.hpp"
#include "core/editor/tool_state.hpp"

namespace ink {

/// How far a body drag turns a bone out of the picture plane, degrees per CSS px.
inline constexpr double kOutOfPlaneDegreesPerCss = 0.5;

class PoseTool : public ToolState {
 public:
  explicit PoseTool(SkeletonState& skeleton) : skel_(skeleton) {}
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  bool active() const override { return dragging_ || groups_.active(); }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  void preview(EditContext& ctx, Vec2 pointer);
  void takeBackPreview(EditContext& ctx);

  const std::vector<ScreenBone>* screenBones(const EditContext& ctx) const;

  SkeletonState& skel_;
  bool dragging_ = false;
  bool body_ = false;  // the press was on the bone's body: out of the picture plane
  std::string bone_;
  std::optional<PosedInstance> atStart_;
  Vec2 head_{0, 0}, tail_{0, 0}, pressed_{0, 0}, pointer_{0, 0};  // scene px at the press, and now
  std::optional<Edit> shown_;                     // the keys applied live
  mutable ScreenBonesCache bones_;
  GroupPoseDrag groups_;
};

}  // namespace ink
