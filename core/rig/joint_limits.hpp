#pragma once
// A bone's joint limits applied to a turn, in one place for posing by keys (forward kinematics,
// the pose edits) and for inverse kinematics.
#include <glm/gtc/quaternion.hpp>

#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"

namespace ink {

/// Each angle clamped to its range; unchanged when the limits are off. Keys hold the angles the
/// animator typed or dragged, so they are clamped as they are.
BoneAngles clampToLimits(const JointLimits& limits, BoneAngles a);

/// A rotation (from IK) clamped to the limits. A rotation has two yaw / pitch / roll forms,
/// (y, p, r) with |p| <= 90 and (y + 180, 180 - p, r + 180): the one whose clamp turns least
/// away from it is used, so a pitch range beyond 90 is reached as it is by keys. Unchanged
/// when the limits are off or either form lies within them.
glm::dquat clampToLimits(const JointLimits& limits, const glm::dquat& rotation);

}  // namespace ink
