#pragma once
// Turning a group hierarchy (forward kinematics of groups): each group turns about its anchor
// by an angle (within its joint limits); a child's anchor is carried by its parent, so turning
// the upper arm carries the forearm and the hand. ("Pose" is the skeleton's word, level 2.)
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/group/group_motion.hpp"
#include "core/group/point_group.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Angle (degrees) per group id; groups not listed stay at 0.
using GroupAngles = std::vector<std::pair<std::string, double>>;

/// Turns the control points of `drawing` by the hierarchy posed at `angles`: a point moves
/// with the deepest group that holds it (that group's transform composes its ancestors').
/// Groups whose parent is missing, or that sit on a cycle, are treated as roots. Each angle is
/// taken within its group's limits (a group with limits on that 0 lies outside turns even
/// when no angle names it). Groups at angle 0 (or a whole turn) move nothing: an unturned
/// drawing stays bit for bit.
void turnGroups(std::vector<Stroke>& drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles);
/// The same on a run of strokes (one instance's in-between inside a frame's drawing).
void turnGroups(std::span<Stroke> drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles);

/// True when `angles` turn one of the groups at all (a whole turn is no turn), limits applied.
bool turnsAGroup(const std::vector<PointGroup>& groups, const GroupAngles& angles);

/// Each group's parent by index, -1 for a root: no parent, a missing one, or on a cycle of
/// parents (which makes it a root and breaks the cycle for the groups below it).
std::vector<int> groupParents(const std::vector<PointGroup>& groups);

/// Each group's world motion at `angles` (limits applied), by index: W(g) = W(parent) o R(angle, anchor).
std::vector<GroupMotion> groupMotions(const std::vector<PointGroup>& groups, const GroupAngles& angles);

/// Which group carries each control point (index into `groups`, -1 for none), by curve and
/// point: the deepest group holding it, the first listed among equals.
std::vector<std::vector<int>> pointHolders(std::span<const Stroke> drawing, const std::vector<PointGroup>& groups);

}  // namespace ink
