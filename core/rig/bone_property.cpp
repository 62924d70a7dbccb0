#include "core/rig/bone_property.hpp"

#include <cmath>

#include "core/anim/track_property.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "core/rig/joint_limits.hpp"

namespace ink {

namespace {

struct AxisName {
  std::string_view suffix;
  BoneAxis axis;
};
constexpr AxisName kAxes[] = {{".yaw", BoneAxis::Yaw}, {".pitch", BoneAxis::Pitch}, {".roll", BoneAxis::Roll}};

std::string_view suffixOf(BoneAxis axis) {
  for (const AxisName& a : kAxes)
    if (a.axis == axis) return a.suffix;
  return {};
}

}  // namespace

std::string boneTrackProperty(std::string_view boneId, BoneAxis axis) {
  return kBonePropertyPrefix + std::string(boneId) + std::string(suffixOf(axis));
}

std::string bonePropertyPrefix(std::string_view boneId) { return kBonePropertyPrefix + std::string(boneId) + "."; }

std::optional<BoneProperty> parseBoneProperty(std::string_view name) {
  const std::string_view prefix = kBonePropertyPrefix;
  if (!name.starts_with(prefix)) return std::nullopt;
  const std::string_view rest = name.substr(prefix.size());
  for (const AxisName& a : kAxes)
    if (rest.size() > a.suffix.size() && rest.ends_with(a.suffix))
      return BoneProperty{rest.substr(0, rest.size() - a.suffix.size()), a.axis};
  return std::nullopt;
}

double& angleOf(BonePose& pose, BoneAxis axis) {
  return axis == BoneAxis::Yaw ? pose.yaw : axis == BoneAxis::Pitch ? pose.pitch : pose.roll;
}

std::vector<BonePose> bonePosesOf(const Instance& instance) {
  std::vector<BonePose> out;
  for (const auto& [name, value] : instance.values) {
    auto p = parseBoneProperty(name);
    if (!p) continue;
    BonePose* pose = nullptr;
    for (BonePose& q : out)
      if (q.boneId == p->boneId) pose = &q;
    if (!pose) pose = &out.emplace_back(), pose->boneId = std::string(p->boneId);
    angleOf(*pose, p->axis) = value;
  }
  return out;
}

BonePose bonePoseOf(const Instance& instance, const std::string& boneId) {
  BonePose pose;
  pose.boneId = boneId;
  for (const auto& [name, value] : instance.values)
    if (auto p = parseBoneProperty(name); p && p->boneId == boneId) angleOf(pose, p->axis) = value;
  return pose;
}

void setBonePose(Instance& instance, const BonePose& pose) {
  BonePose copy = pose;
  for (const AxisName& a : kAxes) setInstanceValue(instance, boneTrackProperty(pose.boneId, a.axis), angleOf(copy, a.axis));
}

void setBonePoses(Instance& instance, const std::vector<BonePose>& poses) {
  eraseInstanceValues(instance, kBonePropertyPrefix);
  for (const BonePose& p : poses) setBonePose(instance, p);
}

void poseRotationsInto(const Skeleton& skeleton, const Instance& instance, PoseScratch& scratch,
                       std::vector<glm::dquat>& out) {
  const std::size_t n = skeleton.bones.size();
  out.assign(n, glm::dquat{1, 0, 0, 0});
  scratch.angles.assign(n, BoneAngles{});
  scratch.named.assign(n, 0);
  if (scratch.reads.size() < instance.values.size()) scratch.reads.resize(instance.values.size());
  for (std::size_t k = 0; k < instance.values.size(); ++k) {
    const auto& [name, value] = instance.values[k];
    PoseScratch::Read& r = scratch.reads[k];
    if (r.name != name) {
      r.name = name;
      const auto p = parseBoneProperty(name);
      r.boneId = p ? std::string(p->boneId) : std::string();
      r.axis = p ? p->axis : BoneAxis::Yaw;
      r.bone = kNoBone;
    }
    if (r.boneId.empty()) continue;
    if (r.bone >= n || skeleton.bones[r.bone].id != r.boneId) r.bone = skeleton.boneIndex(r.boneId);
    const std::size_t i = r.bone;
    if (i == kNoBone) continue;
    BoneAngles& a = scratch.angles[i];
    (r.axis == BoneAxis::Yaw ? a.yaw : r.axis == BoneAxis::Pitch ? a.pitch : a.roll) = value;
    scratch.named[i] = 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const BoneAngles& a = scratch.angles[i];
    if (!scratch.named[i] || !std::isfinite(a.yaw) || !std::isfinite(a.pitch) || !std::isfinite(a.roll)) continue;
    out[i] = rotationFromAngles(clampToLimits(skeleton.bones[i].limits, a));
  }
}

std::vector<glm::dquat> poseRotations(const Skeleton& skeleton, const Instance& instance) {
  PoseScratch scratch;
  std::vector<glm::dquat> out;
  poseRotationsInto(skeleton, instance, scratch, out);
  return out;
}

std::vector<std::string> boneKeyableProperties(const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const Bone& b : skeleton.bones)
    for (const AxisName& a : kAxes) names.push_back(boneTrackProperty(b.id, a.axis));
  return names;
}

}  // namespace ink
