#include "core/edit/pose_edits.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/track_edit.hpp"
#include "core/anim/track_property.hpp"

namespace ink {

namespace {

constexpr const char* kAxes[] = {"yaw", "pitch", "roll"};
constexpr double kMaxPoseDegrees = 1e6;  // the file's range for angles (io kDegrees)

double* axisOf(BoneAngles& a, int k) { return k == 0 ? &a.yaw : k == 1 ? &a.pitch : &a.roll; }

}  // namespace

std::string boneTrackProperty(const std::string& boneId, const char* axis) {
  return std::string(kBonePropertyPrefix) + boneId + "." + axis;
}

const Instance* findInstance(const Scene& scene, const std::string& instanceId) {
  for (const Instance& in : scene.instances)
    if (in.id == instanceId) return &in;
  return nullptr;
}

const Model* modelOfInstance(const Document& doc, const std::string& instanceId) {
  const Instance* in = findInstance(doc.scene, instanceId);
  if (!in) return nullptr;
  auto m = modelIndex(doc.models, in->modelId);
  return m ? &doc.models[*m] : nullptr;
}

std::optional<BoneAngles> bonePoseAt(const Document& doc, const std::string& instanceId, const std::string& boneId,
                                     double frame) {
  const Model* m = modelOfInstance(doc, instanceId);
  if (!m || m->skeleton.boneIndex(boneId) == kNoBone) return std::nullopt;
  BoneAngles a;
  for (const BonePose& p : findInstance(doc.scene, instanceId)->bonePoses)
    if (p.boneId == boneId) a = {p.yaw, p.pitch, p.roll};
  for (int k = 0; k < 3; ++k) {
    const Track* t = doc.timeline.find({instanceId, boneTrackProperty(boneId, kAxes[k])});
    if (t && t->animates()) *axisOf(a, k) = t->valueAt(frame);
  }
  return a;
}

std::vector<BonePose> poseAt(const Document& doc, const std::string& instanceId, double frame) {
  std::vector<BonePose> out;
  const Model* m = modelOfInstance(doc, instanceId);
  if (!m) return out;
  for (const Bone& b : m->skeleton.bones) {
    BoneAngles a = *bonePoseAt(doc, instanceId, b.id, frame);
    out.push_back({b.id, a.yaw, a.pitch, a.roll});
  }
  return out;
}

BoneAngles clampToLimits(const Bone& bone, BoneAngles a) {
  const JointLimits& l = bone.limits;
  if (!l.on) return a;
  return {std::clamp(a.yaw, l.minYaw, l.maxYaw), std::clamp(a.pitch, l.minPitch, l.maxPitch),
          std::clamp(a.roll, l.minRoll, l.maxRoll)};
}

EditPlan planPoseKeys(const Document& doc, const std::string& instanceId, const std::vector<BonePose>& pose,
                      double frame, KeyInterpolation interpolation, const char* label) {
  if (!findInstance(doc.scene, instanceId)) return EditPlan::refuse("no instance " + instanceId);
  const Model* m = modelOfInstance(doc, instanceId);
  if (!m) return EditPlan::refuse("instance " + instanceId + " has no model");
  if (!std::isfinite(frame) || frame < 0) return EditPlan::refuse("a key needs a frame >= 0");
  Timeline tl = doc.timeline;
  std::size_t posed = 0;
  for (const BonePose& p : pose) {
    std::size_t i = m->skeleton.boneIndex(p.boneId);
    if (i == kNoBone) continue;
    if (!std::isfinite(p.yaw) || !std::isfinite(p.pitch) || !std::isfinite(p.roll))
      return EditPlan::refuse("a pose's angles must be numbers");
    for (double v : {p.yaw, p.pitch, p.roll})
      if (std::abs(v) > kMaxPoseDegrees)
        return EditPlan::refuse("a pose's angles are within +-1000000 degrees (the file's range)");
    BoneAngles a = clampToLimits(m->skeleton.bones[i], {p.yaw, p.pitch, p.roll});
    for (int k = 0; k < 3; ++k) {
      TrackTarget target{instanceId, boneTrackProperty(p.boneId, kAxes[k])};
      auto t = std::find_if(tl.tracks.begin(), tl.tracks.end(), [&](const Track& tr) { return tr.target == target; });
      if (t == tl.tracks.end()) t = tl.tracks.insert(tl.tracks.end(), Track{target, {}});
      Key key;
      key.frame = frame;
      key.interpolation = interpolation;
      // Re-posing at a key keeps how that key eases (its interpolation and TCB values).
      for (const Key& was : t->keys)
        if (was.frame == frame) key = was;
      key.value = *axisOf(a, k);
      setKey(*t, key);
    }
    ++posed;
  }
  if (posed == 0) return EditPlan::refuse("the pose names none of this skeleton's bones");
  EditPlan p;
  p.ok = true;
  p.edit = modelEdit(doc, {}, label);
  p.edit.timelineBefore = doc.timeline;
  p.edit.timelineAfter = std::move(tl);
  return p;
}

}  // namespace ink
