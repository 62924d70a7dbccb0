#pragma once
// The model-space frames of one IK chain, kept up to date cheaply while a solver turns its
// joints one at a time (only the joints after the turned one move). Same composition as
// boneFrames: frame = parent frame * translate(head) * rotate(rest * pose).
#include <cstddef>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/rig/bone.hpp"

namespace ink {

/// The shortest turn taking direction `from` to direction `to` (any lengths > 0). Opposite
/// directions turn half a revolution about `fallbackAxis` (made perpendicular to `from`; when
/// it is not usable, about some axis perpendicular to `from`). Identity for a zero vector.
glm::dquat swingBetween(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& fallbackAxis);

class ChainPose {
 public:
  /// Takes the chain's pose rotations and the frame it hangs from. False (nothing usable) when
  /// `chain` is empty, names a bone out of range, is not a parent-to-child run of the skeleton,
  /// or `pose` is shorter than the bones.
  bool reset(const Skeleton& skeleton, const std::vector<glm::dquat>& pose, const std::vector<std::size_t>& chain);

  std::size_t size() const { return joints_.size(); }
  const Bone& bone(std::size_t k) const { return *joints_[k].bone; }
  const glm::dvec3& head(std::size_t k) const { return joints_[k].head; }
  const glm::dquat& world(std::size_t k) const { return joints_[k].world; }
  const glm::dquat& pose(std::size_t k) const { return joints_[k].pose; }
  /// The tail of the chain's last bone, model px.
  const glm::dvec3& end() const { return end_; }

  /// The pose rotation that gives joint k the model-space rotation `world`.
  glm::dquat poseFor(std::size_t k, const glm::dquat& world) const;
  /// Sets joint k's pose rotation, clamped to its bone's limits, and moves the joints after it.
  void setPose(std::size_t k, const glm::dquat& pose);
  /// Writes the chain's pose rotations into `pose` (by bone index).
  void writeTo(std::vector<glm::dquat>& pose) const;

 private:
  struct Joint {
    const Bone* bone = nullptr;
    std::size_t index = 0;
    glm::dquat pose{1, 0, 0, 0}, world{1, 0, 0, 0};
    glm::dvec3 head{0, 0, 0};
  };
  void update(std::size_t from);

  std::vector<Joint> joints_;
  glm::dquat base_{1, 0, 0, 0};  // rotation of the frame the chain's root hangs from
  glm::dvec3 rootHead_{0, 0, 0};  // the chain root's head, model px
  glm::dvec3 end_{0, 0, 0};
};

}  // namespace ink
