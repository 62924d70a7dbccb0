#pragma once
// Poses of an instance's skeleton at a frame: read from its bone tracks ("bone:<id>.yaw",
// ".pitch", ".roll"), else its bonePoses, else rest; written as keys at the frame, the three
// tracks of each posed bone in one timeline edit.
#include <optional>
#include <string>
#include <vector>

#include "core/anim/key.hpp"
#include "core/commands/edit_plan.hpp"
#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"

namespace ink {

const Instance* findInstance(const Scene& scene, const std::string& instanceId);
/// The instance's model, or null (missing instance or model).
const DocumentModel* modelOfInstance(const Document& doc, const std::string& instanceId);

/// Nullopt for a missing instance, model or bone.
std::optional<BoneAngles> bonePoseAt(const Document& doc, const std::string& instanceId, const std::string& boneId,
                                     double frame);
/// Every bone of the instance's skeleton, in skeleton order; empty for a missing instance.
std::vector<BonePose> poseAt(const Document& doc, const std::string& instanceId, double frame);

/// Keys every entry of `pose` whose bone the skeleton has (others are skipped; none at all is
/// refused), clamped to the limits, at `frame`, as one edit labelled `label`.
EditPlan planPoseKeys(const Document& doc, const std::string& instanceId, const std::vector<BonePose>& pose,
                      double frame, KeyInterpolation interpolation, const char* label);

// A bone's pose key as the timeline shows it: one diamond at a frame where any of its three
// tracks has a key. Each edit below changes the keys of all three tracks at that frame in one
// timeline edit (one undo step), or refuses and changes nothing. Frames match within 1e-9.

/// Retimes the pose key at `from` to `to`. Refused when none of the tracks has a key at
/// `from`, or when any of them has a key at `to` (the row already shows a diamond there: two
/// pose keys are never merged). from == to changes nothing.
EditPlan planMoveBoneKey(const Document& doc, const std::string& instanceId, const std::string& boneId, double from,
                         double to);
/// Removes the pose key at `frame` (the tracks left without keys go).
EditPlan planDeleteBoneKey(const Document& doc, const std::string& instanceId, const std::string& boneId,
                           double frame);
/// Gives every key of the pose key at `frame` this interpolation and TCB values (each in
/// -1..1), keeping their values.
EditPlan planSetBoneKeyInterpolation(const Document& doc, const std::string& instanceId, const std::string& boneId,
                                     double frame, KeyInterpolation interpolation, double tension,
                                     double continuity, double bias);

}  // namespace ink
