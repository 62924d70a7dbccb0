#pragma once
// Forward kinematics: every bone's frame in model px from the rest skeleton and a pose.
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/rig/bone.hpp"

namespace ink {

/// One bone in model px: its frame's rotation (bone axes to model axes), head and tail.
struct BoneFrame {
  glm::dquat rotation{1, 0, 0, 0};
  glm::dvec3 head{0, 0, 0}, tail{0, 0, 0};
  bool operator==(const BoneFrame&) const = default;
};

/// Pose rotations by bone index (identity for bones the pose does not name; unknown bone
/// ids and non-finite angles ignored), limits applied.
std::vector<glm::dquat> poseRotations(const Skeleton& skeleton, const std::vector<BonePose>& pose);

/// Frames of every bone, by bone index: frame = parent frame * translate(head) *
/// rotate(rest * pose). `pose` by bone index; shorter than the bones means identity for the
/// rest. Writes into `out` (resized), so a frame allocates nothing once warm.
void boneFrames(const Skeleton& skeleton, const std::vector<glm::dquat>& pose, std::vector<BoneFrame>& out);
/// The same, with each bone's parent index (kNoBone for a root) found once by the caller: a
/// frame then compares no bone ids (each lookup by id is a string compare per bone).
void boneFrames(const Skeleton& skeleton, const std::vector<glm::dquat>& pose,
                const std::vector<std::size_t>& parents, std::vector<BoneFrame>& out);
/// The rest frames (every pose rotation the identity).
std::vector<BoneFrame> restFrames(const Skeleton& skeleton);

/// The pose rotation of `bone` that gives its frame the model-space rotation `world`, given
/// its parent's frame (for IK and on-canvas rotation): rest^-1 * parent^-1 * world.
glm::dquat poseForWorldRotation(const Bone& bone, const glm::dquat& parentWorld, const glm::dquat& world);

}  // namespace ink
