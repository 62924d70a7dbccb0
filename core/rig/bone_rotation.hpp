#pragma once
// Rotations of bones as quaternions, and their yaw / pitch / roll form for the animator. The
// order and senses are the scene's (anim/rotation.hpp): yaw about Y (takes +z towards +x),
// then pitch about the turned X (takes +y towards +z), then roll about the turned Z (takes +x
// towards +y: clockwise on screen, since +y is down). Degrees.
#include <glm/gtc/quaternion.hpp>

namespace ink {

struct BoneAngles {
  double yaw = 0, pitch = 0, roll = 0;
};

/// q = Y(yaw) * X(pitch) * Z(roll), normalised.
glm::dquat rotationFromAngles(double yaw, double pitch, double roll);
glm::dquat rotationFromAngles(const BoneAngles& a);
/// The inverse of rotationFromAngles: yaw and roll in (-180, 180], pitch in [-90, 90]. At
/// pitch +-90 (gimbal lock) roll is 0 and yaw carries the turn.
BoneAngles anglesFromRotation(const glm::dquat& q);

/// True for a finite quaternion of length 1 (within 1e-6).
bool isUnitRotation(const glm::dquat& q);

}  // namespace ink
