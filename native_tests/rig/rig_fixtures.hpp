#pragma once
// Skeletons and poses the rig tests share: limbs along +x, each bone hanging from its
// parent's tail, and random poses from a seeded generator (their chain ends are targets the
// chain can certainly reach).
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"
#include "core/rig/forward_kinematics.hpp"

namespace ink::test {

/// Bones "b1".."bN" of the given lengths, a chain from a root at `root` (model px).
inline Skeleton limb(const std::vector<double>& lengths, glm::dvec3 root = {0, 0, 0}) {
  Skeleton s;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    Bone b;
    b.id = "b" + std::to_string(i + 1);
    b.name = "bone " + std::to_string(i + 1);
    b.parentId = i == 0 ? "" : s.bones.back().id;
    b.head = i == 0 ? root : glm::dvec3{s.bones.back().length, 0, 0};
    b.length = lengths[i];
    s.bones.push_back(b);
  }
  return s;
}

/// A random pose of every bone: yaw and roll in [-spread, spread], pitch in [-spread/2, spread/2].
inline std::vector<glm::dquat> randomPose(std::size_t bones, std::mt19937& rng, double spread = 120) {
  std::uniform_real_distribution<double> angle(-spread, spread);
  std::vector<glm::dquat> pose;
  for (std::size_t i = 0; i < bones; ++i) pose.push_back(rotationFromAngles(angle(rng), angle(rng) / 2, angle(rng)));
  return pose;
}

/// Where the tail of bone `i` is with `pose`, by forward kinematics.
inline glm::dvec3 tailOf(const Skeleton& s, const std::vector<glm::dquat>& pose, std::size_t i) {
  std::vector<BoneFrame> frames;
  boneFrames(s, pose, frames);
  return frames[i].tail;
}

inline glm::dvec3 headOf(const Skeleton& s, const std::vector<glm::dquat>& pose, std::size_t i) {
  std::vector<BoneFrame> frames;
  boneFrames(s, pose, frames);
  return frames[i].head;
}

inline std::vector<glm::dquat> restPose(const Skeleton& s) { return std::vector<glm::dquat>(s.bones.size(), glm::dquat{1, 0, 0, 0}); }

}  // namespace ink::test
