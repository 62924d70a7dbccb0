#pragma once
// Inverse kinematics of a group hierarchy: the angles of a chain of groups (each the parent of
// the next) that bring a point carried by the chain's end group to a target, in the drawing's
// plane. Every group turns about its anchor as in forward kinematics (group_turns.hpp) and
// within its joint limits. Drawing px.
#include <cstddef>
#include <vector>

#include "core/base/result.hpp"
#include "core/group/group_turns.hpp"

namespace ink {

/// How a reach ended.
struct GroupReach {
  bool reached = false;  // the point is within the tolerance of the target
  double distance = 0;   // point to target after the solve, px
  int sweeps = 0;        // passes over the chain
};

/// The chain of `count` groups ending at group index `end`, root first (fewer when the
/// hierarchy is shorter); count 0 reaches up to the root. Empty when `end` is out of range.
std::vector<std::size_t> groupChainEndingAt(const std::vector<PointGroup>& groups, std::size_t end, std::size_t count);

/// Turns the chain's groups so that `point` (in the rest drawing, carried by the chain's end
/// group) reaches `target` (where the point is drawn once turned): `angles` (by group id) is
/// updated for the chain's groups, every other angle is left as it is (the groups above the
/// chain carry it where they turn it now). Each pass bends each pair of groups analytically as a
/// limb, from the end towards the root, the groups after the pair held as they are (keeping
/// the side each bends to now), then descends cyclically from the end towards the root,
/// until the point is within `tolerance` px or `maxSweeps` passes; the limits are applied after every turn, so
/// a target they forbid is reached as near as they allow. Out of reach the chain points at the
/// target. A point on the anchor of every group of the chain cannot be moved: nothing turns.
/// Refused (angles untouched) for an empty chain, one naming a group out of range or not a
/// parent-to-child run, and a point or target that is not finite. The angles stay finite.
Result<GroupReach> reachWithGroups(const std::vector<PointGroup>& groups, GroupAngles& angles,
                                   const std::vector<std::size_t>& chain, Vec2 point, Vec2 target,
                                   int maxSweeps = 64, double tolerance = 0.01);

}  // namespace ink
