#include "core/rig/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/rig/chain_pose.hpp"

namespace ink {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

IkResult refused() { return {false, std::numeric_limits<double>::infinity(), 0}; }

// Solvers see the pose sized to the bones (missing entries are the rest).
bool prepare(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain, const glm::dvec3& target,
             ChainPose& frames) {
  if (!finite(target)) return false;
  if (pose.size() < skeleton.bones.size()) pose.resize(skeleton.bones.size(), glm::dquat{1, 0, 0, 0});
  return frames.reset(skeleton, pose, chain);
}

glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& otherwise) {
  const double l = glm::length(v);
  return l > 1e-12 ? v / l : otherwise;
}

// The part of v across `axis` (a unit vector), or zero.
glm::dvec3 across(const glm::dvec3& v, const glm::dvec3& axis) { return v - axis * glm::dot(v, axis); }

// Which way the joint goes, across the line from the upper head to the target: towards the
// pole; with the pole on that line, the way the limb bends now; straight now too, up on the
// picture plane (or, for a line straight into the picture, up the screen).
glm::dvec3 bendDirection(const glm::dvec3& towardsTarget, const glm::dvec3& toPole, const glm::dvec3& toJoint,
                         double scale) {
  for (const glm::dvec3& v : {toPole, toJoint}) {
    const glm::dvec3 a = across(v, towardsTarget);
    if (glm::length(a) > 1e-9 * std::max(scale, 1.0)) return glm::normalize(a);
  }
  const glm::dvec3 up = glm::cross(towardsTarget, glm::dvec3{0, 0, 1});
  return glm::length(up) > 1e-9 ? glm::normalize(up) : glm::dvec3{0, -1, 0};
}

}  // namespace

IkChain chainEndingAt(const Skeleton& skeleton, std::size_t endBone, std::size_t count) {
  IkChain chain;
  const std::size_t n = skeleton.bones.size();
  for (std::size_t i = endBone; i < n && chain.size() < count;) {
    chain.push_back(i);
    const std::string& parentId = skeleton.bones[i].parentId;
    const std::size_t p = parentId.empty() ? kNoBone : skeleton.boneIndex(parentId);
    if (p >= i) break;  // a root (or a parent listed after its child, which FK treats as none)
    i = p;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

IkResult solveTwoBone(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain,
                      const glm::dvec3& target, const glm::dvec3& pole, double tolerance) {
  ChainPose frames;
  if (chain.size() != 2 || !finite(pole) || !prepare(skeleton, pose, chain, target, frames)) return refused();
  const glm::dvec3 shoulder = frames.head(0), elbow = frames.head(1), hand = frames.end();
  const double upper = glm::length(elbow - shoulder), lower = frames.bone(1).length;
  const double reach = upper + lower;

  // Along the line to the target, the elbow sits where the law of cosines puts it, clamped
  // so that out of reach the limb is straight and too close it is folded.
  const glm::dvec3 toTarget = target - shoulder;
  const double d = glm::length(toTarget);
  const glm::dvec3 towards = unitOr(toTarget, unitOr(hand - shoulder, unitOr(elbow - shoulder, {1, 0, 0})));
  const glm::dvec3 bend = bendDirection(towards, pole - shoulder, elbow - shoulder, reach);
  const glm::dvec3 planeNormal = glm::cross(towards, bend);
  glm::dvec3 newElbow = shoulder;
  if (upper > 0) {
    const double c = d > 0 ? std::clamp((upper * upper + d * d - lower * lower) / (2 * upper * d), -1.0, 1.0) : -1.0;
    const double s = std::sqrt(std::max(0.0, 1 - c * c));
    newElbow = shoulder + upper * (c * towards + s * bend);
    frames.setPose(0, frames.poseFor(0, swingBetween(elbow - shoulder, newElbow - shoulder, planeNormal) * frames.world(0)));
  }
  // The forearm points at the target from where the elbow went (held back by its limits,
  // perhaps): on it when reachable, straight out beyond it, folded back short of it.
  const glm::dvec3 forearm = frames.end() - frames.head(1);
  const glm::dvec3 aim = unitOr(target - frames.head(1), towards);
  frames.setPose(1, frames.poseFor(1, swingBetween(forearm, aim, planeNormal) * frames.world(1)));

  frames.writeTo(pose);
  const double distance = glm::length(target - frames.end());
  return {distance <= tolerance, distance, 1};
}

IkResult solveChain(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain,
                    const glm::dvec3& target, int maxIterations, double tolerance) {
  ChainPose frames;
  if (!prepare(skeleton, pose, chain, target, frames)) return refused();
  IkResult result;
  double distance = glm::length(target - frames.end());
  for (int sweep = 0; sweep < maxIterations && distance > tolerance; ++sweep) {
    result.iterations = sweep + 1;
    // From the end towards the root, each joint turns so that the end points at the target.
    for (std::size_t k = frames.size(); k-- > 0 && distance > tolerance;) {
      const glm::dvec3 pivot = frames.head(k);
      const glm::dquat turn = swingBetween(frames.end() - pivot, target - pivot, {0, 0, 1});
      frames.setPose(k, frames.poseFor(k, turn * frames.world(k)));
      distance = glm::length(target - frames.end());
    }
  }
  frames.writeTo(pose);
  result.distance = distance;
  result.reached = distance <= tolerance;
  return result;
}

}  // namespace ink
