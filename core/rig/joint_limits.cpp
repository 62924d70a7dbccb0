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

// How far v lies outside [lo, hi] (0 inside).
double outside(double v, double lo, double hi) { return v < lo ? lo - v : v > hi ? v - hi : 0.0; }

// The equivalent of v (whole turns away) nearest the range [lo, hi], and that distance; of two
// as near, the one nearer v itself.
std::pair<double, double> nearestTurn(double v, double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  const double w = v + 360.0 * std::round((mid - v) / 360.0);
  std::pair<double, double> best{v, outside(v, lo, hi)};
  for (double k : {-1.0, 0.0, 1.0}) {
    const double c = w + 360 * k, d = outside(c, lo, hi);
    if (d < best.second || (d == best.second && std::abs(c - v) < std::abs(best.first - v))) best = {c, d};
  }
  return best;
}

double intoRange(double v, double lo, double hi) {
  auto [w, gap] = nearestTurn(v, lo, hi);
  return gap == 0 ? w : std::clamp(w, lo, hi);
}

bool within(const JointLimits& l, const BoneAngles& a) {
  return nearestTurn(a.yaw, l.minYaw, l.maxYaw).second == 0 && nearestTurn(a.pitch, l.minPitch, l.maxPitch).second == 0 &&
         nearestTurn(a.roll, l.minRoll, l.maxRoll).second == 0;
}

// How far apart two rotations are (1 - |cos of half the angle between them|: 0 when equal).
double apart(const glm::dquat& a, const glm::dquat& b) { return 1.0 - std::abs(glm::dot(a, b)); }

}  // namespace

BoneAngles clampToLimits(const JointLimits& l, BoneAngles a) {
  if (!l.on) return a;
  return {intoRange(a.yaw, l.minYaw, l.maxYaw), intoRange(a.pitch, l.minPitch, l.maxPitch),
          intoRange(a.roll, l.minRoll, l.maxRoll)};
}

BoneAngles limitedAngles(const JointLimits& l, const glm::dquat& rotation) {
  const BoneAngles a = anglesFromRotation(rotation);
  if (!l.on) return a;
  const BoneAngles b{wrapped(a.yaw + 180), wrapped(180 - a.pitch), wrapped(a.roll + 180)};
  if (within(l, a)) return clampToLimits(l, a);  // (whole turns into the range)
  if (within(l, b)) return clampToLimits(l, b);
  const BoneAngles ca = clampToLimits(l, a), cb = clampToLimits(l, b);
  return apart(rotationFromAngles(ca), rotation) <= apart(rotationFromAngles(cb), rotation) ? ca : cb;
}

glm::dquat clampToLimits(const JointLimits& l, const glm::dquat& rotation) {
  if (!l.on) return rotation;
  const BoneAngles a = anglesFromRotation(rotation);
  const BoneAngles b{wrapped(a.yaw + 180), wrapped(180 - a.pitch), wrapped(a.roll + 180)};
  if (within(l, a) || within(l, b)) return rotation;
  return rotationFromAngles(limitedAngles(l, rotation));
}

}  // namespace ink
