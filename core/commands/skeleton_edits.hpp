#pragma once
// Rest-skeleton edits planned as one undoable edit each: the new skeleton goes into the
// model's header (a SetHeader step), checked by checkSkeleton before anything is committed.
// Pure functions of the document; the Editor and the Bone tool commit the plans.
#include <string>
#include <vector>

#include "core/commands/edit_plan.hpp"
#include "core/geom/vec2.hpp"
#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"

namespace ink {

/// A root (parentId "") with its head at `head`, or a child with its head at the parent's
/// tail; it points at `tail` in the drawing plane (model px). id = the new bone's id.
EditPlan planAddBone(const Document& doc, const std::string& modelId, const std::string& parentId, Vec2 head,
                     Vec2 tail, std::string name);
EditPlan planRenameBone(const Document& doc, const std::string& modelId, const std::string& boneId, std::string name);
/// Children hang from the bone's parent keeping their world rest frame; its bindings go, a
/// binding sharing points with it becomes rigid; instances' bonePoses and "bone:<id>.*"
/// tracks of it go in the same edit.
EditPlan planDeleteBone(const Document& doc, const std::string& modelId, const std::string& boneId);
/// Keeps the bone's world rest frame; refuses cycles; keeps parents first.
EditPlan planSetBoneParent(const Document& doc, const std::string& modelId, const std::string& boneId,
                           const std::string& parentId);
/// Length and rest rotation relative to the parent; children sitting at its tail move with it.
EditPlan planSetBoneRest(const Document& doc, const std::string& modelId, const std::string& boneId, double length,
                         BoneAngles rest);
/// The Bone tool's tail drag: the bone turns about its head in the drawing plane so its tail
/// lands on `tail` (model px), and takes the length that puts it there.
EditPlan planTurnBoneTo(const Document& doc, const std::string& modelId, const std::string& boneId, Vec2 tail);
EditPlan planSetBoneLimits(const Document& doc, const std::string& modelId, const std::string& boneId,
                           const JointLimits& limits);

// Bindings and order overrides (binding_edits.cpp).
EditPlan planBindToBone(const Document& doc, const std::string& modelId, const std::string& partId,
                        const std::string& curveId, const std::string& boneId);
EditPlan planSetBindingWeights(const Document& doc, const std::string& modelId, const std::string& partId,
                               const std::string& curveId, const std::string& secondBoneId,
                               std::vector<WeightKnot> weights);
EditPlan planUnbind(const Document& doc, const std::string& modelId, const std::string& partId,
                    const std::string& curveId);
EditPlan planAddOrderOverride(const Document& doc, const std::string& modelId, OrderOverride override);
EditPlan planRemoveOrderOverride(const Document& doc, const std::string& modelId, const std::string& overrideId);

/// The edit that gives `modelId` the skeleton `after` (checked first), labelled `label`.
/// Shared by the plans above.
EditPlan planSkeleton(const Document& doc, const std::string& modelId, Skeleton after, const char* label);
/// The model, or null.
const DocumentModel* findModel(const Document& doc, const std::string& modelId);

}  // namespace ink
