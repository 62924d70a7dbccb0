#pragma once
// The Pose tool on a model's group hierarchy (level 3), in the camera view: a press on a drawn
// control point of a group grabs it; dragging turns the chain of groups carrying it (the
// group and its ancestors, or the chain length chosen) so that the point follows the pointer,
// within the groups' joint limits (inverse kinematics, core/group/group_reach.hpp). The
// angles are keyed at the pose frame, shown live, and recorded as one undo step on release.
#include <optional>
#include <string>

#include "core/commands/group_pose.hpp"
#include "core/commands/pose_edits.hpp"
#include "core/editor/skeleton_state.hpp"
#include "core/render/overlay.hpp"

namespace ink {

/// A press this close to a group's drawn control point grabs it, CSS px.
inline constexpr double kGroupPointReachCss = 12.0;

class GroupPoseDrag {
 public:
  /// True when the press grabbed a point of the pose instance's hierarchy (the drag begins).
  bool down(EditContext& ctx, const SkeletonState& skel, Vec2 scene);
  void move(EditContext& ctx, const SkeletonState& skel, Vec2 scene);
  void up(EditContext& ctx, const SkeletonState& skel, Vec2 scene, bool positionOk);
  void cancel(EditContext& ctx);
  bool active() const { return grab_.has_value(); }
  /// The anchors of the instance's groups (rings), and while dragging the grabbed point and its target.
  void drawOverlay(const EditContext& ctx, const SkeletonState& skel, Overlay& out) const;

 private:
  void takeBackPreview(EditContext& ctx);
  const GroupPoseView* viewOf(const EditContext& ctx, const SkeletonState& skel) const;

  std::optional<GroupPoseView> view_;  // at the press, its angles following the drag
  std::optional<GroupGrab> grab_;
  Vec2 pointer_{0, 0};
  std::optional<Edit> shown_;  // the keys applied live
  // The hierarchy drawn while no drag runs, kept while the document revision, instance and frame stay.
  mutable std::optional<GroupPoseView> shownView_;
  mutable std::uint64_t shownRevision_ = ~std::uint64_t(0);
  mutable std::string shownInstance_;
  mutable double shownFrame_ = -1;
};

}  // namespace ink
