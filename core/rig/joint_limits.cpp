#include "core/rig/joint_limits.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

double wrapped(double degrees) {  // into (-180, 180]
  double d = std::fmod(degrees, 360.0);
  if (d <= -180) d += 360;
  if (d > 180) d -= 360;
  return d;
}

bool within(const JointLimits& l, const BoneAngles& a) {
  return a.yaw >= l.minYaw && a.yaw <= l.maxYaw && a.pitch >= l.minPitch && a.pitch <= l.maxPitch &&
         a.roll >= l.minRoll && a.roll <= l.maxRoll;
}

// How far apart two rotations are (1 - |cos of half the angle between them|: 0 when equal).
double apart(const glm::dquat& a, const glm::dquat& b) { return 1.0 - std::abs(glm::dot(a, b)); }

}  // namespace

BoneAngles clampToLimits(const JointLimits& l, BoneAngles a) {
  if (!l.on) return a;
  return {std::clamp(a.yaw, l.minYaw, l.maxYaw), std::clamp(a.pitch, l.minPitch, l.maxPitch),
          std::clamp(a.roll, l.minRoll, l.maxRoll)};
}

glm::dquat clampToLimits(const JointLimits& l, const glm::dquat& rotation) {
  if (!l.on) return rotation;
  const BoneAngles a = anglesFromRotation(rotation);
  const BoneAngles b{wrapped(a.yaw + 180), wrapped(180 - a.pitch), wrapped(a.roll + 180)};
  if (within(l, a) || within(l, b)) return rotation;
  const glm::dquat ca = rotationFromAngles(clampToLimits(l, a)), cb = rotationFromAngles(clampToLimits(l, b));
  return apart(ca, rotation) <= apart(cb, rotation) ? ca : cb;
}

}  // namespace ink
