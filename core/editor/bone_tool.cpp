#include "core/editor/bone_tool.hpp"

#include <limits>

#include "core/editor/commit_plan.hpp"
#include "core/editor/select_tool.hpp"
#include "core/commands/skeleton_edits.hpp"
#include "core/editor/skeleton_overlay.hpp"
#include "core/rig/forward_kinematics.hpp"

namespace ink {

namespace {

constexpr const char* kNeedsModel = "Bones belong to a model: make one of its extremes the drawing you edit";

const Skeleton* targetSkeleton(const EditContext& ctx) {
  if (ctx.target.isSketch()) return nullptr;
  const DocumentModel* m = findModel(ctx.doc, ctx.target.modelId);
  return m ? &m->skeleton : nullptr;
}

Vec2 xy(const glm::dvec3& v) { return {v.x, v.y}; }

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = lengthSquared(d);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return glm::distance(p, a + d * t);
}

/// The skeleton a planned edit would give the model (its SetHeader step's after).
std::optional<Skeleton> plannedSkeleton(const EditPlan& p) {
  if (!p) return std::nullopt;
  for (const ModelStep& s : p.value().edit.modelSteps)
    if (auto* h = std::get_if<step::SetHeader>(&s)) return h->after.skeleton;
  return std::nullopt;
}

}  // namespace

BoneTool::Hit BoneTool::hitAt(const EditContext& ctx, Vec2 scene) const {
  const Skeleton* sk = targetSkeleton(ctx);
  if (!sk) return {};
  const std::vector<BoneFrame> frames = restFrames(*sk);
  const double jointReach = ctx.cssToScene(kJointReachCss), boneReach = ctx.cssToScene(kBoneReachCss);
  // The selected bone's tail first, so it can be turned even where other joints crowd it.
  const std::size_t sel = skel_.tailTurns ? sk->boneIndex(skel_.selectedBone) : kNoBone;
  if (sel != kNoBone && glm::distance(scene, xy(frames[sel].tail)) <= jointReach) return {sk->bones[sel].id, true, true};
  Hit best;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sk->bones.size(); ++i) {
    for (bool tail : {true, false}) {
      const double d = glm::distance(scene, xy(tail ? frames[i].tail : frames[i].head));
      if (d <= jointReach && d < nearest) nearest = d, best = {sk->bones[i].id, true, tail};
    }
  }
  if (!best.boneId.empty()) return best;
  for (std::size_t i = 0; i < sk->bones.size(); ++i) {
    const double d = distanceToSegment(scene, xy(frames[i].head), xy(frames[i].tail));
    if (d <= boneReach && d < nearest) nearest = d, best = {sk->bones[i].id, false, false};
  }
  return best;
}

void BoneTool::down(EditContext& ctx, const PointerEvent& e) {
  if (!targetSkeleton(ctx)) {
    ctx.toolMessage = kNeedsModel;
    mode_ = Mode::Idle;
    return;
  }
  ctx.toolMessage.clear();
  mode_ = Mode::Pressing;
  downCss_ = e.css;
  start_ = now_ = e.scene;
  hit_ = hitAt(ctx, e.scene);
  preview_.reset();
}

void BoneTool::startDrag(EditContext& ctx) {
  const Skeleton& sk = *targetSkeleton(ctx);
  const std::vector<BoneFrame> frames = restFrames(sk);
  const std::size_t i = sk.boneIndex(hit_.boneId);
  if (i != kNoBone && hit_.joint && hit_.tail && hit_.boneId == skel_.selectedBone && skel_.tailTurns) {
    mode_ = Mode::Turning;
    return;
  }
  mode_ = Mode::NewBone;
  parent_.clear();
  if (i == kNoBone || !hit_.joint) return;  // empty paper (or a bone's middle): a root at the press
  if (hit_.tail) {
    parent_ = hit_.boneId;
    start_ = xy(frames[i].tail);
    return;
  }
  // A head: at its parent's tail it is that joint; else (a root) another root from there.
  const Bone& b = sk.bones[i];
  const std::size_t p = b.parentId.empty() ? kNoBone : sk.boneIndex(b.parentId);
  if (p != kNoBone && glm::distance(xy(frames[p].tail), xy(frames[i].head)) < 1e-9) parent_ = b.parentId;
  start_ = xy(frames[i].head);
}

void BoneTool::move(EditContext& ctx, const PointerEvent& e) {
  if (mode_ == Mode::Idle || !e.positionOk) return;
  now_ = e.scene;
  if (mode_ == Mode::Pressing && glm::distance(e.css, downCss_) > kTapTravelCss) startDrag(ctx);
  if (mode_ == Mode::Turning)
    preview_ = plannedSkeleton(planTurnBoneTo(ctx.doc, ctx.target.modelId, hit_.boneId, now_));
}

void BoneTool::up(EditContext& ctx, const PointerEvent& e) {
  if (e.positionOk) move(ctx, e);
  const std::string model = ctx.target.modelId;
  Result<std::string> r{std::string()};
  switch (mode_) {
    case Mode::Pressing:
      skel_.selectedBone = hit_.boneId;
      skel_.tailTurns = !hit_.boneId.empty();
      break;
    case Mode::NewBone:
      r = commitPlanned(ctx, planAddBone(ctx.doc, model, parent_, start_, now_, {}));
      if (r) skel_.selectedBone = r.value(), skel_.tailTurns = false;
      break;
    case Mode::Turning: r = commitPlanned(ctx, planTurnBoneTo(ctx.doc, model, hit_.boneId, now_)); break;
    case Mode::Idle: break;
  }
  if (!r) ctx.toolMessage = r.error();
  cancel(ctx);
}

void BoneTool::cancel(EditContext&) {
  mode_ = Mode::Idle;
  preview_.reset();
  parent_.clear();
}

void BoneTool::drawOverlay(const EditContext& ctx, Overlay& out) const {
  const Skeleton* sk = targetSkeleton(ctx);
  if (!sk) return;
  const Skeleton& shown = preview_ ? *preview_ : *sk;
  if (skel_.showWeights) drawWeights(*findModel(ctx.doc, ctx.target.modelId), ctx.drawing(), out);
  drawSkeleton(shown, restFrames(shown), skel_.selectedBone, ctx.cssToScene(1.0), out);
  if (mode_ == Mode::NewBone) drawBone(start_, now_, true, ctx.cssToScene(1.0), out);
}

}  // namespace ink
