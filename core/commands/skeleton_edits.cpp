#include "core/commands/skeleton_edits.hpp"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

#include "core/anim/track_property.hpp"
#include "core/rig/bone_property.hpp"
#include "core/commands/model_edits.hpp"
#include "core/doc/name_limit.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "core/rig/skeleton_checks.hpp"
#include "core/stroke/stroke_limits.hpp"

namespace ink {

namespace {

constexpr double kMinBoneLength = 1.0;  // px: a shorter drag is a slip, not a bone
// The file's ranges (io kBoneLength, kPosition): what is refused here never reaches a save.
constexpr double kMaxBoneLength = 1e5;
constexpr double kMaxPosition = kPositionLimit;
constexpr const char* kLengthRange = "a bone is 1 to 100000 px long";
// A child at its parent's tail is at (length, 0, 0) up to rounding from the rest maths.
constexpr double kAtTail = 1e-9;

const glm::dvec3 kViewAxis{0, 0, 1};

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool inPositionRange(Vec2 v) { return std::abs(v.x) <= kMaxPosition && std::abs(v.y) <= kMaxPosition; }

/// A rotation about the model's view axis taking +x to the direction of `d` (drawing plane).
glm::dquat inPlane(Vec2 d) { return glm::angleAxis(std::atan2(d.y, d.x), kViewAxis); }

glm::dquat parentWorld(const Skeleton& sk, const std::vector<BoneFrame>& frames, const std::string& parentId) {
  std::size_t p = parentId.empty() ? kNoBone : sk.boneIndex(parentId);
  return p == kNoBone ? glm::dquat{1, 0, 0, 0} : frames[p].rotation;
}

/// Puts `bone` (whose world rest frame is `world`) under `parentId`, keeping `world`.
void hangKeepingWorld(Bone& bone, const BoneFrame& world, const std::string& parentId, const Skeleton& sk,
                      const std::vector<BoneFrame>& frames) {
  bone.parentId = parentId;
  std::size_t p = parentId.empty() ? kNoBone : sk.boneIndex(parentId);
  if (p == kNoBone) {
    bone.head = world.head;
    bone.rest = world.rotation;
    return;
  }
  const glm::dquat inv = glm::inverse(frames[p].rotation);
  bone.head = inv * (world.head - frames[p].head);
  bone.rest = glm::normalize(inv * world.rotation);
}

/// Children whose head sat at the old tail of bone `id` move to its new tail.
void moveChildrenToTail(Skeleton& sk, const std::string& id, double oldLength, double newLength) {
  for (Bone& b : sk.bones)
    if (b.parentId == id && std::abs(b.head.x - oldLength) <= kAtTail * std::max(1.0, oldLength) &&
        std::abs(b.head.y) <= kAtTail && std::abs(b.head.z) <= kAtTail)
      b.head = {newLength, 0, 0};
}

bool isDescendant(const Skeleton& sk, const std::string& candidate, const std::string& ancestor) {
  std::string at = candidate;
  for (std::size_t guard = 0; !at.empty() && guard <= sk.bones.size(); ++guard) {
    if (at == ancestor) return true;
    std::size_t i = sk.boneIndex(at);
    if (i == kNoBone) return false;
    at = sk.bones[i].parentId;
  }
  return false;
}

std::string checkName(const std::string& name) {
  if (name.empty()) return "a bone needs a name";
  if (name.size() > kMaxNameBytes) return nameTooLongMessage("a bone");
  return {};
}

}  // namespace

const DocumentModel* findModel(const Document& doc, const std::string& modelId) {
  auto i = modelIndex(doc.models, modelId);
  return i ? &doc.models[*i] : nullptr;
}

EditPlan planSkeleton(const Document& doc, const std::string& modelId, Skeleton after, const char* label) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  SkeletonContext ctx;
  for (const Part& p : m->parts) ctx.partIds.push_back(p.id);
  if (!m->extremes.empty())
    for (const Stroke& s : m->extremes.front().curves) ctx.curveIds.push_back(s.id);
  for (const Extreme& e : m->extremes) ctx.extremeIds.push_back(e.id);
  for (const Channel& c : m->channels) ctx.channelIds.push_back(c.id);
  if (auto why = checkSkeleton(after, ctx)) return refuse(*why);
  ModelHeader before = headerOf(*m), changed = before;
  changed.skeleton = std::move(after);
  return fromSteps(doc, ModelSteps{step::SetHeader{modelId, std::move(before), std::move(changed)}}, label);
}

EditPlan planAddBone(const Document& doc, const std::string& modelId, const std::string& parentId, Vec2 head,
                     Vec2 tail, std::string name) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  if (name.empty()) name = "bone " + std::to_string(sk.bones.size() + 1);
  if (std::string why = checkName(name); !why.empty()) return refuse(why);
  std::size_t parent = parentId.empty() ? kNoBone : sk.boneIndex(parentId);
  if (!parentId.empty() && parent == kNoBone) return refuse("no bone " + parentId + " in this model");
  const std::vector<BoneFrame> frames = restFrames(sk);
  if (parent != kNoBone) head = {frames[parent].tail.x, frames[parent].tail.y};
  if (!finite(head) || !finite(tail)) return refuse("a bone's ends must be numbers");
  if (!inPositionRange(head) || !inPositionRange(tail))
    return refuse("a bone's ends are within +-1e9 px (the file's range)");
  const double length = glm::distance(head, tail);
  if (!(length >= kMinBoneLength) || length > kMaxBoneLength) return refuse(kLengthRange);
  Document ids;
  ids.nextId = doc.nextId;
  Bone b;
  b.id = ids.newId('b');
  b.name = std::move(name);
  b.parentId = parentId;
  b.length = length;
  BoneFrame world{inPlane(tail - head), {head.x, head.y, parent == kNoBone ? 0.0 : frames[parent].tail.z}, {}};
  hangKeepingWorld(b, world, parentId, sk, frames);
  if (parent != kNoBone) b.head = {sk.bones[parent].length, 0, 0};  // exactly at the tail
  std::string id = b.id;
  sk.bones.push_back(std::move(b));
  EditPlan p = planSkeleton(doc, modelId, std::move(sk), "Add bone");
  if (!p) return p;
  p.value().id = id;
  p.value().edit.nextIdAfter = ids.nextId;
  return p;
}

EditPlan planRenameBone(const Document& doc, const std::string& modelId, const std::string& boneId, std::string name) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  if (std::string why = checkName(name); !why.empty()) return refuse(why);
  Skeleton sk = m->skeleton;
  std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone) return refuse("no bone " + boneId + " in this model");
  sk.bones[i].name = std::move(name);
  return planSkeleton(doc, modelId, std::move(sk), "Rename bone");
}

EditPlan planDeleteBone(const Document& doc, const std::string& modelId, const std::string& boneId) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone) return refuse("no bone " + boneId + " in this model");
  const std::vector<BoneFrame> frames = restFrames(sk);
  const std::string grandparent = sk.bones[i].parentId;
  for (std::size_t c = 0; c < sk.bones.size(); ++c)
    if (sk.bones[c].parentId == boneId) hangKeepingWorld(sk.bones[c], frames[c], grandparent, sk, frames);
  sk.bones.erase(sk.bones.begin() + std::ptrdiff_t(i));
  std::erase_if(sk.bindings, [&](const BoneBinding& b) { return b.boneId == boneId; });
  for (BoneBinding& b : sk.bindings)
    if (b.secondBoneId == boneId) b.secondBoneId.clear(), b.weights.clear();
  EditPlan p = planSkeleton(doc, modelId, std::move(sk), "Delete bone");
  if (!p) return p;
  dropFromInstances(
      doc, modelId, p.value(),
      [&](Instance& in) { eraseInstanceValues(in, bonePropertyPrefix(boneId)); },
      [&](const std::string& property) {
        auto prop = parseBoneProperty(property);
        return prop ? prop->boneId == boneId : property.rfind(bonePropertyPrefix(boneId), 0) == 0;
      });
  return p;
}

EditPlan planSetBoneParent(const Document& doc, const std::string& modelId, const std::string& boneId,
                           const std::string& parentId) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone) return refuse("no bone " + boneId + " in this model");
  if (!parentId.empty() && sk.boneIndex(parentId) == kNoBone)
    return refuse("no bone " + parentId + " in this model");
  if (!parentId.empty() && isDescendant(sk, parentId, boneId))
    return refuse("'" + sk.bones[i].name + "' cannot hang from itself or from a bone it carries");
  const std::vector<BoneFrame> frames = restFrames(sk);
  hangKeepingWorld(sk.bones[i], frames[i], parentId, sk, frames);
  if (!sortParentsFirst(sk.bones)) return refuse("the bones would not form a hierarchy");
  return planSkeleton(doc, modelId, std::move(sk), "Bone parent");
}

EditPlan planSetBoneRest(const Document& doc, const std::string& modelId, const std::string& boneId, double length,
                         BoneAngles rest) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone) return refuse("no bone " + boneId + " in this model");
  if (!std::isfinite(length) || length < kMinBoneLength || length > kMaxBoneLength)
    return refuse(kLengthRange);
  if (!std::isfinite(rest.yaw) || !std::isfinite(rest.pitch) || !std::isfinite(rest.roll))
    return refuse("a bone's rest angles must be numbers");
  moveChildrenToTail(sk, boneId, sk.bones[i].length, length);
  sk.bones[i].length = length;
  sk.bones[i].rest = rotationFromAngles(rest);
  return planSkeleton(doc, modelId, std::move(sk), "Bone rest");
}

EditPlan planTurnBoneTo(const Document& doc, const std::string& modelId, const std::string& boneId, Vec2 tail) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone) return refuse("no bone " + boneId + " in this model");
  if (!finite(tail)) return refuse("a bone's ends must be numbers");
  const std::vector<BoneFrame> frames = restFrames(sk);
  const BoneFrame& f = frames[i];
  const Vec2 head{f.head.x, f.head.y}, was = Vec2{f.tail.x, f.tail.y} - head, to = tail - head;
  const double seen = glm::length(was);  // the bone's length as the drawing plane shows it
  if (seen < 1e-9 || glm::length(to) < kMinBoneLength)
    return refuse("a bone seen end-on cannot be turned in the drawing plane");
  Bone& b = sk.bones[i];
  const double length = b.length * glm::length(to) / seen;
  if (length < kMinBoneLength || length > kMaxBoneLength) return refuse(kLengthRange);
  const double turn = std::atan2(cross(was, to), glm::dot(was, to));
  const glm::dquat world = glm::normalize(glm::angleAxis(turn, kViewAxis) * f.rotation);
  b.rest = poseForWorldRotation(Bone{}, parentWorld(sk, frames, b.parentId), world);
  moveChildrenToTail(sk, boneId, b.length, length);
  b.length = length;
  return planSkeleton(doc, modelId, std::move(sk), "Turn bone");
}

EditPlan planSetBoneLimits(const Document& doc, const std::string& modelId, const std::string& boneId,
                           const JointLimits& limits) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone) return refuse("no bone " + boneId + " in this model");
  const JointLimits& l = limits;
  for (double v : {l.minYaw, l.maxYaw, l.minPitch, l.maxPitch, l.minRoll, l.maxRoll})
    if (!std::isfinite(v)) return refuse("joint limits must be numbers");
  if (l.minYaw > l.maxYaw || l.minPitch > l.maxPitch || l.minRoll > l.maxRoll)
    return refuse("a joint limit's minimum is above its maximum");
  sk.bones[i].limits = limits;
  return planSkeleton(doc, modelId, std::move(sk), "Joint limits");
}

}  // namespace ink
