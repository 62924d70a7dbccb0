#pragma once
// An instance's group hierarchy (level 3) as the camera shows it at one frame, for turning it
// on the canvas: its rest drawing, which group carries each control point, where the instance
// is placed; grabbing a drawn point and reaching for the pointer with the chain of groups that
// carries it (inverse kinematics, core/group/group_reach.hpp); and the angles keyed at a frame,
// all the chain's groups in one timeline edit.
#include <optional>
#include <string>
#include <vector>

#include "core/commands/edit_plan.hpp"
#include "core/doc/document.hpp"
#include "core/group/group_turns.hpp"
#include "core/model/drawing_transform.hpp"

namespace ink {

struct GroupPoseView {
  const DocumentModel* model = nullptr;
  std::string instanceId;
  GroupAngles angles;        // the instance's group angles at the frame (its keys, else its values)
  DrawingTransform place;    // model px -> scene px, the instance's placement on the screen
  std::vector<Stroke> rest;  // the in-between at the instance's coords, model px, unturned
  std::vector<std::vector<int>> holders;  // pointHolders(rest, model->groups)
  std::vector<GroupMotion> world;         // groupMotions at `angles`
};

/// Refused for a missing instance or model, a model without groups, a model with bones (its
/// parts are placed by their bones: pose those), and an instance behind the camera.
Result<GroupPoseView> groupPoseViewAt(const Document& doc, const std::string& instanceId, double frame);

/// A drawn control point of the hierarchy: the group that carries it, where it is at rest
/// (model px) and where it is drawn (scene px).
struct GroupGrab {
  std::size_t group = 0;
  Vec2 restPoint{0, 0}, shown{0, 0};
};

/// The carried control point drawn nearest `scene`, within `reach` scene px; nullopt when none is.
std::optional<GroupGrab> grabGroupPoint(const GroupPoseView& view, Vec2 scene, double reach);

/// The chain of `chainLength` groups (0: up to the root) ending at the grabbed point's group
/// turned so that the point shows at `target` (scene px), within the limits: the new angles of
/// the chain's groups, root first. Refused when the target is not a point.
Result<GroupAngles> reachGroupsTo(const GroupPoseView& view, const GroupGrab& grab, std::size_t chainLength,
                                  Vec2 target);

/// Where each group's anchor is drawn (scene px), by group index.
std::vector<Vec2> shownAnchors(const GroupPoseView& view);

/// Keys each named group's angle (within its limits) at `frame`, one timeline edit labelled
/// `label`; a key already there keeps its interpolation. Refused, nothing changed, for a missing
/// instance, a group the instance's model lacks, an angle that is not a number or beyond
/// +-1,000,000 degrees (the file's range), no angle at all, or a frame below 0.
EditPlan planGroupKeys(const Document& doc, const std::string& instanceId, const GroupAngles& angles, double frame,
                       const char* label);

}  // namespace ink
