#include "core/rig/chain_pose.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/rig/bone_rotation.hpp"
#include "core/rig/joint_limits.hpp"

namespace ink {

namespace {

// The parent as boneFrames sees it: a parent listed after its child counts as none.
std::size_t parentOf(const Skeleton& skeleton, std::size_t i) {
  const std::string& parentId = skeleton.bones[i].parentId;
  if (parentId.empty()) return kNoBone;
  const std::size_t p = skeleton.boneIndex(parentId);
  return p < i ? p : kNoBone;
}

glm::dvec3 anyPerpendicular(const glm::dvec3& u) {
  // The axis u is least aligned with gives a well-conditioned cross product.
  const glm::dvec3 a = std::abs(u.x) < 0.6 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0};
  return glm::normalize(glm::cross(u, a));
}

}  // namespace

glm::dquat swingBetween(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& fallbackAxis) {
  const double lf = glm::length(from), lt = glm::length(to);
  if (!(lf > 0) || !(lt > 0)) return {1, 0, 0, 0};
  const glm::dvec3 u = from / lf, v = to / lt;
  const double c = glm::dot(u, v);
  if (c < -1 + 1e-12) {
    glm::dvec3 axis = fallbackAxis - u * glm::dot(fallbackAxis, u);
    const double la = glm::length(axis);
    axis = la > 1e-9 ? axis / la : anyPerpendicular(u);
    return {0, axis.x, axis.y, axis.z};
  }
  // Half-angle form: (1 + cos, sin * axis) normalised is the turn by the angle between them.
  const glm::dvec3 s = glm::cross(u, v);
  return glm::normalize(glm::dquat{1 + c, s.x, s.y, s.z});
}

bool ChainPose::reset(const Skeleton& skeleton, const std::vector<glm::dquat>& pose,
                      const std::vector<std::size_t>& chain) {
  joints_.clear();
  const std::size_t n = skeleton.bones.size();
  if (chain.empty() || pose.size() < n) return false;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (chain[k] >= n) return false;
    if (k > 0 && parentOf(skeleton, chain[k]) != chain[k - 1]) return false;
  }
  // The frame the chain hangs from: its root's ancestors composed upwards (indices fall at
  // every step, so this ends).
  glm::dquat rotation{1, 0, 0, 0};
  glm::dvec3 offset = skeleton.bones[chain[0]].head;
  for (std::size_t a = parentOf(skeleton, chain[0]); a != kNoBone; a = parentOf(skeleton, a)) {
    const Bone& b = skeleton.bones[a];
    const glm::dquat local = b.rest * pose[a];
    offset = b.head + local * offset;
    rotation = local * rotation;
  }
  base_ = rotation;
  rootHead_ = offset;
  joints_.resize(chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k) {
    joints_[k].bone = &skeleton.bones[chain[k]];
    joints_[k].index = chain[k];
    joints_[k].pose = pose[chain[k]];
  }
  update(0);
  return true;
}

glm::dquat ChainPose::poseFor(std::size_t k, const glm::dquat& world) const {
  const glm::dquat& parent = k == 0 ? base_ : joints_[k - 1].world;
  return glm::normalize(glm::inverse(joints_[k].bone->rest) * glm::inverse(parent) * world);
}

void ChainPose::setPose(std::size_t k, const glm::dquat& pose) {
  joints_[k].pose = clampToLimits(joints_[k].bone->limits, glm::normalize(pose));
  update(k);
}

void ChainPose::writeTo(std::vector<glm::dquat>& pose) const {
  for (const Joint& j : joints_) pose[j.index] = j.pose;
}

void ChainPose::update(std::size_t from) {
  for (std::size_t k = from; k < joints_.size(); ++k) {
    Joint& j = joints_[k];
    if (k == 0) {
      j.head = rootHead_;
      j.world = base_ * (j.bone->rest * j.pose);
    } else {
      const Joint& p = joints_[k - 1];
      j.head = p.head + p.world * j.bone->head;
      j.world = p.world * (j.bone->rest * j.pose);
    }
  }
  const Joint& last = joints_.back();
  end_ = last.head + last.world * glm::dvec3{last.bone->length, 0, 0};
}

}  // namespace ink
