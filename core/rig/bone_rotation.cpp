#include "core/rig/bone_rotation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

namespace ink {

namespace {
const glm::dvec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

// glm::angleAxis, without its sin and cos where their values are exact: at a half angle of ±0
// sin gives it back and cos gives 1 (most posed bones turn about one or two of their axes).
glm::dquat turnAbout(double radians, const glm::dvec3& axis) {
  const double half = radians * 0.5;
  if (half == 0) return glm::dquat(1.0, axis * half);
  return glm::angleAxis(radians, axis);
}
}  // namespace

glm::dquat rotationFromAngles(double yaw, double pitch, double roll) {
  // glm's angleAxis is right-handed, which is the sense of anim/rotation.hpp on every axis.
  const glm::dquat q = turnAbout(glm::radians(yaw), kY) * turnAbout(glm::radians(pitch), kX) *
                       turnAbout(glm::radians(roll), kZ);
  return glm::normalize(q);
}

glm::dquat rotationFromAngles(const BoneAngles& a) { return rotationFromAngles(a.yaw, a.pitch, a.roll); }

BoneAngles anglesFromRotation(const glm::dquat& q) {
  // M = Y(a) X(b) Z(c): M[2] (third column) = (sin a cos b, -sin b, cos a cos b).
  const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
  BoneAngles a;
  const double cosPitch = std::hypot(m[2][0], m[2][2]);
  if (cosPitch > 1e-12) {
    const double yaw = std::atan2(m[2][0], m[2][2]);
    // Near the lock yaw is poorly determined, so pitch and roll are read from N = Y(-yaw) M =
    // X(b) Z(c), whose entries cos b, sin b, cos c, sin c are well conditioned: whatever yaw
    // came out, the three together give M back to rounding (asin of -M[2][1] lost digits).
    const glm::dmat3 n = glm::mat3_cast(glm::angleAxis(-yaw, kY)) * m;
    a.yaw = glm::degrees(yaw);
    a.pitch = glm::degrees(std::atan2(-n[2][1], n[2][2]));
    a.roll = glm::degrees(std::atan2(-n[1][0], n[0][0]));
  } else {
    // Gimbal lock: yaw and roll turn about the same axis; give it all to yaw. M[0] = (cos a, 0, -sin a).
    a.pitch = m[2][1] < 0 ? 90 : -90;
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
