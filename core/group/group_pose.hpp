#pragma once
// Posing a group hierarchy (forward kinematics of groups): each group turns about its anchor
// by an angle; a child's anchor is carried by its parent, so turning the upper arm carries the
// forearm and the hand.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/group/point_group.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Angle (degrees) per group id; groups not listed stay at 0.
using GroupAngles = std::vector<std::pair<std::string, double>>;

/// Turns the control points of `drawing` by the hierarchy posed at `angles`: a point moves
/// with the deepest group that holds it (that group's transform composes its ancestors').
/// Groups whose parent is missing, or that sit on a cycle, are treated as roots.
/// Groups at angle 0 (or a whole turn) move nothing: an unposed drawing stays bit for bit.
void poseDrawing(std::vector<Stroke>& drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles);
/// The same on a run of strokes (one instance's in-between inside a frame's drawing).
void poseDrawing(std::span<Stroke> drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles);

}  // namespace ink
