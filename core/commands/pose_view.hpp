#pragma once
// An instance's skeleton as the camera shows it at one frame, for posing on the canvas: its
// bones on the screen (RiggedModel::screenBones), and model-space points mapped to the screen
// and back. The mapping is whatever the frame evaluation does (so a bone is grabbed where it
// is drawn): model points are projected as probe bones and the map is linearised locally
// (its null direction is the line of sight in model space).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "core/rig/rigged_model.hpp"
#include "core/doc/document.hpp"

namespace ink {

struct PosedInstance {
  const DocumentModel* model = nullptr;
  Instance instance;  // animated to the frame, holding its whole pose there as its bones' values
  Camera camera;
  std::vector<BonePose> pose;
};

/// Nullopt for a missing instance or model.
std::optional<PosedInstance> posedInstanceAt(const Document& doc, const std::string& instanceId, double frame);
/// The same instance with another pose.
PosedInstance withPose(PosedInstance p, std::vector<BonePose> pose);

std::vector<ScreenBone> screenBonesOf(const PosedInstance& p);

/// The pose context's bones on the screen, kept while the document revision, the instance and
/// the frame stay (the Pose tool draws them on every App frame); the RiggedModel is built again
/// only when the instance's model changed, not for every pose edit of a drag.
class ScreenBonesCache {
 public:
  /// Null for a missing instance or model.
  const std::vector<ScreenBone>* bonesOf(const Document& doc, std::uint64_t revision, const std::string& instanceId,
                                         double frame);

 private:
  bool valid_ = false;
  std::uint64_t revision_ = 0;
  std::string instance_;
  double frame_ = 0;
  std::optional<std::vector<ScreenBone>> bones_;
  bool built_ = false;
  DocumentModel model_;  // what rig_ was built from
  RiggedModel rig_;
};

/// Screen positions (scene px) of model-space points; empty when the evaluation gives none.
std::vector<Vec2> projectModelPoints(const PosedInstance& p, const std::vector<glm::dvec3>& points);

/// The model-space point at `start`'s depth (in the plane through it square to the camera's
/// view axis) that shows at `target` on the screen. Nullopt when the map is degenerate there.
std::optional<glm::dvec3> modelPointUnder(const PosedInstance& p, const glm::dvec3& start, Vec2 target);

/// The camera's view axis in model space (the instance's yaw and pitch turn the model in the
/// scene), unit, oriented so that a right-handed turn about it by a positive angle turns
/// things near `point` clockwise on screen. Nullopt when the map is degenerate there.
std::optional<glm::dvec3> viewAxis(const PosedInstance& p, const glm::dvec3& point);

/// FK on the canvas: `boneId` turned about its head, about the view axis, so that its tail's
/// direction on screen turns by `degrees` (clockwise); the bone's new pose, in the form its
/// joint limits allow (rig/joint_limits.hpp limitedAngles).
std::optional<BonePose> turnInPicture(const PosedInstance& p, const std::string& boneId, double degrees);

/// Out of the picture plane on the canvas, as a trackball: `boneId` turned about its head by
/// `rightDegrees` about the screen's vertical axis and `downDegrees` about its horizontal axis
/// (the camera's axes turned by the instance's roll), its near side going right and down for
/// positive angles; the turn is composed into its world rotation. The bone's new pose, in the
/// form its joint limits allow.
std::optional<BonePose> turnOutOfPicture(const PosedInstance& p, const std::string& boneId, double rightDegrees,
                                         double downDegrees);

/// IK: the chain of `chainLength` bones ending at `endBoneId` reaching for `target` (scene px);
/// the new poses of the chain's bones, root first. Nullopt when there is no chain or the
/// target cannot be mapped into the model.
std::optional<std::vector<BonePose>> reachPose(const PosedInstance& p, const std::string& endBoneId,
                                               std::size_t chainLength, Vec2 target);

/// The two-bone limb ending at `endBoneId` bent the other way: its end where it is, its joint
/// mirrored across the line from its root to the end (a knee or elbow turned to bend the other
/// way; joint limits apply). The new poses of its two bones, root first; nullopt when the bone
/// has no parent to make a limb with.
std::optional<std::vector<BonePose>> flippedBendPose(const PosedInstance& p, const std::string& endBoneId);

}  // namespace ink
