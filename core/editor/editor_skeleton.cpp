// The Editor's level 2 commands: the rest skeleton, bindings, order overrides and posing.
// Each is planned by a pure function (skeleton_edits, binding_edits, pose_edits, pose_view,
// part_extreme) and committed as one undoable edit.
#include <algorithm>

#include "core/editor/editor_state.hpp"
#include "core/commands/part_extreme.hpp"
#include "core/commands/motion_path_edits.hpp"
#include "core/commands/pose_edits.hpp"
#include "core/commands/pose_view.hpp"
#include "core/commands/skeleton_edits.hpp"

namespace ink {

namespace {

bool anyModelHasBone(const Document& doc, const std::string& boneId) {
  for (const DocumentModel& m : doc.models)
    if (m.skeleton.boneIndex(boneId) != kNoBone) return true;
  return false;
}

}  // namespace

const std::string& Editor::selectedBone() const {
  std::string& sel = s_->skel.selectedBone;
  if (!sel.empty() && !anyModelHasBone(s_->ctx.doc, sel)) sel.clear();
  return sel;
}

void Editor::selectBone(std::string boneId) {
  s_->skel.selectedBone = anyModelHasBone(s_->ctx.doc, boneId) ? std::move(boneId) : std::string();
  s_->skel.tailTurns = !s_->skel.selectedBone.empty();
}

Result<std::string> Editor::addBone(const std::string& modelId, const std::string& parentId, Vec2 head, Vec2 tail,
                           std::string name) {
  Result<std::string> r = s_->commitPlan(planAddBone(s_->ctx.doc, modelId, parentId, head, tail, std::move(name)));
  if (r.ok()) s_->skel.selectedBone = r.value(), s_->skel.tailTurns = false;
  return r;
}
Result<> Editor::renameBone(const std::string& modelId, const std::string& boneId, std::string name) {
  return s_->commitPlan(planRenameBone(s_->ctx.doc, modelId, boneId, std::move(name))).withoutValue();
}
Result<> Editor::deleteBone(const std::string& modelId, const std::string& boneId) {
  return s_->commitPlan(planDeleteBone(s_->ctx.doc, modelId, boneId)).withoutValue();
}
Result<> Editor::setBoneParent(const std::string& modelId, const std::string& boneId, const std::string& parentId) {
  return s_->commitPlan(planSetBoneParent(s_->ctx.doc, modelId, boneId, parentId)).withoutValue();
}
Result<> Editor::setBoneRest(const std::string& modelId, const std::string& boneId, double length, BoneAngles rest) {
  return s_->commitPlan(planSetBoneRest(s_->ctx.doc, modelId, boneId, length, rest)).withoutValue();
}
Result<> Editor::setBoneLimits(const std::string& modelId, const std::string& boneId, const JointLimits& limits) {
  return s_->commitPlan(planSetBoneLimits(s_->ctx.doc, modelId, boneId, limits)).withoutValue();
}
Result<> Editor::bindToBone(const std::string& modelId, const std::string& partId, const std::string& curveId,
                              const std::string& boneId) {
  return s_->commitPlan(planBindToBone(s_->ctx.doc, modelId, partId, curveId, boneId)).withoutValue();
}
Result<> Editor::bindCurvesToBone(const std::string& modelId, const std::vector<std::string>& curveIds,
                                    const std::string& boneId) {
  if (curveIds.empty()) return refuse("bind which curves? none is selected");
  const DocumentModel* m = findModel(s_->ctx.doc, modelId);
  if (!m) return refuse("no model " + modelId);
  if (m->skeleton.boneIndex(boneId) == kNoBone) return refuse("no bone " + boneId + " in this model");
  // The new skeleton binds them all; planSkeleton checks it (curves of the model) as a whole.
  Skeleton sk = m->skeleton;
  for (const std::string& id : curveIds) {
    if (id.empty()) return refuse("bind which curve? a curve id is empty");
    BoneBinding b{{}, id, boneId, {}, {}};
    auto at = std::find_if(sk.bindings.begin(), sk.bindings.end(),
                           [&](const BoneBinding& x) { return x.partId.empty() && x.curveId == id; });
    if (at != sk.bindings.end()) *at = std::move(b);
    else sk.bindings.push_back(std::move(b));
  }
  return s_->commitPlan(planSkeleton(s_->ctx.doc, modelId, std::move(sk), "Bind curves to bone")).withoutValue();
}

Result<> Editor::setBindingWeights(const std::string& modelId, const std::string& partId, const std::string& curveId,
                                     const std::string& secondBoneId, std::vector<WeightKnot> weights) {
  return s_->commitPlan(
      planSetBindingWeights(s_->ctx.doc, modelId, partId, curveId, secondBoneId, std::move(weights))).withoutValue();
}
Result<> Editor::unbind(const std::string& modelId, const std::string& partId, const std::string& curveId) {
  return s_->commitPlan(planUnbind(s_->ctx.doc, modelId, partId, curveId)).withoutValue();
}
Result<std::string> Editor::addOrderOverride(const std::string& modelId, OrderOverride override) {
  return s_->commitPlan(planAddOrderOverride(s_->ctx.doc, modelId, std::move(override)));
}
Result<> Editor::removeOrderOverride(const std::string& modelId, const std::string& overrideId) {
  return s_->commitPlan(planRemoveOrderOverride(s_->ctx.doc, modelId, overrideId)).withoutValue();
}
void Editor::setShowWeights(bool on) { s_->skel.showWeights = on; }
bool Editor::showWeights() const { return s_->skel.showWeights; }

void Editor::setPoseContext(std::string instanceId, double frame) {
  if (instanceId != s_->skel.poseInstance || frame != s_->skel.poseFrame) s_->cancelGesture();
  s_->skel.poseInstance = std::move(instanceId);
  s_->skel.poseFrame = std::isfinite(frame) && frame >= 0 ? frame : 0;
}

void Editor::setPathContext(std::string instanceId, double frame) {
  PathContext& c = s_->pathContext;
  if (instanceId != c.instance || frame != c.frame) {
    if (s_->gesture == &s_->path) s_->cancelGesture();
  }
  c.instance = std::move(instanceId);
  c.frame = std::isfinite(frame) && frame >= 0 ? frame : 0;
}

Result<> Editor::removeMotionPath(const std::string& instanceId) {
  return s_->commitPlan(planRemoveMotionPath(s_->ctx.doc, instanceId)).withoutValue();
}

std::optional<BoneAngles> Editor::bonePoseAt(const std::string& instanceId, const std::string& boneId,
                                             double frame) const {
  return ink::bonePoseAt(s_->ctx.doc, instanceId, boneId, frame);
}

Result<> Editor::poseBone(const std::string& instanceId, const std::string& boneId, BoneAngles pose, double frame,
                            KeyInterpolation interpolation) {
  const DocumentModel* m = modelOfInstance(s_->ctx.doc, instanceId);
  if (m && m->skeleton.boneIndex(boneId) == kNoBone) return refuse("no bone " + boneId + " in this model");
  return s_->commitPlan(planPoseKeys(s_->ctx.doc, instanceId, {{boneId, pose.yaw, pose.pitch, pose.roll}}, frame,
                                     interpolation, "Pose bone")).withoutValue();
}

Result<> Editor::reachFor(const std::string& instanceId, const std::string& endBoneId, std::size_t chainLength,
                            Vec2 target, double frame) {
  auto posed = posedInstanceAt(s_->ctx.doc, instanceId, frame);
  if (!posed) return refuse("no instance " + instanceId + " with a model");
  if (posed->model->skeleton.boneIndex(endBoneId) == kNoBone)
    return refuse("no bone " + endBoneId + " in this model");
  if (!std::isfinite(target.x) || !std::isfinite(target.y)) return refuse("the target must be a point");
  auto pose = reachPose(*posed, endBoneId, chainLength, target);
  if (!pose) return refuse("the chain cannot reach for a point there from this view");
  return s_->commitPlan(planPoseKeys(s_->ctx.doc, instanceId, *pose, frame, KeyInterpolation::Linear, "Reach"))
      .withoutValue();
}

Result<> Editor::flipBend(const std::string& instanceId, const std::string& endBoneId, double frame) {
  auto posed = posedInstanceAt(s_->ctx.doc, instanceId, frame);
  if (!posed) return refuse("no instance " + instanceId + " with a model");
  if (posed->model->skeleton.boneIndex(endBoneId) == kNoBone)
    return refuse("no bone " + endBoneId + " in this model");
  auto pose = flippedBendPose(*posed, endBoneId);
  if (!pose) return refuse("bone " + endBoneId + " has no parent: a bend needs two bones");
  return s_->commitPlan(planPoseKeys(s_->ctx.doc, instanceId, *pose, frame, KeyInterpolation::Linear, "Flip bend"))
      .withoutValue();
}

void Editor::setIkChainLength(std::size_t bones) { s_->skel.ikChainLength = std::clamp<std::size_t>(bones, 1, kMaxIkChainLength); }
std::size_t Editor::ikChainLength() const { return s_->skel.ikChainLength; }

std::vector<BonePose> Editor::poseAt(const std::string& instanceId, double frame) const {
  return ink::poseAt(s_->ctx.doc, instanceId, frame);
}

Result<> Editor::pastePose(const std::string& instanceId, const std::vector<BonePose>& pose, double frame) {
  return s_->commitPlan(planPoseKeys(s_->ctx.doc, instanceId, pose, frame, KeyInterpolation::Linear, "Paste pose"))
      .withoutValue();
}

Result<> Editor::moveBoneKey(const std::string& instanceId, const std::string& boneId, double fromFrame,
                               double toFrame) {
  return s_->commitPlan(planMoveBoneKey(s_->ctx.doc, instanceId, boneId, fromFrame, toFrame)).withoutValue();
}
Result<> Editor::deleteBoneKey(const std::string& instanceId, const std::string& boneId, double frame) {
  return s_->commitPlan(planDeleteBoneKey(s_->ctx.doc, instanceId, boneId, frame)).withoutValue();
}
Result<> Editor::setBoneKeyInterpolation(const std::string& instanceId, const std::string& boneId, double frame,
                                           KeyInterpolation interpolation, double tension, double continuity,
                                           double bias) {
  return s_->commitPlan(
             planSetBoneKeyInterpolation(s_->ctx.doc, instanceId, boneId, frame, interpolation, tension, continuity, bias))
      .withoutValue();
}

Result<std::string> Editor::createPartExtreme(const std::string& instanceId, const std::string& partId, double frame) {
  Result<std::string> r = s_->commitPlan(planCreatePartExtreme(s_->ctx.doc, instanceId, partId, frame));
  if (r.ok()) setTarget({modelOfInstance(s_->ctx.doc, instanceId)->id, r.value()});
  return r;
}

}  // namespace ink
