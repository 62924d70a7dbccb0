#pragma once
// Level 2's track properties: a bone's turn relative to its rest, "bone:<boneId>.yaw",
// ".pitch" and ".roll" (degrees). The timeline keys them and an instance holds their unkeyed
// values by name (Instance::values); these read and write them as BonePoses.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/anim/scene.hpp"
#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"

namespace ink {

/// Prefix of a track property that turns a bone of the model's skeleton: "bone:".
inline constexpr const char* kBonePropertyPrefix = "bone:";

enum class BoneAxis { Yaw, Pitch, Roll };

struct BoneProperty {
  std::string_view boneId;
  BoneAxis axis = BoneAxis::Yaw;
};

/// "bone:<boneId>.<axis>".
std::string boneTrackProperty(std::string_view boneId, BoneAxis axis);
/// "bone:<boneId>.": the prefix of the bone's three properties.
std::string bonePropertyPrefix(std::string_view boneId);
/// The bone and axis a name stands for (a view into `name`), or nullopt for any other name.
std::optional<BoneProperty> parseBoneProperty(std::string_view name);

/// The axis's angle of a pose.
double& angleOf(BonePose& pose, BoneAxis axis);

/// The pose an instance holds for its bones (its "bone:" values), one entry per bone named, in
/// the order its values first name them; an axis not held is 0.
std::vector<BonePose> bonePosesOf(const Instance& instance);
/// The pose an instance holds for one bone (at rest when it holds none).
BonePose bonePoseOf(const Instance& instance, const std::string& boneId);
/// Sets the instance's values of the pose's bone (all three axes).
void setBonePose(Instance& instance, const BonePose& pose);
/// Makes `poses` the whole pose the instance holds (every other bone's values taken out).
void setBonePoses(Instance& instance, const std::vector<BonePose>& poses);

/// Memory poseRotationsInto reuses from frame to frame.
struct PoseScratch {
  std::vector<BoneAngles> angles;    // by bone
  std::vector<unsigned char> named;  // by bone: the instance names it
  /// What the instance's value at each position named last frame. The names stay the same
  /// from frame to frame, and reading one (the prefix, the axis, the bone found by id) is a
  /// handful of string compares: with this, one compare of the name and one of the bone id.
  struct Read {
    std::string name;
    std::string boneId;  // "" when the value is not a bone's
    BoneAxis axis = BoneAxis::Yaw;
    std::size_t bone = kNoBone;  // a guess, checked against the skeleton each frame
  };
  std::vector<Read> reads;
};

/// Pose rotations by bone index from an instance's values (identity for bones it does not
/// name; unknown bone ids and bones with a non-finite angle ignored), limits applied, into
/// `out`: no copy of the pose is made, and a warm frame allocates nothing.
void poseRotationsInto(const Skeleton& skeleton, const Instance& instance, PoseScratch& scratch,
                       std::vector<glm::dquat>& out);
std::vector<glm::dquat> poseRotations(const Skeleton& skeleton, const Instance& instance);

/// The skeleton's keyable names: yaw, pitch and roll per bone, in the skeleton's order.
std::vector<std::string> boneKeyableProperties(const Skeleton& skeleton);

}  // namespace ink
