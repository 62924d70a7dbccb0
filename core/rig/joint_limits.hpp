#pragma once
// A bone's joint limits applied to a turn, in one place for posing by keys (forward kinematics,
// the pose edits) and for turns found by dragging or inverse kinematics.
#include <glm/gtc/quaternion.hpp>

#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"

namespace ink {

/// Each angle into its range: an angle with an equivalent a whole turn away inside the range
/// becomes that equivalent (a yaw range of 90..270 holds -160 as 200), any other is clamped to
/// the range's nearer end. Unchanged when the limits are off.
BoneAngles clampToLimits(const JointLimits& limits, BoneAngles a);

/// The yaw / pitch / roll form of a rotation within the limits, for keying a turn found by a
/// drag or by IK. A rotation has two forms, (y, p, r) with |p| <= 90 and (y + 180, 180 - p,
/// r + 180): the one within the limits, else the one whose clamp turns least, clamped. The
/// |p| <= 90 form (anglesFromRotation) when the limits are off.
BoneAngles limitedAngles(const JointLimits& limits, const glm::dquat& rotation);

/// The rotation of limitedAngles; the rotation itself when it is within the limits or they
/// are off.
glm::dquat clampToLimits(const JointLimits& limits, const glm::dquat& rotation);

}  // namespace ink
