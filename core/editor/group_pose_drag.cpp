#include "core/editor/group_pose_drag.hpp"

#include <algorithm>

namespace ink {

namespace {
constexpr Rgba kAnchorRing{0.95f, 0.55f, 0.1f, 1.0f};
constexpr Rgba kGrabbed{1.0f, 0.55f, 0.0f, 1.0f};
constexpr Rgba kTarget{0.9f, 0.1f, 0.5f, 1.0f};
}  // namespace

bool GroupPoseDrag::down(EditContext& ctx, const SkeletonState& skel, Vec2 scene) {
  cancel(ctx);
  const DocumentModel* m = modelOfInstance(ctx.doc, skel.poseInstance);
  if (!m || m->groups.empty() || !m->skeleton.empty()) return false;  // bones pose a rigged model
  Result<GroupPoseView> v = groupPoseViewAt(ctx.doc, skel.poseInstance, skel.poseFrame);
  if (!v) {
    ctx.toolMessage = v.error();
    return false;
  }
  std::optional<GroupGrab> g = grabGroupPoint(v.value(), scene, ctx.cssToScene(kGroupPointReachCss));
  if (!g) {
    ctx.toolMessage = "press on a point of a group to turn its chain";
    return false;
  }
  ctx.toolMessage.clear();
  view_ = std::move(v.value());
  grab_ = g;
  pointer_ = scene;
  return true;
}

void GroupPoseDrag::takeBackPreview(EditContext& ctx) {
  if (!shown_) return;
  revertEdit(ctx.doc, *shown_);
  shown_.reset();
  ctx.history.noteChange();
}

void GroupPoseDrag::move(EditContext& ctx, const SkeletonState& skel, Vec2 scene) {
  if (!grab_) return;
  pointer_ = scene;
  Result<GroupAngles> angles = reachGroupsTo(*view_, *grab_, skel.groupChainLength, scene);
  if (!angles) {
    ctx.toolMessage = angles.error();
    return;
  }
  takeBackPreview(ctx);
  EditPlan plan = planGroupKeys(ctx.doc, skel.poseInstance, angles.value(), skel.poseFrame, "Reach with groups");
  if (!plan) {
    ctx.toolMessage = plan.error();
    return;
  }
  applyEdit(ctx.doc, plan.value().edit);
  shown_ = std::move(plan.value().edit);
  ctx.history.noteChange();
  // The next move starts from here, so the chain follows the pen without jumping.
  for (const auto& turned : angles.value()) {
    auto a = std::find_if(view_->angles.begin(), view_->angles.end(),
                          [&](const auto& e) { return e.first == turned.first; });
    if (a == view_->angles.end()) view_->angles.push_back(turned);
    else a->second = turned.second;
  }
}

void GroupPoseDrag::up(EditContext& ctx, const SkeletonState& skel, Vec2 scene, bool positionOk) {
  if (!grab_) return;
  if (positionOk && glm::distance(scene, pointer_) > 0) move(ctx, skel, scene);
  // The keys are already in the document: one undo step for the whole drag.
  if (shown_) ctx.history.record(std::move(*shown_));
  shown_.reset();
  grab_.reset();
  view_.reset();
}

void GroupPoseDrag::cancel(EditContext& ctx) {
  takeBackPreview(ctx);
  grab_.reset();
  view_.reset();
}

const GroupPoseView* GroupPoseDrag::viewOf(const EditContext& ctx, const SkeletonState& skel) const {
  const std::uint64_t revision = ctx.history.revision();
  if (revision != shownRevision_ || skel.poseInstance != shownInstance_ || skel.poseFrame != shownFrame_) {
    shownRevision_ = revision, shownInstance_ = skel.poseInstance, shownFrame_ = skel.poseFrame;
    shownView_.reset();
    const DocumentModel* m = modelOfInstance(ctx.doc, skel.poseInstance);
    if (m && !m->groups.empty())
      if (Result<GroupPoseView> v = groupPoseViewAt(ctx.doc, skel.poseInstance, skel.poseFrame)) shownView_ = std::move(v.value());
  }
  return shownView_ ? &*shownView_ : nullptr;
}

void GroupPoseDrag::drawOverlay(const EditContext& ctx, const SkeletonState& skel, Overlay& out) const {
  if (const GroupPoseView* v = viewOf(ctx, skel))
    for (Vec2 a : shownAnchors(*v)) out.handles.push_back({a, 9.0f, HandleShape::Circle, kAnchorRing});
  if (!grab_) return;
  out.handles.push_back({pointer_, 10.0f, HandleShape::Diamond, kGrabbed});
  out.handles.push_back({pointer_, 16.0f, HandleShape::Circle, kTarget});
}

}  // namespace ink
