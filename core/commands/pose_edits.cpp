#include "core/commands/pose_edits.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/track_edit.hpp"
#include "core/anim/track_property.hpp"
#include "core/rig/bone_property.hpp"
#include "core/commands/scene_edits.hpp"
#include "core/rig/joint_limits.hpp"

namespace ink {

namespace {

constexpr BoneAxis kAxes[] = {BoneAxis::Yaw, BoneAxis::Pitch, BoneAxis::Roll};
constexpr double kMaxPoseDegrees = 1e6;  // the file's range for angles (io kDegrees)

constexpr double kSameFrame = 1e-9;  // as the timeline's key edits match frames

double* axisOf(BoneAngles& a, int k) { return k == 0 ? &a.yaw : k == 1 ? &a.pitch : &a.roll; }

/// Why the instance's bone has no pose keys to edit ("" when it may).
std::string checkBone(const Document& doc, const std::string& instanceId, const std::string& boneId) {
  if (!findInstance(doc.scene, instanceId)) return "no instance " + instanceId;
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m) return "instance " + instanceId + " has no model";
  if (m->skeleton.boneIndex(boneId) == kNoBone) return "no bone " + boneId + " in this model";
  return {};
}

/// The bone's three tracks in `tl` (null where a track is missing), yaw, pitch, roll.
std::vector<Track*> boneTracks(Timeline& tl, const std::string& instanceId, const std::string& boneId) {
  std::vector<Track*> out;
  for (BoneAxis axis : kAxes) {
    TrackTarget target{instanceId, boneTrackProperty(boneId, axis)};
    auto t = std::find_if(tl.tracks.begin(), tl.tracks.end(), [&](const Track& tr) { return tr.target == target; });
    out.push_back(t == tl.tracks.end() ? nullptr : &*t);
  }
  return out;
}

Key* keyNear(Track* t, double frame) {
  if (!t) return nullptr;
  for (Key& k : t->keys)
    if (std::abs(k.frame - frame) < kSameFrame) return &k;
  return nullptr;
}

std::string noKeyAt(const std::string& boneId, double frame) {
  return "bone " + boneId + " has no pose key at frame " + frameText(frame);
}

}  // namespace

const Instance* findInstance(const Scene& scene, const std::string& instanceId) {
  for (const Instance& in : scene.instances)
    if (in.id == instanceId) return &in;
  return nullptr;
}

const DocumentModel* modelOfInstance(const Document& doc, const std::string& instanceId) {
  const Instance* in = findInstance(doc.scene, instanceId);
  if (!in) return nullptr;
  auto m = modelIndex(doc.models, in->modelId);
  return m ? &doc.models[*m] : nullptr;
}

std::optional<BoneAngles> bonePoseAt(const Document& doc, const std::string& instanceId, const std::string& boneId,
                                     double frame) {
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m || m->skeleton.boneIndex(boneId) == kNoBone) return std::nullopt;
  const BonePose held = bonePoseOf(*findInstance(doc.scene, instanceId), boneId);
  BoneAngles a{held.yaw, held.pitch, held.roll};
  for (int k = 0; k < 3; ++k) {
    const Track* t = doc.timeline.find({instanceId, boneTrackProperty(boneId, kAxes[k])});
    if (t && t->animates()) *axisOf(a, k) = t->valueAt(frame);
  }
  return a;
}

std::vector<BonePose> poseAt(const Document& doc, const std::string& instanceId, double frame) {
  std::vector<BonePose> out;
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m) return out;
  for (const Bone& b : m->skeleton.bones) {
    BoneAngles a = *bonePoseAt(doc, instanceId, b.id, frame);
    out.push_back({b.id, a.yaw, a.pitch, a.roll});
  }
  return out;
}

EditPlan planPoseKeys(const Document& doc, const std::string& instanceId, const std::vector<BonePose>& pose,
                      double frame, KeyInterpolation interpolation, const char* label) {
  if (!findInstance(doc.scene, instanceId)) return refuse("no instance " + instanceId);
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m) return refuse("instance " + instanceId + " has no model");
  if (!std::isfinite(frame) || frame < 0) return refuse("a key needs a frame >= 0");
  Timeline tl = doc.timeline;
  std::size_t posed = 0;
  for (const BonePose& p : pose) {
    std::size_t i = m->skeleton.boneIndex(p.boneId);
    if (i == kNoBone) continue;
    if (!std::isfinite(p.yaw) || !std::isfinite(p.pitch) || !std::isfinite(p.roll))
      return refuse("a pose's angles must be numbers");
    for (double v : {p.yaw, p.pitch, p.roll})
      if (std::abs(v) > kMaxPoseDegrees)
        return refuse("a pose's angles are within +-1000000 degrees (the file's range)");
    BoneAngles a = clampToLimits(m->skeleton.bones[i].limits, BoneAngles{p.yaw, p.pitch, p.roll});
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
  if (posed == 0) return refuse("the pose names none of this skeleton's bones");
  return planTimeline(doc, std::move(tl), label);
}

EditPlan planMoveBoneKey(const Document& doc, const std::string& instanceId, const std::string& boneId, double from,
                         double to) {
  if (std::string why = checkBone(doc, instanceId, boneId); !why.empty()) return refuse(why);
  if (!std::isfinite(to) || to < 0) return refuse("a key needs a frame >= 0");
  Timeline tl = doc.timeline;
  std::vector<Track*> tracks = boneTracks(tl, instanceId, boneId);
  if (std::none_of(tracks.begin(), tracks.end(), [&](Track* t) { return keyNear(t, from); }))
    return refuse(noKeyAt(boneId, from));
  if (std::abs(from - to) < kSameFrame) return planTimeline(doc, std::move(tl), "Move pose key");
  if (std::any_of(tracks.begin(), tracks.end(), [&](Track* t) { return keyNear(t, to); }))
    return refuse("bone " + boneId + " already has a pose key at frame " + frameText(to));
  for (Track* t : tracks) {
    Key* k = keyNear(t, from);
    if (!k) continue;
    Key moved = *k;
    moved.frame = to;
    removeKey(*t, k->frame);
    setKey(*t, moved);
  }
  return planTimeline(doc, std::move(tl), "Move pose key");
}

EditPlan planDeleteBoneKey(const Document& doc, const std::string& instanceId, const std::string& boneId,
                           double frame) {
  if (std::string why = checkBone(doc, instanceId, boneId); !why.empty()) return refuse(why);
  Timeline tl = doc.timeline;
  std::size_t removed = 0;
  for (Track* t : boneTracks(tl, instanceId, boneId))
    if (Key* k = keyNear(t, frame)) removed += removeKey(*t, k->frame);
  if (removed == 0) return refuse(noKeyAt(boneId, frame));
  std::erase_if(tl.tracks, [&](const Track& t) {
    return t.target.object == instanceId && t.keys.empty() &&
           t.target.property.rfind(bonePropertyPrefix(boneId), 0) == 0;
  });
  return planTimeline(doc, std::move(tl), "Delete pose key");
}

EditPlan planSetBoneKeyInterpolation(const Document& doc, const std::string& instanceId, const std::string& boneId,
                                     double frame, KeyInterpolation interpolation, double tension,
                                     double continuity, double bias) {
  if (std::string why = checkBone(doc, instanceId, boneId); !why.empty()) return refuse(why);
  for (double v : {tension, continuity, bias})
    if (!std::isfinite(v) || v < -1 || v > 1) return refuse("tension, continuity and bias lie in -1..1");
  Timeline tl = doc.timeline;
  std::size_t changed = 0;
  for (Track* t : boneTracks(tl, instanceId, boneId)) {
    Key* k = keyNear(t, frame);
    if (!k) continue;
    k->interpolation = interpolation;
    k->tension = tension;
    k->continuity = continuity;
    k->bias = bias;
    ++changed;
  }
  if (changed == 0) return refuse(noKeyAt(boneId, frame));
  return planTimeline(doc, std::move(tl), "Pose key easing");
}

}  // namespace ink
