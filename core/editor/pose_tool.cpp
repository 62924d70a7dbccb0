#include "core/editor/pose_tool.hpp"

#include <cmath>
#include <limits>

#include <glm/trigonometric.hpp>

#include "core/commands/pose_edits.hpp"
#include "core/editor/skeleton_overlay.hpp"
#include "core/editor/stroke_geometry.hpp"

namespace ink {

namespace {
constexpr const char* kNeedsInstance = "Posing needs an instance: choose the instance to pose";
constexpr const char* kCannotReach = "The bone cannot be turned there from this view";
}  // namespace

void PoseTool::down(EditContext& ctx, const PointerEvent& e) {
  dragging_ = false;
  atStart_ = posedInstanceAt(ctx.doc, skel_.poseInstance, skel_.poseFrame);
  if (!atStart_) {
    ctx.toolMessage = kNeedsInstance;
    return;
  }
  ctx.toolMessage.clear();
  const std::vector<ScreenBone>* bones = screenBones(ctx);
  if (!bones) return;
  if (bones->empty()) {
    groups_.down(ctx, skel_, e.scene);
    return;
  }
  auto grab = [&](const ScreenBone& b) { bone_ = b.boneId, head_ = b.head, tail_ = b.tail; };
  double nearest = std::numeric_limits<double>::infinity();
  const double reach = ctx.cssToScene(kJointReachCss);
  for (const ScreenBone& b : *bones) {
    const double d = glm::distance(e.scene, b.tail);
    if (b.inFront && d <= reach && d < nearest) nearest = d, grab(b);
  }
  body_ = nearest > reach;
  if (body_) {
    // Not on a tail: on a bone's body, away from its tail handle?
    const double near = ctx.cssToScene(kBoneReachCss);
    for (const ScreenBone& b : *bones) {
      const double d = distanceToSegment(e.scene, b.head, b.tail);
      if (b.inFront && d <= near && d < nearest && glm::distance(e.scene, b.tail) > reach) nearest = d, grab(b);
    }
    if (nearest > near) {
      groups_.down(ctx, skel_, e.scene);  // not on a bone: perhaps on a group's point
      return;
    }
  }
  skel_.selectedBone = bone_;
  pressed_ = pointer_ = e.scene;
  dragging_ = true;
}

const std::vector<ScreenBone>* PoseTool::screenBones(const EditContext& ctx) const {
  return bones_.bonesOf(ctx.doc, ctx.history.revision(), skel_.poseInstance, skel_.poseFrame);
}

void PoseTool::takeBackPreview(EditContext& ctx) {
  if (!shown_) return;
  revertEdit(ctx.doc, *shown_);
  shown_.reset();
  ctx.history.noteChange();
}

void PoseTool::preview(EditContext& ctx, Vec2 pointer) {
  pointer_ = pointer;
  std::optional<std::vector<BonePose>> pose;
  if (body_) {
    const Vec2 moved = (pointer - pressed_) / ctx.cssToScene(1.0);  // CSS px
    if (auto p = turnOutOfPicture(*atStart_, bone_, moved.x * kOutOfPlaneDegreesPerCss, moved.y * kOutOfPlaneDegreesPerCss))
      pose = std::vector<BonePose>{*p};
  } else if (skel_.ikChainLength <= 1) {
    const Vec2 was = tail_ - head_, now = pointer - head_;
    if (glm::length(now) < 1e-9 || glm::length(was) < 1e-9) return;
    const double turn = glm::degrees(std::atan2(cross(was, now), glm::dot(was, now)));
    if (auto p = turnInPicture(*atStart_, bone_, turn)) pose = std::vector<BonePose>{*p};
  } else {
    pose = reachPose(*atStart_, bone_, skel_.ikChainLength, pointer);
  }
  if (!pose) {
    ctx.toolMessage = kCannotReach;
    return;
  }
  takeBackPreview(ctx);
  EditPlan plan = planPoseKeys(ctx.doc, skel_.poseInstance, *pose, skel_.poseFrame, KeyInterpolation::Linear,
                               body_ ? "Turn bone out of the picture" : skel_.ikChainLength <= 1 ? "Turn bone" : "Reach");
  if (!plan) {
    ctx.toolMessage = plan.error();
    return;
  }
  applyEdit(ctx.doc, plan.value().edit);
  shown_ = std::move(plan.value().edit);
  ctx.history.noteChange();
}

void PoseTool::move(EditContext& ctx, const PointerEvent& e) {
  if (groups_.active() && e.positionOk) groups_.move(ctx, skel_, e.scene);
  if (dragging_ && e.positionOk) preview(ctx, e.scene);
}

void PoseTool::up(EditContext& ctx, const PointerEvent& e) {
  groups_.up(ctx, skel_, e.scene, e.positionOk);
  if (!dragging_) return;
  if (e.positionOk && glm::distance(e.scene, pointer_) > 0) preview(ctx, e.scene);
  // The keys are already in the document: one undo step for the whole drag.
  if (shown_) ctx.history.record(std::move(*shown_));
  shown_.reset();
  dragging_ = false;
  atStart_.reset();
}

void PoseTool::cancel(EditContext& ctx) {
  groups_.cancel(ctx);
  takeBackPreview(ctx);
  dragging_ = false;
  atStart_.reset();
}

void PoseTool::drawOverlay(const EditContext& ctx, Overlay& out) const {
  groups_.drawOverlay(ctx, skel_, out);
  const std::vector<ScreenBone>* bones = screenBones(ctx);
  if (!bones) return;
  drawScreenBones(*bones, skel_.selectedBone, ctx.cssToScene(1.0), out);
  if (!dragging_) return;
  out.handles.push_back({pointer_, 10.0f, HandleShape::Diamond, {1.0f, 0.55f, 0.0f, 1.0f}});
  if (!body_ && skel_.ikChainLength > 1) {
    OverlayHandle target{pointer_, 16.0f, HandleShape::Circle, {0.9f, 0.1f, 0.5f, 1.0f}};
    out.handles.push_back(target);
  }
}

}  // namespace ink
