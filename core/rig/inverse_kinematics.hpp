#pragma once
// Inverse kinematics: the pose rotations that bring a chain's end (the last bone's tail) to a
// target. Two bones analytically, with a pole giving the bend direction; longer chains by
// cyclic coordinate descent. Both respect the bones' joint limits. Model px.
#include <cstddef>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/base/result.hpp"
#include "core/rig/bone.hpp"

namespace ink {

/// How a solve ended.
struct IkReach {
  bool reached = false;  // the end is within the tolerance of the target
  double distance = 0;   // end to target after the solve, px
  int iterations = 0;    // 1 for the analytic solve
};

/// Both solvers refuse (pose untouched) a chain that is empty, names a bone out of range or is
/// not a parent-to-child run of the skeleton (solveTwoBone: not exactly 2 bones), and a
/// non-finite target or pole. After every joint
/// turn a bone with limits on is clamped to them (rig/joint_limits.hpp clampToLimits), so a
/// target the limits forbid is reported not reached.

/// A chain: bone indices from its root to its end, each the parent of the next.
using IkChain = std::vector<std::size_t>;

/// The chain of `count` bones ending at `endBone` (fewer when the hierarchy is shorter).
IkChain chainEndingAt(const Skeleton& skeleton, std::size_t endBone, std::size_t count);

/// Two-bone limb (chain of exactly 2). Rewrites pose[chain[0]] and pose[chain[1]] so that the
/// end lies on the target, bending in the plane of (upper head, target, pole): the joint moves
/// towards `pole` (a point in model px). Out of reach: the limb straightens and points at the
/// target. Closer than |L1 - L2|: folds as far as it goes. A pole on the line to the target
/// keeps the way the limb bends now; a straight limb then bends up the picture plane (-y).
/// `pose` by bone index (grown with the rest to the bones' count when shorter).
Result<IkReach> solveTwoBone(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain,
                      const glm::dvec3& target, const glm::dvec3& pole, double tolerance = 0.01);

/// Any chain: cyclic coordinate descent from the end towards the root, until the end is within
/// `tolerance` px of the target or `maxIterations` sweeps. Descent alone crawls on nearly
/// straight chains (hundreds of sweeps), so a sweep that leaves the end short goes on with a
/// reaching pass (FABRIK, turned into joint rotations) and a damped least-squares step (see
/// rig/chain_moves.hpp): a few sweeps. A two-bone chain bends as a limb (keeping its bend).
/// Out of reach: straight at the target in one sweep.
Result<IkReach> solveChain(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain,
                    const glm::dvec3& target, int maxIterations = 32, double tolerance = 0.01);

}  // namespace ink
