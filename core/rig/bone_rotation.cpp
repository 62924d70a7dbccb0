#include "core/rig/bone_rotation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

namespace ink {

namespace {
const glm::dvec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};
}  // namespace

glm::dquat rotationFromAngles(double yaw, double pitch, double roll) {
  // glm's angleAxis is right-handed, which is the sense of anim/rotation.hpp on every axis.
  const glm::dquat q = glm::angleAxis(glm::radians(yaw), kY) * glm::angleAxis(glm::radians(pitch), kX) *
                       glm::angleAxis(glm::radians(roll), kZ);
  return glm::normalize(q);
}

glm::dquat rotationFromAngles(const BoneAngles& a) { return rotationFromAngles(a.yaw, a.pitch, a.roll); }

BoneAngles anglesFromRotation(const glm::dquat& q) {
  // M = Y(a) X(b) Z(c): M[2] (third column) = (sin a cos b, -sin b, cos a cos b),
  // row 1 = (cos b sin c, cos b cos c, -sin b).
  const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
  BoneAngles a;
  const double sinPitch = std::clamp(-m[2][1], -1.0, 1.0);
  a.pitch = glm::degrees(std::asin(sinPitch));
  if (std::abs(sinPitch) < 1 - 1e-12) {
    a.yaw = glm::degrees(std::atan2(m[2][0], m[2][2]));
    a.roll = glm::degrees(std::atan2(m[0][1], m[1][1]));
  } else {
    // Gimbal lock: yaw and roll turn about the same axis; give it all to yaw.
    a.roll = 0;
    a.yaw = glm::degrees(std::atan2(-m[0][2], m[0][0]));
  }
  if (a.yaw <= -180) a.yaw += 360;
  if (a.roll <= -180) a.roll += 360;
  return a;
}

bool isUnitRotation(const glm::dquat& q) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return false;
  const double n = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return std::abs(n - 1) <= 2e-6;
}

}  // namespace ink
