#include "core/rig/forward_kinematics.hpp"

#include <cmath>

#include "core/rig/bone_rotation.hpp"
#include "core/rig/joint_limits.hpp"

namespace ink {

namespace {

glm::dquat limited(const Bone& bone, const BonePose& p) {
  return rotationFromAngles(clampToLimits(bone.limits, BoneAngles{p.yaw, p.pitch, p.roll}));
}

}  // namespace

std::vector<glm::dquat> poseRotations(const Skeleton& skeleton, const std::vector<BonePose>& pose) {
  std::vector<glm::dquat> out(skeleton.bones.size(), glm::dquat{1, 0, 0, 0});
  for (const BonePose& p : pose) {
    if (!std::isfinite(p.yaw) || !std::isfinite(p.pitch) || !std::isfinite(p.roll)) continue;
    const std::size_t i = skeleton.boneIndex(p.boneId);
    if (i == kNoBone) continue;
    out[i] = limited(skeleton.bones[i], p);
  }
  return out;
}

void boneFrames(const Skeleton& skeleton, const std::vector<glm::dquat>& pose, const std::vector<std::size_t>& parents,
                std::vector<BoneFrame>& out) {
  const std::size_t n = skeleton.bones.size();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Bone& bone = skeleton.bones[i];
    const glm::dquat local = i < pose.size() ? bone.rest * pose[i] : bone.rest;
    // Parents come first, so the parent's frame is already done.
    const std::size_t parent = i < parents.size() ? parents[i] : kNoBone;
    BoneFrame& f = out[i];
    if (parent == kNoBone || parent >= i) {
      f.rotation = local;
      f.head = bone.head;
    } else {
      const BoneFrame& p = out[parent];
      f.rotation = p.rotation * local;
      f.head = p.head + p.rotation * bone.head;
    }
    f.tail = f.head + f.rotation * glm::dvec3{bone.length, 0, 0};
  }
}

void boneFrames(const Skeleton& skeleton, const std::vector<glm::dquat>& pose, std::vector<BoneFrame>& out) {
  std::vector<std::size_t> parents;
  parents.reserve(skeleton.bones.size());
  for (const Bone& b : skeleton.bones) parents.push_back(b.parentId.empty() ? kNoBone : skeleton.boneIndex(b.parentId));
  boneFrames(skeleton, pose, parents, out);
}

std::vector<BoneFrame> restFrames(const Skeleton& skeleton) {
  std::vector<BoneFrame> out;
  boneFrames(skeleton, {}, out);
  return out;
}

glm::dquat poseForWorldRotation(const Bone& bone, const glm::dquat& parentWorld, const glm::dquat& world) {
  return glm::normalize(glm::inverse(bone.rest) * glm::inverse(parentWorld) * world);
}

}  // namespace ink
